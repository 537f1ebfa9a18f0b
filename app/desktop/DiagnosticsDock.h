#pragma once
#include <QDockWidget>

#include <vector>

class QChart;
class QChartView;
class QLabel;
class QLineSeries;
class QValueAxis;

namespace telar::desktop {

class PlaybackController;
class SimulationController;

/// Live plots of kinetic energy, largest strain and steps per second over simulated time
/// (Qt Charts). Live: sampled from the simulation's newest frame. Playback: the whole
/// recording is plotted once and a cursor follows the playhead (steps per second are not
/// recorded: that plot stays empty).
class DiagnosticsDock : public QDockWidget {
    Q_OBJECT
public:
    DiagnosticsDock(SimulationController* sim, PlaybackController* playback,
                    QWidget* parent = nullptr);

    /// Points in each series (tests).
    int pointCount(int series) const;
    void clear();

protected:
    void changeEvent(QEvent* event) override;

private:
    struct Plot {
        QChart* chart = nullptr;
        QChartView* view = nullptr;
        QLineSeries* series = nullptr;
        QLineSeries* cursor = nullptr;
        QValueAxis* x = nullptr;
        QValueAxis* y = nullptr;
        double yMax = 0.0;
    };
    void retranslateUi();
    void sample();
    void loadRecording();
    void moveCursor();
    void append(Plot& p, double t, double v);
    void fit(Plot& p, double t0, double t1);

    SimulationController* sim_;
    PlaybackController* playback_;
    std::vector<Plot> plots_;
    double lastTime_ = -1.0;
};

} // namespace telar::desktop
