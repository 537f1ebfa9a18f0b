#include "SweepSpec.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLocale>

#include <cmath>

namespace telar::cli {

namespace {

[[noreturn]] void fail(const QString& file, const QString& path, const QString& msg) {
    throw SpecError(
        (file + QStringLiteral(": ") + path + QStringLiteral(": ") + msg).toStdString());
}

QString jsonType(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null:
        return QStringLiteral("null");
    case QJsonValue::Bool:
        return QStringLiteral("a boolean");
    case QJsonValue::Double:
        return QStringLiteral("a number");
    case QJsonValue::String:
        return QStringLiteral("a string");
    case QJsonValue::Array:
        return QStringLiteral("a list");
    case QJsonValue::Object:
        return QStringLiteral("an object");
    default:
        return QStringLiteral("undefined");
    }
}

QString number(double v) {
    return QString::number(v, 'g', QLocale::FloatingPointShortest);
}

/// A value a `--set` can take: number, boolean, string, or a list of numbers (vec3, colour).
void checkValue(const QJsonValue& v, const QString& file, const QString& path) {
    if (v.isDouble() || v.isBool() || v.isString())
        return;
    if (v.isArray()) {
        const QJsonArray a = v.toArray();
        if (a.isEmpty())
            fail(file, path, QStringLiteral("an empty list is not a value"));
        for (int i = 0; i < a.size(); ++i)
            if (!a[i].isDouble())
                fail(file, path + QStringLiteral("[%1]").arg(i),
                     QStringLiteral("expected a number, found %1").arg(jsonType(a[i])));
        return;
    }
    fail(file, path,
         QStringLiteral("expected a number, boolean, string or list of numbers, found %1")
             .arg(jsonType(v)));
}

/// {"from": A, "to": B, "steps": N} (N values, ends included) or {"from", "to", "step"}.
std::vector<QJsonValue> rangeValues(const QJsonObject& r, const QString& file,
                                    const QString& path) {
    for (auto it = r.begin(); it != r.end(); ++it)
        if (it.key() != QLatin1String("from") && it.key() != QLatin1String("to") &&
            it.key() != QLatin1String("steps") && it.key() != QLatin1String("step"))
            fail(file, path + QLatin1Char('.') + it.key(),
                 QStringLiteral("unknown key (a range has from, to and steps or step)"));
    auto num = [&](const char* k) {
        const QJsonValue v = r.value(QLatin1String(k));
        if (!v.isDouble())
            fail(file, path + QLatin1Char('.') + QLatin1String(k),
                 v.isUndefined()
                     ? QStringLiteral("missing (a range has from, to and steps or step)")
                     : QStringLiteral("expected a number, found %1").arg(jsonType(v)));
        return v.toDouble();
    };
    const double from = num("from"), to = num("to");
    const bool hasSteps = r.contains(QLatin1String("steps")),
               hasStep = r.contains(QLatin1String("step"));
    if (hasSteps == hasStep)
        fail(file, path, QStringLiteral("give either steps (how many values) or step (spacing)"));
    int n = 0;
    if (hasSteps) {
        const double s = num("steps");
        if (s != std::floor(s) || s < 1 || s > 100000)
            fail(file, path + QStringLiteral(".steps"),
                 QStringLiteral("%1 is not a whole number from 1 to 100000").arg(number(s)));
        n = static_cast<int>(s);
        if (n == 1 && from != to)
            fail(file, path + QStringLiteral(".steps"),
                 QStringLiteral("1 step cannot span from %1 to %2").arg(number(from), number(to)));
    } else {
        const double step = num("step");
        if (!(step > 0))
            fail(file, path + QStringLiteral(".step"),
                 QStringLiteral("%1 is not a spacing > 0").arg(number(step)));
        const double count = std::floor(std::abs(to - from) / step * (1 + 1e-12)) + 1;
        if (count > 100000)
            fail(file, path, QStringLiteral("more than 100000 values"));
        n = static_cast<int>(count);
    }
    std::vector<QJsonValue> out;
    for (int i = 0; i < n; ++i) {
        double v;
        if (hasSteps)
            v = n == 1 ? from : from + (to - from) * i / (n - 1);
        else
            v = from + (to >= from ? 1 : -1) * num("step") * i;
        // Keep the written ends exact, and 0.30000000000000004 as 0.3.
        v = QString::number(v, 'g', 15).toDouble();
        out.push_back(v);
    }
    return out;
}

} // namespace

QString valueText(const QJsonValue& v) {
    if (v.isDouble())
        return number(v.toDouble());
    if (v.isBool())
        return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    if (v.isArray()) {
        QStringList parts;
        for (const QJsonValue& e : v.toArray())
            parts << number(e.toDouble());
        return parts.join(QLatin1Char(','));
    }
    return v.toString();
}

QString RunPoint::name() const {
    QStringList parts;
    for (const auto& [key, v] : values)
        parts << key + QLatin1Char('=') + valueText(v);
    return parts.isEmpty() ? QStringLiteral("(defaults)") : parts.join(QLatin1Char(' '));
}

SweepSpec parseSweepSpec(const QJsonObject& o, const QString& file) {
    static const QStringList known = {QStringLiteral("scene"),   QStringLiteral("duration"),
                                      QStringLiteral("threads"), QStringLiteral("actions"),
                                      QStringLiteral("set"),     QStringLiteral("vary"),
                                      QStringLiteral("collect")};
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!known.contains(it.key()))
            fail(file, it.key(),
                 QStringLiteral("unknown key (known: %1)").arg(known.join(QStringLiteral(", "))));
    SweepSpec s;
    const QJsonValue scene = o.value(QStringLiteral("scene"));
    if (!scene.isString() || scene.toString().isEmpty())
        fail(file, QStringLiteral("scene"),
             scene.isUndefined()
                 ? QStringLiteral("missing (a scene id such as \"flag\", or a .telar file)")
                 : QStringLiteral("expected a scene id or file name, found %1")
                       .arg(jsonType(scene)));
    s.scene = scene.toString();
    // A file is named relative to the spec; a bare id stays an id.
    if (s.scene.endsWith(QLatin1String(".telar")) || s.scene.contains(QLatin1Char('/'))) {
        const QString abs = QFileInfo(QFileInfo(file).absoluteDir(), s.scene).absoluteFilePath();
        if (!QFileInfo::exists(abs))
            fail(file, QStringLiteral("scene"), QStringLiteral("no such file: %1").arg(abs));
        s.scene = abs;
    }
    if (o.contains(QStringLiteral("duration"))) {
        const QJsonValue d = o.value(QStringLiteral("duration"));
        if (!d.isDouble() || !(d.toDouble() > 0) || d.toDouble() > 3600)
            fail(file, QStringLiteral("duration"),
                 QStringLiteral("expected seconds in (0, 3600], found %1")
                     .arg(d.isDouble() ? number(d.toDouble()) : jsonType(d)));
        s.duration = d.toDouble();
    }
    if (o.contains(QStringLiteral("threads"))) {
        const QJsonValue t = o.value(QStringLiteral("threads"));
        if (!t.isDouble() || t.toDouble() != std::floor(t.toDouble()) || t.toDouble() < 1 ||
            t.toDouble() > 64)
            fail(file, QStringLiteral("threads"),
                 QStringLiteral("expected a whole number 1 to 64"));
        s.threads = t.toInt();
    }
    if (o.contains(QStringLiteral("actions"))) {
        const QJsonValue a = o.value(QStringLiteral("actions"));
        if (!a.isArray())
            fail(file, QStringLiteral("actions"),
                 QStringLiteral("expected a list of \"T:ID[:on|off]\", found %1").arg(jsonType(a)));
        const QJsonArray arr = a.toArray();
        for (int i = 0; i < arr.size(); ++i) {
            if (!arr[i].isString())
                fail(file, QStringLiteral("actions[%1]").arg(i),
                     QStringLiteral("expected \"T:ID[:on|off]\", found %1").arg(jsonType(arr[i])));
            // The form of `run --action`, checked here so a bad one fails before any run.
            const QString text = arr[i].toString();
            const QStringList parts = text.split(QLatin1Char(':'));
            bool timeOk = false;
            const double t = parts.value(0).toDouble(&timeOk);
            const QString where = QStringLiteral("actions[%1] = \"%2\"").arg(i).arg(text);
            if (parts.size() < 2 || parts.size() > 3 || parts[1].isEmpty())
                fail(file, where, QStringLiteral("expected an --action T:ID[:on|off]"));
            if (!timeOk || !(t >= 0) || !std::isfinite(t))
                fail(file, where,
                     QStringLiteral("\"%1\" is not a time in seconds >= 0 (--action T:ID[:on|off])")
                         .arg(parts[0]));
            if (parts.size() == 3 && parts[2] != QLatin1String("on") &&
                parts[2] != QLatin1String("off"))
                fail(file, where,
                     QStringLiteral("\"%1\" is not on or off (--action T:ID[:on|off])")
                         .arg(parts[2]));
            s.actions << text;
        }
    }
    if (o.contains(QStringLiteral("set"))) {
        const QJsonValue v = o.value(QStringLiteral("set"));
        if (!v.isObject())
            fail(file, QStringLiteral("set"),
                 QStringLiteral("expected an object {\"KEY\": value}, found %1").arg(jsonType(v)));
        const QJsonObject set = v.toObject();
        for (auto it = set.begin(); it != set.end(); ++it) {
            checkValue(it.value(), file, QStringLiteral("set.") + it.key());
            s.fixed.emplace_back(it.key(), it.value());
        }
    }
    if (o.contains(QStringLiteral("vary"))) {
        const QJsonValue v = o.value(QStringLiteral("vary"));
        if (!v.isObject())
            fail(file, QStringLiteral("vary"),
                 QStringLiteral("expected an object {\"KEY\": [values] or {\"from\", \"to\", "
                                "\"steps\"}}, found %1")
                     .arg(jsonType(v)));
        const QJsonObject vary = v.toObject();
        for (auto it = vary.begin(); it != vary.end(); ++it) {
            const QString path = QStringLiteral("vary.") + it.key();
            for (const auto& f : s.fixed)
                if (f.first == it.key())
                    fail(file, path, QStringLiteral("is also in \"set\": give it in one place"));
            SweepAxis axis{it.key(), {}};
            if (it.value().isArray()) {
                const QJsonArray arr = it.value().toArray();
                if (arr.isEmpty())
                    fail(file, path, QStringLiteral("an empty list gives no runs"));
                for (int i = 0; i < arr.size(); ++i) {
                    checkValue(arr[i], file, path + QStringLiteral("[%1]").arg(i));
                    axis.values.push_back(arr[i]);
                }
            } else if (it.value().isObject()) {
                axis.values = rangeValues(it.value().toObject(), file, path);
            } else {
                fail(file, path,
                     QStringLiteral("expected a list of values or a range {\"from\", \"to\", "
                                    "\"steps\"}, found %1")
                         .arg(jsonType(it.value())));
            }
            s.axes.push_back(std::move(axis));
        }
    }
    if (o.contains(QStringLiteral("collect"))) {
        const QJsonValue v = o.value(QStringLiteral("collect"));
        if (!v.isObject())
            fail(file, QStringLiteral("collect"),
                 QStringLiteral("expected an object {\"recording\": true, \"fps\": 30}"));
        const QJsonObject c = v.toObject();
        for (auto it = c.begin(); it != c.end(); ++it) {
            const QString path = QStringLiteral("collect.") + it.key();
            if (it.key() == QLatin1String("summary")) {
                if (!it.value().isBool() || !it.value().toBool())
                    fail(file, path, QStringLiteral("the run summary is always collected"));
            } else if (it.key() == QLatin1String("recording")) {
                if (!it.value().isBool())
                    fail(file, path, QStringLiteral("expected true or false"));
                s.record = it.value().toBool();
            } else if (it.key() == QLatin1String("fps")) {
                if (!it.value().isDouble() || !(it.value().toDouble() > 0) ||
                    it.value().toDouble() > 1000)
                    fail(file, path, QStringLiteral("expected frames per second in (0, 1000]"));
                s.fps = it.value().toDouble();
            } else {
                fail(file, path, QStringLiteral("unknown key (known: summary, recording, fps)"));
            }
        }
    }
    std::size_t runs = 1;
    for (const SweepAxis& a : s.axes) {
        runs *= a.values.size();
        if (runs > 100000)
            fail(file, QStringLiteral("vary"), QStringLiteral("more than 100000 runs"));
    }
    return s;
}

SweepSpec readSweepSpec(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw SpecError((path + QStringLiteral(": ") + f.errorString()).toStdString());
    const QByteArray bytes = f.readAll();
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &pe);
    if (pe.error != QJsonParseError::NoError) {
        // Line and column of the offset, as an editor shows them.
        int line = 1, col = 1;
        for (int i = 0; i < pe.offset && i < bytes.size(); ++i) {
            if (bytes[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        throw SpecError(QStringLiteral("%1:%2:%3: %4")
                            .arg(path)
                            .arg(line)
                            .arg(col)
                            .arg(pe.errorString())
                            .toStdString());
    }
    if (!doc.isObject())
        throw SpecError(
            (path + QStringLiteral(": expected a JSON object {\"scene\": ..., \"vary\": ...}"))
                .toStdString());
    return parseSweepSpec(doc.object(), path);
}

std::vector<RunPoint> expandGrid(const SweepSpec& spec) {
    std::size_t total = 1;
    for (const SweepAxis& a : spec.axes)
        total *= a.values.size();
    std::vector<RunPoint> out;
    out.reserve(total);
    for (std::size_t i = 0; i < total; ++i) {
        RunPoint p;
        p.index = static_cast<int>(i);
        std::size_t rest = i;
        std::vector<std::pair<QString, QJsonValue>> rev;
        for (auto a = spec.axes.rbegin(); a != spec.axes.rend(); ++a) {
            rev.emplace_back(a->key, a->values[rest % a->values.size()]);
            rest /= a->values.size();
        }
        p.values.assign(rev.rbegin(), rev.rend());
        out.push_back(std::move(p));
    }
    return out;
}

} // namespace telar::cli
