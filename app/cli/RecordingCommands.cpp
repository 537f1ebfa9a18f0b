// info, export. (Being implemented.)
#include "ArgParser.h"

#include <iostream>
#include <string>
#include <vector>

namespace telar::cli {
int runInfo(const std::vector<std::string>&) {
    std::cerr << "telar-cli info: not implemented yet\n";
    return 2;
}
int runExport(const std::vector<std::string>&) {
    std::cerr << "telar-cli export: not implemented yet\n";
    return 2;
}
} // namespace telar::cli
