#include "ParamPath.h"

#include <QCoreApplication>

namespace telar {

namespace {
QString tr(const char* s) {
    return QCoreApplication::translate("ParamPath", s);
}
} // namespace

QString ParamPath::help() {
    return tr("use scene.<key>, force.<index>.<key>, force.<index>.enabled or "
              "simulation.<key>");
}

Result<ParamPath> ParamPath::parse(const QString& text) {
    const auto rest = [&](int n) { return text.mid(n); };
    if (text.startsWith(QLatin1String("scene.")) && !rest(6).isEmpty())
        return scene(rest(6));
    if (text.startsWith(QLatin1String("simulation.")) && !rest(11).isEmpty())
        return simulation(rest(11));
    if (text.startsWith(QLatin1String("force."))) {
        const QString r = rest(6);
        const int dot = r.indexOf(QLatin1Char('.'));
        const QString idx = dot < 0 ? r : r.left(dot);
        // Digits only: "force.+1.x" or "force. 1.x" name no force.
        bool digits = !idx.isEmpty() && idx.size() <= 9;
        for (QChar c : idx)
            digits = digits && c.isDigit() && c.unicode() < 128;
        if (!digits || dot < 0 || r.mid(dot + 1).isEmpty())
            return Result<ParamPath>::failure(tr("%1: expected force.<index>.<key>").arg(text));
        return force(idx.toInt(), r.mid(dot + 1));
    }
    return Result<ParamPath>::failure(tr("%1: unknown setting (%2)").arg(text, help()));
}

bool ParamPath::isForceSwitch() const {
    return root_ == Root::Force && key_ == QLatin1String("enabled");
}

QString ParamPath::prefix() const {
    switch (root_) {
    case Root::Scene:
        return QStringLiteral("scene.");
    case Root::Force:
        return QStringLiteral("force.%1.").arg(force_);
    case Root::Simulation:
        break;
    }
    return QStringLiteral("simulation.");
}

} // namespace telar
