// Dispatch of the telar_core subcommands to their files.
#include "CliCommands.h"

#include "ArgParser.h"

#include <QCoreApplication>

#include <memory>

namespace telar::cli {

// SceneCommands.cpp
int runPlugins(const std::vector<std::string>& args);
int runSchema(const std::vector<std::string>& args);
int runNew(const std::vector<std::string>& args);
int runRun(const std::vector<std::string>& args);
// RecordingCommands.cpp
int runInfo(const std::vector<std::string>& args);
int runExport(const std::vector<std::string>& args);

std::string extraUsage() {
    return "  plugins [--json]\n"
           "  schema ID [--json]\n"
           "  new SCENE_ID -o FILE\n"
           "  run SCENE_ID|FILE [--duration S] [--fps F] [--record REC] [--threads T]\n"
           "          [--set KEY=VALUE]... [--action T:ID[:on|off]]... [--json]\n"
           "  info REC\n"
           "  export REC --format obj-pc2|png|mp4 -o OUT\n"
           "exit codes: 0 done, 2 bad input, 3 the simulation became unhealthy,\n"
           "            4 I/O failure (a file cannot be read or written; the OS reason is given),\n"
           "            130 interrupted\n";
}

std::optional<int> runExtraCommand(const std::string& cmd, int argc, char** argv,
                                   const std::vector<std::string>& args) {
    using Fn = int (*)(const std::vector<std::string>&);
    Fn fn = nullptr;
    if (cmd == "plugins")
        fn = runPlugins;
    else if (cmd == "schema")
        fn = runSchema;
    else if (cmd == "new")
        fn = runNew;
    else if (cmd == "run")
        fn = runRun;
    else if (cmd == "info")
        fn = runInfo;
    else if (cmd == "export")
        fn = runExport;
    if (!fn)
        return std::nullopt;
    QCoreApplication app(argc, argv); // plugin loading and file access need an application
    return fn(args);
}

} // namespace telar::cli
