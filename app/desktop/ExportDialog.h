#pragma once
#include "recording/Exporters.h"

#include <QDialog>

#include <functional>

class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace telar {
class PluginRegistry;
}

namespace telar::desktop {

/// File ▸ Export Recording: OBJ + PC2, a PNG sequence or an MP4 (when ffmpeg is installed),
/// run under a QProgressDialog whose Cancel leaves nothing incomplete (RecordingExport).
class ExportDialog : public QDialog {
    Q_OBJECT
public:
    ExportDialog(const PluginRegistry& registry, const QString& recording,
                 QWidget* parent = nullptr);

    void setFormat(const QString& name);
    void setOutput(const QString& path);
    QString format() const;
    QString output() const;
    /// What the progress dialog and the messages call the recording ("Recording 2"); the
    /// file's name by default.
    void setRecordingName(const QString& name);
    /// The file name Browse… suggests, without extension: the recording's display name
    /// ("Recording 2"), never the internal file's ("recording-8").
    QString suggestedBaseName() const;
    /// `path` when it is a new or empty folder, else a new "PATH 2" ("PATH 3"...) beside it.
    static QString freshFolderName(const QString& path);
    /// After a successful export from the dialog: says where the files are and offers to
    /// open the folder (tests replace it).
    std::function<void(const Exporters::Exported&, const QString& folder)> onFinished;
    /// The text onFinished shows: the files, the folder, then a line per warning (a texture
    /// the OBJ export could not copy).
    QString finishedText(const Exporters::Exported& r, const QString& folder) const;
    /// Runs the export (with its progress dialog). Also what OK does.
    Result<Exporters::Exported> runExport();

    /// Cancel after this many frames (tests: a cancel half-way). < 0: never.
    int cancelAfterFrames = -1;

    /// Export (OK): on success closes and calls onFinished, else says why and stays open.
    void accept() override;

private:
    void updateHint();

    const PluginRegistry& registry_;
    QString recording_;
    QString recordingName_;
    QComboBox* format_ = nullptr;
    QLineEdit* output_ = nullptr;
    QSpinBox* width_ = nullptr;
    QSpinBox* height_ = nullptr;
    QLabel* hint_ = nullptr;
};

} // namespace telar::desktop
