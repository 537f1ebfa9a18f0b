#pragma once
#include <string>
#include <vector>

namespace telar::cli {

/// `telar-cli bench`: runs the hang/drop scenarios and prints figures. Returns the exit code.
int runBench(const std::vector<std::string>& args);

} // namespace telar::cli
