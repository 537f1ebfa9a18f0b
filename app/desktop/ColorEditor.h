#pragma once
#include "ParamEditor.h"

#include <QColor>

class QToolButton;

namespace telar::desktop {

/// A swatch button opening QColorDialog; stores "#rrggbb".
class ColorEditor : public ParamEditor {
    Q_OBJECT
public:
    ColorEditor(const ParamSpec& spec, QWidget* parent);
    QVariant value() const override;
    void setValue(const QVariant& v) override;
    QToolButton* button() const { return button_; }
    /// As if the user picked c in the dialog.
    void pick(const QColor& c);

private:
    void updateSwatch();
    QToolButton* button_ = nullptr;
    QColor color_;
};

} // namespace telar::desktop
