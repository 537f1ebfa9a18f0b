#include "SweepPlot.h"
#include "SweepPlotAxis.h"

#include <QChart>
#include <QFile>
#include <QGraphicsScene>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace telar::cli {

void plotSweep(const std::vector<RunRecord>& runs, const PlotOptions& o) {
    // Series in the order their value first appears (the grid order), points by x.
    std::vector<std::pair<QString, std::map<double, double>>> lines;
    int plotted = 0;
    for (const RunRecord& r : runs) {
        if (r.state != RunRecord::State::Done)
            continue;
        const auto y = quantity(r, o.quantity);
        if (!y)
            continue;
        std::optional<double> x;
        QString series;
        for (const auto& [k, v] : r.values) {
            if (k == o.xKey)
                x = plotXValue(v);
            if (k == o.seriesKey)
                series = k + QStringLiteral(" = ") + valueText(v);
        }
        if (!x)
            continue;
        auto it = std::find_if(lines.begin(), lines.end(),
                               [&](const auto& l) { return l.first == series; });
        if (it == lines.end()) {
            lines.emplace_back(series, std::map<double, double>{});
            it = std::prev(lines.end());
        }
        it->second[*x] = *y;
        ++plotted;
    }
    if (plotted == 0) {
        QStringList known;
        for (const RunRecord& r : runs)
            if (!r.summary.isEmpty()) {
                for (const auto& [k, v] : flatten(r.summary))
                    if (v.isDouble())
                        known << k;
                break;
            }
        throw SpecError(QStringLiteral("--plot-y %1: no finished run reports it%2")
                            .arg(o.quantity, known.isEmpty()
                                                 ? QString()
                                                 : QStringLiteral(" (they report: %1)")
                                                       .arg(known.join(QStringLiteral(", "))))
                            .toStdString());
    }

    QChart chart;
    chart.setTitle(QStringLiteral("%1 against %2").arg(o.quantity, o.xKey));
    auto* ax = new QValueAxis;
    auto* ay = new QValueAxis;
    ax->setTitleText(o.xKey);
    ay->setTitleText(o.quantity);
    chart.addAxis(ax, Qt::AlignBottom);
    chart.addAxis(ay, Qt::AlignLeft);
    double xmin = std::numeric_limits<double>::max(), xmax = -xmin, ymin = xmin, ymax = -xmin;
    for (const auto& [name, pts] : lines) {
        auto* line = new QLineSeries;
        auto* dots = new QScatterSeries;
        line->setName(name.isEmpty() ? o.quantity : name);
        dots->setMarkerSize(7);
        for (const auto& [x, y] : pts) {
            line->append(x, y);
            dots->append(x, y);
            xmin = std::min(xmin, x);
            xmax = std::max(xmax, x);
            ymin = std::min(ymin, y);
            ymax = std::max(ymax, y);
        }
        chart.addSeries(line);
        chart.addSeries(dots);
        dots->setColor(line->color());
        for (QAbstractSeries* s :
             {static_cast<QAbstractSeries*>(line), static_cast<QAbstractSeries*>(dots)}) {
            s->attachAxis(ax);
            s->attachAxis(ay);
        }
    }
    // One marker per line in the legend: the dots repeat the line's name.
    for (QLegendMarker* m : chart.legend()->markers())
        if (qobject_cast<QScatterSeries*>(m->series()))
            m->setVisible(false);
    chart.legend()->setVisible(lines.size() > 1 || !lines.front().first.isEmpty());
    const double padX = xmax > xmin ? 0.03 * (xmax - xmin) : 0.5;
    const double padY =
        ymax > ymin ? 0.05 * (ymax - ymin) : (ymin != 0 ? std::abs(ymin) * 0.05 : 0.5);
    ax->setRange(xmin - padX, xmax + padX);
    ay->setRange(ymin - padY, ymax + padY);
    ax->applyNiceNumbers();
    ay->applyNiceNumbers();

    const QSize size(960, 640);
    QGraphicsScene scene;
    scene.addItem(&chart);
    chart.setGeometry(QRectF(QPointF(0, 0), size));
    QImage image(size, QImage::Format_ARGB32);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        scene.render(&painter, QRectF(QPointF(0, 0), size), QRectF(QPointF(0, 0), size));
    }
    scene.removeItem(&chart);
    if (!image.save(o.png, "PNG"))
        throw IoError(("--plot " + o.png + ": cannot write the image").toStdString());
}

std::vector<RunRecord> readResults(const QString& resultsJson) {
    QFile f(resultsJson);
    if (!f.open(QIODevice::ReadOnly))
        throw IoError((resultsJson + QStringLiteral(": ") + f.errorString()).toStdString());
    std::vector<RunRecord> out;
    for (const QJsonValue& v : QJsonDocument::fromJson(f.readAll())["runs"].toArray()) {
        const QJsonObject o = v.toObject();
        RunRecord r;
        r.index = o["index"].toInt();
        r.name = o["name"].toString();
        r.state = o["state"].toString() == QLatin1String("done") ? RunRecord::State::Done
                                                                 : RunRecord::State::Failed;
        const QJsonObject values = o["values"].toObject();
        for (auto it = values.begin(); it != values.end(); ++it)
            r.values.emplace_back(it.key(), it.value());
        r.summary = o["summary"].toObject();
        out.push_back(std::move(r));
    }
    return out;
}

} // namespace telar::cli
