#include "SceneAction.h"

namespace telar {

QString actionKindName(SceneAction::Kind k) {
    switch (k) {
    case SceneAction::Kind::Press:
        return QStringLiteral("press");
    case SceneAction::Kind::Hold:
        return QStringLiteral("hold");
    case SceneAction::Kind::Toggle:
        return QStringLiteral("toggle");
    }
    return {};
}

} // namespace telar
