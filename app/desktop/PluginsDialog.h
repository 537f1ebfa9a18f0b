#pragma once
#include <QDialog>

namespace telar {
class PluginRegistry;
}

namespace telar::desktop {

/// Help ▸ Plugins: every loaded scene and force plugin, and every file that failed with
/// its reason.
class PluginsDialog : public QDialog {
    Q_OBJECT
public:
    PluginsDialog(const PluginRegistry& registry, QWidget* parent = nullptr);
};

} // namespace telar::desktop
