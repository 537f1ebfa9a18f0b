// Physics-only build: telar-cli has just `bench`.
#include "CliCommands.h"

namespace telar::cli {
std::string extraUsage() {
    return {};
}
std::optional<int> runExtraCommand(const std::string&, int, char**,
                                   const std::vector<std::string>&) {
    return std::nullopt;
}
} // namespace telar::cli
