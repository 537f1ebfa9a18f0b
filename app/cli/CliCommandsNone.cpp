// Physics-only build: telar-cli has just `bench`.
#include "CliCommands.h"

namespace telar::cli {
std::string extraUsage() {
    return {};
}
std::string extraCommandUsage(const std::string&) {
    return {};
}
bool hasExtraCommand(const std::string&) {
    return false;
}
std::string exitCodesUsage() {
    return "exit codes: 0 done, 2 bad input, 3 the simulation became unhealthy\n";
}
std::optional<int> runExtraCommand(const std::string&, int, char**,
                                   const std::vector<std::string>&) {
    return std::nullopt;
}
} // namespace telar::cli
