// The --plot options of telar-cli sweep, checked before any run, and the call of the
// drawing helper telar-sweep-plot.
#include "SweepPlot.h"
#include "SweepPlotAxis.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QProcess>

#include <cmath>

namespace telar::cli {

namespace {

QString helperPath() {
    return QDir(QCoreApplication::applicationDirPath())
        .absoluteFilePath(QStringLiteral("telar-sweep-plot"));
}

QStringList axisKeys(const SweepSpec& spec) {
    QStringList keys;
    for (const SweepAxis& a : spec.axes)
        keys << a.key;
    return keys;
}

} // namespace

std::optional<double> plotXValue(const QJsonValue& v) {
    if (v.isDouble())
        return v.toDouble();
    if (v.isString()) { // "6,0,0" (fit --format): the numbers of the text
        QJsonArray a;
        for (const QString& part : v.toString().split(QLatin1Char(','))) {
            bool ok = false;
            const double d = part.trimmed().toDouble(&ok);
            if (!ok)
                return std::nullopt;
            a.append(d);
        }
        return plotXValue(a);
    }
    if (v.isArray()) {
        double s = 0;
        for (const QJsonValue& e : v.toArray())
            s += e.toDouble() * e.toDouble();
        return std::sqrt(s);
    }
    return std::nullopt;
}

void checkPlotOptions(const SweepSpec& spec, PlotOptions* o) {
    const QStringList keys = axisKeys(spec);
    if (keys.isEmpty())
        throw SpecError("--plot: the spec varies nothing (no \"vary\")");
    if (o->xKey.isEmpty())
        o->xKey = keys[0];
    if (o->seriesKey.isEmpty() && keys.size() > 1)
        o->seriesKey = keys[0] == o->xKey ? keys[1] : keys[0];
    for (const auto& [opt, k] : {std::pair{"--plot-x", o->xKey}, {"--plot-series", o->seriesKey}})
        if (!k.isEmpty() && !keys.contains(k))
            throw SpecError(QStringLiteral("%1: \"%2\" is not a varied key (varied: %3)")
                                .arg(QLatin1String(opt), k, keys.join(QStringLiteral(", ")))
                                .toStdString());
    if (o->xKey == o->seriesKey)
        throw SpecError("--plot-series: must differ from the x key");
    for (const SweepAxis& a : spec.axes)
        if (a.key == o->xKey)
            for (const QJsonValue& v : a.values)
                if (!plotXValue(v))
                    throw SpecError(QStringLiteral("--plot-x %1: the value \"%2\" is not a number "
                                                   "or a vector")
                                        .arg(a.key, valueText(v))
                                        .toStdString());
    if (!QFileInfo(helperPath()).isExecutable())
        throw SpecError(("--plot: no " + helperPath() +
                         " (it is built beside telar-cli when Qt Charts is installed)")
                            .toStdString());
    if (!o->png.endsWith(QLatin1String(".png"), Qt::CaseInsensitive))
        throw SpecError(("--plot " + o->png + ": the file name must end in .png").toStdString());
}

void runPlotHelper(const QString& dir, const PlotOptions& o) {
    const QString helper = helperPath();
    QProcess p;
    p.setStandardInputFile(QProcess::nullDevice());
    p.start(helper, {QDir(dir).absoluteFilePath(QStringLiteral("results.json")), o.png, o.quantity,
                     o.xKey, o.seriesKey});
    if (!p.waitForStarted(30000))
        throw IoError(("--plot: cannot start " + helper + " (" + p.errorString() +
                       "; it is built beside telar-cli when Qt Charts is installed)")
                          .toStdString());
    p.waitForFinished(120000);
    const QString err = QString::fromUtf8(p.readAllStandardError()).trimmed();
    if (p.exitStatus() != QProcess::NormalExit)
        throw IoError(("--plot: " + helper + " crashed: " + err).toStdString());
    if (p.exitCode() == 2)
        throw SpecError(err.toStdString());
    if (p.exitCode() != 0)
        throw IoError(err.toStdString());
}

} // namespace telar::cli
