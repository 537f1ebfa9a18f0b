#include "ParamForm.h"

#include "ParamEditor.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QScrollArea>
#include <QStyle>
#include <QVBoxLayout>

namespace telar::desktop {

ParamForm::ParamForm(const ParamSchema& schema, const QString& prefix, QWidget* parent)
    : QWidget(parent), prefix_(prefix) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    QHash<QString, QFormLayout*> groups;
    for (const ParamSpec& spec : schema.specs()) {
        const QString groupName = spec.group.isEmpty() ? tr("General") : spec.group;
        QFormLayout*& form = groups[groupName];
        if (!form) {
            auto* box = new QGroupBox(groupName, this);
            box->setObjectName(QStringLiteral("group:") + groupName);
            form = new QFormLayout(box);
            form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
            form->setLabelAlignment(Qt::AlignRight | Qt::AlignVCenter);
            // A long label (Spanish ones are) goes above its editor rather than squeezing it.
            form->setRowWrapPolicy(QFormLayout::WrapLongRows);
            layout->addWidget(box);
        }
        ParamEditor* editor = ParamEditor::create(spec, this);
        auto* label = new QLabel(spec.label.isEmpty() ? spec.key : spec.label, this);
        label->setToolTip(editor->toolTip());
        label->setBuddy(editor);
        form->addRow(label, editor);
        editors_.insert(spec.key, editor);
        order_.append(spec.key);
        const QString path = prefix_ + spec.key;
        connect(editor, &ParamEditor::edited, this,
                [this, path](const QVariant& v) { Q_EMIT edited(path, v); });
        connect(editor, &ParamEditor::editFinished, this,
                [this, path] { Q_EMIT editFinished(path); });
    }
    if (schema.isEmpty()) {
        auto* none = new QLabel(tr("No parameters."), this);
        none->setEnabled(false);
        layout->addWidget(none);
    }
    layout->addStretch(1);
}

void ParamForm::setValues(const ParamValues& values) {
    for (auto it = editors_.begin(); it != editors_.end(); ++it)
        if (values.contains(it.key()))
            it.value()->setValue(values.value(it.key()));
}

void ParamForm::setValue(const QString& key, const QVariant& v) {
    if (ParamEditor* e = editors_.value(key))
        e->setValue(v);
}

void fitScrollAreaToWidget(QScrollArea* scroll) {
    if (!scroll || !scroll->widget())
        return;
    scroll->widget()->ensurePolished();
    const int bar = scroll->style()->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr, scroll);
    scroll->setMinimumWidth(scroll->widget()->minimumSizeHint().width() + bar + 2);
}

} // namespace telar::desktop
