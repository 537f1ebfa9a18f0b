#pragma once
#include "ParamEditor.h"

class QSpinBox;
class QSlider;

namespace telar::desktop {

/// A QSpinBox with the unit as suffix, plus a slider when the range is finite.
class IntEditor : public ParamEditor {
    Q_OBJECT
public:
    IntEditor(const ParamSpec& spec, QWidget* parent);
    QVariant value() const override;
    void setValue(const QVariant& v) override;
    QSpinBox* spinBox() const { return spin_; }
    QSlider* slider() const { return slider_; }

private:
    QSpinBox* spin_ = nullptr;
    QSlider* slider_ = nullptr;
};

} // namespace telar::desktop
