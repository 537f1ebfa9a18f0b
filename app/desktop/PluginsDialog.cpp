#include "PluginsDialog.h"

#include "plugin/PluginRegistry.h"
#include "sdk/ForcePlugin.h"
#include "sdk/ScenePlugin.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace telar::desktop {

PluginsDialog::PluginsDialog(const PluginRegistry& registry, QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Plugins"));
    resize(720, 420);
    auto* layout = new QVBoxLayout(this);
    auto* tree = new QTreeWidget(this);
    tree->setObjectName(QStringLiteral("pluginTree"));
    tree->setHeaderLabels({tr("Plugin"), tr("Id"), tr("Version"), tr("File / reason")});
    tree->setRootIsDecorated(true);
    tree->setAlternatingRowColors(true);
    // The metadata's name and description, in the interface's language.
    auto addGroup = [&](const QString& title, const QList<PluginInfo>& plugins) {
        auto* group = new QTreeWidgetItem(tree, {tr("%1 (%2)").arg(title).arg(plugins.size())});
        group->setFirstColumnSpanned(true);
        for (const PluginInfo& p : plugins) {
            const QString name = p.displayName();
            const QString about = p.displayDescription();
            auto* item = new QTreeWidgetItem(group, {name, p.id, p.version, p.file});
            item->setToolTip(0, about);
            item->setToolTip(3, p.file);
        }
        group->setExpanded(true);
    };
    addGroup(tr("Scenes"), registry.scenes());
    addGroup(tr("Forces"), registry.forces());
    const QList<PluginFailure> failures = registry.failures();
    auto* failed = new QTreeWidgetItem(tree, {tr("Failed (%1)").arg(failures.size())});
    failed->setFirstColumnSpanned(true);
    for (const PluginFailure& f : failures) {
        auto* item = new QTreeWidgetItem(
            failed, {f.file.section(QLatin1Char('/'), -1), QString(), QString(), f.reason});
        item->setToolTip(0, f.file);
        item->setToolTip(3, f.reason);
        item->setForeground(3, QColor(0xb0, 0x20, 0x20));
    }
    failed->setExpanded(true);
    tree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(tree, 1);
    auto* folders = new QLabel(
        tr("Searched: %1").arg(PluginRegistry::defaultFolders().join(QStringLiteral(", "))), this);
    folders->setWordWrap(true);
    folders->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(folders);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

} // namespace telar::desktop
