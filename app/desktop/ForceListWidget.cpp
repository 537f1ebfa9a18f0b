#include "ForceListWidget.h"

#include "Document.h"
#include "ParamForm.h"

#include "plugin/PluginRegistry.h"
#include "sdk/ForcePlugin.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QScrollArea>
#include <QSplitter>
#include <QStyle>
#include <QToolButton>
#include <QVBoxLayout>

namespace telar::desktop {

ForceListWidget::ForceListWidget(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* buttons = new QHBoxLayout;
    add_ = new QToolButton(this);
    add_->setIcon(style()->standardIcon(QStyle::SP_FileDialogNewFolder));
    add_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    add_->setPopupMode(QToolButton::InstantPopup);
    auto* menu = new QMenu(add_);
    for (const PluginInfo& info : doc_->registry().forces()) {
        QAction* a = menu->addAction(info.id);
        a->setData(info.id);
        a->setObjectName(QStringLiteral("addForce:") + info.id);
        connect(a, &QAction::triggered, this, [this, id = info.id] {
            doc_->addForce(id);
            setCurrentIndex(int(doc_->description().forces.size()) - 1);
        });
    }
    if (menu->isEmpty())
        menu->addAction(tr("No force plugins loaded"))->setEnabled(false);
    add_->setMenu(menu);
    remove_ = new QToolButton(this);
    remove_->setIcon(style()->standardIcon(QStyle::SP_TrashIcon));
    up_ = new QToolButton(this);
    up_->setArrowType(Qt::UpArrow);
    down_ = new QToolButton(this);
    down_->setArrowType(Qt::DownArrow);
    buttons->addWidget(add_);
    buttons->addStretch(1);
    buttons->addWidget(up_);
    buttons->addWidget(down_);
    buttons->addWidget(remove_);
    layout->addLayout(buttons);

    auto* splitter = new QSplitter(Qt::Vertical, this);
    list_ = new QListWidget(splitter);
    list_->setObjectName(QStringLiteral("forceList"));
    scroll_ = new QScrollArea(splitter);
    scroll_->setWidgetResizable(true);
    scroll_->setFrameShape(QFrame::NoFrame);
    splitter->addWidget(list_);
    splitter->addWidget(scroll_);
    splitter->setStretchFactor(1, 3);
    layout->addWidget(splitter, 1);

    connect(remove_, &QToolButton::clicked, this, [this] {
        const int i = currentIndex();
        doc_->removeForce(i);
        setCurrentIndex(std::min(i, int(doc_->description().forces.size()) - 1));
    });
    connect(up_, &QToolButton::clicked, this, [this] {
        const int i = currentIndex();
        doc_->moveForce(i, i - 1);
        setCurrentIndex(i - 1);
    });
    connect(down_, &QToolButton::clicked, this, [this] {
        const int i = currentIndex();
        doc_->moveForce(i, i + 1);
        setCurrentIndex(i + 1);
    });
    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!rebuilding_)
            showForm(row);
        updateButtons();
    });
    connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        if (rebuilding_)
            return;
        const int row = list_->row(item);
        doc_->setForceEnabled(row, item->checkState() == Qt::Checked);
    });
    connect(doc_, &Document::structureChanged, this, &ForceListWidget::rebuild);
    connect(doc_, &Document::descriptionReplaced, this, &ForceListWidget::rebuild);
    connect(doc_, &Document::valueChanged, this, &ForceListWidget::onValueChanged);
    retranslateUi();
    rebuild();
}

int ForceListWidget::currentIndex() const {
    return list_->currentRow();
}

void ForceListWidget::setCurrentIndex(int index) {
    list_->setCurrentRow(index);
    showForm(index);
}

void ForceListWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void ForceListWidget::retranslateUi() {
    add_->setText(tr("Add"));
    add_->setToolTip(tr("Add a force from any loaded force plugin"));
    remove_->setToolTip(tr("Remove the selected force"));
    up_->setToolTip(tr("Move the selected force up (forces are summed; order matters only for "
                       "display and files)"));
    down_->setToolTip(tr("Move the selected force down"));
    list_->setToolTip(tr("Forces acting on the scene; untick one to switch it off"));
    if (QMenu* menu = add_->menu())
        for (QAction* a : menu->actions()) {
            const QString id = a->data().toString();
            if (id.isEmpty())
                continue;
            // The metadata's name in the interface's language.
            if (const PluginInfo* p = doc_->registry().info(QStringLiteral("force"), id)) {
                a->setText(p->displayName());
                a->setToolTip(p->displayDescription());
            }
        }
}

void ForceListWidget::rebuild() {
    const int keep = list_->currentRow();
    rebuilding_ = true;
    list_->clear();
    const auto& forces = doc_->description().forces;
    for (int i = 0; i < forces.size(); ++i) {
        const ForceInstance& f = forces[i];
        const PluginInfo* p = doc_->registry().info(QStringLiteral("force"), f.id);
        auto* item =
            new QListWidgetItem(p ? p->displayName() : tr("%1 (not loaded)").arg(f.id), list_);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
        item->setCheckState(f.enabled ? Qt::Checked : Qt::Unchecked);
        item->setToolTip(p ? p->displayDescription()
                           : tr("The plugin of this force is not loaded"));
        item->setData(Qt::UserRole, f.id);
    }
    const int row =
        forces.isEmpty() ? -1 : std::clamp(keep < 0 ? 0 : keep, 0, int(forces.size()) - 1);
    list_->setCurrentRow(row);
    rebuilding_ = false;
    formIndex_ = -2; // force a new form: indices may now name other forces
    showForm(row);
    updateButtons();
}

void ForceListWidget::showForm(int index) {
    if (index == formIndex_ && form_)
        return;
    formIndex_ = index;
    if (QWidget* old = scroll_->takeWidget())
        old->deleteLater();
    form_ = nullptr;
    const auto& forces = doc_->description().forces;
    if (index < 0 || index >= forces.size()) {
        auto* hint = new QLabel(tr("Add a force with the Add button."), scroll_);
        hint->setAlignment(Qt::AlignCenter);
        hint->setEnabled(false);
        scroll_->setWidget(hint);
        return;
    }
    const ForceInstance& f = forces[index];
    form_ = new ParamForm(doc_->forceSchema(f.id), QStringLiteral("force.%1.").arg(index));
    form_->setValues(f.values);
    connect(form_, &ParamForm::edited, doc_, &Document::editValue);
    connect(form_, &ParamForm::editFinished, doc_, [this] { doc_->endEdit(); });
    scroll_->setWidget(form_);
    fitScrollAreaToWidget(scroll_); // a wider form (another force, Spanish) widens the dock
}

void ForceListWidget::onValueChanged(const QString& path, const QVariant& value) {
    const QStringList parts = path.split(QLatin1Char('.'));
    if (parts.size() != 3 || parts[0] != QLatin1String("force"))
        return;
    const int index = parts[1].toInt();
    if (parts[2] == QLatin1String("enabled")) {
        if (QListWidgetItem* item = list_->item(index)) {
            rebuilding_ = true;
            item->setCheckState(value.toBool() ? Qt::Checked : Qt::Unchecked);
            rebuilding_ = false;
        }
        return;
    }
    if (form_ && index == formIndex_)
        form_->setValue(parts[2], value);
}

void ForceListWidget::updateButtons() {
    const int i = currentIndex();
    const int n = list_->count();
    remove_->setEnabled(i >= 0);
    up_->setEnabled(i > 0);
    down_->setEnabled(i >= 0 && i < n - 1);
}

} // namespace telar::desktop
