#pragma once
#include "ParamEditor.h"

class QDoubleSpinBox;
class QSlider;

namespace telar::desktop {

/// A QDoubleSpinBox with the unit as suffix, plus a slider when the range is finite.
class DoubleEditor : public ParamEditor {
    Q_OBJECT
public:
    DoubleEditor(const ParamSpec& spec, QWidget* parent);
    QVariant value() const override;
    void setValue(const QVariant& v) override;
    QDoubleSpinBox* spinBox() const { return spin_; }
    QSlider* slider() const { return slider_; } ///< nullptr without a finite range

private:
    int toSlider(double v) const;
    double fromSlider(int s) const;
    QDoubleSpinBox* spin_ = nullptr;
    QSlider* slider_ = nullptr;
    bool syncing_ = false;
};

} // namespace telar::desktop
