// telar-sweep-plot RESULTS.json PNG QUANTITY XKEY [SERIESKEY]: the drawing half of
// telar-cli sweep --plot (SweepPlot.h says why it is a process of its own). Exit codes as
// telar-cli's: 0 drawn, 2 bad input, 4 I/O failure.
#include "SweepPlot.h"

#include <QApplication>

#include <iostream>

int main(int argc, char** argv) {
    // Qt Charts draws through a QGraphicsScene, which needs a QApplication; the off-screen
    // platform gives it one without a display.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    const QStringList args = app.arguments().mid(1);
    if (args.size() < 4 || args.size() > 5) {
        std::cerr << "usage: telar-sweep-plot RESULTS.json PNG QUANTITY XKEY [SERIESKEY] "
                     "(called by telar-cli sweep --plot)\n";
        return 2;
    }
    telar::cli::PlotOptions o;
    o.png = args[1];
    o.quantity = args[2];
    o.xKey = args[3];
    o.seriesKey = args.value(4);
    try {
        telar::cli::plotSweep(telar::cli::readResults(args[0]), o);
    } catch (const telar::cli::SpecError& e) {
        std::cerr << e.what() << "\n";
        return 2;
    } catch (const telar::cli::IoError& e) {
        std::cerr << e.what() << "\n";
        return 4;
    }
    return 0;
}
