#include "ClothMesh.h"

#include "TextureCheck.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QTexture>
#include <Qt3DRender/QTextureImage>

#include <QByteArray>
#include <QColor>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QUrl>

#include <cstring>

namespace telar::desktop {

namespace {
constexpr int kFloatsPerVertex = 6; // position xyz, normal xyz
} // namespace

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
    const std::size_t copies = doubleSided_ ? 2 : 1;
    const auto vertexCount = static_cast<uint>(count_ * copies);

    auto* geometry = new Qt3DCore::QGeometry(this);

    vertices_ = new Qt3DCore::QBuffer(geometry);
    vertices_->setData(QByteArray(qsizetype(vertexCount * kFloatsPerVertex * sizeof(float)), 0));

    auto* position = new QAttribute(geometry);
    position->setName(QAttribute::defaultPositionAttributeName());
    position->setAttributeType(QAttribute::VertexAttribute);
    position->setVertexBaseType(QAttribute::Float);
    position->setVertexSize(3);
    position->setBuffer(vertices_);
    position->setByteStride(kFloatsPerVertex * sizeof(float));
    position->setByteOffset(0);
    position->setCount(vertexCount);
    geometry->addAttribute(position);

    auto* normal = new QAttribute(geometry);
    normal->setName(QAttribute::defaultNormalAttributeName());
    normal->setAttributeType(QAttribute::VertexAttribute);
    normal->setVertexBaseType(QAttribute::Float);
    normal->setVertexSize(3);
    normal->setBuffer(vertices_);
    normal->setByteStride(kFloatsPerVertex * sizeof(float));
    normal->setByteOffset(3 * sizeof(float));
    normal->setCount(vertexCount);
    geometry->addAttribute(normal);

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

    auto* renderer = new Qt3DRender::QGeometryRenderer(this);
    renderer->setPrimitiveType(Qt3DRender::QGeometryRenderer::Triangles);
    renderer->setGeometry(geometry);
    renderer->setVertexCount(static_cast<int>(triangles * copies * 3));
    addComponent(renderer);

    material_ = new Qt3DExtras::QDiffuseSpecularMaterial(this);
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
    addComponent(material_);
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
}

} // namespace telar::desktop
