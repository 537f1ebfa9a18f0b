#include "Authoring.h"

#include <QJsonArray>

namespace telar {

QString dragKindName(DragEvent::Kind k) {
    switch (k) {
    case DragEvent::Kind::Grab:
        return QStringLiteral("grab");
    case DragEvent::Kind::Move:
        return QStringLiteral("move");
    case DragEvent::Kind::Release:
        break;
    }
    return QStringLiteral("release");
}

bool dragKindFromName(const QString& name, DragEvent::Kind* k) {
    for (DragEvent::Kind c :
         {DragEvent::Kind::Grab, DragEvent::Kind::Move, DragEvent::Kind::Release})
        if (name == dragKindName(c)) {
            *k = c;
            return true;
        }
    return false;
}

QString objectTypeName(SceneObject::Type t) {
    switch (t) {
    case SceneObject::Type::Sphere:
        return QStringLiteral("sphere");
    case SceneObject::Type::Box:
        return QStringLiteral("box");
    case SceneObject::Type::Capsule:
        return QStringLiteral("capsule");
    case SceneObject::Type::Mesh:
        return QStringLiteral("mesh");
    case SceneObject::Type::Cloth:
        break;
    }
    return QStringLiteral("cloth");
}

bool objectTypeFromName(const QString& name, SceneObject::Type* t) {
    using T = SceneObject::Type;
    for (T c : {T::Sphere, T::Box, T::Capsule, T::Mesh, T::Cloth})
        if (name == objectTypeName(c)) {
            *t = c;
            return true;
        }
    return false;
}

namespace {
QJsonArray vec(const physics::Vec3& v) {
    return QJsonArray{v.x(), v.y(), v.z()};
}
} // namespace

QJsonObject objectJson(const SceneObject& o) {
    using T = SceneObject::Type;
    QJsonObject j{{QStringLiteral("type"), objectTypeName(o.type)}};
    if (!o.name.isEmpty())
        j[QStringLiteral("name")] = o.name;
    switch (o.type) {
    case T::Sphere:
        j[QStringLiteral("center")] = vec(o.center);
        j[QStringLiteral("radius")] = o.radius;
        break;
    case T::Box:
        j[QStringLiteral("center")] = vec(o.center);
        j[QStringLiteral("half")] = vec(o.half);
        break;
    case T::Capsule:
        j[QStringLiteral("a")] = vec(o.a);
        j[QStringLiteral("b")] = vec(o.b);
        j[QStringLiteral("radius")] = o.radius;
        break;
    case T::Mesh:
        j[QStringLiteral("file")] = o.file;
        j[QStringLiteral("center")] = vec(o.center);
        j[QStringLiteral("scale")] = o.scale;
        j[QStringLiteral("thickness")] = o.thickness;
        break;
    case T::Cloth:
        j[QStringLiteral("center")] = vec(o.center);
        j[QStringLiteral("width")] = o.width;
        j[QStringLiteral("height")] = o.height;
        j[QStringLiteral("columns")] = o.columns;
        j[QStringLiteral("rows")] = o.rows;
        j[QStringLiteral("horizontal")] = o.horizontal;
        j[QStringLiteral("mass")] = o.mass;
        j[QStringLiteral("pinTop")] = o.pinTop;
        j[QStringLiteral("fabric")] = o.fabric;
        break;
    }
    if (o.type != T::Cloth)
        j[QStringLiteral("friction")] = o.friction;
    j[QStringLiteral("color")] = o.color;
    return j;
}

QJsonObject dragEventJson(const DragEvent& e) {
    QJsonObject o{{QStringLiteral("event"), dragKindName(e.kind)},
                  {QStringLiteral("time"), e.time}};
    if (e.kind == DragEvent::Kind::Grab) {
        o[QStringLiteral("cloth")] = e.cloth;
        o[QStringLiteral("column")] = e.column;
        o[QStringLiteral("row")] = e.row;
    }
    if (e.kind != DragEvent::Kind::Release)
        o[QStringLiteral("target")] = QJsonArray{e.target.x(), e.target.y(), e.target.z()};
    return o;
}

} // namespace telar
