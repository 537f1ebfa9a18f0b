#pragma once
// The subcommands that need telar_core (Qt): plugins, schema, new, run, info, export.
#include <optional>
#include <string>
#include <vector>

namespace telar::cli {

/// Usage lines of the commands available in this build.
std::string extraUsage();
/// Runs `cmd` when this build has it; nullopt when it does not.
std::optional<int> runExtraCommand(const std::string& cmd, int argc, char** argv,
                                   const std::vector<std::string>& args);

} // namespace telar::cli
