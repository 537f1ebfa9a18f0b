#pragma once
// The fabric presets shipped with Telar (resources/fabrics/fabrics.json, built into the SDK
// library), each value with where it comes from.
#include "sdk/FabricDesc.h"
#include "util/Result.h"

#include <QJsonObject>
#include <QList>
#include <QMap>
#include <QString>

#include <span>

namespace telar {

/// One value of a fabric as the presets file (and the scene's custom fields) give it: its
/// key in the file, the unit it is in there, the factor to SI and the FabricDesc field.
struct FabricValueKey {
    const char* key;  ///< "arealDensity", "tensileWarp", ...
    const char* unit; ///< UTF-8: "g/m²", "N/m", "µN·m", "ms", "mm"
    double toSi;      ///< file unit → SI
    double FabricDesc::*field;
};
/// The eight values in file order.
std::span<const FabricValueKey> fabricValueKeys();

/// Where one value of a preset comes from.
struct FabricValueOrigin {
    QString source;            ///< a key of FabricLibrary::sources(), empty when illustrative
    QString how;               ///< what was read, and any arithmetic
    bool illustrative = false; ///< made up for Telar: not a measurement
};

struct FabricPreset {
    QString id;     ///< e.g. "denim"
    QString name;   ///< English
    QString nameEs; ///< Spanish
    FabricDesc values;
    /// Per value key ("arealDensity", "bendingWarp", ...: FabricLibrary::valueKeys()).
    QMap<QString, FabricValueOrigin> origins;
    /// The sources its values cite, sorted.
    QStringList sources() const;
    /// The name in the current UI language ("es" or not).
    QString displayName(const QString& language) const;
};

class FabricLibrary {
public:
    /// The presets built into Telar. A broken built-in file is a build defect: the tests
    /// load it, and an empty library is returned (never a crash) if it ever failed.
    static const FabricLibrary& builtIn();
    /// Reads a presets file; `where` names it in messages ("fabrics.json: fabrics[3].id: ...").
    static Result<FabricLibrary> fromJson(const QByteArray& json, const QString& where);
    /// The value keys of a preset, in file order, with the unit each has in the file.
    static const QList<std::pair<QString, QString>>& valueKeys();

    const QList<FabricPreset>& presets() const { return presets_; }
    const FabricPreset* find(const QString& id) const;
    /// Source id → {"cite", "kind"}.
    const QJsonObject& sources() const { return sources_; }

private:
    QList<FabricPreset> presets_;
    QJsonObject sources_;
};

} // namespace telar
