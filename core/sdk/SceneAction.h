#pragma once
#include <QList>
#include <QString>

namespace telar {

/// A keyboard-driven scene action.
///  Press: fires once (on = true).  Hold: on while held, off on release.  Toggle: flips.
struct SceneAction {
    enum class Kind { Press, Hold, Toggle };
    QString id;         ///< "cut-wind"
    QString label;      ///< "Cut wind" (translatable)
    QString defaultKey; ///< QKeySequence text: "Space", "W", "Up", "PgUp"
    Kind kind = Kind::Press;
    QString tooltip;
};

QString actionKindName(SceneAction::Kind k); ///< "press", "hold", "toggle"

} // namespace telar
