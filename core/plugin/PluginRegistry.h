#pragma once
#include "sdk/ForcePlugin.h"
#include "sdk/ScenePlugin.h"

#include <QList>
#include <QMap>
#include <QString>
#include <QStringList>

#include <memory>

class QPluginLoader;

namespace telar {

struct PluginInfo {
    QString id;
    QString kind; ///< "scene" or "force"
    QString name;
    QString description;
    QString version;
    int apiVersion = 0;
    QString file;
    /// A force plugin whose metadata says "clothModel": true: an internal-force model that
    /// the host adds for the cloths built with it (FabricClothOptions::model), never a force
    /// a user adds to a scene's list.
    bool clothModel = false;
    /// Translations from the metadata ("name[es]", "description[es]"), by language code.
    QMap<QString, QString> names, descriptions;
    /// The name and description in the current locale's language (QLocale()), falling back
    /// to the app's translator, then to the metadata's own text; the id when there is no name.
    QString displayName() const;
    QString displayDescription() const;
};

struct PluginFailure {
    QString file;
    QString reason; ///< one readable line
};

/// Finds, checks and loads the scene and force plugins.
///
/// Scans, in order: the installed folder (relative to the executable: ../lib/telar/plugins)
/// when it exists, otherwise the build tree's plugin folder; then each folder of
/// TELAR_PLUGIN_PATH. For every
/// file it reads metaData() first (IID, apiVersion, id, kind), loads with
/// QLibrary::ResolveAllSymbolsHint, and keeps a readable failure for anything wrong (not
/// a plugin, wrong IID or API version, missing symbol, duplicate id), then goes on.
class PluginRegistry {
public:
    PluginRegistry();
    ~PluginRegistry();
    PluginRegistry(const PluginRegistry&) = delete;
    PluginRegistry& operator=(const PluginRegistry&) = delete;

    /// The default folders described above.
    static QStringList defaultFolders();
    /// Scans defaultFolders().
    void scanDefault();
    /// Scans one folder (non-recursive, then its "scenes" and "forces" subfolders).
    void scanFolder(const QString& folder);
    /// Loads one file; false (with a failure recorded) if it is not a valid plugin.
    bool loadFile(const QString& file);

    const ScenePlugin* scene(const QString& id) const;
    /// sp->defaultSimulation() for a scene plugin of this registry, safe for one built
    /// against an older SDK: SimulationSettings grows at its end (API 6: selfCollision,
    /// clothCollision), and such a plugin's smaller struct leaves those members unwritten,
    /// so they take SimulationSettings' own defaults. Every host call goes through here.
    SimulationSettings defaultSimulation(const ScenePlugin* sp) const;
    const ForcePlugin* force(const QString& id) const;
    QList<PluginInfo> scenes() const; ///< sorted by id
    /// The force plugins a scene's force list may name (not the cloth models), by id.
    QList<PluginInfo> forces() const;
    /// The internal-force models ("clothModel": true), by id; force() finds them too.
    QList<PluginInfo> clothModels() const;
    const PluginInfo* info(const QString& kind, const QString& id) const;
    /// info(kind, id)->displayName(), or the id itself for a plugin that is not loaded.
    QString displayName(const QString& kind, const QString& id) const;
    QString displayDescription(const QString& kind, const QString& id) const;
    QList<PluginFailure> failures() const { return failures_; }

private:
    struct Entry;
    std::vector<std::unique_ptr<Entry>> entries_;
    QList<PluginFailure> failures_;
    QStringList scannedFiles_;
};

} // namespace telar
