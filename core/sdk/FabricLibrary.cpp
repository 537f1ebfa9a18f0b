#include "FabricLibrary.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>

#include <cmath>

namespace telar {

namespace {

const FabricValueKey kKeys[] = {
    {"arealDensity", "g/m²", 1e-3, &FabricDesc::arealDensity},
    {"tensileWarp", "N/m", 1.0, &FabricDesc::tensileWarp},
    {"tensileWeft", "N/m", 1.0, &FabricDesc::tensileWeft},
    {"shearRigidity", "N/m", 1.0, &FabricDesc::shearRigidity},
    {"bendingWarp", "µN·m", 1e-6, &FabricDesc::bendingWarp},
    {"bendingWeft", "µN·m", 1e-6, &FabricDesc::bendingWeft},
    {"dampingTime", "ms", 1e-3, &FabricDesc::dampingTime},
    {"thickness", "mm", 1e-3, &FabricDesc::thickness},
};

} // namespace

std::span<const FabricValueKey> fabricValueKeys() {
    return kKeys;
}

QStringList FabricPreset::sources() const {
    QSet<QString> s;
    for (const FabricValueOrigin& o : origins)
        if (!o.source.isEmpty())
            s.insert(o.source);
    QStringList out(s.begin(), s.end());
    out.sort();
    return out;
}

QString FabricPreset::displayName(const QString& language) const {
    return language.startsWith(QLatin1String("es")) && !nameEs.isEmpty() ? nameEs : name;
}

const QList<std::pair<QString, QString>>& FabricLibrary::valueKeys() {
    static const QList<std::pair<QString, QString>> keys = [] {
        QList<std::pair<QString, QString>> k;
        for (const FabricValueKey& v : kKeys)
            k.append({QString::fromLatin1(v.key), QString::fromUtf8(v.unit)});
        return k;
    }();
    return keys;
}

Result<FabricLibrary> FabricLibrary::fromJson(const QByteArray& json, const QString& where) {
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &err);
    if (err.error != QJsonParseError::NoError)
        return Result<FabricLibrary>::failure(QStringLiteral("%1: not JSON at byte %2: %3")
                                                  .arg(where)
                                                  .arg(err.offset)
                                                  .arg(err.errorString()));
    const QJsonObject root = doc.object();
    if (root.value(QLatin1String("format")).toString() != QLatin1String("telar-fabrics"))
        return Result<FabricLibrary>::failure(
            QStringLiteral("%1: format: expected \"telar-fabrics\"").arg(where));
    FabricLibrary lib;
    lib.sources_ = root.value(QLatin1String("sources")).toObject();
    const QJsonArray list = root.value(QLatin1String("fabrics")).toArray();
    if (list.isEmpty())
        return Result<FabricLibrary>::failure(QStringLiteral("%1: fabrics: no presets").arg(where));
    QSet<QString> ids;
    for (int n = 0; n < list.size(); ++n) {
        const QString at = QStringLiteral("%1: fabrics[%2]").arg(where).arg(n);
        const QJsonObject o = list.at(n).toObject();
        FabricPreset p;
        p.id = o.value(QLatin1String("id")).toString();
        p.name = o.value(QLatin1String("name")).toString();
        p.nameEs = o.value(QLatin1String("name_es")).toString();
        if (p.id.isEmpty() || p.name.isEmpty())
            return Result<FabricLibrary>::failure(at + QStringLiteral(": needs an id and a name"));
        if (ids.contains(p.id))
            return Result<FabricLibrary>::failure(
                at + QStringLiteral(".id: \"%1\" is already used").arg(p.id));
        ids.insert(p.id);
        for (const FabricValueKey& k : kKeys) {
            const QString key = QString::fromLatin1(k.key);
            const QJsonValue jv = o.value(key);
            const QJsonObject vo = jv.toObject();
            const QJsonValue num = vo.value(QLatin1String("value"));
            if (!jv.isObject() || !num.isDouble() || !std::isfinite(num.toDouble()) ||
                num.toDouble() < 0.0)
                return Result<FabricLibrary>::failure(
                    at + QStringLiteral(".%1: needs {\"value\": a number ≥ 0 in %2, and a "
                                        "\"source\" or \"illustrative\": true}")
                             .arg(key, QString::fromUtf8(k.unit)));
            FabricValueOrigin origin;
            origin.source = vo.value(QLatin1String("source")).toString();
            origin.how = vo.value(QLatin1String("how")).toString();
            origin.illustrative = vo.value(QLatin1String("illustrative")).toBool(false);
            // A value is either sourced or said to be made up, never silently neither.
            if (origin.source.isEmpty() == !origin.illustrative)
                return Result<FabricLibrary>::failure(
                    at + QStringLiteral(".%1: give exactly one of \"source\" and "
                                        "\"illustrative\": true")
                             .arg(key));
            if (!origin.source.isEmpty() && !lib.sources_.contains(origin.source))
                return Result<FabricLibrary>::failure(
                    at +
                    QStringLiteral(".%1.source: \"%2\" is not in sources").arg(key, origin.source));
            p.values.*(k.field) = num.toDouble() * k.toSi;
            p.origins.insert(key, origin);
        }
        if (!(p.values.arealDensity > 0.0) || !(p.values.tensileWarp > 0.0) ||
            !(p.values.tensileWeft > 0.0))
            return Result<FabricLibrary>::failure(
                at + QStringLiteral(": areal density and tensile stiffness must be > 0"));
        lib.presets_.append(p);
    }
    return lib;
}

const FabricLibrary& FabricLibrary::builtIn() {
    static const FabricLibrary lib = [] {
        QFile f(QStringLiteral(":/telar/fabrics/fabrics.json"));
        if (!f.open(QIODevice::ReadOnly))
            return FabricLibrary{};
        Result<FabricLibrary> r = fromJson(f.readAll(), QStringLiteral("fabrics.json"));
        return r.ok() ? std::move(r).value() : FabricLibrary{};
    }();
    return lib;
}

const FabricPreset* FabricLibrary::find(const QString& id) const {
    for (const FabricPreset& p : presets_)
        if (p.id == id)
            return &p;
    return nullptr;
}

} // namespace telar
