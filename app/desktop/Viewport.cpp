#include "Viewport.h"

#include "ClothMesh.h"
#include "SkyBackground.h"

#include <Qt3DCore/QEntity>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QCuboidMesh>
#include <Qt3DExtras/QCylinderMesh>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <Qt3DExtras/QForwardRenderer>
#include <Qt3DExtras/QPlaneMesh>
#include <Qt3DExtras/QSphereMesh>
#include <Qt3DExtras/Qt3DWindow>
#include <Qt3DLogic/QFrameAction>
#include <Qt3DRender/QCamera>
#include <Qt3DRender/QDirectionalLight>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>
#include <Qt3DRender/QTexture>
#include <Qt3DRender/QTextureImage>

#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace telar::desktop {

namespace {
QVector3D toQt(const physics::Vec3& v) {
    return QVector3D(float(v.x()), float(v.y()), float(v.z()));
}
physics::Vec3 toVec(const QVector3D& v) {
    return physics::Vec3(v.x(), v.y(), v.z());
}

QColor colorOr(const QString& text, const QColor& fallback) {
    const QColor c(text);
    return c.isValid() ? c : fallback;
}

constexpr float kMaxPitch = 1.55f; // just short of straight up/down: keeps "up" defined

/// Multisampling costs a software rasteriser (Mesa llvmpipe under Xvfb or in a VM) about
/// as many times its fill rate as there are samples, CPU the simulation thread needs:
/// 4x on real GPUs, none in software. TELAR_MSAA=<samples> overrides.
int multisampleCount() {
    bool set = false;
    const int forced = qEnvironmentVariableIntValue("TELAR_MSAA", &set);
    if (set)
        return std::max(0, forced);
    static const int samples = [] {
        QOffscreenSurface surface;
        surface.create();
        QOpenGLContext context;
        if (!context.create() || !context.makeCurrent(&surface))
            return 0;
        const auto* text =
            reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER));
        const QByteArray renderer = QByteArray(text ? text : "").toLower();
        context.doneCurrent();
        const bool software = renderer.contains("llvmpipe") || renderer.contains("softpipe") ||
                              renderer.contains("swiftshader") || renderer.contains("software");
        return software ? 0 : 4;
    }();
    return samples;
}
} // namespace

Viewport::Viewport(QWidget* parent) : QWidget(parent) {
    window_ = new Qt3DExtras::Qt3DWindow();
    QSurfaceFormat format = window_->format();
    format.setSamples(multisampleCount());
    window_->setFormat(format);
    window_->installEventFilter(this);
    container_ = QWidget::createWindowContainer(window_, this);
    container_->setFocusPolicy(Qt::StrongFocus);
    container_->setMinimumSize(160, 120);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(container_);

    auto* forward = window_->defaultFrameGraph();
    forward->setClearColor(QColor(0xab, 0xcc, 0xeb));
    // The cloth's bounding volume changes every frame; the sky quad lives in clip space.
    forward->setFrustumCullingEnabled(false);
    capture_ = new Qt3DRender::QRenderCapture();
    forward->setParent(capture_);
    window_->setActiveFrameGraph(capture_);
    window_->renderSettings()->setRenderPolicy(Qt3DRender::QRenderSettings::OnDemand);

    root_ = new Qt3DCore::QEntity();
    sky_ = new SkyBackground(root_);
    auto* frameAction = new Qt3DLogic::QFrameAction(root_);
    connect(frameAction, &Qt3DLogic::QFrameAction::triggered, this, [this](float dt) {
        ++engineFrames_;
        // The engine starts a frame only when the previous one is drawn: right after an
        // upload, the time since the last frame is what drawing one frame costs.
        if (uploadedAtMs_ >= 0) {
            const double cost = double(dt) * 1000.0;
            frameCostMs_ = frameCostMs_ == 0.0 ? cost : 0.7 * frameCostMs_ + 0.3 * cost;
            uploadedAtMs_ = -1;
        }
    });
    root_->addComponent(frameAction);

    // A key light from above front-left and a weak fill from the back, so the side of a
    // cloth turned away from the key light is dim but readable.
    auto* keyEntity = new Qt3DCore::QEntity(root_);
    auto* key = new Qt3DRender::QDirectionalLight(keyEntity);
    key->setWorldDirection(QVector3D(-0.35f, -1.0f, -0.55f).normalized());
    key->setColor(QColor(255, 250, 240));
    key->setIntensity(0.95f);
    keyEntity->addComponent(key);
    auto* fillEntity = new Qt3DCore::QEntity(root_);
    auto* fill = new Qt3DRender::QDirectionalLight(fillEntity);
    fill->setWorldDirection(QVector3D(0.5f, -0.4f, 0.7f).normalized());
    fill->setColor(QColor(200, 215, 255));
    fill->setIntensity(0.35f);
    fillEntity->addComponent(fill);

    Qt3DRender::QCamera* cam = window_->camera();
    cam->lens()->setPerspectiveProjection(fov_, 16.0f / 9.0f, 0.05f, 500.0f);
    window_->setRootEntity(root_);
    applyCamera();

    fpsClock_.start();
    auto* timer = new QTimer(this);
    timer->setTimerType(Qt::PreciseTimer);
    connect(timer, &QTimer::timeout, this, &Viewport::pullFrame);
    timer->start(16);
}

Viewport::~Viewport() {
    // The container owns the window; delete the window's scene before it.
    window_->removeEventFilter(this);
}

void Viewport::setFrameSource(std::function<FramePtr()> source) {
    source_ = std::move(source);
}

void Viewport::setAlwaysRender(bool always) {
    window_->renderSettings()->setRenderPolicy(always ? Qt3DRender::QRenderSettings::Always
                                                      : Qt3DRender::QRenderSettings::OnDemand);
}

void Viewport::setClothsVisible(bool visible) {
    for (ClothMesh* mesh : cloths_)
        mesh->setEnabled(visible);
}

void Viewport::setScene(SceneInfoPtr info, bool resetCamera) {
    scene_ = std::move(info);
    frame_.reset();
    delete content_; // deletes every child node of the old scene
    content_ = nullptr;
    cloths_.clear();
    bodies_.clear();
    textures_.clear();
    refusedTextures_.clear();
    if (!scene_)
        return;
    content_ = new Qt3DCore::QEntity(root_);
    const SceneLook& look = scene_->look;
    const QColor top = colorOr(look.skyTop, QColor(0x6f, 0xa8, 0xdc));
    const QColor bottom = colorOr(look.skyBottom, QColor(0xe8, 0xf1, 0xfa));
    sky_->setColors(top, bottom);
    window_->defaultFrameGraph()->setClearColor(
        QColor::fromRgbF((top.redF() + bottom.redF()) / 2, (top.greenF() + bottom.greenF()) / 2,
                         (top.blueF() + bottom.blueF()) / 2));

    for (std::size_t k = 0; k < scene_->cloths.size(); ++k) {
        ClothLook clothLook = k < look.cloths.size() ? look.cloths[k] : ClothLook{};
        checkTexture(&clothLook.texture);
        auto* mesh = new ClothMesh(scene_->cloths[k], clothLook, content_);
        cloths_.push_back(mesh);
    }
    for (std::size_t k = 0; k < look.bodies.size(); ++k) {
        auto* entity = new Qt3DCore::QEntity(content_);
        auto* mesh = new Qt3DExtras::QSphereMesh(entity);
        mesh->setRadius(1.0f);
        mesh->setRings(32);
        mesh->setSlices(48);
        auto* material = new Qt3DExtras::QDiffuseSpecularMaterial(entity);
        const QColor c = colorOr(look.bodies[k].color, QColor(0xc0, 0x30, 0x30));
        material->setDiffuse(c);
        material->setAmbient(c.darker(250));
        material->setSpecular(QColor(90, 90, 90));
        material->setShininess(40.0f);
        auto* transform = new Qt3DCore::QTransform(entity);
        transform->setScale(0.0f); // hidden until the first frame places it
        entity->addComponent(mesh);
        entity->addComponent(material);
        entity->addComponent(transform);
        bodies_.push_back(transform);
    }
    buildProps(look);
    const auto textures = content_->findChildren<Qt3DRender::QAbstractTexture*>();
    textures_.assign(textures.begin(), textures.end());
    if (resetCamera) {
        home_ = look.camera;
        resetView();
    }
}

void Viewport::buildProps(const SceneLook& look) {
    for (const Prop& p : look.props) {
        auto* entity = new Qt3DCore::QEntity(content_);
        auto* transform = new Qt3DCore::QTransform(entity);
        switch (p.kind) {
        case Prop::Kind::Cylinder: {
            const QVector3D a = toQt(p.a), b = toQt(p.b);
            auto* mesh = new Qt3DExtras::QCylinderMesh(entity);
            mesh->setRadius(float(p.radius));
            mesh->setLength(std::max(1e-4f, (b - a).length()));
            mesh->setSlices(24);
            mesh->setRings(2);
            transform->setTranslation((a + b) / 2);
            if ((b - a).length() > 1e-6f) // QCylinderMesh runs along y
                transform->setRotation(
                    QQuaternion::rotationTo(QVector3D(0, 1, 0), (b - a).normalized()));
            entity->addComponent(mesh);
            break;
        }
        case Prop::Kind::Box: {
            auto* mesh = new Qt3DExtras::QCuboidMesh(entity);
            mesh->setXExtent(float(2 * p.b.x()));
            mesh->setYExtent(float(2 * p.b.y()));
            mesh->setZExtent(float(2 * p.b.z()));
            transform->setTranslation(toQt(p.a));
            entity->addComponent(mesh);
            break;
        }
        case Prop::Kind::Sphere: {
            auto* mesh = new Qt3DExtras::QSphereMesh(entity);
            mesh->setRadius(float(p.radius));
            mesh->setRings(24);
            mesh->setSlices(36);
            transform->setTranslation(toQt(p.a));
            entity->addComponent(mesh);
            break;
        }
        case Prop::Kind::Plane: {
            auto* mesh = new Qt3DExtras::QPlaneMesh(entity); // in xz, facing +y
            mesh->setWidth(float(std::max(1e-3, 2 * p.b.x())));
            mesh->setHeight(float(std::max(1e-3, 2 * p.b.z())));
            transform->setTranslation(toQt(p.a));
            entity->addComponent(mesh);
            break;
        }
        }
        auto* material = new Qt3DExtras::QDiffuseSpecularMaterial(entity);
        const QColor c = colorOr(p.color, QColor(128, 128, 128));
        QString propTexture = p.texture;
        checkTexture(&propTexture);
        if (!propTexture.isEmpty()) {
            auto* texture = new Qt3DRender::QTexture2D(material);
            auto* image = new Qt3DRender::QTextureImage(texture);
            image->setSource(ClothMesh::textureUrl(propTexture));
            image->setMirrored(false);
            texture->addTextureImage(image);
            texture->setMinificationFilter(Qt3DRender::QAbstractTexture::Linear);
            texture->setMagnificationFilter(Qt3DRender::QAbstractTexture::Linear);
            material->setDiffuse(QVariant::fromValue<Qt3DRender::QAbstractTexture*>(texture));
        } else {
            material->setDiffuse(c);
        }
        material->setAmbient(c.darker(250));
        // Grounds and boards are matte; poles and balls get a little shine.
        const bool matte = p.kind == Prop::Kind::Plane || p.kind == Prop::Kind::Box;
        material->setSpecular(matte ? QColor(0, 0, 0) : QColor(60, 60, 60));
        material->setShininess(matte ? 1.0f : 24.0f);
        entity->addComponent(material);
        entity->addComponent(transform);
    }
}

void Viewport::setFrame(const FramePtr& frame) {
    if (!frame || frame == frame_)
        return;
    frame_ = frame;
    const std::size_t n = std::min(cloths_.size(), frame->cloths.size());
    for (std::size_t k = 0; k < n; ++k)
        cloths_[k]->setFrame(frame->cloths[k]);
    const std::size_t b = std::min(bodies_.size(), frame->bodies.size());
    for (std::size_t k = 0; k < b; ++k) {
        bodies_[k]->setTranslation(toQt(frame->bodies[k].position));
        bodies_[k]->setScale(float(frame->bodies[k].radius));
    }
    ++framesDrawn_;
    ++fpsFrames_;
    uploadClock_.start();
    uploadedAtMs_ = 0;
}

void Viewport::pullFrame() {
    // Keep drawing to dutyCycle_ of the time: after a frame that cost c, wait c / duty.
    const bool throttled = dutyCycle_ < 1.0 && uploadClock_.isValid() &&
                           double(uploadClock_.elapsed()) < frameCostMs_ / dutyCycle_;
    if (source_ && !throttled)
        setFrame(source_());
    const qint64 ms = fpsClock_.elapsed();
    if (ms >= 1000) {
        fps_ = fpsFrames_ * 1000.0 / double(ms);
        fpsFrames_ = 0;
        fpsClock_.restart();
    }
}

CameraSpec Viewport::camera() const {
    CameraSpec c;
    c.target = toVec(target_);
    const QVector3D dir(std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_),
                        std::cos(pitch_) * std::cos(yaw_));
    c.position = toVec(target_ + dir * distance_);
    c.fovDegrees = fov_;
    return c;
}

void Viewport::setCamera(const CameraSpec& c) {
    target_ = toQt(c.target);
    const QVector3D d = toQt(c.position) - target_;
    distance_ = std::max(0.05f, d.length());
    pitch_ =
        std::clamp(std::asin(std::clamp(d.y() / distance_, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
    yaw_ = std::atan2(d.x(), d.z());
    fov_ = float(std::clamp(c.fovDegrees, 5.0, 150.0));
    applyCamera();
}

void Viewport::resetView() {
    setCamera(home_);
}

void Viewport::applyCamera() {
    Qt3DRender::QCamera* cam = window_->camera();
    const CameraSpec c = camera();
    cam->setFieldOfView(fov_);
    cam->setUpVector(QVector3D(0, 1, 0));
    cam->setPosition(toQt(c.position));
    cam->setViewCenter(target_);
    const float far = std::max(100.0f, distance_ * 20.0f);
    cam->setFarPlane(far);
    cam->setNearPlane(std::max(0.01f, distance_ / 500.0f));
    Q_EMIT cameraChanged();
}

bool Viewport::eventFilter(QObject* watched, QEvent* event) {
    if (watched != window_)
        return QWidget::eventFilter(watched, event);
    switch (event->type()) {
    case QEvent::Resize: {
        const QSize s = window_->size();
        if (s.height() > 0)
            window_->camera()->setAspectRatio(float(s.width()) / float(s.height()));
        break;
    }
    case QEvent::MouseButtonPress: {
        auto* e = static_cast<QMouseEvent*>(event);
        lastMouse_ = e->position().toPoint();
        const bool pan = e->button() == Qt::RightButton || e->button() == Qt::MiddleButton ||
                         (e->button() == Qt::LeftButton && (e->modifiers() & Qt::ShiftModifier));
        drag_ = pan ? Drag::Pan : e->button() == Qt::LeftButton ? Drag::Orbit : Drag::None;
        container_->setFocus(Qt::MouseFocusReason);
        return drag_ != Drag::None;
    }
    case QEvent::MouseMove: {
        if (drag_ == Drag::None)
            break;
        auto* e = static_cast<QMouseEvent*>(event);
        const QPoint p = e->position().toPoint();
        const QPoint d = p - lastMouse_;
        lastMouse_ = p;
        if (drag_ == Drag::Orbit) {
            yaw_ -= float(d.x()) * 0.008f;
            pitch_ = std::clamp(pitch_ + float(d.y()) * 0.008f, -kMaxPitch, kMaxPitch);
        } else {
            // Move the target in the view plane so the point under the cursor follows it.
            const float h = float(std::max(1, window_->height()));
            const float perPixel = 2.0f * distance_ * std::tan(fov_ * float(M_PI) / 360.0f) / h;
            const QVector3D forward = (target_ - toQt(camera().position)).normalized();
            const QVector3D right =
                QVector3D::crossProduct(forward, QVector3D(0, 1, 0)).normalized();
            const QVector3D up = QVector3D::crossProduct(right, forward).normalized();
            target_ += (-right * float(d.x()) + up * float(d.y())) * perPixel;
        }
        applyCamera();
        return true;
    }
    case QEvent::MouseButtonRelease:
        if (drag_ != Drag::None) {
            drag_ = Drag::None;
            return true;
        }
        break;
    case QEvent::Wheel: {
        auto* e = static_cast<QWheelEvent*>(event);
        const float steps = float(e->angleDelta().y()) / 120.0f;
        distance_ = std::clamp(distance_ * std::pow(0.88f, steps), 0.05f, 500.0f);
        applyCamera();
        return true;
    }
    default:
        break;
    }
    return QWidget::eventFilter(watched, event);
}

void Viewport::capture(std::function<void(const QImage&)> done) {
    Qt3DRender::QRenderCaptureReply* reply = capture_->requestCapture();
    connect(reply, &Qt3DRender::QRenderCaptureReply::completed, this,
            [reply, done = std::move(done)] {
                done(reply->image());
                reply->deleteLater();
            });
}

void Viewport::checkTexture(QString* path) {
    if (path->isEmpty())
        return;
    if (const QString why = ClothMesh::textureProblem(*path); !why.isEmpty()) {
        // Drawn in its colour instead: Qt 3D would block on a FIFO or read a device forever.
        refusedTextures_ << QStringLiteral("%1 (%2)").arg(*path, why);
        path->clear();
    }
}

bool Viewport::texturesSettled(QStringList* errors) const {
    bool settled = true;
    if (errors)
        *errors << refusedTextures_;
    for (const Qt3DRender::QAbstractTexture* texture : textures_) {
        switch (texture->status()) {
        case Qt3DRender::QAbstractTexture::Ready:
            break;
        case Qt3DRender::QAbstractTexture::Error:
            if (errors)
                for (const auto* image : texture->textureImages())
                    if (const auto* file = qobject_cast<const Qt3DRender::QTextureImage*>(image))
                        errors->append(file->source().toString());
            break;
        default:
            settled = false;
        }
    }
    return settled;
}

} // namespace telar::desktop
