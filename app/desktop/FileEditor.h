#pragma once
#include "ParamEditor.h"

class QLineEdit;
class QToolButton;

namespace telar::desktop {

/// A path field with a "…" button opening QFileDialog with the spec's filter.
class FileEditor : public ParamEditor {
    Q_OBJECT
public:
    FileEditor(const ParamSpec& spec, QWidget* parent);
    QVariant value() const override;
    void setValue(const QVariant& v) override;
    QLineEdit* lineEdit() const { return edit_; }
    QToolButton* browseButton() const { return browse_; }

private:
    QLineEdit* edit_ = nullptr;
    QToolButton* browse_ = nullptr;
};

} // namespace telar::desktop
