#pragma once
// One description of a parameter drives the forms, the scene file and the CLI's --set.
#include <QList>
#include <QString>
#include <QVariant>

#include <limits>

namespace telar {

/// Value representation per type (in ParamValues / QVariant):
///   Double → double, Int → int, Bool → bool, Enum → QString (item id),
///   Vec3 → QVariantList of 3 doubles, Color → QString "#rrggbb", String/File → QString.
// ParamType::Vec3 is scoped, so it never hides telar::Vec3 (sdk/Math.h); g++'s -Wshadow warns
// about it all the same when both are visible.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
enum class ParamType { Double, Int, Bool, Enum, Vec3, Color, String, File };
#pragma GCC diagnostic pop

/// What an edit of a parameter needs, from the cheapest to the dearest. Live: applied to the
/// running simulation at once. Forces: the force objects are made again (same place, same
/// state of the scene). Solver: the integrator is made again (positions and velocities kept).
/// Rebuild: the scene is rebuilt from its description (time back to 0). The values are part of
/// the plugin interface (a plugin built before Forces and Solver existed still means Rebuild).
enum class ApplyMode { Live = 0, Rebuild = 1, Forces = 2, Solver = 3 };

/// "live", "forces", "solver", "rebuild" (schema JSON, `telar-cli schema`).
QString applyModeName(ApplyMode m);

struct EnumItem {
    QString id;    ///< stored value
    QString label; ///< shown to the user (translatable)
};

struct ParamSpec {
    QString key;   ///< unique within its schema, e.g. "gridWidth"
    QString label; ///< "Grid width"
    QString group; ///< form group, e.g. "Cloth", "Springs"
    ParamType type = ParamType::Double;
    QVariant defaultValue;
    double minimum = -std::numeric_limits<double>::infinity(); ///< Double, Int, Vec3 parts
    double maximum = std::numeric_limits<double>::infinity();
    double step = 0.0; ///< spin-box step (0 = editor's choice)
    int decimals = 3;  ///< Double/Vec3 display precision
    /// Double only: the value must be a whole number (a seed up to 2^53, beyond an int).
    bool integral = false;
    QString unit; ///< "m", "N/m", "s"...
    QString tooltip;
    QList<EnumItem> enumItems; ///< Enum only
    QString fileFilter;        ///< File only, e.g. "Images (*.png *.jpg)"
    ApplyMode apply = ApplyMode::Rebuild;

    bool hasRange() const {
        return minimum > -std::numeric_limits<double>::infinity() &&
               maximum < std::numeric_limits<double>::infinity();
    }
};

QString paramTypeName(ParamType t); ///< "double", "int", ... (JSON / schema)
bool paramTypeFromName(const QString& n, ParamType* t);

} // namespace telar
