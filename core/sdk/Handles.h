#pragma once
// Stable typed handles to what a scene holds (Box2D v3's ids are the model): a plugin keeps
// a handle, never a pointer, and the host resolves it on every call, so the data behind it
// may move. A handle names the world it came from: one kept past a rebuild (a new world) is
// refused instead of reaching into the wrong scene. Plain values: copy them freely.
#include <cstdint>

namespace telar {

template <class Tag> struct Handle {
    std::uint32_t index1 = 0;   ///< index + 1; 0 = null
    std::uint16_t world = 0;    ///< the serial of the world it belongs to
    std::uint16_t revision = 0; ///< bumped when a slot is reused
    bool isNull() const { return index1 == 0; }
    bool operator==(const Handle&) const = default;
};

using ClothId = Handle<struct ClothTag>;
using BodyId = Handle<struct BodyTag>;
using ColliderId = Handle<struct ColliderTag>;

/// A particle of a cloth by its grid coordinates: i along the columns (u), j along the rows
/// (v), both from 0.
struct GridPoint {
    int i = 0;
    int j = 0;
    bool operator==(const GridPoint&) const = default;
};

} // namespace telar
