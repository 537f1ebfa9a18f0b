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
