#pragma once
#include "SceneInfo.h"
#include "ViewMode.h"

#include <Qt3DCore/QEntity>

#include <QColor>

#include <array>
#include <vector>

namespace Qt3DCore {
class QBuffer;
class QAttribute;
} // namespace Qt3DCore
namespace Qt3DRender {
class QMaterial;
}
namespace Qt3DExtras {
class QDiffuseSpecularMaterial;
class QPerVertexColorMaterial;
} // namespace Qt3DExtras

namespace telar::desktop {

/// The heat map's colour for a strain (|d| - L0) / L0: blue at 0 (or compressed), through
/// cyan, green and yellow, to red at kStrainMapTop and above. RGB in [0, 1].
std::array<float, 3> strainColor(double strain);
/// The strain drawn red, 10 %: the goal for peak structural strain in issue 13.
inline constexpr double kStrainMapTop = 0.10;

/// One cloth as a dynamic, smooth-shaded, textured triangle mesh.
///
/// The vertex buffer holds every particle twice: the first copy with the simulated
/// normals, the second with the normals negated, and the index buffer draws the second
/// copy with reversed winding. So both sides are lit correctly (Qt3D culls back faces by
/// default), and a flag seen from behind shows its print mirrored, as a real one does.
/// Positions and normals are replaced every frame; UVs and indices never change.
///
/// The other view modes draw from the same vertex buffer: lines over the triangles' edges or
/// over the springs (one colour per family), points at the particles; the strain map colours
/// the surface per vertex by the largest strain of the particle's structural springs. Pinned
/// particles are drawn as points over everything, in every mode.
class ClothMesh : public Qt3DCore::QEntity {
    Q_OBJECT
public:
    ClothMesh(const ClothTopology& topology, const ClothLook& look, Qt3DCore::QNode* parent);

    /// Uploads positions and normals (3 floats per particle each). Ignores frames of
    /// another size (a rebuild in flight).
    void setFrame(const FrameSnapshot::ClothFrame& frame);
    void setMode(ViewMode mode);
    ViewMode mode() const { return mode_; }
    /// Particles pinned in the last frame (local indices), those outside a cut cloth left out.
    const std::vector<std::uint32_t>& pinned() const { return pinned_; }
    /// Largest structural strain of each particle in the last frame (empty until a frame in
    /// strain mode).
    const std::vector<float>& strain() const { return strain_; }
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
    /// A child entity drawing `indices` (or every vertex when empty) from the vertex buffer
    /// as `primitive`, in a flat colour.
    Qt3DCore::QEntity* overlay(const std::vector<quint32>& indices, int primitive,
                               const QColor& color, float pointSize, bool onTop);
    /// The strain map's colours from positions_.
    void updateStrain();
    void updatePins(const FrameSnapshot::ClothFrame& frame);
    /// Unlit, in one colour; points of pointSize pixels; drawn over everything when onTop.
    static Qt3DRender::QMaterial* flatMaterial(const QColor& color, float pointSize, bool onTop,
                                               Qt3DCore::QNode* parent);

    std::size_t count_ = 0;
    QString textureProblem_;
    QColor tint_;
    Qt3DExtras::QDiffuseSpecularMaterial* material_ = nullptr;
    bool doubleSided_ = true;
    Qt3DCore::QBuffer* vertices_ = nullptr;
    Qt3DCore::QBuffer* colors_ = nullptr;
    Qt3DCore::QBuffer* pinBuffer_ = nullptr;
    Qt3DCore::QAttribute* pinPositions_ = nullptr;
    Qt3DCore::QAttribute* pinNormals_ = nullptr;
    Qt3DCore::QEntity* surface_ = nullptr;
    Qt3DCore::QEntity* wire_ = nullptr;
    Qt3DCore::QEntity* points_ = nullptr;
    Qt3DCore::QEntity* pins_ = nullptr;
    std::array<Qt3DCore::QEntity*, 3> springs_{};
    Qt3DExtras::QPerVertexColorMaterial* heat_ = nullptr;
    std::vector<ClothTopology::Spring> structural_;
    ViewMode mode_ = ViewMode::Shaded;
    std::vector<std::uint32_t> pinned_;
    std::vector<std::uint8_t> inside_; ///< ClothTopology::inside
    std::vector<float> strain_;
    std::vector<float> positions_; ///< the last frame's (xyz per particle)
};

} // namespace telar::desktop
