#include "ColorEditor.h"

#include <QColorDialog>
#include <QHBoxLayout>
#include <QPainter>
#include <QPixmap>
#include <QToolButton>

namespace telar::desktop {

ColorEditor::ColorEditor(const ParamSpec& spec, QWidget* parent) : ParamEditor(spec, parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    button_ = new QToolButton(this);
    button_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    button_->setToolTip(toolTip());
    layout->addWidget(button_);
    layout->addStretch(1);
    connect(button_, &QToolButton::clicked, this, [this] {
        const QColor c = QColorDialog::getColor(color_, this, spec_.label);
        if (c.isValid())
            pick(c);
    });
    setValue(spec.defaultValue);
}

void ColorEditor::pick(const QColor& c) {
    if (!c.isValid() || c == color_)
        return;
    color_ = c;
    updateSwatch();
    Q_EMIT edited(value());
    Q_EMIT editFinished();
}

QVariant ColorEditor::value() const {
    return color_.name(QColor::HexRgb);
}

void ColorEditor::setValue(const QVariant& v) {
    const QColor c(v.toString());
    color_ = c.isValid() ? c : QColor(Qt::black);
    updateSwatch();
}

void ColorEditor::updateSwatch() {
    QPixmap swatch(28, 16);
    swatch.fill(color_);
    QPainter p(&swatch);
    p.setPen(palette().color(QPalette::Mid));
    p.drawRect(swatch.rect().adjusted(0, 0, -1, -1));
    p.end();
    button_->setIcon(QIcon(swatch));
    button_->setIconSize(swatch.size());
    button_->setText(color_.name(QColor::HexRgb));
}

} // namespace telar::desktop
