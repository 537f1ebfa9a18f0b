#pragma once
#include "ClothMesh.h"
#include "SceneInfo.h"
#include "ViewportPick.h"

#include "scene/SceneDescription.h"

#include <QElapsedTimer>
#include <QImage>
#include <QStringList>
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

class SkyBackground;
class StrainLegend;

/// The 3D view: cloths as dynamic meshes, bodies as spheres, the scene's props, a sky
/// gradient and a directional light, seen through an orbit camera (left drag orbits,
/// right or middle drag — or Shift+left — pans, the wheel zooms).
///
/// It is also where the user touches the cloth: with the grab tool on, a left drag that
/// starts on a cloth pulls its nearest particle in the plane facing the camera
/// (grabStarted / grabMoved / grabReleased; a drag that starts beside the cloth still
/// orbits); Ctrl+click on a cloth asks to pin or unpin the particle under the cursor
/// (pinClicked). Cloths are drawn in one of the ViewMode's.
///
/// It never touches the simulation: it pulls the newest FrameSnapshot from a frame source
/// at display rate and uploads it only when it is new. How often it draws depends on the
/// display and the renderer only, never on how fast the simulation steps: a slow scene
/// shows fewer different frames, not fewer drawn ones.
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
    /// Back to the scene's camera (SceneLook::camera or the description's camera). The
    /// scene's own camera is moved back along its line of sight until every cloth and prop
    /// (but the ground) is in view at the viewport's current shape, and again when the
    /// viewport is resized while the view has not been moved; a camera stored in the
    /// description (setHomeCamera) is used as it is.
    void resetView();
    void setHomeCamera(const CameraSpec& c) {
        home_ = c;
        fitHome_ = false;
    }
    /// The camera `c` moved back along its line of sight until the scene's content (the
    /// frame shown, the props) fits the view at aspect ratio `aspect` (width / height).
    /// With `only`: until those points fit (instead of the content).
    CameraSpec framed(const CameraSpec& c, double aspect,
                      const std::vector<physics::Vec3>* only = nullptr) const;

    /// Renders continuously (true) or only when something changed (false, the default:
    /// keeps the CPU for the simulation when Mesa renders in software).
    void setAlwaysRender(bool always);
    /// Shows or hides every cloth (props and bodies stay).
    void setClothsVisible(bool visible);
    void setViewMode(ViewMode mode);
    ViewMode viewMode() const { return mode_; }
    /// The grab tool: a left drag on a cloth pulls it (off: every plain left drag orbits).
    void setGrabTool(bool on);
    bool grabTool() const { return grabTool_; }
    /// Looks at everything in the scene (cloths, bodies, props but the ground) from the
    /// current direction, as close as fits the view.
    void frameAll();
    /// What the forces look like in the view: an arrow along a wind's velocity or a constant
    /// force (above the cloths), arrows into an attractor's centre (out of it when it pushes).
    struct ForceMarker {
        enum class Kind { Flow, Attractor } kind = Kind::Flow;
        physics::Vec3 vector = physics::Vec3::Zero(); ///< Flow: the direction and size
        physics::Vec3 center = physics::Vec3::Zero(); ///< Attractor
        bool pushes = false;                          ///< Attractor: negative strength
        QString color = QStringLiteral("#2f6fd0");
    };
    /// The markers of d's enabled wind, constant and attractor forces.
    static std::vector<ForceMarker> forceMarkers(const SceneDescription& d);
    /// The force markers drawn (none hides them); kept across setScene().
    void setForceMarkers(const std::vector<ForceMarker>& markers);
    void setForceMarkersVisible(bool visible);
    std::size_t forceArrowCount() const { return arrowCount_; }
    /// Looks at the box [lo, hi] from the current direction, as close as fits the view.
    void frameBox(const physics::Vec3& lo, const physics::Vec3& hi);
    /// The ray through a point of the 3D view (its own pixels, top-left origin).
    Ray rayAt(QPointF pixel) const;
    /// The cloth particle under a point of the 3D view in the frame shown, if any.
    std::optional<ClothHit> pickAt(QPointF pixel) const;
    /// The widget that shows the 3D window (mouse events for tests go to window3D()).
    QWidget* container() const { return container_; }
    QWindow* window3D() const;
    /// Captures the next rendered frame through Qt3DRender::QRenderCapture.
    void capture(std::function<void(const QImage&)> done);
    /// True once every texture has loaded (or failed); failures are listed in *errors.
    bool texturesSettled(QStringList* errors = nullptr) const;
    /// Textures of the scene shown that are not drawn, one line each (textureProblem());
    /// their surfaces are drawn in their plain colour.
    QStringList textureProblems() const { return textureProblems_; }

    /// The engine's frame interval right after an upload: what one frame costs to draw.
    double frameCostMs() const { return frameCostMs_; }

    /// New frames uploaded (and so drawn) per second, over the last second.
    double framesPerSecond() const { return fps_; }
    std::uint64_t framesDrawn() const { return framesDrawn_; }
    /// Frames of Qt 3D's aspect engine (Qt3DLogic::QFrameAction), for comparison.
    std::uint64_t engineFrames() const { return engineFrames_; }
    const SceneInfoPtr& scene() const { return scene_; }

Q_SIGNALS:
    void cameraChanged();
    /// The user pressed on particle (column, row) of cloth `cloth` with the grab tool; the
    /// target is where the particle is (m).
    void grabStarted(int cloth, int column, int row, const QVector3D& target);
    /// The held particle's target moved (m): the cursor's point in the grab plane.
    void grabMoved(const QVector3D& target);
    void grabReleased();
    /// Ctrl+click on particle (column, row) of cloth `cloth`.
    void pinClicked(int cloth, int column, int row);
    /// After setScene() (or later, when Qt 3D fails to decode one): textures not drawn.
    void texturesFailed(const QStringList& problems);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void pullFrame();
    void applyCamera();
    void buildProps(const SceneLook& look);
    /// The scene's mesh colliders (SceneInfo::meshes), drawn in their colours.
    void buildMeshes();
    void buildForceMarkers();
    /// An arrow from `from` along `along` (its length), a shaft and a cone, under parent.
    void addArrow(Qt3DCore::QEntity* parent, const physics::Vec3& from, const physics::Vec3& along,
                  const QColor& color);

    Qt3DExtras::Qt3DWindow* window_ = nullptr;
    QWidget* container_ = nullptr;
    Qt3DCore::QEntity* root_ = nullptr;
    Qt3DCore::QEntity* content_ = nullptr;
    SkyBackground* sky_ = nullptr;
    Qt3DRender::QRenderCapture* capture_ = nullptr;
    std::vector<ClothMesh*> cloths_;
    std::vector<Qt3DCore::QTransform*> bodies_;
    std::vector<Qt3DRender::QAbstractTexture*> textures_;
    QStringList textureProblems_;
    SceneInfoPtr scene_;
    FramePtr frame_;
    std::function<FramePtr()> source_;

    // orbit camera
    QVector3D target_{0, 0.5f, 0};
    float distance_ = 4.0f, yaw_ = 0.0f, pitch_ = 0.3f, fov_ = 45.0f;
    CameraSpec home_;
    bool fitHome_ = false;        ///< home_ is the scene's camera: frame the content with it
    bool atHome_ = false;         ///< the view is home_ (not moved since): refit on resize
    bool fitOnNextFrame_ = false; ///< setScene() reset the camera before any frame
    QPoint lastMouse_;
    QPoint pressMouse_;
    std::optional<ClothHit> pinPending_; ///< a Ctrl+press on a cloth, until its release
    enum class Drag { None, Orbit, Pan, Grab } drag_ = Drag::None;
    ViewMode mode_ = ViewMode::Shaded;
    bool grabTool_ = false;
    physics::Vec3 grabPlane_ = physics::Vec3::Zero();   ///< a point of the grab plane, m
    physics::Vec3 grabNormal_ = physics::Vec3::UnitZ(); ///< its normal: towards the camera
    physics::Vec3 grabOffset_ = physics::Vec3::Zero();  ///< cursor point − particle at the press
    StrainLegend* legend_ = nullptr;
    std::vector<ForceMarker> markers_;
    Qt3DCore::QEntity* markerRoot_ = nullptr;
    bool markersVisible_ = true;
    bool markersAtFrame_ = false;
    std::size_t arrowCount_ = 0;

    // frame rate
    QElapsedTimer fpsClock_;
    int fpsFrames_ = 0;
    double fps_ = 0.0;
    std::uint64_t framesDrawn_ = 0;
    std::uint64_t engineFrames_ = 0;
    double frameCostMs_ = 0.0; ///< recent average wall time of one frame
    qint64 uploadedAtMs_ = -1; ///< fpsClock time of the last upload, until it is drawn
};

} // namespace telar::desktop
