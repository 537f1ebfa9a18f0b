#pragma once
#include "scene/SceneDescription.h"

#include <QString>

#include <optional>

namespace telar {
class PluginRegistry;
}

namespace telar::desktop {

struct CommandLine;

/// How telar starts for a command line (after parsing).
struct StartPlan {
    std::optional<SceneDescription> description; ///< the scene to start with
    /// A FILE that cannot be opened: the window opens an empty scene and shows this in a
    /// dialog (started from a file manager, there is no terminal to read stderr in).
    QString problem;
    /// The recording to show (--play REC, or a .telarrec FILE that could be read).
    QString play;
    int exitCode = 0; ///< != 0: quit at once (bad input of a batch use: --grab)
};
/// Reads FILE or builds --scene, applies --set; every problem also goes to stderr as one
/// line. Bad input is fatal (exit 2) only for batch uses and for --scene/--set.
StartPlan planStart(const PluginRegistry& reg, const CommandLine& cl);

/// The whole of telar's main(): parses the command line (before any display is needed, so
/// bad arguments exit 2 even without one), loads the plugins, then either opens the main
/// window, or grabs a capture (--grab) or measures rates (--measure) and quits.
int runApplication(int argc, char** argv);

} // namespace telar::desktop
