// plugins, schema, new, run. (Being implemented.)
#include "ArgParser.h"

#include <iostream>
#include <string>
#include <vector>

namespace telar::cli {
namespace {
int notYet(const char* what) {
    std::cerr << "telar-cli " << what << ": not implemented yet\n";
    return 2;
}
} // namespace
int runPlugins(const std::vector<std::string>&) {
    return notYet("plugins");
}
int runSchema(const std::vector<std::string>&) {
    return notYet("schema");
}
int runNew(const std::vector<std::string>&) {
    return notYet("new");
}
int runRun(const std::vector<std::string>&) {
    return notYet("run");
}
} // namespace telar::cli
