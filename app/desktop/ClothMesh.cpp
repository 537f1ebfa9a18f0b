#include "ClothMesh.h"

#include "TextureCheck.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <Qt3DExtras/QPerVertexColorMaterial>
#include <Qt3DRender/QDepthTest>
#include <Qt3DRender/QEffect>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QPointSize>
#include <Qt3DRender/QRenderPass>
#include <Qt3DRender/QTechnique>
#include <Qt3DRender/QTexture>
#include <Qt3DRender/QTextureImage>

#include <QByteArray>
#include <QColor>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QUrl>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace telar::desktop {

namespace {
constexpr int kFloatsPerVertex = 6; // position xyz, normal xyz

/// The edges of the triangles, each once (a < b), as pairs of local indices.
std::vector<quint32> triangleEdges(const ClothTopology& t) {
    std::vector<std::uint64_t> keys;
    keys.reserve(t.triangles.size() * 3);
    for (const auto& tri : t.triangles)
        for (int e = 0; e < 3; ++e) {
            const std::uint64_t a = tri[e], b = tri[(e + 1) % 3];
            keys.push_back(a < b ? (a << 32) | b : (b << 32) | a);
        }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    std::vector<quint32> out;
    out.reserve(keys.size() * 2);
    for (std::uint64_t k : keys) {
        out.push_back(static_cast<quint32>(k >> 32));
        out.push_back(static_cast<quint32>(k & 0xffffffffu));
    }
    return out;
}

std::vector<quint32> springIndices(const std::vector<ClothTopology::Spring>& springs) {
    std::vector<quint32> out;
    out.reserve(springs.size() * 2);
    for (const ClothTopology::Spring& s : springs) {
        out.push_back(s.a);
        out.push_back(s.b);
    }
    return out;
}

Qt3DCore::QAttribute* positionAttribute(Qt3DCore::QBuffer* buffer, uint count, int stride,
                                        Qt3DCore::QNode* parent) {
    using Qt3DCore::QAttribute;
    auto* position = new QAttribute(parent);
    position->setName(QAttribute::defaultPositionAttributeName());
    position->setAttributeType(QAttribute::VertexAttribute);
    position->setVertexBaseType(QAttribute::Float);
    position->setVertexSize(3);
    position->setBuffer(buffer);
    position->setByteStride(static_cast<uint>(stride));
    position->setByteOffset(0);
    position->setCount(count);
    return position;
}
Qt3DCore::QAttribute* normalAttribute(Qt3DCore::QBuffer* buffer, uint count,
                                      Qt3DCore::QNode* parent) {
    using Qt3DCore::QAttribute;
    auto* normal = new QAttribute(parent);
    normal->setName(QAttribute::defaultNormalAttributeName());
    normal->setAttributeType(QAttribute::VertexAttribute);
    normal->setVertexBaseType(QAttribute::Float);
    normal->setVertexSize(3);
    normal->setBuffer(buffer);
    normal->setByteStride(kFloatsPerVertex * sizeof(float));
    normal->setByteOffset(3 * sizeof(float));
    normal->setCount(count);
    return normal;
}
} // namespace

QString viewModeName(ViewMode m) {
    switch (m) {
    case ViewMode::Shaded:
        return QStringLiteral("shaded");
    case ViewMode::Wireframe:
        return QStringLiteral("wireframe");
    case ViewMode::Particles:
        return QStringLiteral("particles");
    case ViewMode::Springs:
        return QStringLiteral("springs");
    case ViewMode::Strain:
        break;
    }
    return QStringLiteral("strain");
}

bool viewModeFromName(const QString& name, ViewMode* m) {
    for (ViewMode c : {ViewMode::Shaded, ViewMode::Wireframe, ViewMode::Particles,
                       ViewMode::Springs, ViewMode::Strain})
        if (viewModeName(c) == name) {
            *m = c;
            return true;
        }
    return false;
}

std::array<float, 3> strainColor(double strain) {
    // Five stops, evenly spaced over [0, kStrainMapTop]: blue, cyan, green, yellow, red.
    static constexpr std::array<std::array<float, 3>, 5> stops = {{{0.15f, 0.30f, 0.95f},
                                                                   {0.10f, 0.80f, 0.90f},
                                                                   {0.20f, 0.80f, 0.25f},
                                                                   {0.98f, 0.85f, 0.10f},
                                                                   {0.90f, 0.12f, 0.10f}}};
    const double t = std::clamp(std::isfinite(strain) ? strain / kStrainMapTop : 1.0, 0.0, 1.0) *
                     double(stops.size() - 1);
    const auto k = std::min<std::size_t>(static_cast<std::size_t>(t), stops.size() - 2);
    const float f = static_cast<float>(t - double(k));
    std::array<float, 3> c{};
    for (int a = 0; a < 3; ++a)
        c[a] = stops[k][a] + (stops[k + 1][a] - stops[k][a]) * f;
    return c;
}

bool ClothMesh::softwareRasterizer() {
    // Asked once, of a context of the same kind as Qt 3D's (GUI thread).
    static const bool software = [] {
        if (qEnvironmentVariableIntValue("LIBGL_ALWAYS_SOFTWARE") != 0)
            return true;
        QOpenGLContext context;
        if (!context.create())
            return false;
        QOffscreenSurface surface;
        surface.setFormat(context.format());
        surface.create();
        if (!context.makeCurrent(&surface))
            return false;
        const auto* name =
            reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER));
        const QByteArray renderer = QByteArray(name ? name : "").toLower();
        context.doneCurrent();
        return renderer.contains("llvmpipe") || renderer.contains("softpipe") ||
               renderer.contains("swrast") || renderer.contains("software");
    }();
    return software;
}

float ClothMesh::textureAnisotropy() {
    // Anisotropic filtering is nearly free on a GPU, but Mesa's llvmpipe does it per
    // fragment in software: a textured cloth seen at a grazing angle (draped, or lying on
    // the floor) then costs seconds a frame, and Qt 3D draws on the GUI thread, so the
    // whole window froze (issue 17 point 1, docs/viewport-pacing.md).
    return softwareRasterizer() ? 1.0f : 8.0f;
}

ClothMesh::ClothMesh(const ClothTopology& topology, const ClothLook& look, Qt3DCore::QNode* parent)
    : Qt3DCore::QEntity(parent), count_(topology.count()), doubleSided_(look.doubleSided) {
    using Qt3DCore::QAttribute;
    inside_ = topology.inside;
    const std::size_t copies = doubleSided_ ? 2 : 1;
    const auto vertexCount = static_cast<uint>(count_ * copies);

    surface_ = new Qt3DCore::QEntity(this);
    auto* geometry = new Qt3DCore::QGeometry(surface_);

    // Owned by the cloth's root: the overlays draw from them too.
    vertices_ = new Qt3DCore::QBuffer(this);
    vertices_->setData(QByteArray(qsizetype(vertexCount * kFloatsPerVertex * sizeof(float)), 0));
    geometry->addAttribute(
        positionAttribute(vertices_, vertexCount, kFloatsPerVertex * sizeof(float), geometry));

    geometry->addAttribute(normalAttribute(vertices_, vertexCount, geometry));

    QByteArray uvBytes(qsizetype(vertexCount * 2 * sizeof(float)), Qt::Uninitialized);
    auto* uv = reinterpret_cast<float*>(uvBytes.data());
    for (std::size_t c = 0; c < copies; ++c)
        for (std::size_t k = 0; k < count_; ++k) {
            const auto& t = k < topology.uvs.size() ? topology.uvs[k] : std::array<float, 2>{};
            uv[(c * count_ + k) * 2 + 0] = t[0];
            uv[(c * count_ + k) * 2 + 1] = t[1];
        }
    auto* uvBuffer = new Qt3DCore::QBuffer(geometry);
    uvBuffer->setData(uvBytes);
    auto* texCoord = new QAttribute(geometry);
    texCoord->setName(QAttribute::defaultTextureCoordinateAttributeName());
    texCoord->setAttributeType(QAttribute::VertexAttribute);
    texCoord->setVertexBaseType(QAttribute::Float);
    texCoord->setVertexSize(2);
    texCoord->setBuffer(uvBuffer);
    texCoord->setByteStride(2 * sizeof(float));
    texCoord->setCount(vertexCount);
    geometry->addAttribute(texCoord);

    colors_ = new Qt3DCore::QBuffer(geometry); // the strain map's, filled in strain mode only
    colors_->setData(QByteArray(qsizetype(vertexCount * 3 * sizeof(float)), 0));
    auto* color = new QAttribute(geometry);
    color->setName(QAttribute::defaultColorAttributeName());
    color->setAttributeType(QAttribute::VertexAttribute);
    color->setVertexBaseType(QAttribute::Float);
    color->setVertexSize(3);
    color->setBuffer(colors_);
    color->setByteStride(3 * sizeof(float));
    color->setCount(vertexCount);
    geometry->addAttribute(color);

    const std::size_t triangles = topology.triangles.size();
    QByteArray indexBytes(qsizetype(triangles * copies * 3 * sizeof(quint32)), Qt::Uninitialized);
    auto* idx = reinterpret_cast<quint32*>(indexBytes.data());
    for (std::size_t t = 0; t < triangles; ++t) {
        const auto& tri = topology.triangles[t];
        idx[t * 3 + 0] = tri[0];
        idx[t * 3 + 1] = tri[1];
        idx[t * 3 + 2] = tri[2];
        if (doubleSided_) { // the back copy, wound the other way
            const auto off = static_cast<quint32>(count_);
            idx[(triangles + t) * 3 + 0] = tri[0] + off;
            idx[(triangles + t) * 3 + 1] = tri[2] + off;
            idx[(triangles + t) * 3 + 2] = tri[1] + off;
        }
    }
    auto* indexBuffer = new Qt3DCore::QBuffer(geometry);
    indexBuffer->setData(indexBytes);
    auto* indices = new QAttribute(geometry);
    indices->setAttributeType(QAttribute::IndexAttribute);
    indices->setVertexBaseType(QAttribute::UnsignedInt);
    indices->setBuffer(indexBuffer);
    indices->setCount(static_cast<uint>(triangles * copies * 3));
    geometry->addAttribute(indices);

    auto* renderer = new Qt3DRender::QGeometryRenderer(surface_);
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    renderer->setGeometry(geometry);
    renderer->setVertexCount(static_cast<int>(triangles * copies * 3));
    surface_->addComponent(renderer);

    material_ = new Qt3DExtras::QDiffuseSpecularMaterial(surface_);
    tint_ = QColor(look.color).isValid() ? QColor(look.color) : QColor(208, 208, 208);
    material_->setSpecular(QColor(14, 14, 14)); // cloth is matte: a faint sheen only
    material_->setShininess(6.0f);
    if (!look.texture.isEmpty())
        textureProblem_ = telar::desktop::textureProblem(look.texture);
    if (!look.texture.isEmpty() && textureProblem_.isEmpty()) {
        auto* texture = new Qt3DRender::QTexture2D(material_);
        auto* image = new Qt3DRender::QTextureImage(texture);
        image->setSource(textureUrl(look.texture));
        // UV v grows down the cloth (row j = 0 at the top), like image rows: no flip.
        image->setMirrored(false);
        texture->addTextureImage(image);
        texture->setGenerateMipMaps(true);
        texture->setMinificationFilter(Qt3DRender::QAbstractTexture::LinearMipMapLinear);
        texture->setMagnificationFilter(Qt3DRender::QAbstractTexture::Linear);
        texture->setMaximumAnisotropy(ClothMesh::textureAnisotropy());
        material_->setDiffuse(QVariant::fromValue<Qt3DRender::QAbstractTexture*>(texture));
        material_->setAmbient(QColor(90, 90, 90));
        const QString source = look.texture;
        connect(texture, &Qt3DRender::QAbstractTexture::statusChanged, this,
                [this, source](Qt3DRender::QAbstractTexture::Status status) {
                    if (status != Qt3DRender::QAbstractTexture::Error || !textureProblem_.isEmpty())
                        return;
                    textureProblem_ = tr("texture '%1' could not be decoded").arg(source);
                    useColor();
                    Q_EMIT textureFailed(textureProblem_);
                });
    } else {
        useColor();
    }
    surface_->addComponent(material_);
    heat_ = new Qt3DExtras::QPerVertexColorMaterial(surface_);

    using GR = Qt3DRender::QGeometryRenderer;
    wire_ = overlay(triangleEdges(topology), GR::Lines, QColor(30, 40, 60), 0.0f, false);
    // A cloth cut to an outline shows the particles of its cells only.
    std::vector<quint32> inside;
    for (std::size_t k = 0; !topology.inside.empty() && k < count_; ++k)
        if (topology.isInside(k))
            inside.push_back(static_cast<quint32>(k));
    points_ = overlay(inside, GR::Points, QColor(20, 30, 50), 4.0f, false);
    // Structural dark blue, bending orange, shear green (physics::SpringKind order).
    const std::array<QColor, 3> familyColors{QColor(25, 45, 140), QColor(230, 120, 20),
                                             QColor(30, 150, 60)};
    for (std::size_t f = 0; f < springs_.size(); ++f)
        springs_[f] =
            overlay(springIndices(topology.springs[f]), GR::Lines, familyColors[f], 0.0f, false);
    structural_ = topology.springs[0];

    pins_ = new Qt3DCore::QEntity(this);
    auto* pinGeometry = new Qt3DCore::QGeometry(pins_);
    pinBuffer_ = new Qt3DCore::QBuffer(pinGeometry);
    pinPositions_ = positionAttribute(pinBuffer_, 0, kFloatsPerVertex * sizeof(float), pinGeometry);
    pinNormals_ = normalAttribute(pinBuffer_, 0, pinGeometry);
    pinGeometry->addAttribute(pinPositions_);
    pinGeometry->addAttribute(pinNormals_);
    auto* pinRenderer = new GR(pins_);
    pinRenderer->setPrimitiveType(GR::Points);
    pinRenderer->setGeometry(pinGeometry);
    pinRenderer->setVertexCount(0);
    pins_->addComponent(pinRenderer);
    pins_->addComponent(flatMaterial(QColor(235, 50, 40), 9.0f, true, pins_));
    setMode(ViewMode::Shaded);
}

Qt3DRender::QMaterial* ClothMesh::flatMaterial(const QColor& color, float pointSize, bool onTop,
                                               Qt3DCore::QNode* parent) {
    // Nearly flat: Qt 3D's shader multiplies the ambient by the diffuse colour, so a white
    // ambient gives the colour itself (× 0.6) and the lights add at most as much again.
    auto* m = new Qt3DExtras::QDiffuseSpecularMaterial(parent);
    m->setDiffuse(
        QColor::fromRgbF(color.redF() * 0.6f, color.greenF() * 0.6f, color.blueF() * 0.6f));
    m->setSpecular(QColor(0, 0, 0));
    m->setAmbient(QColor(255, 255, 255));
    for (Qt3DRender::QTechnique* t : m->effect()->techniques())
        for (Qt3DRender::QRenderPass* pass : t->renderPasses()) {
            if (pointSize > 0.0f) {
                auto* size = new Qt3DRender::QPointSize(pass);
                size->setSizeMode(Qt3DRender::QPointSize::Fixed);
                size->setValue(pointSize);
                pass->addRenderState(size);
            }
            if (onTop) {
                auto* depth = new Qt3DRender::QDepthTest(pass);
                depth->setDepthFunction(Qt3DRender::QDepthTest::Always);
                pass->addRenderState(depth);
            }
        }
    return m;
}

Qt3DCore::QEntity* ClothMesh::overlay(const std::vector<quint32>& indices, int primitive,
                                      const QColor& color, float pointSize, bool onTop) {
    using Qt3DCore::QAttribute;
    auto* entity = new Qt3DCore::QEntity(this);
    auto* geometry = new Qt3DCore::QGeometry(entity);
    // The first copy of the vertices only: the front side's positions, and its normals
    // (unused by the flat colour, but Qt 3D's shader normalises them: none would be NaN).
    geometry->addAttribute(positionAttribute(vertices_, static_cast<uint>(count_),
                                             kFloatsPerVertex * sizeof(float), geometry));
    geometry->addAttribute(normalAttribute(vertices_, static_cast<uint>(count_), geometry));
    auto* renderer = new Qt3DRender::QGeometryRenderer(entity);
    if (!indices.empty()) {
        auto* indexBuffer = new Qt3DCore::QBuffer(geometry);
        indexBuffer->setData(QByteArray(reinterpret_cast<const char*>(indices.data()),
                                        qsizetype(indices.size() * sizeof(quint32))));
        auto* index = new QAttribute(geometry);
        index->setAttributeType(QAttribute::IndexAttribute);
        index->setVertexBaseType(QAttribute::UnsignedInt);
        index->setBuffer(indexBuffer);
        index->setCount(static_cast<uint>(indices.size()));
        geometry->addAttribute(index);
        renderer->setVertexCount(static_cast<int>(indices.size()));
    } else {
        renderer->setVertexCount(static_cast<int>(count_));
    }
    renderer->setPrimitiveType(
        static_cast<Qt3DRender::QGeometryRenderer::PrimitiveType>(primitive));
    renderer->setGeometry(geometry);
    entity->addComponent(renderer);
    entity->addComponent(flatMaterial(color, pointSize, onTop, entity));
    return entity;
}

void ClothMesh::setMode(ViewMode mode) {
    const ViewMode old = mode_;
    mode_ = mode;
    surface_->setEnabled(mode == ViewMode::Shaded || mode == ViewMode::Strain);
    wire_->setEnabled(mode == ViewMode::Wireframe);
    points_->setEnabled(mode == ViewMode::Particles);
    for (Qt3DCore::QEntity* e : springs_)
        e->setEnabled(mode == ViewMode::Springs);
    if ((old == ViewMode::Strain) != (mode == ViewMode::Strain) || old == mode) {
        surface_->removeComponent(material_);
        surface_->removeComponent(heat_);
        surface_->addComponent(mode == ViewMode::Strain ? static_cast<Qt3DRender::QMaterial*>(heat_)
                                                        : material_);
    }
    if (mode == ViewMode::Strain)
        updateStrain();
}

void ClothMesh::updateStrain() {
    if (positions_.size() != count_ * 3)
        return;
    strain_.assign(count_, 0.0f);
    const float* p = positions_.data();
    for (const ClothTopology::Spring& s : structural_) {
        if (s.a >= count_ || s.b >= count_ || !(s.rest > 0.0f))
            continue;
        const float dx = p[s.b * 3] - p[s.a * 3], dy = p[s.b * 3 + 1] - p[s.a * 3 + 1],
                    dz = p[s.b * 3 + 2] - p[s.a * 3 + 2];
        const float e = std::sqrt(dx * dx + dy * dy + dz * dz) / s.rest - 1.0f;
        strain_[s.a] = std::max(strain_[s.a], e);
        strain_[s.b] = std::max(strain_[s.b], e);
    }
    const std::size_t copies = doubleSided_ ? 2 : 1;
    QByteArray bytes(qsizetype(count_ * copies * 3 * sizeof(float)), Qt::Uninitialized);
    auto* out = reinterpret_cast<float*>(bytes.data());
    for (std::size_t k = 0; k < count_; ++k) {
        const std::array<float, 3> c = strainColor(strain_[k]);
        for (std::size_t copy = 0; copy < copies; ++copy)
            std::copy(c.begin(), c.end(), out + (copy * count_ + k) * 3);
    }
    colors_->setData(bytes);
}

void ClothMesh::updatePins(const FrameSnapshot::ClothFrame& frame) {
    if (frame.pinned.empty() && pinned_.empty())
        return; // nothing pinned before or now: the (empty) buffer stays
    // The particles outside a cut cloth are held by the host, not pinned by anyone: no pins.
    pinned_.clear();
    for (std::uint32_t k : frame.pinned)
        if (inside_.empty() || (k < inside_.size() && inside_[k]))
            pinned_.push_back(k);
    QByteArray bytes(qsizetype(pinned_.size() * kFloatsPerVertex * sizeof(float)),
                     Qt::Uninitialized);
    auto* out = reinterpret_cast<float*>(bytes.data());
    std::size_t n = 0;
    for (std::uint32_t k : pinned_)
        if (k < count_) {
            float* v = out + n * kFloatsPerVertex;
            std::copy_n(frame.positions.data() + k * 3, 3, v);
            v[3] = 0.0f; // any unit normal: the points are drawn unlit
            v[4] = 0.0f;
            v[5] = 1.0f;
            ++n;
        }
    bytes.resize(qsizetype(n * kFloatsPerVertex * sizeof(float)));
    pinBuffer_->setData(bytes);
    pinPositions_->setCount(static_cast<uint>(n));
    pinNormals_->setCount(static_cast<uint>(n));
    if (auto* r = pins_->componentsOfType<Qt3DRender::QGeometryRenderer>().value(0))
        r->setVertexCount(static_cast<int>(n));
}

void ClothMesh::useColor() {
    material_->setDiffuse(tint_);
    material_->setAmbient(tint_.darker(300));
}

void ClothMesh::setFrame(const FrameSnapshot::ClothFrame& frame) {
    if (frame.positions.size() != count_ * 3 || frame.normals.size() != count_ * 3)
        return;
    const std::size_t copies = doubleSided_ ? 2 : 1;
    // A new array every frame, filled completely before Qt 3D sees it and never written
    // again: the renderer may still be drawing from the previous one on its own thread.
    QByteArray bytes(qsizetype(count_ * copies * kFloatsPerVertex * sizeof(float)),
                     Qt::Uninitialized);
    auto* out = reinterpret_cast<float*>(bytes.data());
    const float* p = frame.positions.data();
    const float* n = frame.normals.data();
    float* back = out + count_ * kFloatsPerVertex;
    for (std::size_t k = 0; k < count_; ++k) {
        float* v = out + k * kFloatsPerVertex;
        v[0] = p[k * 3 + 0];
        v[1] = p[k * 3 + 1];
        v[2] = p[k * 3 + 2];
        v[3] = n[k * 3 + 0];
        v[4] = n[k * 3 + 1];
        v[5] = n[k * 3 + 2];
        if (copies == 2) {
            float* b = back + k * kFloatsPerVertex;
            b[0] = v[0];
            b[1] = v[1];
            b[2] = v[2];
            b[3] = -v[3];
            b[4] = -v[4];
            b[5] = -v[5];
        }
    }
    vertices_->setData(bytes);
    positions_ = frame.positions;
    if (mode_ == ViewMode::Strain)
        updateStrain();
    updatePins(frame);
}

} // namespace telar::desktop
