#include "Viewport.h"

#include "ClothMesh.h"
#include "SkyBackground.h"
#include "TextureCheck.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QEntity>
#include <Qt3DCore/QGeometry>
#include <Qt3DCore/QTransform>
#include <Qt3DExtras/QConeMesh>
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
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QRenderCapture>
#include <Qt3DRender/QRenderSettings>
#include <Qt3DRender/QTexture>
#include <Qt3DRender/QTextureImage>

#include <QLinearGradient>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QPainter>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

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

/// Pixels the mouse may move between a Ctrl+press and its release for it to be a click.
constexpr int kClickSlop = 4;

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

/// The strain map's key, under the 3D view in strain mode: the colours from 0 to
/// kStrainMapTop and what they mean.
class StrainLegend : public QWidget {
public:
    explicit StrainLegend(QWidget* parent) : QWidget(parent) {
        setObjectName(QStringLiteral("strainLegend"));
        setFixedHeight(fontMetrics().height() * 2 + 6);
        setToolTip(Viewport::tr("Each particle coloured by the largest strain (stretch beyond "
                                "rest length) of its structural springs"));
    }

protected:
    void paintEvent(QPaintEvent*) override {
        QPainter p(this);
        p.fillRect(rect(), palette().window());
        const int h = fontMetrics().height();
        const QString left = Viewport::tr("0 %");
        const QString right = Viewport::tr("≥ %1 %").arg(kStrainMapTop * 100.0, 0, 'f', 0);
        const QString title = Viewport::tr("Strain");
        const int x0 =
            fontMetrics().horizontalAdvance(title) + 16 + fontMetrics().horizontalAdvance(left) + 6;
        const int x1 = width() - fontMetrics().horizontalAdvance(right) - 14;
        p.drawText(QRect(6, 0, x0, height()), Qt::AlignVCenter | Qt::AlignLeft,
                   title + QStringLiteral("   ") + left);
        if (x1 > x0 + 10) {
            QLinearGradient g(x0, 0, x1, 0);
            for (int k = 0; k <= 10; ++k) {
                const auto c = strainColor(kStrainMapTop * k / 10.0);
                g.setColorAt(k / 10.0, QColor::fromRgbF(c[0], c[1], c[2]));
            }
            p.fillRect(QRect(x0, (height() - h) / 2, x1 - x0, h), g);
        }
        p.drawText(QRect(x1 + 6, 0, width() - x1 - 6, height()), Qt::AlignVCenter | Qt::AlignLeft,
                   right);
    }
};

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
    legend_ = new StrainLegend(this);
    legend_->hide();
    layout->addWidget(legend_);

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

void Viewport::setViewMode(ViewMode mode) {
    mode_ = mode;
    for (ClothMesh* mesh : cloths_)
        mesh->setMode(mode);
    legend_->setVisible(mode == ViewMode::Strain);
}

void Viewport::setGrabTool(bool on) {
    grabTool_ = on;
    if (!on && drag_ == Drag::Grab) {
        drag_ = Drag::None;
        Q_EMIT grabReleased();
    }
}

QWindow* Viewport::window3D() const {
    return window_;
}

Ray Viewport::rayAt(QPointF pixel) const {
    return cameraRay(camera(), QSizeF(window_->size()), pixel);
}

std::optional<ClothHit> Viewport::pickAt(QPointF pixel) const {
    if (!scene_ || !frame_)
        return std::nullopt;
    return pickCloth(*scene_, *frame_, rayAt(pixel));
}

void Viewport::frameAll() {
    // The centre of what is there, then framed(): back along the current line of sight
    // from there until everything fits.
    physics::Vec3 lo = physics::Vec3::Constant(std::numeric_limits<double>::infinity());
    physics::Vec3 hi = -lo;
    auto include = [&](const physics::Vec3& p) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    };
    if (frame_) {
        for (const auto& cloth : frame_->cloths)
            for (std::size_t k = 0; k + 2 < cloth.positions.size(); k += 3)
                include(physics::Vec3(cloth.positions[k], cloth.positions[k + 1],
                                      cloth.positions[k + 2]));
        for (const auto& b : frame_->bodies) {
            include(b.position - physics::Vec3::Constant(b.radius));
            include(b.position + physics::Vec3::Constant(b.radius));
        }
    }
    if (scene_)
        for (const Prop& p : scene_->look.props) {
            if (p.kind == Prop::Kind::Plane)
                continue;
            include(p.a);
            if (p.kind == Prop::Kind::Cylinder)
                include(p.b);
        }
    if (!(lo.array() <= hi.array()).all())
        return; // nothing to look at
    frameBox(lo, hi);
}

void Viewport::frameBox(const physics::Vec3& lo, const physics::Vec3& hi) {
    if (!lo.allFinite() || !hi.allFinite() || !(lo.array() <= hi.array()).all())
        return;
    CameraSpec c = camera();
    const physics::Vec3 dir = (c.position - c.target).normalized();
    c.target = (lo + hi) / 2;
    c.position = c.target + dir * 1e-3;
    const QSize s = window_->size();
    const double aspect = s.height() > 0 && s.width() > 0 ? double(s.width()) / s.height() : 1.6;
    std::vector<physics::Vec3> corners;
    for (int k = 0; k < 8; ++k)
        corners.emplace_back((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                             (k & 4) ? hi.z() : lo.z());
    setCamera(framed(c, aspect, &corners));
}

void Viewport::setScene(SceneInfoPtr info, bool resetCamera) {
    scene_ = std::move(info);
    frame_.reset();
    // Every child node of the old scene goes with it, later: nodes made in this turn of the
    // event loop (force arrows, a scene built a moment ago) still have Qt 3D's construction
    // events queued, which must not find their parent deleted.
    if (content_) {
        content_->setEnabled(false);
        content_->setParent(static_cast<Qt3DCore::QNode*>(nullptr));
        content_->deleteLater();
    }
    content_ = nullptr;
    markerRoot_ = nullptr;
    cloths_.clear();
    bodies_.clear();
    textures_.clear();
    textureProblems_.clear();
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
        const ClothLook clothLook = k < look.cloths.size() ? look.cloths[k] : ClothLook{};
        auto* mesh = new ClothMesh(scene_->cloths[k], clothLook, content_);
        mesh->setMode(mode_);
        cloths_.push_back(mesh);
        if (!mesh->textureProblem().isEmpty())
            textureProblems_.append(mesh->textureProblem());
        connect(mesh, &ClothMesh::textureFailed, this, [this](const QString& problem) {
            textureProblems_.append(problem);
            Q_EMIT texturesFailed({problem});
        });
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
    buildMeshes();
    markerRoot_ = nullptr;  // went with the old content
    markersAtFrame_ = true; // placed over the cloths once a frame shows where they are
    buildForceMarkers();
    const auto textures = content_->findChildren<Qt3DRender::QAbstractTexture*>();
    textures_.assign(textures.begin(), textures.end());
    textureProblems_.removeDuplicates();
    if (!textureProblems_.isEmpty())
        Q_EMIT texturesFailed(textureProblems_);
    if (resetCamera) {
        home_ = look.camera;
        fitHome_ = true;
        fitOnNextFrame_ = true;
        resetView();
    }
}

std::vector<Viewport::ForceMarker> Viewport::forceMarkers(const SceneDescription& d) {
    std::vector<ForceMarker> out;
    auto vec = [](const QVariant& v) {
        const QVariantList l = v.toList();
        return l.size() == 3 ? physics::Vec3(l[0].toDouble(), l[1].toDouble(), l[2].toDouble())
                             : physics::Vec3::Zero();
    };
    for (const ForceInstance& f : d.forces) {
        if (!f.enabled)
            continue;
        ForceMarker m;
        if (f.id == QLatin1String("wind")) {
            m.vector = vec(f.values.value(QStringLiteral("velocity")));
        } else if (f.id == QLatin1String("constant")) {
            m.vector = vec(f.values.value(QStringLiteral("force")));
            m.color = QStringLiteral("#d07a2f");
        } else if (f.id == QLatin1String("attractor")) {
            m.kind = ForceMarker::Kind::Attractor;
            m.center = vec(f.values.value(QStringLiteral("center")));
            m.pushes = f.values.value(QStringLiteral("strength")).toDouble() < 0.0;
            m.color = QStringLiteral("#8a3fc0");
        } else {
            continue;
        }
        out.push_back(m);
    }
    return out;
}

void Viewport::setForceMarkers(const std::vector<ForceMarker>& markers) {
    markers_ = markers;
    buildForceMarkers();
}

void Viewport::setForceMarkersVisible(bool visible) {
    markersVisible_ = visible;
    if (markerRoot_)
        markerRoot_->setEnabled(visible);
}

void Viewport::addArrow(Qt3DCore::QEntity* parent, const physics::Vec3& from,
                        const physics::Vec3& along, const QColor& color) {
    const double length = along.norm();
    if (!(length > 1e-6))
        return;
    const QVector3D dir = toQt(along / length);
    const QQuaternion turn = QQuaternion::rotationTo(QVector3D(0, 1, 0), dir);
    const double head = std::min(0.35 * length, 0.12);
    auto part = [&](Qt3DCore::QComponent* mesh, const physics::Vec3& middle) {
        auto* e = new Qt3DCore::QEntity(parent);
        auto* t = new Qt3DCore::QTransform(e);
        t->setTranslation(toQt(middle));
        t->setRotation(turn);
        auto* m = new Qt3DExtras::QDiffuseSpecularMaterial(e);
        m->setDiffuse(color);
        m->setAmbient(color.darker(200));
        m->setSpecular(QColor(30, 30, 30));
        e->addComponent(mesh);
        e->addComponent(t);
        e->addComponent(m);
    };
    const physics::Vec3 unit = along / length;
    auto* shaft = new Qt3DExtras::QCylinderMesh();
    shaft->setRadius(float(std::max(0.006, 0.02 * length)));
    shaft->setLength(float(length - head));
    shaft->setSlices(12);
    part(shaft, from + unit * ((length - head) / 2));
    auto* cone = new Qt3DExtras::QConeMesh();
    cone->setBottomRadius(float(std::max(0.018, 0.06 * length)));
    cone->setTopRadius(0.0f);
    cone->setLength(float(head));
    cone->setSlices(16);
    part(cone, from + unit * (length - head / 2));
    ++arrowCount_;
}

void Viewport::buildForceMarkers() {
    if (markerRoot_) {
        // Later, not now: nodes made in this turn of the event loop still have Qt 3D's
        // construction events queued, which must not find their parent gone.
        markerRoot_->setEnabled(false);
        markerRoot_->deleteLater();
        markerRoot_ = nullptr;
    }
    arrowCount_ = 0;
    if (!content_ || markers_.empty())
        return;
    markerRoot_ = new Qt3DCore::QEntity(content_);
    markerRoot_->setEnabled(markersVisible_);
    // Flows go above the cloths: the top of their box at the time, at its centre.
    physics::Vec3 lo = physics::Vec3::Constant(std::numeric_limits<double>::infinity());
    physics::Vec3 hi = -lo;
    if (frame_)
        for (const auto& cloth : frame_->cloths)
            for (std::size_t k = 0; k + 2 < cloth.positions.size(); k += 3) {
                const physics::Vec3 p(cloth.positions[k], cloth.positions[k + 1],
                                      cloth.positions[k + 2]);
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            }
    if (!(lo.array() <= hi.array()).all()) {
        lo = physics::Vec3(-0.5, 0.5, -0.5);
        hi = physics::Vec3(0.5, 1.5, 0.5);
    }
    int flows = 0;
    for (const ForceMarker& m : markers_) {
        const QColor color = colorOr(m.color, QColor(0x2f, 0x6f, 0xd0));
        if (m.kind == ForceMarker::Kind::Flow) {
            const double size = m.vector.norm();
            if (!(size > 0.0))
                continue;
            // 0.1 m per unit (m/s or N/kg), between 0.3 and 1.2 m: readable, never huge.
            const physics::Vec3 along = m.vector / size * std::clamp(0.1 * size, 0.3, 1.2);
            const physics::Vec3 middle((lo.x() + hi.x()) / 2, hi.y() + 0.25 + 0.2 * flows,
                                       (lo.z() + hi.z()) / 2);
            addArrow(markerRoot_, middle - along / 2, along, color);
            ++flows;
        } else {
            constexpr double kReach = 0.3; // m: six arrows from this far
            for (int axis = 0; axis < 3; ++axis)
                for (double sign : {-1.0, 1.0}) {
                    physics::Vec3 d = physics::Vec3::Zero();
                    d[axis] = sign * kReach;
                    const physics::Vec3 tip = m.center + d * 0.25;
                    if (m.pushes)
                        addArrow(markerRoot_, tip, d * 0.75, color);
                    else
                        addArrow(markerRoot_, m.center + d, -d * 0.75, color);
                }
        }
    }
}

void Viewport::buildMeshes() {
    using Qt3DCore::QAttribute;
    for (const MeshShape& m : scene_->meshes) {
        const auto count = static_cast<uint>(m.positions.size() / 3);
        if (count == 0 || m.normals.size() != m.positions.size() || m.indices.empty())
            continue;
        auto* entity = new Qt3DCore::QEntity(content_);
        auto* geometry = new Qt3DCore::QGeometry(entity);
        auto attribute = [&](const std::vector<float>& values, const QString& name) {
            auto* buffer = new Qt3DCore::QBuffer(geometry);
            buffer->setData(QByteArray(reinterpret_cast<const char*>(values.data()),
                                       qsizetype(values.size() * sizeof(float))));
            auto* a = new QAttribute(geometry);
            a->setName(name);
            a->setAttributeType(QAttribute::VertexAttribute);
            a->setVertexBaseType(QAttribute::Float);
            a->setVertexSize(3);
            a->setBuffer(buffer);
            a->setByteStride(3 * sizeof(float));
            a->setCount(count);
            geometry->addAttribute(a);
        };
        attribute(m.positions, QAttribute::defaultPositionAttributeName());
        attribute(m.normals, QAttribute::defaultNormalAttributeName());
        auto* indexBuffer = new Qt3DCore::QBuffer(geometry);
        indexBuffer->setData(QByteArray(reinterpret_cast<const char*>(m.indices.data()),
                                        qsizetype(m.indices.size() * sizeof(std::uint32_t))));
        auto* index = new QAttribute(geometry);
        index->setAttributeType(QAttribute::IndexAttribute);
        index->setVertexBaseType(QAttribute::UnsignedInt);
        index->setBuffer(indexBuffer);
        index->setCount(static_cast<uint>(m.indices.size()));
        geometry->addAttribute(index);
        auto* renderer = new Qt3DRender::QGeometryRenderer(entity);
        renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
        renderer->setGeometry(geometry);
        renderer->setVertexCount(static_cast<int>(m.indices.size()));
        auto* material = new Qt3DExtras::QDiffuseSpecularMaterial(entity);
        const QColor c = colorOr(m.color, QColor(0x8f, 0xb3, 0xd9));
        material->setDiffuse(c);
        material->setAmbient(c.darker(250));
        material->setSpecular(QColor(40, 40, 40));
        material->setShininess(16.0f);
        entity->addComponent(renderer);
        entity->addComponent(material);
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
            // Drawn a few millimetres below its collision plane: a cloth lying on the
            // floor is in that plane, and the two would fight over the depth (the floor
            // showing through as "scraps" of cloth).
            constexpr float kBelowCloth = 0.004f;
            transform->setTranslation(toQt(p.a) - QVector3D(0.0f, kBelowCloth, 0.0f));
            entity->addComponent(mesh);
            break;
        }
        }
        auto* material = new Qt3DExtras::QDiffuseSpecularMaterial(entity);
        const QColor c = colorOr(p.color, QColor(128, 128, 128));
        const QString problem = p.texture.isEmpty() ? QString() : textureProblem(p.texture);
        if (!problem.isEmpty())
            textureProblems_.append(problem);
        if (!p.texture.isEmpty() && problem.isEmpty()) {
            auto* texture = new Qt3DRender::QTexture2D(material);
            auto* image = new Qt3DRender::QTextureImage(texture);
            image->setSource(textureUrl(p.texture));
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
    if (fitOnNextFrame_) { // the cloths' places are known now
        fitOnNextFrame_ = false;
        if (atHome_)
            resetView();
    }
    const std::size_t n = std::min(cloths_.size(), frame->cloths.size());
    for (std::size_t k = 0; k < n; ++k)
        cloths_[k]->setFrame(frame->cloths[k]);
    if (markersAtFrame_) {
        markersAtFrame_ = false;
        buildForceMarkers();
    }
    const std::size_t b = std::min(bodies_.size(), frame->bodies.size());
    for (std::size_t k = 0; k < b; ++k) {
        bodies_[k]->setTranslation(toQt(frame->bodies[k].position));
        bodies_[k]->setScale(float(frame->bodies[k].radius));
    }
    ++framesDrawn_;
    ++fpsFrames_;
    uploadedAtMs_ = 0;
}

void Viewport::pullFrame() {
    if (source_)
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
    atHome_ = false; // resetView() sets it again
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
    const QSize s = window_->size();
    const double aspect = s.height() > 0 && s.width() > 0 ? double(s.width()) / s.height() : 1.6;
    setCamera(fitHome_ ? framed(home_, aspect) : home_);
    atHome_ = true;
}

CameraSpec Viewport::framed(const CameraSpec& c, double aspect,
                            const std::vector<physics::Vec3>* only) const {
    // For a point q (relative to the target) seen from target + dir * d, looking at the
    // target: it is in view when |q·right| <= tanH (d - q·dir) and |q·up| <= tanV (d - q·dir),
    // so d >= q·dir + max(|q·right| / tanH, |q·up| / tanV). The farthest of those, with a
    // margin, unless the scene's own distance is already enough.
    const physics::Vec3 toCamera = c.position - c.target;
    const double home = toCamera.norm();
    if (home < 1e-9 || aspect <= 0.0)
        return c;
    const physics::Vec3 dir = toCamera / home;
    physics::Vec3 right = physics::Vec3(0, 1, 0).cross(dir);
    if (right.norm() < 1e-9)
        right = physics::Vec3(1, 0, 0);
    right.normalize();
    const physics::Vec3 up = dir.cross(right).normalized();
    constexpr double kMargin = 0.92; // of the half-width and half-height
    const double tanV = std::tan(c.fovDegrees * std::numbers::pi / 360.0) * kMargin;
    const double tanH = tanV * aspect;
    double need = 0.0;
    auto include = [&](const physics::Vec3& p) {
        const physics::Vec3 q = p - c.target;
        need = std::max(
            need, q.dot(dir) + std::max(std::abs(q.dot(right)) / tanH, std::abs(q.dot(up)) / tanV));
    };
    if (only)
        for (const physics::Vec3& p : *only)
            include(p);
    if (frame_ && !only)
        for (const auto& cloth : frame_->cloths)
            for (std::size_t k = 0; k + 2 < cloth.positions.size(); k += 3)
                include(physics::Vec3(cloth.positions[k], cloth.positions[k + 1],
                                      cloth.positions[k + 2]));
    if (scene_ && !only)
        for (const Prop& p : scene_->look.props) {
            switch (p.kind) {
            case Prop::Kind::Cylinder:
                include(p.a);
                include(p.b);
                break;
            case Prop::Kind::Box:
                for (int corner = 0; corner < 8; ++corner)
                    include(p.a + physics::Vec3((corner & 1) ? p.b.x() : -p.b.x(),
                                                (corner & 2) ? p.b.y() : -p.b.y(),
                                                (corner & 4) ? p.b.z() : -p.b.z()));
                break;
            case Prop::Kind::Sphere:
                for (const physics::Vec3& d : {right, up})
                    for (double sign : {-1.0, 1.0})
                        include(p.a + sign * p.radius * d);
                break;
            case Prop::Kind::Plane: // the ground runs to the horizon: never framed
                break;
            }
        }
    if (need <= home)
        return c;
    CameraSpec out = c;
    out.position = c.target + dir * need;
    return out;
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
        if (atHome_ && fitHome_) // the view's shape changed: frame the content again
            resetView();
        break;
    }
    case QEvent::MouseButtonPress: {
        auto* e = static_cast<QMouseEvent*>(event);
        lastMouse_ = e->position().toPoint();
        pressMouse_ = lastMouse_;
        container_->setFocus(Qt::MouseFocusReason);
        const bool left = e->button() == Qt::LeftButton;
        if (left && (e->modifiers() & Qt::ControlModifier)) {
            // A pin edit on release, if the mouse has not moved: a click, not a drag.
            pinPending_ = pickAt(e->position());
            drag_ = Drag::None;
            return true;
        }
        if (left && grabTool_ && !(e->modifiers() & Qt::ShiftModifier)) {
            if (const std::optional<ClothHit> hit = pickAt(e->position())) {
                const CameraSpec c = camera();
                grabNormal_ = (c.position - c.target).normalized();
                grabPlane_ = hit->particle;
                // The cursor's point in the plane through the particle: moving the mouse by
                // d moves the target by d there, so the particle stays under the cursor.
                const std::optional<physics::Vec3> onPlane =
                    rayPlane(rayAt(e->position()), grabPlane_, grabNormal_);
                grabOffset_ =
                    onPlane ? physics::Vec3(*onPlane - hit->particle) : physics::Vec3::Zero();
                drag_ = Drag::Grab;
                Q_EMIT grabStarted(hit->cloth, hit->column, hit->row, toQt(hit->particle));
                return true;
            }
        }
        const bool pan = e->button() == Qt::RightButton || e->button() == Qt::MiddleButton ||
                         (left && (e->modifiers() & Qt::ShiftModifier));
        drag_ = pan ? Drag::Pan : left ? Drag::Orbit : Drag::None;
        return drag_ != Drag::None;
    }
    case QEvent::MouseMove: {
        if (drag_ == Drag::None)
            break;
        auto* e = static_cast<QMouseEvent*>(event);
        if (drag_ == Drag::Grab) {
            if (const std::optional<physics::Vec3> onPlane =
                    rayPlane(rayAt(e->position()), grabPlane_, grabNormal_))
                Q_EMIT grabMoved(toQt(*onPlane - grabOffset_));
            return true;
        }
        const QPoint p = e->position().toPoint();
        const QPoint d = p - lastMouse_;
        lastMouse_ = p;
        atHome_ = false;
        if (drag_ == Drag::Orbit) {
            yaw_ -= float(d.x()) * 0.008f;
            pitch_ = std::clamp(pitch_ + float(d.y()) * 0.008f, -kMaxPitch, kMaxPitch);
        } else {
            // Move the target in the view plane so the point under the cursor follows it.
            const float h = float(std::max(1, window_->height()));
            const float perPixel =
                2.0f * distance_ * std::tan(fov_ * std::numbers::pi_v<float> / 360.0f) / h;
            const QVector3D forward = (target_ - toQt(camera().position)).normalized();
            const QVector3D right =
                QVector3D::crossProduct(forward, QVector3D(0, 1, 0)).normalized();
            const QVector3D up = QVector3D::crossProduct(right, forward).normalized();
            target_ += (-right * float(d.x()) + up * float(d.y())) * perPixel;
        }
        applyCamera();
        return true;
    }
    case QEvent::MouseButtonRelease: {
        auto* e = static_cast<QMouseEvent*>(event);
        if (pinPending_) {
            const std::optional<ClothHit> hit = std::exchange(pinPending_, std::nullopt);
            if ((e->position().toPoint() - pressMouse_).manhattanLength() <= kClickSlop)
                Q_EMIT pinClicked(hit->cloth, hit->column, hit->row);
            return true;
        }
        if (drag_ == Drag::Grab) {
            drag_ = Drag::None;
            Q_EMIT grabReleased();
            return true;
        }
        if (drag_ != Drag::None) {
            drag_ = Drag::None;
            return true;
        }
        break;
    }
    case QEvent::Wheel: {
        auto* e = static_cast<QWheelEvent*>(event);
        const float steps = float(e->angleDelta().y()) / 120.0f;
        distance_ = std::clamp(distance_ * std::pow(0.88f, steps), 0.05f, 500.0f);
        atHome_ = false;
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

bool Viewport::texturesSettled(QStringList* errors) const {
    bool settled = true;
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
