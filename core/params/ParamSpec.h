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
enum class ParamType { Double, Int, Bool, Enum, Vec3, Color, String, File };

/// Live: applied to the running simulation at once. Rebuild: the scene is rebuilt.
enum class ApplyMode { Live, Rebuild };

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
    QString unit;      ///< "m", "N/m", "s"...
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
