#include "SceneFile.h"

#include "sdk/FabricLibrary.h"

#include "io/PrintableText.h"
#include "io/SafeFile.h"
#include "plugin/PluginRegistry.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QRegularExpression>
#include <QSaveFile>
#include <QSet>

#include <algorithm>
#include <cmath>
#include <vector>

#ifndef TELAR_VERSION
#define TELAR_VERSION "0.0.0"
#endif

namespace telar::SceneFile {

namespace {

QString tr(const char* s) {
    return QCoreApplication::translate("SceneFile", s);
}

/// Refuse absurd inputs before parsing them (a scene file is a few kilobytes).
constexpr qint64 kMaxFileBytes = 64 * 1024 * 1024;

QString jsonType(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null:
        return QStringLiteral("null");
    case QJsonValue::Bool:
        return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QJsonValue::Double:
        return QString::number(v.toDouble(), 'g', 10);
    case QJsonValue::String:
        return QStringLiteral("\"%1\"").arg(v.toString().left(40));
    case QJsonValue::Array:
        return tr("a list");
    case QJsonValue::Object:
        return tr("an object");
    case QJsonValue::Undefined:
        break;
    }
    return tr("nothing");
}

/// QJsonParseError's texts are terse; these say what was expected.
QString parseErrorText(const QJsonParseError& e) {
    switch (e.error) {
    case QJsonParseError::UnterminatedObject:
        return tr("expected ',' or '}'");
    case QJsonParseError::MissingNameSeparator:
        return tr("expected ':'");
    case QJsonParseError::UnterminatedArray:
        return tr("expected ',' or ']'");
    case QJsonParseError::MissingValueSeparator:
        return tr("expected ','");
    case QJsonParseError::IllegalValue:
        return tr("expected a value (number, string, true, false, null, [ or {)");
    case QJsonParseError::TerminationByNumber:
        return tr("unexpected end of file after a number");
    case QJsonParseError::IllegalNumber:
        return tr("invalid number");
    case QJsonParseError::IllegalEscapeSequence:
        return tr("invalid escape sequence in a string");
    case QJsonParseError::IllegalUTF8String:
        return tr("invalid UTF-8 in a string");
    case QJsonParseError::UnterminatedString:
        return tr("unterminated string");
    case QJsonParseError::MissingObject:
        return tr("expected an object");
    case QJsonParseError::DeepNesting:
        return tr("nested too deeply");
    case QJsonParseError::DocumentTooLarge:
        return tr("document too large");
    case QJsonParseError::GarbageAtEnd:
        return tr("unexpected text after the end of the document");
    case QJsonParseError::NoError:
        break;
    }
    return e.errorString();
}

/// 1-based line and column (in characters) of a byte offset.
void lineColumn(const QByteArray& bytes, qsizetype offset, int* line, int* col) {
    offset = std::clamp<qsizetype>(offset, 0, bytes.size());
    int l = 1, c = 1;
    for (qsizetype i = 0; i < offset; ++i) {
        const auto ch = static_cast<unsigned char>(bytes[i]);
        if (ch == '\n') {
            ++l;
            c = 1;
        } else if ((ch & 0xC0) != 0x80) { // not a UTF-8 continuation byte
            ++c;
        }
    }
    *line = l;
    *col = c;
}

struct Reader {
    QString name;
    SceneDescription* d;
    QStringList* warnings;
    QString error;
    int formatMajor = 0, formatMinor = 0; ///< the file's format version

    bool fail(const QString& path, const QString& msg) {
        error = path.isEmpty() ? QStringLiteral("%1: %2").arg(name, msg)
                               : QStringLiteral("%1: %2: %3").arg(name, path, msg);
        return false;
    }
    void unknownKey(const QString& path, const QJsonValue& v) {
        d->unknown.insert(path, v.toVariant());
        warnings->append(tr("%1: %2: unknown key (kept, not used)").arg(name, path));
    }
    /// Optional string member; false + error if present with another type.
    bool string(const QJsonObject& o, const QString& key, const QString& path, QString* out,
                bool required = false) {
        const QJsonValue v = o.value(key);
        if (v.isUndefined()) {
            if (required)
                return fail(path, tr("missing (expected a string)"));
            return true;
        }
        if (!v.isString())
            return fail(path, tr("%1 is not a string").arg(jsonType(v)));
        *out = v.toString();
        return true;
    }
    bool values(const QJsonObject& o, const QString& path, ParamValues* out) {
        const QJsonValue v = o.value(QStringLiteral("values"));
        if (v.isUndefined())
            return true;
        if (!v.isObject())
            return fail(path, tr("%1 is not an object").arg(jsonType(v)));
        *out = v.toObject().toVariantMap();
        return true;
    }
    bool vec3(const QJsonValue& v, const QString& path, physics::Vec3* out) {
        const QJsonArray a = v.toArray();
        if (!v.isArray() || a.size() != 3)
            return fail(path, tr("%1 is not a list of 3 numbers").arg(jsonType(v)));
        for (int i = 0; i < 3; ++i) {
            if (!a[i].isDouble())
                return fail(QStringLiteral("%1[%2]").arg(path).arg(i),
                            tr("%1 is not a number").arg(jsonType(a[i])));
            (*out)[i] = a[i].toDouble();
            if (!std::isfinite((*out)[i]))
                return fail(QStringLiteral("%1[%2]").arg(path).arg(i), tr("not a finite number"));
        }
        return true;
    }

    bool readVersion(const QJsonObject& root) {
        const QJsonValue v = root.value(QStringLiteral("version"));
        QString text;
        if (v.isString())
            text = v.toString();
        else if (v.isDouble())
            text = QString::number(v.toDouble());
        else if (v.isUndefined())
            return fail(
                QStringLiteral("version"),
                tr("missing (expected e.g. \"%1.%2\")").arg(kFormatMajor).arg(kFormatMinor));
        else
            return fail(QStringLiteral("version"), tr("%1 is not a version").arg(jsonType(v)));
        bool ok = false;
        const int major = text.section(QLatin1Char('.'), 0, 0).toInt(&ok);
        if (!ok || major < 0)
            return fail(QStringLiteral("version"), tr("\"%1\" is not a version like \"%2.%3\"")
                                                       .arg(text, QString::number(kFormatMajor),
                                                            QString::number(kFormatMinor)));
        if (major > kFormatMajor)
            return fail(QString(), tr("written by a newer Telar (scene format %1; this build reads "
                                      "format %2.x): update Telar to open it")
                                       .arg(text, QString::number(kFormatMajor)));
        if (major < 1)
            return fail(QStringLiteral("version"),
                        tr("\"%1\" is not a known scene format version").arg(text));
        formatMajor = major;
        formatMinor = std::max(0, text.section(QLatin1Char('.'), 1, 1).toInt()); // "1": 1.0
        return true;
    }

    bool readScene(const QJsonObject& root) {
        const QJsonValue sv = root.value(QStringLiteral("scene"));
        if (sv.isUndefined())
            return fail(QStringLiteral("scene"), tr("missing (expected {\"id\": ..., \"values\": "
                                                    "{...}})"));
        if (!sv.isObject())
            return fail(QStringLiteral("scene"), tr("%1 is not an object").arg(jsonType(sv)));
        const QJsonObject s = sv.toObject();
        if (!string(s, QStringLiteral("id"), QStringLiteral("scene.id"), &d->sceneId, true) ||
            !string(s, QStringLiteral("version"), QStringLiteral("scene.version"),
                    &d->sceneVersion) ||
            !values(s, QStringLiteral("scene.values"), &d->values))
            return false;
        for (auto it = s.begin(); it != s.end(); ++it)
            if (it.key() != QLatin1String("id") && it.key() != QLatin1String("version") &&
                it.key() != QLatin1String("values"))
                unknownKey(QStringLiteral("scene.") + jsonPathKey(it.key()), it.value());
        return true;
    }

    bool readForces(const QJsonObject& root, const ScenePlugin* sp, const PluginRegistry& reg) {
        const QJsonValue fv = root.value(QStringLiteral("forces"));
        if (fv.isUndefined()) {
            // No list at all: the scene's own default forces (an empty list means none).
            for (const ForceRef& r : sp->defaultForces()) {
                ForceInstance f;
                f.id = r.id;
                f.values = r.values;
                f.enabled = r.enabled;
                if (const PluginInfo* i = reg.info(QStringLiteral("force"), r.id))
                    f.version = i->version;
                d->forces << f;
            }
            return true;
        }
        if (!fv.isArray())
            return fail(QStringLiteral("forces"), tr("%1 is not a list").arg(jsonType(fv)));
        const QJsonArray a = fv.toArray();
        for (int i = 0; i < a.size(); ++i) {
            const QString path = QStringLiteral("forces[%1]").arg(i);
            if (!a[i].isObject())
                return fail(path, tr("%1 is not an object").arg(jsonType(a[i])));
            const QJsonObject o = a[i].toObject();
            ForceInstance f;
            if (!string(o, QStringLiteral("id"), path + QStringLiteral(".id"), &f.id, true) ||
                !string(o, QStringLiteral("version"), path + QStringLiteral(".version"),
                        &f.version) ||
                !values(o, path + QStringLiteral(".values"), &f.values))
                return false;
            const QJsonValue en = o.value(QStringLiteral("enabled"));
            if (!en.isUndefined()) {
                if (!en.isBool())
                    return fail(path + QStringLiteral(".enabled"),
                                tr("%1 is not true or false").arg(jsonType(en)));
                f.enabled = en.toBool();
            }
            for (auto it = o.begin(); it != o.end(); ++it)
                if (it.key() != QLatin1String("id") && it.key() != QLatin1String("version") &&
                    it.key() != QLatin1String("values") && it.key() != QLatin1String("enabled"))
                    unknownKey(path + QLatin1Char('.') + jsonPathKey(it.key()), it.value());
            d->forces << f;
        }
        return true;
    }

    bool readSimulation(const QJsonObject& root, const ScenePlugin* sp, const PluginRegistry& reg) {
        d->simulation = reg.defaultSimulation(sp);
        if (formatMajor == 1 && formatMinor < 3) {
            // Written before cloth contact existed: it ran without, whatever the scene's
            // defaults are now (the keys, if present after all, still count).
            d->simulation.selfCollision = false;
            d->simulation.clothCollision = false;
        }
        const QJsonValue sv = root.value(QStringLiteral("simulation"));
        if (sv.isUndefined())
            return true;
        if (!sv.isObject())
            return fail(QStringLiteral("simulation"), tr("%1 is not an object").arg(jsonType(sv)));
        const QJsonObject s = sv.toObject();
        for (auto it = s.begin(); it != s.end(); ++it) {
            const QString path = QStringLiteral("simulation.") + it.key();
            if (!simulationKeys().contains(it.key())) {
                unknownKey(QStringLiteral("simulation.") + jsonPathKey(it.key()), it.value());
                continue;
            }
            QVariant v = it.value().toVariant();
            if (it.value().isString() && it.key() != QLatin1String("integrator") &&
                it.key() != QLatin1String("longRange") && it.key() != QLatin1String("multilevel") &&
                it.key() != QLatin1String("selfCollision") &&
                it.key() != QLatin1String("clothCollision"))
                return fail(path, tr("%1 is not a number").arg(jsonType(it.value())));
            if (Status set = setSimulationValue(&d->simulation, it.key(), v); !set)
                return fail(QString(), set.error());
        }
        return true;
    }

    /// A whole number >= 0 at o[key] (required).
    bool index(const QJsonObject& o, const QString& key, const QString& path, int* out) {
        const QJsonValue v = o.value(key);
        if (v.isUndefined())
            return fail(path, tr("missing (expected a whole number >= 0)"));
        const double x = v.toDouble(-1.0);
        if (!v.isDouble() || !(x >= 0.0) || x != std::floor(x) || x > 1e9)
            return fail(path, tr("%1 is not a whole number >= 0").arg(jsonType(v)));
        *out = static_cast<int>(x);
        return true;
    }

    /// The particle (cloth, column, row) of a pin or a grab.
    bool particle(const QJsonObject& o, const QString& path, int* cloth, int* column, int* row) {
        return index(o, QStringLiteral("cloth"), path + QStringLiteral(".cloth"), cloth) &&
               index(o, QStringLiteral("column"), path + QStringLiteral(".column"), column) &&
               index(o, QStringLiteral("row"), path + QStringLiteral(".row"), row);
    }

    /// A list of objects at root[key]; false + error when present and not one.
    bool objectList(const QJsonObject& root, const QString& key, QList<QJsonObject>* out) {
        const QJsonValue v = root.value(key);
        if (v.isUndefined())
            return true;
        if (!v.isArray())
            return fail(key, tr("%1 is not a list").arg(jsonType(v)));
        const QJsonArray a = v.toArray();
        for (qsizetype i = 0; i < a.size(); ++i) {
            if (!a[i].isObject())
                return fail(QStringLiteral("%1[%2]").arg(key).arg(i),
                            tr("%1 is not an object").arg(jsonType(a[i])));
            out->append(a[i].toObject());
        }
        return true;
    }

    bool readPins(const QJsonObject& root) {
        QList<QJsonObject> list;
        if (!objectList(root, QStringLiteral("pins"), &list))
            return false;
        for (qsizetype i = 0; i < list.size(); ++i) {
            const QJsonObject& o = list[i];
            const QString path = QStringLiteral("pins[%1]").arg(i);
            PinEdit p;
            if (!particle(o, path, &p.cloth, &p.column, &p.row))
                return false;
            const QJsonValue on = o.value(QStringLiteral("pinned"));
            if (!on.isUndefined() && !on.isBool())
                return fail(path + QStringLiteral(".pinned"),
                            tr("%1 is not true or false").arg(jsonType(on)));
            p.pinned = on.toBool(true);
            for (auto it = o.begin(); it != o.end(); ++it)
                if (!QStringList{QStringLiteral("cloth"), QStringLiteral("column"),
                                 QStringLiteral("row"), QStringLiteral("pinned")}
                         .contains(it.key()))
                    unknownKey(path + QLatin1Char('.') + jsonPathKey(it.key()), it.value());
            d->pins.append(p);
        }
        return true;
    }

    bool readDrags(const QJsonObject& root) {
        QList<QJsonObject> list;
        if (!objectList(root, QStringLiteral("drags"), &list))
            return false;
        double last = 0.0;
        for (qsizetype i = 0; i < list.size(); ++i) {
            const QJsonObject& o = list[i];
            const QString path = QStringLiteral("drags[%1]").arg(i);
            DragEvent e;
            const QJsonValue ev = o.value(QStringLiteral("event"));
            if (ev.isUndefined())
                return fail(path + QStringLiteral(".event"),
                            tr("missing (expected \"grab\", \"move\" or \"release\")"));
            if (!ev.isString() || !dragKindFromName(ev.toString(), &e.kind))
                return fail(path + QStringLiteral(".event"),
                            tr("%1 is not \"grab\", \"move\" or \"release\"").arg(jsonType(ev)));
            const QJsonValue tv = o.value(QStringLiteral("time"));
            if (!tv.isDouble() || !std::isfinite(tv.toDouble()) || tv.toDouble() < 0.0)
                return fail(path + QStringLiteral(".time"),
                            tv.isUndefined() ? tr("missing (expected a time >= 0 s)")
                                             : tr("%1 is not a time >= 0 s").arg(jsonType(tv)));
            e.time = tv.toDouble();
            if (e.time < last)
                return fail(path + QStringLiteral(".time"),
                            tr("%1 s comes before the previous drag event (%2 s): drags are "
                               "listed in time order")
                                .arg(e.time)
                                .arg(last));
            last = e.time;
            QStringList known{QStringLiteral("event"), QStringLiteral("time")};
            if (e.kind == DragEvent::Kind::Grab) {
                if (!particle(o, path, &e.cloth, &e.column, &e.row))
                    return false;
                known << QStringLiteral("cloth") << QStringLiteral("column")
                      << QStringLiteral("row");
            }
            if (e.kind != DragEvent::Kind::Release) {
                const QJsonValue target = o.value(QStringLiteral("target"));
                if (target.isUndefined())
                    return fail(path + QStringLiteral(".target"),
                                tr("missing (expected [x, y, z] in m)"));
                if (!vec3(target, path + QStringLiteral(".target"), &e.target))
                    return false;
                known << QStringLiteral("target");
            }
            for (auto it = o.begin(); it != o.end(); ++it)
                if (!known.contains(it.key()))
                    unknownKey(path + QLatin1Char('.') + jsonPathKey(it.key()), it.value());
            d->drags.append(e);
        }
        return true;
    }

    /// An optional number at o[key] in [lo, hi].
    bool number(const QJsonObject& o, const QString& key, const QString& path, double lo, double hi,
                const char* unit, double* out) {
        const QJsonValue v = o.value(key);
        if (v.isUndefined())
            return true;
        const double x = v.toDouble();
        if (!v.isDouble() || !std::isfinite(x))
            return fail(path, tr("%1 is not a number").arg(jsonType(v)));
        if (x < lo || x > hi)
            return fail(path, tr("%1 is out of range (%2 to %3 %4)")
                                  .arg(jsonType(v), QString::number(lo), QString::number(hi),
                                       QString::fromUtf8(unit)));
        *out = x;
        return true;
    }
    bool flag(const QJsonObject& o, const QString& key, const QString& path, bool* out) {
        const QJsonValue v = o.value(key);
        if (v.isUndefined())
            return true;
        if (!v.isBool())
            return fail(path, tr("%1 is not true or false").arg(jsonType(v)));
        *out = v.toBool();
        return true;
    }
    bool point(const QJsonObject& o, const QString& key, const QString& path, physics::Vec3* out) {
        const QJsonValue v = o.value(key);
        if (v.isUndefined())
            return true;
        if (!vec3(v, path, out))
            return false;
        if (out->cwiseAbs().maxCoeff() > 1e4)
            return fail(
                path,
                tr("%1 m is farther than 10 km from the origin").arg(out->cwiseAbs().maxCoeff()));
        return true;
    }

    bool readObject(const QJsonObject& o, const QString& path, SceneObject* out) {
        using T = SceneObject::Type;
        const QJsonValue tv = o.value(QStringLiteral("type"));
        if (tv.isUndefined())
            return fail(path + QStringLiteral(".type"),
                        tr("missing (expected sphere, box, capsule, mesh or cloth)"));
        if (!tv.isString() || !objectTypeFromName(tv.toString(), &out->type))
            return fail(path + QStringLiteral(".type"),
                        tr("%1 is not sphere, box, capsule, mesh or cloth").arg(jsonType(tv)));
        QStringList known{QStringLiteral("type"), QStringLiteral("name"), QStringLiteral("color")};
        auto at = [&](const char* key) {
            known << QString::fromLatin1(key);
            return path + QLatin1Char('.') + QString::fromLatin1(key);
        };
        auto key = [](const char* k) { return QString::fromLatin1(k); };
        if (!string(o, key("name"), path + QStringLiteral(".name"), &out->name) ||
            !string(o, key("color"), path + QStringLiteral(".color"), &out->color))
            return false;
        if (out->name.size() > 200)
            return fail(path + QStringLiteral(".name"), tr("longer than 200 characters"));
        static const QRegularExpression rgb(QStringLiteral("^#[0-9a-fA-F]{6}$"));
        if (!rgb.match(out->color).hasMatch())
            return fail(path + QStringLiteral(".color"),
                        tr("\"%1\" is not a colour like \"#8fb3d9\"").arg(out->color.left(40)));
        bool ok = true;
        if (out->type != T::Cloth)
            ok = number(o, key("friction"), at("friction"), 0.0, 10.0, "", &out->friction);
        switch (out->type) {
        case T::Sphere:
            ok = ok && point(o, key("center"), at("center"), &out->center) &&
                 number(o, key("radius"), at("radius"), 1e-3, 100.0, "m", &out->radius);
            break;
        case T::Box:
            ok = ok && point(o, key("center"), at("center"), &out->center) &&
                 point(o, key("half"), at("half"), &out->half);
            if (ok && out->half.minCoeff() < 1e-3)
                return fail(path + QStringLiteral(".half"),
                            tr("every half extent must be at least 1 mm"));
            break;
        case T::Capsule:
            ok = ok && point(o, key("a"), at("a"), &out->a) &&
                 point(o, key("b"), at("b"), &out->b) &&
                 number(o, key("radius"), at("radius"), 1e-3, 100.0, "m", &out->radius);
            break;
        case T::Mesh:
            if (!o.value(key("file")).isString() || o.value(key("file")).toString().isEmpty())
                return fail(at("file"), o.value(key("file")).isUndefined()
                                            ? tr("missing (expected the path of an OBJ file)")
                                            : tr("%1 is not the path of an OBJ file")
                                                  .arg(jsonType(o.value(key("file")))));
            out->file = o.value(key("file")).toString();
            known << key("file");
            ok = ok && point(o, key("center"), at("center"), &out->center) &&
                 number(o, key("scale"), at("scale"), 1e-6, 1e6, "", &out->scale) &&
                 number(o, key("thickness"), at("thickness"), 0.0, 0.1, "m", &out->thickness);
            break;
        case T::Cloth: {
            double columns = out->columns, rows = out->rows;
            ok = point(o, key("center"), at("center"), &out->center) &&
                 number(o, key("width"), at("width"), 1e-3, 100.0, "m", &out->width) &&
                 number(o, key("height"), at("height"), 1e-3, 100.0, "m", &out->height) &&
                 number(o, key("columns"), at("columns"), 2, 256, "", &columns) &&
                 number(o, key("rows"), at("rows"), 2, 256, "", &rows) &&
                 number(o, key("mass"), at("mass"), 1e-4, 1e4, "kg", &out->mass) &&
                 flag(o, key("horizontal"), at("horizontal"), &out->horizontal) &&
                 flag(o, key("pinTop"), at("pinTop"), &out->pinTop) &&
                 string(o, key("fabric"), at("fabric"), &out->fabric);
            if (ok && (columns != std::floor(columns) || rows != std::floor(rows)))
                return fail(path, tr("columns and rows are whole numbers"));
            if (ok && out->fabric != QLatin1String("springs") &&
                !FabricLibrary::builtIn().find(out->fabric))
                return fail(at("fabric"), tr("\"%1\" is not springs or a fabric preset "
                                             "(telar-cli fabrics lists them)")
                                              .arg(out->fabric));
            out->columns = static_cast<int>(columns);
            out->rows = static_cast<int>(rows);
            break;
        }
        }
        if (!ok)
            return false;
        for (auto it = o.begin(); it != o.end(); ++it)
            if (!known.contains(it.key()))
                unknownKey(path + QLatin1Char('.') + jsonPathKey(it.key()), it.value());
        return true;
    }

    bool readObjects(const QJsonObject& root) {
        QList<QJsonObject> list;
        if (!objectList(root, QStringLiteral("objects"), &list))
            return false;
        if (list.size() > 256)
            return fail(QStringLiteral("objects"),
                        tr("%1 objects: a scene holds at most 256").arg(list.size()));
        for (qsizetype i = 0; i < list.size(); ++i) {
            SceneObject obj;
            if (!readObject(list[i], QStringLiteral("objects[%1]").arg(i), &obj))
                return false;
            d->objects.append(obj);
        }
        return true;
    }

    bool readCamera(const QJsonObject& root) {
        const QJsonValue cv = root.value(QStringLiteral("camera"));
        if (cv.isUndefined())
            return true;
        if (!cv.isObject())
            return fail(QStringLiteral("camera"), tr("%1 is not an object").arg(jsonType(cv)));
        const QJsonObject c = cv.toObject();
        d->hasCamera = true;
        for (auto it = c.begin(); it != c.end(); ++it) {
            const QString path = QStringLiteral("camera.") + it.key();
            if (it.key() == QLatin1String("position")) {
                if (!vec3(it.value(), path, &d->camera.position))
                    return false;
            } else if (it.key() == QLatin1String("target")) {
                if (!vec3(it.value(), path, &d->camera.target))
                    return false;
            } else if (it.key() == QLatin1String("fov")) {
                if (!it.value().isDouble())
                    return fail(path, tr("%1 is not a number").arg(jsonType(it.value())));
                d->camera.fovDegrees = it.value().toDouble();
            } else {
                unknownKey(QStringLiteral("camera.") + jsonPathKey(it.key()), it.value());
            }
        }
        return true;
    }
};

QJsonArray vec3Json(const physics::Vec3& v) {
    return QJsonArray{v.x(), v.y(), v.z()};
}

/// One segment of a dotted JSON path: a key (unescaped, see jsonPathKey) and, for
/// "key[3]", the array index.
struct PathPart {
    QString key;
    int index = -1;
};

/// Splits "forces[1].values.a\\.b" into {forces, 1}, {values}, {a.b}: dots and brackets
/// separate only when they are not escaped.
QList<PathPart> splitPath(const QString& path) {
    QList<PathPart> parts;
    PathPart cur;
    for (qsizetype i = 0; i < path.size(); ++i) {
        const QChar c = path[i];
        if (c == QLatin1Char('\\') && i + 1 < path.size()) {
            cur.key += path[++i];
        } else if (c == QLatin1Char('.')) {
            parts << cur;
            cur = {};
        } else if (c == QLatin1Char('[')) {
            const qsizetype close = path.indexOf(QLatin1Char(']'), i);
            bool ok = false;
            const int index = close > i ? path.mid(i + 1, close - i - 1).toInt(&ok) : -1;
            if (!ok || index < 0)
                return {}; // not a path this reader wrote: drop the value
            cur.index = index;
            i = close;
        } else {
            cur.key += c;
        }
    }
    parts << cur;
    return parts;
}

/// Puts value at a JSON path unless something is there already (known keys win over kept
/// unknown ones). Paths that no longer resolve are dropped.
void insertAt(QJsonObject& root, const QList<PathPart>& parts, int k, const QJsonValue& value);

void insertInValue(QJsonValue& slot, const QList<PathPart>& parts, int k, const QJsonValue& value) {
    if (!slot.isObject() && !slot.isUndefined() && !slot.isNull())
        return;
    QJsonObject o = slot.toObject();
    insertAt(o, parts, k, value);
    slot = o;
}

void insertAt(QJsonObject& obj, const QList<PathPart>& parts, int k, const QJsonValue& value) {
    if (k >= parts.size())
        return;
    const QString& key = parts[k].key;
    const int index = parts[k].index;
    const bool last = k == parts.size() - 1;
    if (index >= 0) {
        QJsonValue av = obj.value(key);
        if (!av.isArray())
            return;
        QJsonArray a = av.toArray();
        if (index >= a.size())
            return;
        QJsonValue e = a[index];
        if (last)
            return; // an array element itself is never an unknown key
        insertInValue(e, parts, k + 1, value);
        a[index] = e;
        obj[key] = a;
        return;
    }
    if (last) {
        if (!obj.contains(key))
            obj[key] = value;
        return;
    }
    QJsonValue child = obj.value(key);
    insertInValue(child, parts, k + 1, value);
    obj[key] = child;
}

/// Messages are one line: control characters from keys or values are shown escaped.
QString oneLine(const QString& s) {
    return printable(s); // "\x1b", like every other message that quotes a file
}

Result<Contents> parseImpl(const QByteArray& bytes, const QString& name, const PluginRegistry& reg);

} // namespace

Result<Contents> parse(const QByteArray& bytes, const QString& name, const PluginRegistry& reg) {
    Result<Contents> r = parseImpl(bytes, name, reg);
    if (!r)
        return Failure{oneLine(r.error()), r.failure().kind};
    for (QString& w : r->warnings)
        w = oneLine(w);
    return r;
}

namespace {

/// The first key that appears twice in one JSON object of `bytes` (a document that
/// QJsonDocument accepted), with its byte offset; QJsonDocument silently keeps the last one,
/// so an appended "scene" object would swap the scene.
bool findDuplicateKey(const QByteArray& bytes, qsizetype* offset, QString* key) {
    struct Level {
        bool object;
        bool expectKey;
        QSet<QString> keys;
    };
    std::vector<Level> stack;
    for (qsizetype i = 0; i < bytes.size(); ++i) {
        const char ch = bytes[i];
        if (ch == '{' || ch == '[') {
            stack.push_back({ch == '{', ch == '{', {}});
        } else if (ch == '}' || ch == ']') {
            if (!stack.empty())
                stack.pop_back();
        } else if (ch == ',') {
            if (!stack.empty() && stack.back().object)
                stack.back().expectKey = true;
        } else if (ch == '"') {
            const qsizetype start = i;
            bool escaped = false;
            for (++i; i < bytes.size(); ++i) {
                if (bytes[i] == '\\')
                    escaped = true, ++i;
                else if (bytes[i] == '"')
                    break;
            }
            if (stack.empty() || !stack.back().object || !stack.back().expectKey)
                continue;
            stack.back().expectKey = false;
            const QByteArray raw = bytes.mid(start, i - start + 1);
            const QString k =
                escaped ? QJsonDocument::fromJson("[" + raw + "]").array().at(0).toString()
                        : QString::fromUtf8(raw.mid(1, raw.size() - 2));
            if (stack.back().keys.contains(k)) {
                *offset = start;
                *key = k;
                return true;
            }
            stack.back().keys.insert(k);
        }
    }
    return false;
}

Result<Contents> parseImpl(const QByteArray& bytes, const QString& name,
                           const PluginRegistry& reg) {
    Contents r;
    if (bytes.size() > kMaxFileBytes) {
        return Failure{
            tr("%1: file too large (%2 bytes; a scene file is at most %3)")
                .arg(name, QString::number(bytes.size()), QString::number(kMaxFileBytes))};
    }
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &pe);
    if (pe.error != QJsonParseError::NoError) {
        int line = 1, col = 1;
        lineColumn(bytes, pe.offset, &line, &col);
        return Failure{
            QStringLiteral("%1:%2:%3: %4")
                .arg(name, QString::number(line), QString::number(col), parseErrorText(pe))};
    }
    if (!doc.isObject()) {
        return Failure{
            tr("%1: not a Telar scene file (the top level is not a JSON object)").arg(name)};
    }
    qsizetype dupAt = 0;
    QString dupKey;
    if (findDuplicateKey(bytes, &dupAt, &dupKey)) {
        int line = 1, col = 1;
        lineColumn(bytes, dupAt, &line, &col);
        return Failure{
            tr("%1:%2:%3: duplicate key \"%4\" (each key may appear once in an object)")
                .arg(name, QString::number(line), QString::number(col), dupKey.left(80))};
    }
    const QJsonObject root = doc.object();
    const QJsonValue format = root.value(QStringLiteral("format"));
    if (format.toString() != QLatin1String("telar-scene")) {
        return Failure{
            format.isUndefined()
                ? tr("%1: not a Telar scene file (no \"format\": \"telar-scene\")").arg(name)
                : tr("%1: format: %2 is not \"telar-scene\"").arg(name, jsonType(format))};
    }

    Reader rd{name, &r.description, &r.warnings, {}};
    if (!rd.readVersion(root) || !rd.readScene(root)) {
        return Failure{rd.error};
    }
    const QJsonValue app = root.value(QStringLiteral("app"));
    if (!app.isUndefined() && !app.isString())
        r.warnings << tr("%1: app: %2 is not a version string (ignored)").arg(name, jsonType(app));
    static const QStringList known = {QStringLiteral("format"), QStringLiteral("version"),
                                      QStringLiteral("app"),    QStringLiteral("scene"),
                                      QStringLiteral("forces"), QStringLiteral("simulation"),
                                      QStringLiteral("camera"), QStringLiteral("pins"),
                                      QStringLiteral("drags"),  QStringLiteral("objects")};
    for (auto it = root.begin(); it != root.end(); ++it)
        if (!known.contains(it.key()))
            rd.unknownKey(jsonPathKey(it.key()), it.value());

    const ScenePlugin* sp = reg.scene(r.description.sceneId);
    if (!sp) {
        return Failure{tr("%1: scene.id: unknown scene \"%2\" (available: %3)")
                           .arg(name, r.description.sceneId, availableScenes(reg))};
    }
    if (!rd.readForces(root, sp, reg) || !rd.readSimulation(root, sp, reg) ||
        !rd.readCamera(root) || !rd.readPins(root) || !rd.readDrags(root) ||
        !rd.readObjects(root)) {
        return Failure{rd.error};
    }
    QStringList w;
    if (Status valid = validateDescription(reg, &r.description, &w); !valid)
        return valid.failure().at(name);
    for (const QString& s : w)
        r.warnings << QStringLiteral("%1: %2").arg(name, s);
    r.warnings.removeDuplicates();
    return r;
}

} // namespace

Result<Contents> read(const QString& path, const PluginRegistry& reg) {
    const QString name = QFileInfo(path).fileName().isEmpty() ? path : QFileInfo(path).fileName();
    // Regular files only, and never more than the limit + 1 bytes: a FIFO would block and
    // /dev/zero would never end (its size is 0).
    const Result<QByteArray> bytes = SafeFile::readAll(path, kMaxFileBytes);
    if (!bytes)
        return bytes.failure();
    Result<Contents> r = parse(*bytes, name, reg);
    if (r)
        r->description.folder = QFileInfo(path).absolutePath();
    return r;
}

QByteArray serialize(const SceneDescription& d, const PluginRegistry& reg) {
    QJsonObject root;
    root[QStringLiteral("format")] = QStringLiteral("telar-scene");
    root[QStringLiteral("version")] = QStringLiteral("%1.%2").arg(kFormatMajor).arg(kFormatMinor);
    root[QStringLiteral("app")] = QStringLiteral(TELAR_VERSION);

    QString sceneVersion = d.sceneVersion;
    if (const PluginInfo* i = reg.info(QStringLiteral("scene"), d.sceneId))
        sceneVersion = i->version;
    root[QStringLiteral("scene")] =
        QJsonObject{{QStringLiteral("id"), d.sceneId},
                    {QStringLiteral("version"), sceneVersion},
                    {QStringLiteral("values"), QJsonObject::fromVariantMap(d.values)}};
    QJsonArray forces;
    for (const ForceInstance& f : d.forces) {
        QString version = f.version;
        if (const PluginInfo* i = reg.info(QStringLiteral("force"), f.id))
            version = i->version;
        forces.append(
            QJsonObject{{QStringLiteral("id"), f.id},
                        {QStringLiteral("version"), version},
                        {QStringLiteral("enabled"), f.enabled},
                        {QStringLiteral("values"), QJsonObject::fromVariantMap(f.values)}});
    }
    root[QStringLiteral("forces")] = forces;
    QJsonObject sim;
    for (const QString& k : simulationKeys()) {
        const QVariant v = simulationValue(d.simulation, k);
        sim[k] = v.typeId() == QMetaType::ULongLong
                     ? QJsonValue(static_cast<qint64>(v.toULongLong()))
                     : QJsonValue::fromVariant(v);
    }
    root[QStringLiteral("simulation")] = sim;
    if (d.hasCamera)
        root[QStringLiteral("camera")] =
            QJsonObject{{QStringLiteral("position"), vec3Json(d.camera.position)},
                        {QStringLiteral("target"), vec3Json(d.camera.target)},
                        {QStringLiteral("fov"), d.camera.fovDegrees}};
    if (!d.pins.isEmpty()) {
        QJsonArray pins;
        for (const PinEdit& p : d.pins)
            pins.append(QJsonObject{{QStringLiteral("cloth"), p.cloth},
                                    {QStringLiteral("column"), p.column},
                                    {QStringLiteral("row"), p.row},
                                    {QStringLiteral("pinned"), p.pinned}});
        root[QStringLiteral("pins")] = pins;
    }
    if (!d.drags.isEmpty()) {
        QJsonArray drags;
        for (const DragEvent& e : d.drags)
            drags.append(dragEventJson(e));
        root[QStringLiteral("drags")] = drags;
    }
    if (!d.objects.isEmpty()) {
        QJsonArray objects;
        for (const SceneObject& o : d.objects)
            objects.append(objectJson(o));
        root[QStringLiteral("objects")] = objects;
    }
    for (auto it = d.unknown.begin(); it != d.unknown.end(); ++it)
        insertAt(root, splitPath(it.key()), 0, QJsonValue::fromVariant(it.value()));
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Status write(const QString& path, const SceneDescription& d, const PluginRegistry& reg) {
    const QByteArray bytes = serialize(d, reg);
    QSaveFile f(path);
    // Only ever replace the file atomically: never write in place, even where the
    // folder does not allow a temporary file beside it.
    f.setDirectWriteFallback(false);
    // Unbuffered: a buffered QSaveFile flushes at commit() and (Qt 6.4) commits a file cut
    // short by a partial write (file-size limit, full disk). Unbuffered, write() reports it.
    if (!f.open(QIODevice::WriteOnly | QIODevice::Unbuffered))
        return Failure::io(tr("%1: cannot write: %2").arg(path, f.errorString()));
    if (!SafeFile::writeAll(f, bytes)) {
        const QString why = tr("%1: cannot write: %2")
                                .arg(path, f.error() == QFileDevice::NoError
                                               ? tr("short write (disk full or file too large)")
                                               : f.errorString());
        f.cancelWriting();
        return Failure::io(why);
    }
    if (!f.commit())
        return Failure::io(tr("%1: cannot write: %2").arg(path, f.errorString()));
    return Status::success();
}

} // namespace telar::SceneFile
