#include "StringEditor.h"

#include <QHBoxLayout>
#include <QLineEdit>
#include <QSignalBlocker>

namespace telar::desktop {

StringEditor::StringEditor(const ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    edit_ = new QLineEdit(this);
    edit_->setToolTip(toolTip());
    layout->addWidget(edit_, 1);
    connect(edit_, &QLineEdit::editingFinished, this, [this] {
        if (edit_->isModified()) {
            edit_->setModified(false);
            Q_EMIT edited(edit_->text());
        }
        Q_EMIT editFinished();
    });
    setValue(spec.defaultValue);
}

QVariant StringEditor::value() const {
    return edit_->text();
}

void StringEditor::setValue(const QVariant& v) {
    const QSignalBlocker b(edit_);
    edit_->setText(v.toString());
    edit_->setModified(false);
}

} // namespace telar::desktop
