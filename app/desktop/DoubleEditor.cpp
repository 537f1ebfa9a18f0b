#include "DoubleEditor.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QSlider>

#include <algorithm>
#include <cmath>
#include <limits>

namespace telar::desktop {

namespace {
constexpr int kSliderSteps = 1000;
}

DoubleEditor::DoubleEditor(const ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    spin_ = new QDoubleSpinBox(this);
    spin_->setDecimals(std::max(0, spec.decimals));
    const double lo = std::isfinite(spec.minimum) ? spec.minimum : -1e12;
    const double hi = std::isfinite(spec.maximum) ? spec.maximum : 1e12;
    spin_->setRange(lo, hi);
    double step = spec.step;
    if (step <= 0.0)
        step = spec.hasRange() ? std::max((hi - lo) / 100.0, std::pow(10.0, -spec.decimals))
                               : std::pow(10.0, -std::min(spec.decimals, 2));
    spin_->setSingleStep(step);
    if (!spec.unit.isEmpty())
        spin_->setSuffix(QLatin1Char(' ') + spec.unit);
    spin_->setKeyboardTracking(false); // typing "0.25" is one edit, not four
    spin_->setAccelerated(true);
    spin_->setToolTip(toolTip());
    // Wide enough for the widest value with its unit ("400.0 N/m"): never clipped. The
    // slider beside it is what gives way in a narrow dock.
    // (Unbounded ends are measured as ±10000: a width for ±1e12 would not fit any dock.)
    spin_->setRange(std::max(lo, -10000.0), std::min(hi, 10000.0));
    spin_->setMinimumWidth(spin_->sizeHint().width());
    spin_->setRange(lo, hi);
    if (spec.hasRange()) {
        slider_ = new QSlider(Qt::Horizontal, this);
        slider_->setRange(0, kSliderSteps);
        slider_->setToolTip(toolTip());
        slider_->setMinimumWidth(40);
        // Dragging a rebuild parameter would restart the scene at every pixel: apply on release.
        slider_->setTracking(spec.apply == ApplyMode::Live);
        layout->addWidget(slider_, 1);
        connect(slider_, &QSlider::valueChanged, this, [this](int s) {
            if (syncing_)
                return;
            spin_->setValue(fromSlider(s)); // emits through the spin box below
        });
        connect(slider_, &QSlider::sliderReleased, this, &ParamEditor::editFinished);
    }
    layout->addWidget(spin_);
    connect(spin_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (slider_ && !slider_->isSliderDown()) {
            syncing_ = true;
            slider_->setValue(toSlider(v));
            syncing_ = false;
        }
        Q_EMIT edited(v);
    });
    connect(spin_, &QDoubleSpinBox::editingFinished, this, &ParamEditor::editFinished);
    setValue(spec.defaultValue);
}

int DoubleEditor::toSlider(double v) const {
    const double lo = spin_->minimum(), hi = spin_->maximum();
    if (hi <= lo)
        return 0;
    return int(std::lround((v - lo) / (hi - lo) * kSliderSteps));
}

double DoubleEditor::fromSlider(int s) const {
    const double lo = spin_->minimum(), hi = spin_->maximum();
    return lo + (hi - lo) * double(s) / kSliderSteps;
}

QVariant DoubleEditor::value() const {
    return spin_->value();
}

void DoubleEditor::setValue(const QVariant& v) {
    const QSignalBlocker b1(spin_);
    spin_->setValue(v.toDouble());
    if (slider_) {
        const QSignalBlocker b2(slider_);
        slider_->setValue(toSlider(spin_->value()));
    }
}

} // namespace telar::desktop
