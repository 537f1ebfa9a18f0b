#pragma once
#include "ParamSpec.h"
#include "sdk/Math.h"
#include "util/Result.h"

#include <QJsonObject>
#include <QVariantMap>

#include <optional>

namespace telar {

/// Values keyed by ParamSpec::key.
using ParamValues = QVariantMap;

/// An ordered list of ParamSpecs with validation. Messages name the key with the schema's
/// prefix, e.g. "scene.gridWidth: 400 is above the maximum 256".
class ParamSchema {
public:
    ParamSchema& add(const ParamSpec& spec);

    // Convenience builders (the spec can be refined through the returned reference).
    ParamSpec& addDouble(const QString& key, const QString& label, const QString& group, double def,
                         double min, double max, const QString& unit = {},
                         const QString& tooltip = {}, ApplyMode apply = ApplyMode::Rebuild);
    ParamSpec& addInt(const QString& key, const QString& label, const QString& group, int def,
                      int min, int max, const QString& unit = {}, const QString& tooltip = {},
                      ApplyMode apply = ApplyMode::Rebuild);
    ParamSpec& addBool(const QString& key, const QString& label, const QString& group, bool def,
                       const QString& tooltip = {}, ApplyMode apply = ApplyMode::Rebuild);
    ParamSpec& addEnum(const QString& key, const QString& label, const QString& group,
                       const QList<EnumItem>& items, const QString& def,
                       const QString& tooltip = {}, ApplyMode apply = ApplyMode::Rebuild);
    ParamSpec& addVec3(const QString& key, const QString& label, const QString& group,
                       const Vec3& def, double min, double max, const QString& unit = {},
                       const QString& tooltip = {}, ApplyMode apply = ApplyMode::Rebuild);
    ParamSpec& addColor(const QString& key, const QString& label, const QString& group,
                        const QString& def, const QString& tooltip = {},
                        ApplyMode apply = ApplyMode::Live);
    ParamSpec& addString(const QString& key, const QString& label, const QString& group,
                         const QString& def, const QString& tooltip = {},
                         ApplyMode apply = ApplyMode::Rebuild);
    ParamSpec& addFile(const QString& key, const QString& label, const QString& group,
                       const QString& def, const QString& filter, const QString& tooltip = {},
                       ApplyMode apply = ApplyMode::Rebuild);

    const QList<ParamSpec>& specs() const { return specs_; }
    const ParamSpec* find(const QString& key) const;
    bool isEmpty() const { return specs_.isEmpty(); }

    /// Every key with its default value.
    ParamValues defaults() const;

    /// Checks `value` against the spec of `key` and gives it in the canonical
    /// representation (e.g. an integral double 3.0 as int 3 for Int). A failure's message
    /// is "<prefix><key>: ...".
    Result<QVariant> validate(const QString& key, const QVariant& value,
                              const QString& prefix = {}) const;
    /// Parses text as typed on a command line ("0.5", "true", "1,2,3", "#ff0000", enum id).
    Result<QVariant> parse(const QString& key, const QString& text,
                           const QString& prefix = {}) const;
    /// Validates all of `values`: fills missing keys with defaults; unknown keys are
    /// reported in *unknown (if given) and dropped. A failure is the first error.
    Result<ParamValues> validateAll(const ParamValues& values, const QString& prefix = {},
                                    QStringList* unknown = nullptr) const;

    /// JSON description (for `telar-cli schema`).
    QJsonObject toJson() const;

private:
    QList<ParamSpec> specs_;
};

// Typed access to canonical values (no validation: use on validated ParamValues).
double paramDouble(const ParamValues& v, const QString& key);
int paramInt(const ParamValues& v, const QString& key);
bool paramBool(const ParamValues& v, const QString& key);
QString paramString(const ParamValues& v, const QString& key);
Vec3 paramVec3(const ParamValues& v, const QString& key);
QVariant vec3ToVariant(const Vec3& v);
Vec3 variantToVec3(const QVariant& v);
/// "true", "on", "1" → true; "false", "off", "0" → false (surrounding spaces ignored);
/// nullopt for anything else. The one reading of a switch typed on a command line.
std::optional<bool> parseBoolText(const QString& text);
/// v as a message shows it: a string quoted, a list as [a, b], "an object", "null".
QString describeValue(const QVariant& v);
/// Whether v holds a number (as JSON and the command line give them: double, int, ...), not a
/// string or a bool.
bool isNumberValue(const QVariant& v);
/// Parses "#rrggbb" into r, g, b in [0, 1]; false if malformed.
bool parseColor(const QString& text, double rgb[3]);

} // namespace telar
