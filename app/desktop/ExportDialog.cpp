#include "ExportDialog.h"

#include "RecordingExport.h"

#include "recording/RecordingReader.h"

#include <QApplication>
#include <QComboBox>
#include <QDesktopServices>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QUrl>

#include <algorithm>

namespace telar::desktop {

ExportDialog::ExportDialog(const PluginRegistry& registry, const QString& recording,
                           QWidget* parent)
    : QDialog(parent), registry_(registry), recording_(recording),
      recordingName_(QFileInfo(recording).completeBaseName()) {
    setObjectName(QStringLiteral("exportDialog"));
    setWindowTitle(tr("Export Recording"));
    auto* form = new QFormLayout(this);
    format_ = new QComboBox(this);
    format_->setObjectName(QStringLiteral("exportFormat"));
    format_->addItem(tr("OBJ + PC2 point cache (Blender, Maya, 3ds Max)"),
                     QStringLiteral("obj-pc2"));
    format_->addItem(tr("PNG image sequence"), QStringLiteral("png"));
    format_->addItem(tr("MP4 video (ffmpeg)"), QStringLiteral("mp4"));
    form->addRow(tr("Format:"), format_);
    auto* row = new QHBoxLayout;
    output_ = new QLineEdit(this);
    output_->setObjectName(QStringLiteral("exportOutput"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    row->addWidget(output_, 1);
    row->addWidget(browse);
    form->addRow(tr("Output:"), row);
    auto* size = new QHBoxLayout;
    width_ = new QSpinBox(this);
    height_ = new QSpinBox(this);
    for (QSpinBox* s : {width_, height_}) {
        s->setRange(16, 8192);
        size->addWidget(s);
    }
    width_->setValue(960);
    height_->setValue(600);
    form->addRow(tr("Image size:"), size);
    hint_ = new QLabel(this);
    hint_->setWordWrap(true);
    form->addRow(hint_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(format_, &QComboBox::currentIndexChanged, this, &ExportDialog::updateHint);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString f = format_->currentData().toString();
        const QString base = suggestedBaseName();
        const QString path = f == QLatin1String("mp4")
                                 ? QFileDialog::getSaveFileName(this, tr("Export Video"),
                                                                base + QStringLiteral(".mp4"),
                                                                tr("MP4 video (*.mp4)"))
                                 : QFileDialog::getExistingDirectory(this, tr("Export to Folder"));
        if (!path.isEmpty())
            output_->setText(f == QLatin1String("png")
                                 ? path + QLatin1Char('/') + tr("%1 frames").arg(base)
                                 : path);
    });
    updateHint();
    // The format and the folder of the last export (QSettings), the size too.
    QSettings settings;
    setFormat(
        settings.value(QStringLiteral("export/format"), QStringLiteral("obj-pc2")).toString());
    width_->setValue(settings.value(QStringLiteral("export/width"), 960).toInt());
    height_->setValue(settings.value(QStringLiteral("export/height"), 600).toInt());
    const QString last = settings.value(QStringLiteral("export/output")).toString();
    if (!last.isEmpty())
        output_->setText(format() == QLatin1String("png") ? freshFolderName(last) : last);
    onFinished = [this](const Exporters::Exported& r, const QString& folder) {
        QMessageBox box(r.warnings.isEmpty() ? QMessageBox::Information : QMessageBox::Warning,
                        tr("Export Recording"), finishedText(r, folder), QMessageBox::Close, this);
        QPushButton* open = box.addButton(tr("Open Folder"), QMessageBox::ActionRole);
        box.exec();
        if (box.clickedButton() == open)
            QDesktopServices::openUrl(QUrl::fromLocalFile(folder));
    };
}

QString ExportDialog::finishedText(const Exporters::Exported& r, const QString& folder) const {
    QString text = tr("Exported %1: %n file(s) in %2.", nullptr, int(r.files.size()))
                       .arg(recordingName_, QDir::toNativeSeparators(folder));
    for (const QString& w : r.warnings)
        text += QStringLiteral("\n\n") + tr("Warning: %1.").arg(w);
    return text;
}

QString ExportDialog::format() const {
    return format_->currentData().toString();
}

QString ExportDialog::output() const {
    return output_->text().trimmed();
}

void ExportDialog::setRecordingName(const QString& name) {
    recordingName_ = name;
}

QString ExportDialog::freshFolderName(const QString& path) {
    // A PNG export needs a new (or empty) folder: the last one has its frames in it, so the
    // next export suggests "NAME 2", "NAME 3"... beside it.
    const QDir dir(path);
    if (!dir.exists() || dir.isEmpty())
        return path;
    QString stem = path;
    while (stem.endsWith(QLatin1Char('/')))
        stem.chop(1);
    const qsizetype space = stem.lastIndexOf(QLatin1Char(' '));
    bool numbered = false;
    if (space > 0)
        stem.mid(space + 1).toInt(&numbered);
    if (numbered)
        stem.truncate(space);
    for (int n = 2; n < 10000; ++n) {
        const QString candidate = QStringLiteral("%1 %2").arg(stem).arg(n);
        if (!QFileInfo::exists(candidate))
            return candidate;
    }
    return path;
}

QString ExportDialog::suggestedBaseName() const {
    QString base = recordingName_.trimmed();
    for (QChar& c : base)
        if (c == QLatin1Char('/') || c == QLatin1Char('\\') || c == QLatin1Char(':') ||
            !c.isPrint())
            c = QLatin1Char('-');
    return base.isEmpty() || base.startsWith(QLatin1Char('.')) ? tr("recording") : base;
}

void ExportDialog::setFormat(const QString& name) {
    format_->setCurrentIndex(std::max(0, format_->findData(name)));
}

void ExportDialog::setOutput(const QString& path) {
    output_->setText(path);
}

void ExportDialog::updateHint() {
    const QString f = format_->currentData().toString();
    const bool images = f != QLatin1String("obj-pc2");
    width_->setEnabled(images);
    height_->setEnabled(images);
    if (f == QLatin1String("obj-pc2"))
        hint_->setText(tr("One OBJ (the mesh at frame 0) and one PC2 (every frame) per cloth, "
                          "into the output folder."));
    else if (f == QLatin1String("png"))
        hint_->setText(tr("One PNG per frame into a new folder (created at the end)."));
    else if (RecordingExport::ffmpeg().isEmpty())
        hint_->setText(tr("ffmpeg is not installed: MP4 export is not available. Export a "
                          "PNG sequence instead."));
    else
        hint_->setText(tr("H.264 video at the recording's frame rate, encoded by ffmpeg."));
}

void ExportDialog::accept() {
    const Result<Exporters::Exported> r = runExport();
    if (r) {
        const QString out = output();
        const QString folder = format() == QLatin1String("mp4") ? QFileInfo(out).absolutePath()
                                                                : QFileInfo(out).absoluteFilePath();
        QDialog::accept();
        if (onFinished)
            onFinished(*r, folder);
    } else if (!r.cancelled()) {
        QMessageBox::warning(this, tr("Export Recording"), r.error());
    }
}

Result<Exporters::Exported> ExportDialog::runExport() {
    RecordingReader rec;
    if (!rec.open(recording_))
        return Failure{rec.error()};
    const auto format = RecordingExport::formatFromName(format_->currentData().toString());
    if (output_->text().trimmed().isEmpty())
        return Failure{tr("choose where to export to")};
    QProgressDialog progress(tr("Exporting %1…").arg(recordingName_), tr("Cancel"), 0, 100, this);
    progress.setObjectName(QStringLiteral("exportProgress"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    Exporters::Options opts;
    opts.progress = [&](std::uint64_t done, std::uint64_t total) {
        progress.setMaximum(int(total));
        progress.setValue(int(done));
        QCoreApplication::processEvents();
        if (cancelAfterFrames >= 0 && done >= std::uint64_t(cancelAfterFrames))
            progress.cancel();
        return !progress.wasCanceled();
    };
    Result<Exporters::Exported> result =
        RecordingExport::run(rec, *format, output_->text().trimmed(),
                             QSize(width_->value(), height_->value()), registry_, opts);
    progress.reset();
    if (result) {
        QSettings settings;
        settings.setValue(QStringLiteral("export/format"), format_->currentData().toString());
        settings.setValue(QStringLiteral("export/output"), output_->text().trimmed());
        settings.setValue(QStringLiteral("export/width"), width_->value());
        settings.setValue(QStringLiteral("export/height"), height_->value());
    }
    return result;
}

} // namespace telar::desktop
