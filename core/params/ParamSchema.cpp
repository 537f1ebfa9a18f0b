#include "ParamSchema.h"

#include <QJsonArray>
#include <QRegularExpression>

#include <cmath>

namespace telar {

namespace {

QString num(double v) {
    return QString::number(v, 'g', 10);
}

QString describe(const QVariant& v) {
    if (v.typeId() == QMetaType::QString)
        return QStringLiteral("\"%1\"").arg(v.toString());
    if (v.typeId() == QMetaType::QVariantList) {
        QStringList parts;
        for (const QVariant& e : v.toList())
            parts << describe(e);
        return QStringLiteral("[%1]").arg(parts.join(QStringLiteral(", ")));
    }
    if (v.typeId() == QMetaType::QVariantMap)
        return QStringLiteral("an object");
    if (!v.isValid() || v.isNull())
        return QStringLiteral("null");
    return v.toString();
}

Status checkRange(const ParamSpec& s, double d, const QString& name) {
    if (!std::isfinite(d))
        return Failure{QStringLiteral("%1: %2 is not a finite number").arg(name, num(d))};
    if (d < s.minimum)
        return Failure{
            QStringLiteral("%1: %2 is below the minimum %3").arg(name, num(d), num(s.minimum))};
    if (d > s.maximum)
        return Failure{
            QStringLiteral("%1: %2 is above the maximum %3").arg(name, num(d), num(s.maximum))};
    return Status::success();
}

} // namespace

QString paramTypeName(ParamType t) {
    switch (t) {
    case ParamType::Double:
        return QStringLiteral("double");
    case ParamType::Int:
        return QStringLiteral("int");
    case ParamType::Bool:
        return QStringLiteral("bool");
    case ParamType::Enum:
        return QStringLiteral("enum");
    case ParamType::Vec3:
        return QStringLiteral("vec3");
    case ParamType::Color:
        return QStringLiteral("color");
    case ParamType::String:
        return QStringLiteral("string");
    case ParamType::File:
        return QStringLiteral("file");
    }
    return {};
}

bool paramTypeFromName(const QString& n, ParamType* t) {
    for (ParamType c : {ParamType::Double, ParamType::Int, ParamType::Bool, ParamType::Enum,
                        ParamType::Vec3, ParamType::Color, ParamType::String, ParamType::File})
        if (paramTypeName(c) == n) {
            *t = c;
            return true;
        }
    return false;
}

ParamSchema& ParamSchema::add(const ParamSpec& spec) {
    specs_.append(spec);
    return *this;
}

ParamSpec& ParamSchema::addDouble(const QString& key, const QString& label, const QString& group,
                                  double def, double min, double max, const QString& unit,
                                  const QString& tooltip, ApplyMode apply) {
    ParamSpec s;
    s.key = key;
    s.label = label;
    s.group = group;
    s.type = ParamType::Double;
    s.defaultValue = def;
    s.minimum = min;
    s.maximum = max;
    s.unit = unit;
    s.tooltip = tooltip;
    s.apply = apply;
    specs_.append(s);
    return specs_.last();
}

ParamSpec& ParamSchema::addInt(const QString& key, const QString& label, const QString& group,
                               int def, int min, int max, const QString& unit,
                               const QString& tooltip, ApplyMode apply) {
    ParamSpec& s = addDouble(key, label, group, def, min, max, unit, tooltip, apply);
    s.type = ParamType::Int;
    s.defaultValue = def;
    s.step = 1;
    s.decimals = 0;
    return s;
}

ParamSpec& ParamSchema::addBool(const QString& key, const QString& label, const QString& group,
                                bool def, const QString& tooltip, ApplyMode apply) {
    ParamSpec s;
    s.key = key;
    s.label = label;
    s.group = group;
    s.type = ParamType::Bool;
    s.defaultValue = def;
    s.tooltip = tooltip;
    s.apply = apply;
    specs_.append(s);
    return specs_.last();
}

ParamSpec& ParamSchema::addEnum(const QString& key, const QString& label, const QString& group,
                                const QList<EnumItem>& items, const QString& def,
                                const QString& tooltip, ApplyMode apply) {
    ParamSpec& s = addBool(key, label, group, false, tooltip, apply);
    s.type = ParamType::Enum;
    s.enumItems = items;
    s.defaultValue = def;
    return s;
}

ParamSpec& ParamSchema::addVec3(const QString& key, const QString& label, const QString& group,
                                const Vec3& def, double min, double max, const QString& unit,
                                const QString& tooltip, ApplyMode apply) {
    ParamSpec& s = addDouble(key, label, group, 0.0, min, max, unit, tooltip, apply);
    s.type = ParamType::Vec3;
    s.defaultValue = vec3ToVariant(def);
    return s;
}

ParamSpec& ParamSchema::addColor(const QString& key, const QString& label, const QString& group,
                                 const QString& def, const QString& tooltip, ApplyMode apply) {
    ParamSpec& s = addBool(key, label, group, false, tooltip, apply);
    s.type = ParamType::Color;
    s.defaultValue = def;
    return s;
}

ParamSpec& ParamSchema::addString(const QString& key, const QString& label, const QString& group,
                                  const QString& def, const QString& tooltip, ApplyMode apply) {
    ParamSpec& s = addBool(key, label, group, false, tooltip, apply);
    s.type = ParamType::String;
    s.defaultValue = def;
    return s;
}

ParamSpec& ParamSchema::addFile(const QString& key, const QString& label, const QString& group,
                                const QString& def, const QString& filter, const QString& tooltip,
                                ApplyMode apply) {
    ParamSpec& s = addString(key, label, group, def, tooltip, apply);
    s.type = ParamType::File;
    s.fileFilter = filter;
    return s;
}

const ParamSpec* ParamSchema::find(const QString& key) const {
    for (const ParamSpec& s : specs_)
        if (s.key == key)
            return &s;
    return nullptr;
}

ParamValues ParamSchema::defaults() const {
    ParamValues v;
    for (const ParamSpec& s : specs_)
        v.insert(s.key, s.defaultValue);
    return v;
}

Result<QVariant> ParamSchema::validate(const QString& key, const QVariant& value,
                                       const QString& prefix) const {
    const QString name = prefix + key;
    const ParamSpec* s = find(key);
    if (!s)
        return Failure{QStringLiteral("%1: unknown parameter").arg(name)};
    switch (s->type) {
    case ParamType::Double: {
        if (!isNumberValue(value))
            return Failure{QStringLiteral("%1: %2 is not a number").arg(name, describe(value))};
        const double d = value.toDouble();
        if (s->integral && (!std::isfinite(d) || std::floor(d) != d))
            return Failure{
                QStringLiteral("%1: %2 is not a whole number").arg(name, describe(value))};
        if (Status e = checkRange(*s, d, name); !e)
            return e.failure();
        return QVariant(d);
    }
    case ParamType::Int: {
        if (!isNumberValue(value))
            return Failure{QStringLiteral("%1: %2 is not a number").arg(name, describe(value))};
        const double d = value.toDouble();
        if (!std::isfinite(d) || std::floor(d) != d)
            return Failure{
                QStringLiteral("%1: %2 is not a whole number").arg(name, describe(value))};
        if (Status e = checkRange(*s, d, name); !e)
            return e.failure();
        if (std::abs(d) > 2.0e9)
            return Failure{QStringLiteral("%1: %2 is too large").arg(name, num(d))};
        return QVariant(static_cast<int>(d));
    }
    case ParamType::Bool:
        if (value.typeId() != QMetaType::Bool)
            return Failure{
                QStringLiteral("%1: %2 is not true or false").arg(name, describe(value))};
        return QVariant(value.toBool());
    case ParamType::Enum: {
        if (value.typeId() != QMetaType::QString)
            return Failure{QStringLiteral("%1: %2 is not a string").arg(name, describe(value))};
        QStringList ids;
        for (const EnumItem& it : s->enumItems) {
            if (it.id == value.toString()) {
                return QVariant(it.id);
            }
            ids << it.id;
        }
        return Failure{QStringLiteral("%1: \"%2\" is not one of %3")
                           .arg(name, value.toString(), ids.join(QStringLiteral(", ")))};
    }
    case ParamType::Vec3: {
        const QVariantList l = value.toList();
        if (value.typeId() != QMetaType::QVariantList || l.size() != 3)
            return Failure{
                QStringLiteral("%1: %2 is not a list of 3 numbers").arg(name, describe(value))};
        QVariantList canon;
        for (int i = 0; i < 3; ++i) {
            if (!isNumberValue(l[i]))
                return Failure{QStringLiteral("%1[%2]: %3 is not a number")
                                   .arg(name)
                                   .arg(i)
                                   .arg(describe(l[i]))};
            if (Status e =
                    checkRange(*s, l[i].toDouble(), QStringLiteral("%1[%2]").arg(name).arg(i));
                !e)
                return e.failure();
            canon << l[i].toDouble();
        }
        return QVariant(canon);
    }
    case ParamType::Color: {
        double rgb[3];
        if (value.typeId() != QMetaType::QString || !parseColor(value.toString(), rgb))
            return Failure{QStringLiteral("%1: %2 is not a colour like \"#ff8800\"")
                               .arg(name, describe(value))};
        return QVariant(value.toString().toLower());
    }
    case ParamType::String:
    case ParamType::File:
        if (value.typeId() != QMetaType::QString)
            return Failure{QStringLiteral("%1: %2 is not a string").arg(name, describe(value))};
        if (value.toString().size() > 4096)
            return Failure{QStringLiteral("%1: text longer than 4096 characters").arg(name)};
        return QVariant(value.toString());
    }
    return Failure{QStringLiteral("%1: unsupported type").arg(name)};
}

Result<QVariant> ParamSchema::parse(const QString& key, const QString& text,
                                    const QString& prefix) const {
    const ParamSpec* s = find(key);
    if (!s)
        return Failure{QStringLiteral("%1%2: unknown parameter").arg(prefix, key)};
    const QString t = text.trimmed();
    QVariant v;
    switch (s->type) {
    case ParamType::Double:
    case ParamType::Int: {
        bool ok = false;
        const double d = t.toDouble(&ok);
        if (!ok)
            return Failure{QStringLiteral("%1%2: \"%3\" is not a number").arg(prefix, key, text)};
        v = d;
        break;
    }
    case ParamType::Bool:
        if (const std::optional<bool> b = parseBoolText(t))
            v = *b;
        else
            return Failure{
                QStringLiteral("%1%2: \"%3\" is not true or false").arg(prefix, key, text)};
        break;
    case ParamType::Vec3: {
        // "x,y,z", "x y z" or, as the scene file writes vectors, "[x, y, z]".
        QString inner = t;
        if ((inner.startsWith(QLatin1Char('[')) && inner.endsWith(QLatin1Char(']'))) ||
            (inner.startsWith(QLatin1Char('(')) && inner.endsWith(QLatin1Char(')'))))
            inner = inner.mid(1, inner.size() - 2);
        const QStringList parts =
            inner.split(QRegularExpression(QStringLiteral("[,\\s]+")), Qt::SkipEmptyParts);
        QVariantList l;
        for (const QString& p : parts) {
            bool ok = false;
            const double d = p.toDouble(&ok);
            if (!ok)
                return Failure{QStringLiteral("%1%2: \"%3\" is not a number").arg(prefix, key, p)};
            l << d;
        }
        v = l;
        break;
    }
    default:
        v = t;
    }
    return validate(key, v, prefix);
}

Result<ParamValues> ParamSchema::validateAll(const ParamValues& values, const QString& prefix,
                                             QStringList* unknown) const {
    ParamValues result;
    for (const ParamSpec& s : specs_) {
        auto it = values.find(s.key);
        if (it == values.end()) {
            result.insert(s.key, s.defaultValue);
            continue;
        }
        Result<QVariant> canon = validate(s.key, it.value(), prefix);
        if (!canon)
            return canon.failure();
        result.insert(s.key, std::move(canon).value());
    }
    for (auto it = values.begin(); it != values.end(); ++it)
        if (!find(it.key()) && unknown)
            unknown->append(prefix + it.key());
    return result;
}

QJsonObject ParamSchema::toJson() const {
    QJsonArray params;
    for (const ParamSpec& s : specs_) {
        QJsonObject o;
        o[QStringLiteral("key")] = s.key;
        o[QStringLiteral("label")] = s.label;
        o[QStringLiteral("group")] = s.group;
        o[QStringLiteral("type")] = paramTypeName(s.type);
        o[QStringLiteral("default")] = QJsonValue::fromVariant(s.defaultValue);
        if (std::isfinite(s.minimum))
            o[QStringLiteral("min")] = s.minimum;
        if (std::isfinite(s.maximum))
            o[QStringLiteral("max")] = s.maximum;
        if (s.step > 0)
            o[QStringLiteral("step")] = s.step;
        if (!s.unit.isEmpty())
            o[QStringLiteral("unit")] = s.unit;
        if (!s.tooltip.isEmpty())
            o[QStringLiteral("tooltip")] = s.tooltip;
        if (s.type == ParamType::Enum) {
            QJsonArray items;
            for (const EnumItem& it : s.enumItems)
                items.append(QJsonObject{{QStringLiteral("id"), it.id},
                                         {QStringLiteral("label"), it.label}});
            o[QStringLiteral("items")] = items;
        }
        if (s.type == ParamType::File && !s.fileFilter.isEmpty())
            o[QStringLiteral("filter")] = s.fileFilter;
        if (s.integral)
            o[QStringLiteral("integral")] = true;
        o[QStringLiteral("apply")] = applyModeName(s.apply);
        params.append(o);
    }
    return QJsonObject{{QStringLiteral("parameters"), params}};
}

std::optional<bool> parseBoolText(const QString& text) {
    const QString t = text.trimmed();
    if (t == QLatin1String("true") || t == QLatin1String("on") || t == QLatin1String("1"))
        return true;
    if (t == QLatin1String("false") || t == QLatin1String("off") || t == QLatin1String("0"))
        return false;
    return std::nullopt;
}

QString describeValue(const QVariant& v) {
    return describe(v);
}

bool isNumberValue(const QVariant& v) {
    switch (v.typeId()) {
    case QMetaType::Double:
    case QMetaType::Float:
    case QMetaType::Int:
    case QMetaType::UInt:
    case QMetaType::LongLong:
    case QMetaType::ULongLong:
        return true;
    default:
        return false;
    }
}

QString applyModeName(ApplyMode m) {
    switch (m) {
    case ApplyMode::Live:
        return QStringLiteral("live");
    case ApplyMode::Forces:
        return QStringLiteral("forces");
    case ApplyMode::Solver:
        return QStringLiteral("solver");
    case ApplyMode::Rebuild:
        break;
    }
    return QStringLiteral("rebuild");
}

double paramDouble(const ParamValues& v, const QString& key) {
    return v.value(key).toDouble();
}
int paramInt(const ParamValues& v, const QString& key) {
    return v.value(key).toInt();
}
bool paramBool(const ParamValues& v, const QString& key) {
    return v.value(key).toBool();
}
QString paramString(const ParamValues& v, const QString& key) {
    return v.value(key).toString();
}
Vec3 paramVec3(const ParamValues& v, const QString& key) {
    return variantToVec3(v.value(key));
}

QVariant vec3ToVariant(const Vec3& v) {
    return QVariantList{v.x(), v.y(), v.z()};
}

Vec3 variantToVec3(const QVariant& v) {
    const QVariantList l = v.toList();
    if (l.size() != 3)
        return Vec3::Zero();
    return {l[0].toDouble(), l[1].toDouble(), l[2].toDouble()};
}

bool parseColor(const QString& text, double rgb[3]) {
    static const QRegularExpression re(QStringLiteral("^#([0-9a-fA-F]{6})$"));
    const auto m = re.match(text);
    if (!m.hasMatch())
        return false;
    const uint value = m.captured(1).toUInt(nullptr, 16);
    rgb[0] = ((value >> 16) & 0xff) / 255.0;
    rgb[1] = ((value >> 8) & 0xff) / 255.0;
    rgb[2] = (value & 0xff) / 255.0;
    return true;
}

} // namespace telar
