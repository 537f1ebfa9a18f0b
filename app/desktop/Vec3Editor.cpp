#include "Vec3Editor.h"

#include <QDoubleSpinBox>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace telar::desktop {

Vec3Editor::Vec3Editor(const ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    // x, y and z one above the other: each box gets the whole field's width, so values
    // with their unit ("y -9.810 m/s²") are never clipped, even in a narrow dock.
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    const char* axes[] = {"x ", "y ", "z "};
    for (int a = 0; a < 3; ++a) {
        auto* spin = new QDoubleSpinBox(this);
        spin->setDecimals(std::max(0, spec.decimals));
        spin->setRange(std::isfinite(spec.minimum) ? spec.minimum : -1e9,
                       std::isfinite(spec.maximum) ? spec.maximum : 1e9);
        spin->setSingleStep(spec.step > 0 ? spec.step : 0.1);
        spin->setPrefix(QString::fromLatin1(axes[a]));
        if (!spec.unit.isEmpty())
            spin->setSuffix(QLatin1Char(' ') + spec.unit);
        spin->setKeyboardTracking(false);
        spin->setToolTip(toolTip());
        // As wide as the widest value (unbounded ends measured as ±10000, as DoubleEditor).
        spin->setRange(std::max(spin->minimum(), -10000.0), std::min(spin->maximum(), 10000.0));
        spin->setMinimumWidth(spin->sizeHint().width());
        spin->setRange(std::isfinite(spec.minimum) ? spec.minimum : -1e9,
                       std::isfinite(spec.maximum) ? spec.maximum : 1e9);
        spin->setObjectName(spec.key + QLatin1Char('.') + QLatin1Char("xyz"[a]));
        layout->addWidget(spin, 1);
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this] { Q_EMIT edited(value()); });
        connect(spin, &QDoubleSpinBox::editingFinished, this, &ParamEditor::editFinished);
        spins_[a] = spin;
    }
    setValue(spec.defaultValue);
}

QVariant Vec3Editor::value() const {
    return QVariantList{spins_[0]->value(), spins_[1]->value(), spins_[2]->value()};
}

void Vec3Editor::setValue(const QVariant& v) {
    const QVariantList list = v.toList();
    for (int a = 0; a < 3 && a < list.size(); ++a) {
        const QSignalBlocker b(spins_[a]);
        spins_[a]->setValue(list[a].toDouble());
    }
}

} // namespace telar::desktop
