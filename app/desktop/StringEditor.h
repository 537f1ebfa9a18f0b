#pragma once
#include "ParamEditor.h"

class QLineEdit;

namespace telar::desktop {

class StringEditor : public ParamEditor {
    Q_OBJECT
public:
    StringEditor(const ParamSpec& spec, QWidget* parent);
    QVariant value() const override;
    void setValue(const QVariant& v) override;
    QLineEdit* lineEdit() const { return edit_; }

private:
    QLineEdit* edit_ = nullptr;
};

} // namespace telar::desktop
