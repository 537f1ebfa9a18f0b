#pragma once
// Turning a recording back into something the viewport can show and the simulation can
// resume from.
#include "SceneInfo.h"

#include "scene/SceneDescription.h"

#include <QString>

#include <functional>
#include <optional>

namespace telar {
class PluginRegistry;
class RecordingReader;
class Runner;
} // namespace telar

namespace telar::desktop {

/// The topology and look of a recording. The look is rebuilt by the scene plugin from the
/// embedded scene description when the plugin is installed and builds the same topology;
/// otherwise the look stored in the recording is used and *note says why (one line for
/// the status bar).
SceneInfoPtr sceneInfoOfRecording(const RecordingReader& rec, const PluginRegistry& reg,
                                  QString* note);

/// The scene description embedded in a recording (nullopt + *error when it cannot be used).
std::optional<SceneDescription> descriptionOfRecording(const RecordingReader& rec,
                                                       const PluginRegistry& reg, QString* error);

/// Puts `runner` at recorded frame k, to resume from there with `current` (the document's
/// description, possibly edited since).
///
/// The recording holds positions but not velocities; it holds the scene description and
/// every action, and the simulation is deterministic, so re-running it to the frame's time
/// restores positions, velocities, force and controller state exactly. That is checked
/// against the recorded positions. Then `current` is applied (live where possible). When the
/// re-run does not reproduce the frame (the recording had live edits), or `current` needs a
/// rebuild, the state is transferred instead: positions from the frame, velocities from the
/// finite difference with the previous frame, the controller state by saveState/restoreState
/// of the re-run; *note says so. False + *error if the topology differs.
///
/// `progress` (may be empty) is called now and then with the share done, 0 to 1, on the
/// thread that runs this.
bool branchRunner(Runner& runner, const RecordingReader& rec, std::uint64_t k,
                  const SceneDescription& current, const PluginRegistry& reg, QString* note,
                  QString* error, const std::function<void(double)>& progress = {});

/// Largest |difference| between the runner's cloth positions and frame k of rec.
double positionError(const Runner& runner, const FrameSnapshot& frame);

} // namespace telar::desktop
