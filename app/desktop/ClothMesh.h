#pragma once
#include "SceneInfo.h"

#include <Qt3DCore/QEntity>

#include <QColor>

namespace Qt3DCore {
class QBuffer;
class QAttribute;
} // namespace Qt3DCore
namespace Qt3DExtras {
class QDiffuseSpecularMaterial;
}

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
    /// Why the look's texture is not drawn (textureProblem(), or Qt 3D failed to load it);
    /// empty when it is, or when there is none. The cloth is then drawn in its tint.
    QString textureProblem() const { return textureProblem_; }
    /// Whether OpenGL draws in software (Mesa llvmpipe, softpipe): asked once.
    static bool softwareRasterizer();
    /// The textures' anisotropic filtering: 8 on a GPU, 1 (none) in software.
    static float textureAnisotropy();

Q_SIGNALS:
    /// Qt 3D could not load a texture that passed textureProblem() (a corrupt image).
    void textureFailed(const QString& problem);

private:
    void useColor();

    std::size_t count_ = 0;
    QString textureProblem_;
    QColor tint_;
    Qt3DExtras::QDiffuseSpecularMaterial* material_ = nullptr;
    bool doubleSided_ = true;
    Qt3DCore::QBuffer* vertices_ = nullptr;
};

} // namespace telar::desktop
