#pragma once
// Command-line uses of recordings: telar --play REC [--at S] [--grab PNG] and
// telar --export REC --format png|mp4|obj-pc2 -o OUT (which telar-cli runs for png/mp4).
#include <QSize>
#include <QString>

namespace telar {
class PluginRegistry;
}

namespace telar::desktop {

class MainWindow;

/// Exit code: 0 done, 2 bad input (or nothing could be rendered), 4 a file could not be
/// read or written (the OS reason is said), 130 interrupted.
int exportRecordingCommand(const PluginRegistry& registry, const QString& rec,
                           const QString& format, const QString& out, QSize size);
/// Captures the recording at time `at` into png. Exit code as GrabSession.
int grabRecording(const PluginRegistry& registry, const QString& rec, double at, const QString& png,
                  QSize size);
/// Shows the recording in the window's timeline at time `at` (paused).
bool openRecordingAt(MainWindow& window, const QString& rec, double at);

} // namespace telar::desktop
