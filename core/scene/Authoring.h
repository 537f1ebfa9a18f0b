#pragma once
// What a user does to a scene by hand, on top of what its plugin builds: pins set or cleared
// on single particles, and particles dragged with the mouse. Both are saved in the scene file
// (`pins`, `drags`), both are validated against the built scene (a cloth index, a column or a
// row that is not there is refused with its JSON path), and drags are inputs with times, so
// recordings keep them and re-simulation replays them.
#include "physics/Types.h"

#include <QJsonObject>
#include <QList>
#include <QString>

namespace telar {

/// A pin set (pinned) or cleared (!pinned) on particle (column, row) of the scene's cloth
/// `cloth` (in the order the scene adds them), applied after the scene is built and before
/// its first step. A pin holds the particle where it is when the pin is applied.
struct PinEdit {
    int cloth = 0;
    int column = 0; ///< i, along the cloth's u axis
    int row = 0;    ///< j, along v
    bool pinned = true;
    bool operator==(const PinEdit&) const = default;
};

/// One event of a drag: the user grabs particle (column, row) of cloth `cloth`, moves the
/// target point (m, world frame) while holding it, and lets go.
///
/// A grabbed particle is held like a pin that moves: at the start of every step its
/// velocity is set to reach the target within that step, at most kDragSpeed, so every
/// integrator and solver honours it as it honours the scenes' moving pins; on release it
/// gets its mass back and keeps its velocity (a throw).
struct DragEvent {
    enum class Kind { Grab, Move, Release };
    Kind kind = Kind::Grab;
    double time = 0.0; ///< s, simulated: when it takes effect (the step starting at or after it)
    int cloth = 0;     ///< Grab only
    int column = 0;    ///< Grab only
    int row = 0;       ///< Grab only
    physics::Vec3 target = physics::Vec3::Zero(); ///< Grab and Move, m
    bool operator==(const DragEvent&) const = default;
};

/// The fastest a dragged particle is moved, m/s. Made up (not from a publication): fast
/// enough to follow a quick mouse across a metre-sized scene within a few frames, slow
/// enough that a 1/60 s step moves it by less than the spacing of a 128 × 128 m² cloth
/// times 2, so the cloth around it follows without tearing.
inline constexpr double kDragSpeed = 10.0;

/// "grab", "move", "release" (the scene file's and the CLI's names).
QString dragKindName(DragEvent::Kind k);
/// The kind a name stands for; false for an unknown name.
bool dragKindFromName(const QString& name, DragEvent::Kind* k);
/// {"event", "time", and for a grab "cloth", "column", "row", for a grab or a move "target"}:
/// an entry of a scene file's `drags` and of `telar-cli info --json`.
QJsonObject dragEventJson(const DragEvent& e);

} // namespace telar
