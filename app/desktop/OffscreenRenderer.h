#pragma once
#include "SceneInfo.h"

#include <QImage>
#include <QSize>

#include <memory>

namespace telar::desktop {

class Viewport;

/// Saves `image` as a PNG at `path` through a fresh temporary renamed into place (never
/// through a planted link). Empty when done, else "PATH: cannot write: REASON".
QString savePng(const QImage& image, const QString& path);

/// Renders frames of a scene into images through a Viewport of its own (a top-level
/// window: Qt 3D needs a real, OpenGL-capable display such as Xvfb; the offscreen QPA
/// platform cannot render it). Used by --grab of recordings, the PNG/MP4 exports and
/// telar-cli (which runs `telar --export`).
class OffscreenRenderer {
public:
    OffscreenRenderer(SceneInfoPtr scene, QSize size);
    ~OffscreenRenderer();

    /// Waits for the textures (at most timeoutMs); lists those that failed.
    QStringList settle(int timeoutMs = 30000);
    /// Shows `frame` and captures it. Null image when nothing was rendered in time.
    QImage render(const FramePtr& frame, int timeoutMs = 30000);
    Viewport* viewport() const { return view_.get(); }

private:
    std::unique_ptr<Viewport> view_;
    bool first_ = true;
};

} // namespace telar::desktop
