// Dispatch of the telar_core subcommands to their files.
#include "CliCommands.h"

#include "ArgParser.h"
#include "SweepCommand.h"

#include <QCoreApplication>

#include <memory>

namespace telar::cli {

// SceneCommands.cpp
int runPlugins(const std::vector<std::string>& args);
int runSchema(const std::vector<std::string>& args);
int runNew(const std::vector<std::string>& args);
int runRun(const std::vector<std::string>& args);
// FabricCommands.cpp
int runFabrics(const std::vector<std::string>& args);
int runMeasure(const std::vector<std::string>& args);
// RecordingCommands.cpp
int runInfo(const std::vector<std::string>& args);
int runExport(const std::vector<std::string>& args);

namespace {
struct Command {
    const char* name;
    int (*run)(const std::vector<std::string>&);
    const char* usage;  ///< its usage lines, each starting with two spaces and the name
    const char* detail; ///< what it does and what each option means, for COMMAND --help
    std::string (*help)() = nullptr; ///< when set, the whole COMMAND --help text instead
};

const Command kCommands[] = {
    {"plugins", runPlugins, "  plugins [--json]\n",
     "Lists the scene and force plugins found, and every plugin that failed to load with\n"
     "its reason.\n"
     "  --json            one JSON object\n"},
    {"schema", runSchema, "  schema ID [--json]\n",
     "The parameters of a scene or force plugin: key, type, default, range, unit. The keys\n"
     "are those of `run --set` (scene.KEY, force.N.KEY, simulation.KEY).\n"
     "  --json            one JSON object\n"},
    {"new", runNew, "  new SCENE_ID -o FILE\n",
     "Writes a new scene file with the defaults of a scene type.\n"
     "  -o FILE           the .telar file to write (an existing file is replaced whole)\n"},
    {"run", runRun,
     "  run SCENE_ID|FILE [--duration S] [--fps F] [--record REC] [--threads T]\n"
     "          [--set KEY=VALUE]... [--action T:ID[:on|off]]... [--json]\n",
     "Simulates a scene type (with its defaults) or a scene file and prints a summary.\n"
     "  --duration S      simulated seconds (default: the scene's)\n"
     "  --set KEY=VALUE   set a parameter first (repeatable), e.g. scene.columns=40,\n"
     "                    force.2.velocity=[6,0,0] (the flag's wind),\n"
     "                    simulation.integrator=xpbd;\n"
     "                    `telar-cli schema SCENE_ID` lists the keys\n"
     "  --action T:ID[:on|off]\n"
     "                    play a scene action at simulated time T (repeatable)\n"
     "  --record REC      record the run to a .telarrec file\n"
     "  --fps F           frames per second of the recording\n"
     "  --threads T       worker threads (results do not depend on it)\n"
     "  --json            print the summary as one JSON object\n"},
    {"fabrics", runFabrics, "  fabrics [--json]\n",
     "Lists the fabric presets (the `fabric` key of a scene): areal density, bending\n"
     "rigidity along warp and weft, and the publications their values come from; a value\n"
     "made up for Telar is marked illustrative.\n"
     "  --json            one JSON object\n"},
    {"measure", runMeasure,
     "  measure cantilever|drape --fabric ID [--spacing MM] [--direction warp|weft]\n"
     "          [--model springs|energies] [--duration S] [--json] [--profile]\n",
     "Simulates Peirce's cantilever test (ASTM D1388) on a 25 mm strip of a fabric: the\n"
     "overhang l at which its tip lies 41.5 degrees below the platform's edge, the bending\n"
     "length c = l/2 and the flexural rigidity G = w c^3, against the fabric's own\n"
     "(B/w)^(1/3). Or Cusick's drape test (ISO 9073-9): a 300 mm disc of the fabric held\n"
     "on a 180 mm disc, settled; the drape coefficient DC = (A_shadow - A_disc) /\n"
     "(A_specimen - A_disc) from its shadow, and the number of folds (nodes).\n"
     "  --fabric ID       a preset (telar-cli fabrics)\n"
     "  --spacing MM      particle spacing, mm (default 5)\n"
     "  --direction D     cantilever: warp (default) or weft, the strip's length along it\n"
     "  --model M         the cloth's internal forces: springs (springs and bending\n"
     "                    elements, default) or energies (the study's, seed section 2;\n"
     "                    explicit integration, slower)\n"
     "  --duration S      drape: simulated seconds to settle (default: by the fabric)\n"
     "  --json            one JSON object\n"
     "  --profile         drape, with --json: the shadow's radius every degree\n"},
    {"info", runInfo, "  info REC\n",
     "Describes a recording: its scene, frames, duration and checksums.\n"},
    {"export", runExport, "  export REC --format obj-pc2|png|mp4 -o OUT\n",
     "Exports a recording.\n"
     "  --format obj-pc2  an OBJ mesh and a PC2 point cache beside it (Blender, Maya)\n"
     "  --format png      a new folder OUT of numbered PNG frames\n"
     "  --format mp4      an H.264 video (needs ffmpeg)\n"
     "  -o OUT            the file or folder to write\n"},
    {"sweep", runSweep,
     "  sweep SPEC.json -o DIR [--executor local|slurm] [-j N]\n"
     "          [--partition P] [--time LIMIT] [--cpus-per-task C] [--sbatch-arg ARG]...\n"
     "          [--plot PNG --plot-y QUANTITY [--plot-x KEY] [--plot-series KEY]]\n",
     "", sweepHelpText},
    {"fit", runFit,
     "  fit SPEC.json -o DIR --key KEY --from A --to B --quantity QUANTITY --target T\n"
     "          [--format TEXT] [--tolerance REL] [--runs N] [--rounds R] [executor options]\n",
     "", fitHelpText},
};

const Command* findCommand(const std::string& cmd) {
    for (const Command& c : kCommands)
        if (cmd == c.name)
            return &c;
    return nullptr;
}
} // namespace

std::string extraUsage() {
    std::string out;
    for (const Command& c : kCommands)
        out += c.usage;
    return out;
}

std::string extraCommandUsage(const std::string& cmd) {
    const Command* c = findCommand(cmd);
    if (!c)
        return std::string();
    return c->help ? c->help() : std::string(c->usage) + c->detail;
}

bool hasExtraCommand(const std::string& cmd) {
    return findCommand(cmd) != nullptr;
}

std::string exitCodesUsage() {
    return "exit codes: 0 done, 2 bad input, 3 the simulation became unhealthy,\n"
           "            4 a file could not be read or written (the system's reason is given),\n"
           "            5 some runs of a sweep or fit failed, 6 fit found no answer,\n"
           "            130 interrupted\n";
}

std::optional<int> runExtraCommand(const std::string& cmd, int argc, char** argv,
                                   const std::vector<std::string>& args) {
    const Command* c = findCommand(cmd);
    if (!c)
        return std::nullopt;
    QCoreApplication app(argc, argv); // plugin loading and file access need an application
    return c->run(args);
}

} // namespace telar::cli
