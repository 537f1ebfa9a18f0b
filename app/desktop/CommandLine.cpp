#include "CommandLine.h"

#include <QCoreApplication>
#include <QRegularExpression>

#include <cmath>

namespace telar::desktop {

namespace {
QString tr(const char* s) {
    return QCoreApplication::translate("CommandLine", s);
}
} // namespace

QString CommandLine::usage() {
    return tr(
        "usage: telar [FILE] [--scene ID] [--grab PNG [--after SECONDS]] [--size WxH]\n"
        "             [--set KEY=VALUE]... [--paused] [--measure SECONDS]\n"
        "       telar --help | --version\n"
        "  FILE              a .telar scene file to open, or a .telarrec recording to play\n"
        "  --scene ID        start a new scene of this type (default: flag)\n"
        "  --grab PNG        simulate, save a capture of the viewport to PNG and quit\n"
        "  --after SECONDS   simulated time of the capture (exact, not wall-clock; default 0)\n"
        "  --size WxH        viewport size of the capture / window size, e.g. 1280x720\n"
        "  --set KEY=VALUE   set a parameter first, e.g. --set scene.columns=40\n"
        "                    (telar-cli schema SCENE_ID lists the keys)\n"
        "  --paused          do not start playing\n"
        "  --measure SECONDS play for SECONDS, print frame and step rates as JSON, quit\n"
        "  --hide-cloths     with --grab: leave the cloths out (to measure their coverage)\n"
        "  --view MODE       draw cloths as shaded (default), wireframe, particles, springs\n"
        "                    or strain (a heat map of the springs' stretch)\n"
        "  --play REC        show a recording (.telarrec); with --grab, capture it\n"
        "  --at SECONDS      with --play: the recording's time to show (default: start)\n"
        "  --export REC --format png|mp4|obj-pc2 -o OUT\n"
        "                    export a recording (png: a new folder of frames) and quit\n"
        "exit codes: 0 done, 2 bad input (or no display to open the window on),\n"
        "            3 the simulation became unhealthy, 4 could not render or write a file\n");
}

std::optional<QString> CommandLine::parse(const QStringList& args, CommandLine* out) {
    CommandLine c;
    auto needValue = [&](int& i, const QString& name, QString* value) -> std::optional<QString> {
        const QString& a = args[i];
        const int eq = a.indexOf(QLatin1Char('='));
        if (eq > 0) {
            *value = a.mid(eq + 1);
            return std::nullopt;
        }
        if (i + 1 >= args.size())
            return tr("%1 needs a value").arg(name);
        *value = args[++i];
        return std::nullopt;
    };
    auto number = [](const QString& name, const QString& text,
                     double* v) -> std::optional<QString> {
        bool ok = false;
        *v = text.toDouble(&ok);
        if (!ok || !std::isfinite(*v) || *v < 0.0)
            return tr("%1: '%2' is not a number of seconds >= 0").arg(name, text);
        return std::nullopt;
    };
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        const QString name = a.section(QLatin1Char('='), 0, 0);
        QString value;
        if (a == QLatin1String("-h") || a == QLatin1String("--help")) {
            c.help = true;
        } else if (a == QLatin1String("--version")) {
            c.version = true;
        } else if (a == QLatin1String("--paused")) {
            c.paused = true;
        } else if (a == QLatin1String("--hide-cloths")) {
            c.hideCloths = true;
        } else if (name == QLatin1String("--scene")) {
            if (auto e = needValue(i, name, &value))
                return e;
            if (value.isEmpty())
                return tr("--scene: empty scene id");
            c.scene = value;
        } else if (name == QLatin1String("--view")) {
            if (auto e = needValue(i, name, &value))
                return e;
            if (!viewModeFromName(value, &c.view))
                return tr("--view: \"%1\" is not shaded, wireframe, particles, springs or strain")
                    .arg(value.left(40));
        } else if (name == QLatin1String("--grab")) {
            if (auto e = needValue(i, name, &value))
                return e;
            if (value.isEmpty())
                return tr("--grab: empty file name");
            c.grab = value;
        } else if (name == QLatin1String("--after")) {
            if (auto e = needValue(i, name, &value))
                return e;
            if (auto e = number(name, value, &c.after))
                return e;
            c.hasAfter = true;
        } else if (name == QLatin1String("--play") || name == QLatin1String("--export")) {
            if (auto e = needValue(i, name, &value))
                return e;
            if (value.isEmpty())
                return tr("%1: empty file name").arg(name);
            (name == QLatin1String("--play") ? c.play : c.exportRec) = value;
        } else if (name == QLatin1String("--at")) {
            if (auto e = needValue(i, name, &value))
                return e;
            if (auto e = number(name, value, &c.at))
                return e;
            c.hasAt = true;
        } else if (name == QLatin1String("--format")) {
            if (auto e = needValue(i, name, &value))
                return e;
            if (value != QLatin1String("png") && value != QLatin1String("mp4") &&
                value != QLatin1String("obj-pc2"))
                return tr("--format: '%1' is not png, mp4 or obj-pc2").arg(value);
            c.exportFormat = value;
        } else if (name == QLatin1String("-o") || name == QLatin1String("--output")) {
            if (auto e = needValue(i, name, &value))
                return e;
            if (value.isEmpty())
                return tr("%1: empty file name").arg(name);
            c.output = value;
        } else if (name == QLatin1String("--measure")) {
            if (auto e = needValue(i, name, &value))
                return e;
            if (auto e = number(name, value, &c.measure))
                return e;
            if (c.measure <= 0.0)
                return tr("--measure: needs a duration > 0");
        } else if (name == QLatin1String("--size")) {
            if (auto e = needValue(i, name, &value))
                return e;
            static const QRegularExpression re(QStringLiteral("^(\\d{1,5})[xX](\\d{1,5})$"));
            const auto m = re.match(value);
            const int w = m.hasMatch() ? m.captured(1).toInt() : 0;
            const int h = m.hasMatch() ? m.captured(2).toInt() : 0;
            if (w < 16 || h < 16 || w > 8192 || h > 8192)
                return tr("--size: '%1' is not WxH with 16..8192 pixels each (e.g. 1280x720)")
                    .arg(value);
            c.size = QSize(w, h);
        } else if (name == QLatin1String("--set")) {
            if (auto e = needValue(i, name, &value))
                return e;
            if (value.indexOf(QLatin1Char('=')) <= 0)
                return tr("--set: '%1' is not KEY=VALUE").arg(value);
            c.settings << value;
        } else if (a.startsWith(QLatin1Char('-')) && a.size() > 1) {
            return tr("unknown option '%1'").arg(a);
        } else {
            if (!c.file.isEmpty())
                return tr("more than one file given ('%1' and '%2')").arg(c.file, a);
            c.file = a;
        }
    }
    // A recording given as FILE (a file manager opening a .telarrec) is played.
    if (c.play.isEmpty() && c.file.endsWith(QLatin1String(".telarrec"), Qt::CaseInsensitive)) {
        c.play = c.file;
        c.playGivenAsFile = true;
        c.file.clear();
    }
    if (!c.file.isEmpty() && !c.scene.isEmpty())
        return tr("give either a FILE or --scene, not both");
    if (c.hasAt && c.play.isEmpty())
        return tr("--at only makes sense with --play");
    if (!c.exportRec.isEmpty() && (c.exportFormat.isEmpty() || c.output.isEmpty()))
        return tr("--export needs --format png|mp4|obj-pc2 and -o OUT");
    if (c.exportRec.isEmpty() && (!c.exportFormat.isEmpty() || !c.output.isEmpty()))
        return tr("--format and -o only make sense with --export");
    if (!c.play.isEmpty() && (!c.file.isEmpty() || !c.scene.isEmpty()))
        return tr("give either --play REC or a scene, not both");
    if (c.hasAfter && c.grab.isEmpty())
        return tr("--after only makes sense with --grab");
    if (c.hideCloths && c.grab.isEmpty())
        return tr("--hide-cloths only makes sense with --grab");
    if (!c.grab.isEmpty() && c.measure > 0.0)
        return tr("--grab and --measure cannot be combined");
    *out = c;
    return std::nullopt;
}

} // namespace telar::desktop
