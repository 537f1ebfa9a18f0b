#include "FileEditor.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QToolButton>

namespace telar::desktop {

FileEditor::FileEditor(const ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    edit_ = new QLineEdit(this);
    edit_->setToolTip(toolTip());
    edit_->setPlaceholderText(tr("No file"));
    browse_ = new QToolButton(this);
    browse_->setText(tr("…"));
    browse_->setToolTip(tr("Choose a file"));
    layout->addWidget(edit_, 1);
    layout->addWidget(browse_);
    connect(edit_, &QLineEdit::editingFinished, this, [this] {
        if (edit_->isModified()) {
            edit_->setModified(false);
            Q_EMIT edited(edit_->text());
        }
        Q_EMIT editFinished();
    });
    connect(browse_, &QToolButton::clicked, this, [this] {
        const QString start =
            edit_->text().isEmpty() ? QString() : QFileInfo(edit_->text()).absolutePath();
        const QString file =
            QFileDialog::getOpenFileName(this, spec_.label, start, spec_.fileFilter);
        if (file.isEmpty() || file == edit_->text())
            return;
        setValue(file);
        Q_EMIT edited(file);
        Q_EMIT editFinished();
    });
    setValue(spec.defaultValue);
}

QVariant FileEditor::value() const {
    return edit_->text();
}

void FileEditor::setValue(const QVariant& v) {
    const QSignalBlocker b(edit_);
    edit_->setText(v.toString());
    edit_->setModified(false);
}

} // namespace telar::desktop
