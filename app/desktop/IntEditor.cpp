#include "IntEditor.h"

#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>

#include <algorithm>
#include <climits>
#include <cmath>

namespace telar::desktop {

IntEditor::IntEditor(const ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    spin_ = new QSpinBox(this);
    const int lo =
        std::isfinite(spec.minimum) ? int(std::max<double>(spec.minimum, INT_MIN)) : INT_MIN;
    const int hi =
        std::isfinite(spec.maximum) ? int(std::min<double>(spec.maximum, INT_MAX)) : INT_MAX;
    spin_->setRange(lo, hi);
    spin_->setSingleStep(spec.step >= 1.0 ? int(spec.step) : 1);
    if (!spec.unit.isEmpty())
        spin_->setSuffix(QLatin1Char(' ') + spec.unit);
    spin_->setKeyboardTracking(false);
    spin_->setAccelerated(true);
    spin_->setToolTip(toolTip());
    // Wide enough for the widest value with its unit ("400.0 N/m"): never clipped. The
    // slider beside it is what gives way in a narrow dock.
    // (Unbounded ends are measured as ±10000: a width for ±1e12 would not fit any dock.)
    spin_->setRange(std::max(lo, -10000), std::min(hi, 10000));
    spin_->setMinimumWidth(spin_->sizeHint().width());
    spin_->setRange(lo, hi);
    // A slider helps for small ranges (grid sizes); for a seed it would be useless.
    if (spec.hasRange() && double(hi) - double(lo) <= 10000.0) {
        slider_ = new QSlider(Qt::Horizontal, this);
        slider_->setRange(lo, hi);
        slider_->setToolTip(toolTip());
        slider_->setMinimumWidth(40);
        // Dragging a rebuild parameter would restart the scene at every pixel: apply on release.
        slider_->setTracking(spec.apply == ApplyMode::Live);
        layout->addWidget(slider_, 1);
        connect(slider_, &QSlider::valueChanged, spin_, &QSpinBox::setValue);
        connect(slider_, &QSlider::sliderReleased, this, &ParamEditor::editFinished);
    }
    layout->addWidget(spin_);
    connect(spin_, &QSpinBox::valueChanged, this, [this](int v) {
        if (slider_) {
            const QSignalBlocker b(slider_);
            slider_->setValue(v);
        }
        Q_EMIT edited(v);
    });
    connect(spin_, &QSpinBox::editingFinished, this, &ParamEditor::editFinished);
    setValue(spec.defaultValue);
}

QVariant IntEditor::value() const {
    return spin_->value();
}

void IntEditor::setValue(const QVariant& v) {
    const QSignalBlocker b1(spin_);
    spin_->setValue(v.toInt());
    if (slider_) {
        const QSignalBlocker b2(slider_);
        slider_->setValue(spin_->value());
    }
}

} // namespace telar::desktop
