#pragma once
// What the GUI thread knows about the scene being simulated: the parts that change only
// when the scene is (re)built. Per-frame data travels separately as FrameSnapshot.
#include "runner/FrameSnapshot.h"
#include "sdk/SceneAction.h"
#include "sdk/SceneLook.h"

#include <QHash>
#include <QList>
#include <QMetaType>
#include <QString>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace telar {
class Runner;
namespace physics {
class World;
}
} // namespace telar

namespace telar::desktop {

/// The topology of one cloth, copied out of the world on the simulation thread.
struct ClothTopology {
    QString name;
    int width = 0;
    int height = 0;
    std::vector<std::array<std::uint32_t, 3>> triangles; ///< local indices
    std::vector<std::array<float, 2>> uvs;               ///< per particle
    /// One spring between local particles a and b, its rest length in m.
    struct Spring {
        std::uint32_t a = 0, b = 0;
        float rest = 0.0f;
    };
    /// The cloth's springs by physics::SpringKind (structural, bend, shear): drawn in the springs
    /// view, and the structural ones give the strain heat map.
    std::array<std::vector<Spring>, 3> springs;
    /// Per particle 1 if it is a corner of one of the cloth's cells (physics::Cloth::inside);
    /// empty when every particle is (a cloth not cut to an outline). A particle outside is
    /// held by the host and has no triangle: it is drawn neither as a pin nor as a point.
    std::vector<std::uint8_t> inside;
    bool isInside(std::size_t k) const {
        return inside.empty() || (k < inside.size() && inside[k]);
    }
    std::size_t count() const { return static_cast<std::size_t>(width) * height; }
};

/// A static triangle mesh to draw (a mesh collider the user added), in world coordinates.
struct MeshShape {
    std::vector<float> positions;       ///< xyz per vertex, m
    std::vector<float> normals;         ///< xyz per vertex (averaged over its faces)
    std::vector<std::uint32_t> indices; ///< three per triangle
    QString color;
};

/// Immutable once published; shared between threads through shared_ptr<const SceneInfo>.
struct SceneInfo {
    QString sceneId;
    std::vector<ClothTopology> cloths;
    SceneLook look;
    QList<SceneAction> actions;
    std::vector<MeshShape> meshes;
    /// The scene's own static obstacles (not bodies, not the objects added), by collider
    /// kind: "floor", "cylinder", … (the Objects dock lists them).
    QStringList obstacles;
    /// The state of every Toggle action when this was published (Runner::actionState).
    QHash<QString, bool> toggles;
    std::size_t particles = 0;
    std::uint64_t generation = 0; ///< increases with every rebuild

    /// Copies topology, look and actions from a world and its look.
    static std::shared_ptr<SceneInfo> fromWorld(const physics::World& w, const SceneLook& look,
                                                const QList<SceneAction>& actions);
    static std::shared_ptr<SceneInfo> fromRunner(const Runner& r);
};

using SceneInfoPtr = std::shared_ptr<const SceneInfo>;
using FramePtr = std::shared_ptr<const FrameSnapshot>;

/// A snapshot of a world built by hand (positions and per-vertex normals of every cloth,
/// bodies), for the viewport's tests and for anything not driven by a Runner.
FrameSnapshot snapshotOfWorld(const physics::World& w);

/// Topology signature: true if a and b have the same cloths (sizes) and bodies count.
bool sameTopology(const SceneInfo& a, const SceneInfo& b);
/// Field-by-field comparison of two looks (SceneLook has no operator==).
bool sameLook(const SceneLook& a, const SceneLook& b);

} // namespace telar::desktop

Q_DECLARE_METATYPE(telar::desktop::SceneInfoPtr)
Q_DECLARE_METATYPE(telar::desktop::FramePtr)
