#pragma once
#include "ViewMode.h"
#include "scene/SceneDescription.h"

#include <QSize>
#include <QString>

namespace telar {
class PluginRegistry;
}

namespace telar::desktop {

/// telar --grab: steps a Runner on this thread exactly to the requested simulated time
/// (deterministic, independent of the machine's speed), shows that frame in a Viewport,
/// captures it with QRenderCapture once the textures have loaded, and writes the PNG.
class GrabSession {
public:
    GrabSession(const PluginRegistry& registry, SceneDescription description);
    /// Exit code: 0 written, 1 could not render or write, 2 bad scene, 3 unhealthy (the
    /// image is still written, to show what went wrong).
    int run(const QString& pngPath, double after, QSize size, bool hideCloths = false,
            ViewMode mode = ViewMode::Shaded);

private:
    const PluginRegistry& registry_;
    SceneDescription desc_;
};

} // namespace telar::desktop
