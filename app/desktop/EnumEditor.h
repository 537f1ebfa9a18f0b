#pragma once
#include "ParamEditor.h"

class QComboBox;

namespace telar::desktop {

/// A QComboBox of the spec's items (labels shown, ids stored).
class EnumEditor : public ParamEditor {
    Q_OBJECT
public:
    EnumEditor(const ParamSpec& spec, QWidget* parent);
    QVariant value() const override;
    void setValue(const QVariant& v) override;
    QComboBox* comboBox() const { return combo_; }

private:
    QComboBox* combo_ = nullptr;
};

} // namespace telar::desktop
