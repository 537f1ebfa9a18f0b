#include "DiagnosticsDock.h"

#include "PlaybackController.h"
#include "SimulationController.h"

#include "recording/RecordingReader.h"

#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QFont>
#include <QLineSeries>
#include <QTimer>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>

namespace telar::desktop {

namespace {
constexpr double kWindow = 20.0; // s of simulated time shown live
constexpr int kMaxPoints = 4000; // per series
} // namespace

DiagnosticsDock::DiagnosticsDock(SimulationController* sim, PlaybackController* playback,
                                 QWidget* parent)
    : QDockWidget(parent), sim_(sim), playback_(playback) {
    setObjectName(QStringLiteral("diagnosticsDock"));
    auto* w = new QWidget(this);
    auto* layout = new QVBoxLayout(w);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    const QColor colours[] = {QColor(0x1565c0), QColor(0xc62828), QColor(0x2e7d32)};
    for (int i = 0; i < 3; ++i) {
        Plot p;
        p.chart = new QChart;
        p.chart->legend()->hide();
        p.chart->setMargins(QMargins(2, 2, 2, 2));
        p.series = new QLineSeries(p.chart);
        p.series->setColor(colours[i]);
        p.cursor = new QLineSeries(p.chart);
        p.cursor->setColor(Qt::darkGray);
        p.chart->addSeries(p.series);
        p.chart->addSeries(p.cursor);
        p.x = new QValueAxis(p.chart);
        p.y = new QValueAxis(p.chart);
        p.x->setLabelFormat(QStringLiteral("%.1f s"));
        p.y->setLabelFormat(i == 1 ? QStringLiteral("%.3f") : QStringLiteral("%.3g"));
        QFont small = p.x->labelsFont();
        small.setPointSizeF(small.pointSizeF() * 0.8);
        for (QValueAxis* a : {p.x, p.y}) {
            a->setLabelsFont(small);
            a->setTickCount(a == p.x ? 5 : 3);
        }
        p.chart->addAxis(p.x, Qt::AlignBottom);
        p.chart->addAxis(p.y, Qt::AlignLeft);
        for (QLineSeries* s : {p.series, p.cursor}) {
            s->attachAxis(p.x);
            s->attachAxis(p.y);
        }
        p.x->setRange(0, kWindow);
        p.y->setRange(0, 1);
        p.view = new QChartView(p.chart, w);
        p.view->setRenderHint(QPainter::Antialiasing);
        p.view->setMinimumHeight(120);
        layout->addWidget(p.view);
        plots_.push_back(p);
    }
    setWidget(w);
    auto* timer = new QTimer(this);
    connect(timer, &QTimer::timeout, this, &DiagnosticsDock::sample);
    timer->start(200);
    connect(playback_, &PlaybackController::opened, this, &DiagnosticsDock::loadRecording);
    connect(playback_, &PlaybackController::closed, this, &DiagnosticsDock::clear);
    connect(playback_, &PlaybackController::frameChanged, this, &DiagnosticsDock::moveCursor);
    retranslateUi();
}

void DiagnosticsDock::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QDockWidget::changeEvent(event);
}

void DiagnosticsDock::retranslateUi() {
    setWindowTitle(tr("Diagnostics"));
    plots_[0].chart->setTitle(tr("Kinetic energy (J)"));
    plots_[1].chart->setTitle(tr("Largest strain"));
    plots_[2].chart->setTitle(playback_->isOpen() ? tr("Steps per second (not recorded)")
                                                  : tr("Steps per second"));
    plots_[0].view->setToolTip(tr("Plotted against simulated time (s)"));
}

int DiagnosticsDock::pointCount(int series) const {
    return plots_[std::size_t(series)].series->count();
}

void DiagnosticsDock::clear() {
    if (!playback_->isOpen())
        plots_[2].chart->setTitle(tr("Steps per second"));
    for (Plot& p : plots_) {
        p.series->clear();
        p.cursor->clear();
        p.yMax = 0.0;
    }
    lastTime_ = -1.0;
}

void DiagnosticsDock::append(Plot& p, double t, double v) {
    p.series->append(t, v);
    if (p.series->count() > kMaxPoints)
        p.series->removePoints(0, p.series->count() - kMaxPoints);
    p.yMax = std::max(p.yMax, v);
}

void DiagnosticsDock::fit(Plot& p, double t0, double t1) {
    p.x->setRange(t0, std::max(t1, t0 + 1e-3));
    p.y->setRange(0.0, p.yMax > 0.0 ? p.yMax * 1.1 : 1.0);
}

void DiagnosticsDock::sample() {
    if (playback_->isOpen() || !isVisible())
        return;
    const FramePtr f = sim_->latestFrame();
    if (!f)
        return;
    if (f->time < lastTime_) // reset or rebuilt: a new run
        clear();
    if (f->time == lastTime_)
        return;
    lastTime_ = f->time;
    append(plots_[0], f->time, f->kineticEnergy);
    append(plots_[1], f->time, f->maxStrain);
    append(plots_[2], f->time, sim_->stepsPerSecond());
    const double t1 = std::max(f->time, kWindow);
    for (Plot& p : plots_)
        fit(p, t1 - kWindow, t1);
}

void DiagnosticsDock::loadRecording() {
    clear();
    retranslateUi();
    const RecordingReader& rec = playback_->reader();
    const std::uint64_t n = rec.frameCount();
    const std::uint64_t stride = std::max<std::uint64_t>(1, n / kMaxPoints);
    QList<QPointF> ke, strain;
    double keMax = 0.0, strainMax = 0.0;
    for (std::uint64_t k = 0; k < n; k += stride) {
        FrameSnapshot f;
        if (!rec.readFrame(k, &f, false))
            break;
        ke.append({f.time, f.kineticEnergy});
        strain.append({f.time, f.maxStrain});
        keMax = std::max(keMax, f.kineticEnergy);
        strainMax = std::max(strainMax, f.maxStrain);
    }
    plots_[0].series->replace(ke);
    plots_[1].series->replace(strain);
    plots_[0].yMax = keMax;
    plots_[1].yMax = strainMax;
    for (Plot& p : plots_)
        fit(p, rec.firstTime(), rec.lastTime());
    moveCursor();
}

void DiagnosticsDock::moveCursor() {
    if (!playback_->isOpen())
        return;
    const double t = playback_->time();
    for (Plot& p : plots_)
        p.cursor->replace(QList<QPointF>{{t, p.y->min()}, {t, p.y->max()}});
}

} // namespace telar::desktop
