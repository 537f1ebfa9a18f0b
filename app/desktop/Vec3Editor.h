#pragma once
#include "ParamEditor.h"

#include <array>

class QDoubleSpinBox;

namespace telar::desktop {

/// Three spin boxes (x, y, z) sharing the spec's unit and range.
class Vec3Editor : public ParamEditor {
    Q_OBJECT
public:
    Vec3Editor(const ParamSpec& spec, QWidget* parent);
    QVariant value() const override; ///< QVariantList of three doubles
    void setValue(const QVariant& v) override;
    QDoubleSpinBox* spinBox(int axis) const { return spins_[axis]; }

private:
    std::array<QDoubleSpinBox*, 3> spins_{};
};

} // namespace telar::desktop
