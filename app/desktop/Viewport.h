#pragma once
#include "SceneInfo.h"

#include <QElapsedTimer>
#include <QImage>
#include <QVector3D>
#include <QWidget>

#include <functional>
#include <vector>

namespace Qt3DCore {
class QEntity;
class QTransform;
} // namespace Qt3DCore
namespace Qt3DExtras {
class Qt3DWindow;
}
namespace Qt3DRender {
class QRenderCapture;
class QAbstractTexture;
} // namespace Qt3DRender

namespace telar::desktop {

class ClothMesh;
class SkyBackground;

/// The 3D view: cloths as dynamic meshes, bodies as spheres, the scene's props, a sky
/// gradient and a directional light, seen through an orbit camera (left drag orbits,
/// right or middle drag — or Shift+left — pans, the wheel zooms).
///
/// It never touches the simulation: it pulls the newest FrameSnapshot from a frame source
/// at display rate and uploads it only when it is new.
class Viewport : public QWidget {
    Q_OBJECT
public:
    explicit Viewport(QWidget* parent = nullptr);
    ~Viewport() override;

    /// Rebuilds the 3D scene for a new topology/look. Keeps the camera unless resetCamera.
    void setScene(SceneInfoPtr info, bool resetCamera);
    /// Uploads one frame at once (also called by the frame-source timer).
    void setFrame(const FramePtr& frame);
    /// Called about 60 times a second; returns the newest frame (may be the same as before).
    void setFrameSource(std::function<FramePtr()> source);

    CameraSpec camera() const;
    void setCamera(const CameraSpec& c);
    /// Back to the scene's camera (SceneLook::camera or the description's camera).
    void resetView();
    void setHomeCamera(const CameraSpec& c) { home_ = c; }

    /// Renders continuously (true) or only when something changed (false, the default:
    /// keeps the CPU for the simulation when Mesa renders in software).
    void setAlwaysRender(bool always);
    /// Shows or hides every cloth (props and bodies stay).
    void setClothsVisible(bool visible);
    /// Captures the next rendered frame through Qt3DRender::QRenderCapture.
    void capture(std::function<void(const QImage&)> done);
    /// True once every texture has loaded (or failed); failures are listed in *errors.
    bool texturesSettled(QStringList* errors = nullptr) const;
    /// Textures refused before loading ("path (why)"), also listed by texturesSettled().
    const QStringList& refusedTextures() const { return refusedTextures_; }

    /// At most this share of wall time goes to drawing (1 = no limit). When the simulation
    /// cannot keep real time, the main window lowers it so that software rendering does
    /// not take the CPU the simulation needs; the frame cost is the engine's frame interval
    /// right after an upload.
    void setRenderDutyCycle(double share) { dutyCycle_ = share; }
    double frameCostMs() const { return frameCostMs_; }

    /// New frames uploaded (and so drawn) per second, over the last second.
    double framesPerSecond() const { return fps_; }
    std::uint64_t framesDrawn() const { return framesDrawn_; }
    /// Frames of Qt 3D's aspect engine (Qt3DLogic::QFrameAction), for comparison.
    std::uint64_t engineFrames() const { return engineFrames_; }
    const SceneInfoPtr& scene() const { return scene_; }

Q_SIGNALS:
    void cameraChanged();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void pullFrame();
    void applyCamera();
    void buildProps(const SceneLook& look);

    Qt3DExtras::Qt3DWindow* window_ = nullptr;
    QWidget* container_ = nullptr;
    Qt3DCore::QEntity* root_ = nullptr;
    Qt3DCore::QEntity* content_ = nullptr;
    SkyBackground* sky_ = nullptr;
    Qt3DRender::QRenderCapture* capture_ = nullptr;
    std::vector<ClothMesh*> cloths_;
    std::vector<Qt3DCore::QTransform*> bodies_;
    /// Clears *path (after noting why) if it names a texture that must not be loaded.
    void checkTexture(QString* path);
    std::vector<Qt3DRender::QAbstractTexture*> textures_;
    QStringList refusedTextures_; ///< "path (why)" of textures not loaded (not regular files)
    SceneInfoPtr scene_;
    FramePtr frame_;
    std::function<FramePtr()> source_;

    // orbit camera
    QVector3D target_{0, 0.5f, 0};
    float distance_ = 4.0f, yaw_ = 0.0f, pitch_ = 0.3f, fov_ = 45.0f;
    CameraSpec home_;
    QPoint lastMouse_;
    enum class Drag { None, Orbit, Pan } drag_ = Drag::None;

    // frame rate
    QElapsedTimer fpsClock_;
    int fpsFrames_ = 0;
    double fps_ = 0.0;
    std::uint64_t framesDrawn_ = 0;
    std::uint64_t engineFrames_ = 0;
    double dutyCycle_ = 1.0;
    double frameCostMs_ = 0.0;  ///< recent average wall time of one frame
    qint64 uploadedAtMs_ = -1;  ///< fpsClock time of the last upload, until it is drawn
    QElapsedTimer uploadClock_; ///< since the last upload
};

} // namespace telar::desktop
