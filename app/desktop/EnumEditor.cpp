#include "EnumEditor.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QSignalBlocker>

namespace telar::desktop {

EnumEditor::EnumEditor(const ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    combo_ = new QComboBox(this);
    for (const EnumItem& item : spec.enumItems)
        combo_->addItem(item.label.isEmpty() ? item.id : item.label, item.id);
    combo_->setToolTip(toolTip());
    layout->addWidget(combo_, 1);
    connect(combo_, &QComboBox::activated, this, [this](int index) {
        Q_EMIT edited(combo_->itemData(index));
        Q_EMIT editFinished();
    });
    setValue(spec.defaultValue);
}

QVariant EnumEditor::value() const {
    return combo_->currentData();
}

void EnumEditor::setValue(const QVariant& v) {
    const QSignalBlocker b(combo_);
    const int index = combo_->findData(v.toString());
    if (index >= 0)
        combo_->setCurrentIndex(index);
}

} // namespace telar::desktop
