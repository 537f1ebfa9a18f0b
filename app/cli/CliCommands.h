#pragma once
// The subcommands that need telar_core (Qt): plugins, schema, new, run, info, export.
#include <optional>
#include <string>
#include <vector>

namespace telar::cli {

/// Usage lines of the commands available in this build.
std::string extraUsage();
/// The usage lines of one of those commands ("  run SCENE_ID|FILE ..."); empty when this
/// build has no such command or the command prints its own help.
std::string extraCommandUsage(const std::string& cmd);
/// Whether this build has the command.
bool hasExtraCommand(const std::string& cmd);
/// The exit codes every command shares, as the usage texts end with them.
std::string exitCodesUsage();
/// Runs `cmd` when this build has it; nullopt when it does not.
std::optional<int> runExtraCommand(const std::string& cmd, int argc, char** argv,
                                   const std::vector<std::string>& args);

} // namespace telar::cli
