#pragma once
#include "params/ParamSpec.h"

#include <QWidget>

namespace telar::desktop {

/// One editor widget for one ParamSpec. setValue() never emits; edited() is emitted for
/// every change the user makes (each slider position, each spin-box click) and
/// editFinished() when the interaction ends (slider released, spin box left, a click on a
/// check box), which closes the undo merge window.
class ParamEditor : public QWidget {
    Q_OBJECT
public:
    ParamEditor(const ParamSpec& spec, QWidget* parent);
    const ParamSpec& spec() const { return spec_; }
    virtual QVariant value() const = 0;
    virtual void setValue(const QVariant& v) = 0;

    /// The editor for spec's type (DoubleEditor for Double, ...).
    static ParamEditor* create(const ParamSpec& spec, QWidget* parent);
    /// The tooltip text: the spec's tooltip, its range and unit, and how it applies.
    static QString tooltipFor(const ParamSpec& spec);

Q_SIGNALS:
    void edited(const QVariant& value);
    void editFinished();

protected:
    ParamSpec spec_;
};

} // namespace telar::desktop
