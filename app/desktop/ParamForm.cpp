#include "ParamForm.h"

#include "ParamEditor.h"

#include <QEvent>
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

namespace {
void applyFormWidth(QScrollArea* scroll) {
    if (!scroll->widget())
        return;
    scroll->widget()->ensurePolished();
    const int bar = scroll->style()->pixelMetric(QStyle::PM_ScrollBarExtent, nullptr, scroll);
    scroll->setMinimumWidth(scroll->widget()->minimumSizeHint().width() + bar + 2);
}

/// Refits its scroll area whenever the widget inside asks for a new layout: a form's
/// narrowest width is only known once its editors are polished and shown (and it changes
/// when rows are shown or hidden, or the language changes).
class FormWidthKeeper : public QObject {
public:
    explicit FormWidthKeeper(QScrollArea* scroll) : QObject(scroll), scroll_(scroll) {
        setObjectName(QLatin1String(kName));
    }
    static constexpr const char* kName = "formWidthKeeper";
    void watch() {
        if (QWidget* w = scroll_->widget())
            w->installEventFilter(this); // once: installing again only moves it first
    }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::LayoutRequest && watched == scroll_->widget())
            applyFormWidth(scroll_);
        return false;
    }

private:
    QScrollArea* scroll_;
};
} // namespace

void fitScrollAreaToWidget(QScrollArea* scroll) {
    if (!scroll)
        return;
    // (No Q_OBJECT, so found by name: a qobject_cast would match any child.)
    auto* keeper = static_cast<FormWidthKeeper*>(scroll->findChild<QObject*>(
        QLatin1String(FormWidthKeeper::kName), Qt::FindDirectChildrenOnly));
    if (!keeper)
        keeper = new FormWidthKeeper(scroll);
    keeper->watch();
    applyFormWidth(scroll);
}

} // namespace telar::desktop
