#include "BoolEditor.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QSignalBlocker>

namespace telar::desktop {

BoolEditor::BoolEditor(const ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    box_ = new QCheckBox(this);
    box_->setToolTip(toolTip());
    layout->addWidget(box_);
    layout->addStretch(1);
    connect(box_, &QCheckBox::toggled, this, [this](bool on) {
        Q_EMIT edited(on);
        Q_EMIT editFinished();
    });
    setValue(spec.defaultValue);
}

QVariant BoolEditor::value() const {
    return box_->isChecked();
}

void BoolEditor::setValue(const QVariant& v) {
    const QSignalBlocker b(box_);
    box_->setChecked(v.toBool());
}

} // namespace telar::desktop
