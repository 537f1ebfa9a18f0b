#pragma once
#include "ParamEditor.h"

class QCheckBox;

namespace telar::desktop {

class BoolEditor : public ParamEditor {
    Q_OBJECT
public:
    BoolEditor(const ParamSpec& spec, QWidget* parent);
    QVariant value() const override;
    void setValue(const QVariant& v) override;
    QCheckBox* checkBox() const { return box_; }

private:
    QCheckBox* box_ = nullptr;
};

} // namespace telar::desktop
