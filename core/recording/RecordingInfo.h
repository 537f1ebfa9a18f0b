#pragma once
#include "scene/Authoring.h"
// What a recording knows besides its frames: where it came from (scene id, the scene
// description bytes, app version), its timing, and the topology and look that every frame
// refers to. Written once at the start of a .telarrec file.
#include "sdk/SceneLook.h"

#include <QByteArray>
#include <QString>

#include <array>
#include <cstdint>
#include <vector>

namespace telar {
namespace physics {
class World;
}

struct RecordingInfo {
    /// One cloth's topology: fixed for the whole recording (Jolt's "shared settings").
    struct Cloth {
        QString name;
        std::uint32_t width = 0;                             ///< grid columns (0 when not a grid)
        std::uint32_t height = 0;                            ///< grid rows
        std::uint32_t vertexCount = 0;                       ///< positions per frame
        std::vector<std::array<std::uint32_t, 3>> triangles; ///< local vertex indices
        std::vector<std::array<float, 2>> uvs;               ///< per vertex
        bool operator==(const Cloth&) const = default;
    };
    struct Body {
        QString name;
        bool operator==(const Body&) const = default;
    };

    QString appVersion; ///< the Telar version that wrote it
    QString sceneId;    ///< scene plugin id ("flag")
    double fps = 30.0;  ///< frames per second of simulated time
    double dt = 0.0;    ///< s, the simulation step the frames were sampled from
    std::uint32_t framesPerChunk = 30;
    std::vector<Cloth> cloths;
    std::vector<Body> bodies;
    SceneLook look;              ///< textures, colours, props, sky, camera
    QByteArray sceneDescription; ///< the .telar JSON bytes it was recorded from

    /// Bytes of one frame on disk.
    std::uint64_t frameSize() const;
    /// Total vertices over all cloths.
    std::uint64_t vertexCount() const;

    /// Topology (cloths with their triangles and UVs, body names) of a built world.
    static RecordingInfo fromWorld(const physics::World& world, const SceneLook& look);
};

/// A scene action taken while recording (a key press, a toggle), at simulated time `time`.
/// A drag event taken while recording (scene/Authoring.h), at simulated time `time`.
using RecordedDrag = DragEvent;

struct RecordedAction {
    double time = 0.0; ///< s
    QString id;
    bool on = true;
    bool operator==(const RecordedAction&) const = default;
};

} // namespace telar
