#include "ClothMesh.h"

#include <Qt3DCore/QAttribute>
#include <Qt3DCore/QBuffer>
#include <Qt3DCore/QGeometry>
#include <Qt3DExtras/QDiffuseSpecularMaterial>
#include <Qt3DRender/QGeometryRenderer>
#include <Qt3DRender/QTexture>
#include <Qt3DRender/QTextureImage>

#include "io/SafeFile.h"

#include <QColor>
#include <QFileInfo>
#include <QUrl>

#include <cstring>

namespace telar::desktop {

namespace {
constexpr int kFloatsPerVertex = 6; // position xyz, normal xyz
constexpr qint64 kMaxTextureBytes = 256 << 20;
} // namespace

QUrl ClothMesh::textureUrl(const QString& path) {
    if (path.startsWith(QLatin1String(":/")))
        return QUrl(QStringLiteral("qrc") + path);
    if (path.startsWith(QLatin1String("qrc:")) || path.startsWith(QLatin1String("file:")))
        return QUrl(path);
    return QUrl::fromLocalFile(path);
}

QString ClothMesh::textureProblem(const QString& path) {
    if (path.startsWith(QLatin1String(":/")) || path.startsWith(QLatin1String("qrc:")))
        return {};
    const QString local = path.startsWith(QLatin1String("file:")) ? QUrl(path).toLocalFile() : path;
    if (const QString why = SafeFile::whyNotRegular(local); !why.isEmpty())
        return why;
    if (QFileInfo(local).size() > kMaxTextureBytes)
        return QStringLiteral("file too large (%1 bytes; at most %2)")
            .arg(QFileInfo(local).size())
            .arg(kMaxTextureBytes);
    return {};
}

ClothMesh::ClothMesh(const ClothTopology& topology, const ClothLook& look, Qt3DCore::QNode* parent)
    : Qt3DCore::QEntity(parent), count_(topology.count()), doubleSided_(look.doubleSided) {
    using Qt3DCore::QAttribute;
    const std::size_t copies = doubleSided_ ? 2 : 1;
    const auto vertexCount = static_cast<uint>(count_ * copies);

    auto* geometry = new Qt3DCore::QGeometry(this);

    vertices_ = new Qt3DCore::QBuffer(geometry);
    scratch_.resize(qsizetype(vertexCount * kFloatsPerVertex * sizeof(float)));
    scratch_.fill(0);
    vertices_->setData(scratch_);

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

    auto* material = new Qt3DExtras::QDiffuseSpecularMaterial(this);
    const QColor tint(look.color);
    material->setSpecular(QColor(14, 14, 14)); // cloth is matte: a faint sheen only
    material->setShininess(6.0f);
    if (!look.texture.isEmpty()) {
        auto* texture = new Qt3DRender::QTexture2D(material);
        auto* image = new Qt3DRender::QTextureImage(texture);
        image->setSource(textureUrl(look.texture));
        // UV v grows down the cloth (row j = 0 at the top), like image rows: no flip.
        image->setMirrored(false);
        texture->addTextureImage(image);
        texture->setGenerateMipMaps(true);
        texture->setMinificationFilter(Qt3DRender::QAbstractTexture::LinearMipMapLinear);
        texture->setMagnificationFilter(Qt3DRender::QAbstractTexture::Linear);
        texture->setMaximumAnisotropy(8.0f);
        material->setDiffuse(QVariant::fromValue<Qt3DRender::QAbstractTexture*>(texture));
        material->setAmbient(QColor(90, 90, 90));
    } else {
        material->setDiffuse(tint.isValid() ? tint : QColor(208, 208, 208));
        material->setAmbient((tint.isValid() ? tint : QColor(208, 208, 208)).darker(300));
    }
    addComponent(material);
}

void ClothMesh::setFrame(const FrameSnapshot::ClothFrame& frame) {
    if (frame.positions.size() != count_ * 3 || frame.normals.size() != count_ * 3)
        return;
    const std::size_t copies = doubleSided_ ? 2 : 1;
    scratch_.resize(qsizetype(count_ * copies * kFloatsPerVertex * sizeof(float)));
    auto* out = reinterpret_cast<float*>(scratch_.data());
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
    vertices_->setData(scratch_);
}

} // namespace telar::desktop
