#pragma once
#include "SceneInfo.h"

#include <Qt3DCore/QEntity>

namespace Qt3DCore {
class QBuffer;
class QAttribute;
} // namespace Qt3DCore

namespace telar::desktop {

/// One cloth as a dynamic, smooth-shaded, textured triangle mesh.
///
/// The vertex buffer holds every particle twice: the first copy with the simulated
/// normals, the second with the normals negated, and the index buffer draws the second
/// copy with reversed winding. So both sides are lit correctly (Qt3D culls back faces by
/// default), and a flag seen from behind shows its print mirrored, as a real one does.
/// Positions and normals are replaced every frame; UVs and indices never change.
class ClothMesh : public Qt3DCore::QEntity {
    Q_OBJECT
public:
    ClothMesh(const ClothTopology& topology, const ClothLook& look, Qt3DCore::QNode* parent);

    /// Uploads positions and normals (3 floats per particle each). Ignores frames of
    /// another size (a rebuild in flight).
    void setFrame(const FrameSnapshot::ClothFrame& frame);
    std::size_t particleCount() const { return count_; }

    /// "qrc:/..." for a Qt resource path (":/..."), a file URL for a path.
    static QUrl textureUrl(const QString& path);
    /// Empty if the texture at `path` may be loaded; else why not (not a regular file, too
    /// large). Resources (":/...") are always fine.
    static QString textureProblem(const QString& path);

private:
    std::size_t count_ = 0;
    bool doubleSided_ = true;
    Qt3DCore::QBuffer* vertices_ = nullptr;
    QByteArray scratch_;
};

} // namespace telar::desktop
