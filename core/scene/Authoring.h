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

/// Something the user added to a scene on top of what its plugin builds (the scene file's
/// `objects`): it takes part in the simulation exactly like the scene's own. Each type uses
/// some of the fields:
/// - sphere: center, radius, friction: a fixed sphere body (drawn, listed with the bodies);
/// - box: center, half (half extents), friction: a solid axis-aligned box;
/// - capsule: a, b, radius, friction: every point within radius of the segment a–b;
/// - mesh: file (OBJ), center (added to its vertices), scale, thickness, friction: a static
///   triangle mesh, cloth kept `thickness` from it on the side it comes from;
/// - cloth: center, width, height, columns, rows, horizontal (in the xz plane, else in xy),
///   mass, pinTop (its row 0 pinned, the edge at +y or −z), fabric, color: a cloth grid.
struct SceneObject {
    enum class Type { Sphere, Box, Capsule, Mesh, Cloth };
    Type type = Type::Sphere;
    QString name;
    physics::Vec3 center = physics::Vec3(0, 0.5, 0); ///< m
    double radius = 0.25;                            ///< m
    physics::Vec3 half = physics::Vec3(0.25, 0.25, 0.25);
    physics::Vec3 a = physics::Vec3(0, 0.25, 0), b = physics::Vec3(0, 0.75, 0); ///< m
    QString file;                     ///< mesh: the OBJ file (relative paths from the scene file)
    double scale = 1.0;               ///< mesh: its coordinates × scale, m per unit
    double thickness = 0.004;         ///< mesh: m (made up: a few mm, like a cloth's own)
    double friction = 0.3;            ///< Coulomb μ of cloth on it (made up: a middling value)
    double width = 1.0, height = 1.0; ///< cloth: m along its columns and rows
    int columns = 16, rows = 16;      ///< cloth: particles
    bool horizontal = true;
    double mass = 0.5; ///< cloth: kg
    bool pinTop = false;
    /// cloth: "springs" (its mass and the default per-spring constants) or a fabric preset
    /// id (FabricLibrary::builtIn()): its mass then comes from the fabric's areal density.
    QString fabric = QStringLiteral("springs");
    QString color = QStringLiteral("#8fb3d9");
    bool operator==(const SceneObject&) const = default;
};

/// "sphere", "box", "capsule", "mesh", "cloth".
QString objectTypeName(SceneObject::Type t);
bool objectTypeFromName(const QString& name, SceneObject::Type* t);
/// The object as an entry of a scene file's `objects` (only its type's fields).
QJsonObject objectJson(const SceneObject& o);

/// "grab", "move", "release" (the scene file's and the CLI's names).
QString dragKindName(DragEvent::Kind k);
/// The kind a name stands for; false for an unknown name.
bool dragKindFromName(const QString& name, DragEvent::Kind* k);
/// {"event", "time", and for a grab "cloth", "column", "row", for a grab or a move "target"}:
/// an entry of a scene file's `drags` and of `telar-cli info --json`.
QJsonObject dragEventJson(const DragEvent& e);

} // namespace telar
