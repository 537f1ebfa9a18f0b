#pragma once
#include "ViewMode.h"

#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>

namespace telar::desktop {

/// telar [FILE] [--scene ID] [--grab PNG [--after SECONDS]] [--size WxH]
///       [--set KEY=VALUE]... [--paused] [--measure SECONDS] [--hide-cloths] [--view MODE]
struct CommandLine {
    QString file;
    QString scene; ///< empty: flag (when no file)
    QString grab;  ///< PNG path: simulate, capture, quit
    double after = 0.0;
    bool hasAfter = false;
    QSize size;              ///< invalid: default
    QStringList settings;    ///< "scene.gridWidth=128", applied like telar-cli --set
    bool paused = false;     ///< start paused
    bool hideCloths = false; ///< --grab without the cloths (tests measure the cloth's coverage)
    ViewMode view = ViewMode::Shaded; ///< --view MODE
    double measure = 0.0;             ///< > 0: play that many wall seconds, print figures, quit
    // recordings (timeline branch)
    QString play;                 ///< --play REC: show a recording (with --grab: capture it)
    bool playGivenAsFile = false; ///< `play` came as FILE (a file manager opening it)
    double at = 0.0;              ///< --at SECONDS: the recording's time to show
    bool hasAt = false;
    QString exportRec;    ///< --export REC: export and quit
    QString exportFormat; ///< --format png|mp4|obj-pc2
    QString output;       ///< -o/--output OUT
    bool help = false;
    bool version = false;

    /// Parses arguments (without the program name). On error returns the one-line message.
    static std::optional<QString> parse(const QStringList& args, CommandLine* out);
    static QString usage();
};

} // namespace telar::desktop
