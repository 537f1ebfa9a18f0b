#include "PluginRegistry.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QLocale>
#include <QPluginLoader>
#include <QRegularExpression>
#include <QtGlobal>

#include <algorithm>
#include <cmath>

namespace telar {

struct PluginRegistry::Entry {
    PluginInfo info;
    // The loader is kept (never unloaded): forces and controllers created by a plugin must
    // not outlive its code, and Qt shares one library instance between loaders anyway.
    std::unique_ptr<QPluginLoader> loader;
    ScenePlugin* scene = nullptr;
    ForcePlugin* force = nullptr;
};

PluginRegistry::PluginRegistry() = default;
PluginRegistry::~PluginRegistry() = default;

QStringList PluginRegistry::defaultFolders() {
    QStringList folders;
    // An installed binary uses the plugins installed beside it (../lib/telar/plugins);
    // only a binary without them (one run from the build tree) uses the build tree's
    // folder. Scanning both would make every installed plugin a duplicate of a build one.
    QString installed;
#ifdef TELAR_PLUGIN_INSTALL_REL
    // applicationDirPath() needs an application object (it warns and returns "" without).
    if (QCoreApplication::instance())
        installed =
            QDir::cleanPath(QCoreApplication::applicationDirPath() + QStringLiteral("/../") +
                            QStringLiteral(TELAR_PLUGIN_INSTALL_REL));
#endif
    if (!installed.isEmpty() && QDir(installed).exists()) {
        folders << installed;
    } else {
#ifdef TELAR_PLUGIN_BUILD_DIR
        folders << QStringLiteral(TELAR_PLUGIN_BUILD_DIR);
#endif
    }
    const QString env = qEnvironmentVariable("TELAR_PLUGIN_PATH");
    for (const QString& f : env.split(QLatin1Char(':'), Qt::SkipEmptyParts))
        folders << f;
    return folders;
}

void PluginRegistry::scanDefault() {
    for (const QString& f : defaultFolders())
        scanFolder(f);
}

void PluginRegistry::scanFolder(const QString& folder) {
    const QDir dir(folder);
    if (!dir.exists())
        return;
    const QStringList files =
        dir.entryList({QStringLiteral("*.so")}, QDir::Files | QDir::NoDotAndDotDot, QDir::Name);
    for (const QString& f : files)
        loadFile(dir.filePath(f));
    for (const char* sub : {"scenes", "forces"}) {
        const QDir subDir(dir.filePath(QLatin1String(sub)));
        if (!subDir.exists())
            continue;
        const QStringList subFiles = subDir.entryList(
            {QStringLiteral("*.so")}, QDir::Files | QDir::NoDotAndDotDot, QDir::Name);
        for (const QString& f : subFiles)
            loadFile(subDir.filePath(f));
    }
}

bool PluginRegistry::loadFile(const QString& file) {
    const QFileInfo fi(file);
    const QString path =
        fi.canonicalFilePath().isEmpty() ? fi.absoluteFilePath() : fi.canonicalFilePath();
    // The same file reached twice (overlapping folders) is not a duplicate plugin.
    if (scannedFiles_.contains(path))
        return entries_.end() != std::find_if(entries_.begin(), entries_.end(),
                                              [&](const auto& e) { return e->info.file == path; });
    scannedFiles_ << path;

    auto fail = [&](const QString& reason) {
        failures_.append(PluginFailure{path, reason});
        return false;
    };
    if (!fi.exists())
        return fail(QCoreApplication::translate("PluginRegistry", "file does not exist"));

    auto loader = std::make_unique<QPluginLoader>(path);
    const QJsonObject meta = loader->metaData();
    if (meta.isEmpty())
        return fail(QCoreApplication::translate("PluginRegistry",
                                                "not a Qt plugin (no plugin metadata): %1")
                        .arg(loader->errorString()));

    const QString iid = meta.value(QStringLiteral("IID")).toString();
    QString expectedKind;
    if (iid == QLatin1String(TELAR_SCENE_PLUGIN_IID))
        expectedKind = QStringLiteral("scene");
    else if (iid == QLatin1String(TELAR_FORCE_PLUGIN_IID))
        expectedKind = QStringLiteral("force");
    else
        return fail(QCoreApplication::translate("PluginRegistry",
                                                "wrong interface IID \"%1\" (expected \"%2\" or "
                                                "\"%3\")")
                        .arg(iid, QStringLiteral(TELAR_SCENE_PLUGIN_IID),
                             QStringLiteral(TELAR_FORCE_PLUGIN_IID)));

    const QJsonValue mdv = meta.value(QStringLiteral("MetaData"));
    if (!mdv.isObject())
        return fail(QCoreApplication::translate("PluginRegistry",
                                                "no \"MetaData\" object in the plugin metadata"));
    const QJsonObject md = mdv.toObject();

    PluginInfo info;
    info.file = path;
    info.id = md.value(QStringLiteral("id")).toString();
    info.kind = md.value(QStringLiteral("kind")).toString();
    info.name = md.value(QStringLiteral("name")).toString();
    info.description = md.value(QStringLiteral("description")).toString();
    info.version = md.value(QStringLiteral("version")).toString();
    info.clothModel = md.value(QStringLiteral("clothModel")).toBool(false);
    // Identity comes from here only; "name[es]" and "description[es]" translate it.
    for (auto it = md.begin(); it != md.end(); ++it) {
        static const QRegularExpression localizedKey(
            QStringLiteral("^(name|description)\\[(\\w+)\\]$"));
        const QRegularExpressionMatch m = localizedKey.match(it.key());
        if (m.hasMatch() && it.value().isString())
            (m.captured(1) == QLatin1String("name") ? info.names : info.descriptions)
                .insert(m.captured(2), it.value().toString());
    }
    const QJsonValue api = md.value(QStringLiteral("apiVersion"));

    if (info.id.isEmpty())
        return fail(QCoreApplication::translate("PluginRegistry", "metadata has no \"id\" string"));
    if (info.kind != expectedKind)
        return fail(QCoreApplication::translate("PluginRegistry",
                                                "plugin '%1': metadata \"kind\" is \"%2\" but its "
                                                "interface is a %3 plugin")
                        .arg(info.id, info.kind, expectedKind));
    const QString supported =
        kPluginCompatVersion == kPluginApiVersion
            ? QString::number(kPluginApiVersion)
            : QStringLiteral("%1 to %2").arg(kPluginCompatVersion).arg(kPluginApiVersion);
    if (!api.isDouble())
        return fail(QCoreApplication::translate("PluginRegistry",
                                                "plugin '%1': metadata has no numeric "
                                                "\"apiVersion\" (this build loads %2)")
                        .arg(info.id, supported));
    info.apiVersion = api.toInt();
    const double v = api.toDouble();
    if (v != std::floor(v) || v < kPluginCompatVersion || v > kPluginApiVersion)
        return fail(QCoreApplication::translate("PluginRegistry",
                                                "plugin '%1': wrong API version %2 (this build "
                                                "loads apiVersion %3%4)")
                        .arg(info.id, QString::number(v), supported,
                             v > kPluginApiVersion
                                 ? QCoreApplication::translate("PluginRegistry",
                                                               "; the plugin needs a newer Telar")
                                 : QCoreApplication::translate(
                                       "PluginRegistry", "; rebuild the plugin against this SDK")));
    if (const PluginInfo* other = this->info(info.kind, info.id))
        return fail(QCoreApplication::translate("PluginRegistry",
                                                "duplicate %1 plugin id '%2' (already loaded "
                                                "from %3)")
                        .arg(info.kind, info.id, other->file));

    // Resolve everything now: a missing symbol must fail here with a message, not crash later.
    loader->setLoadHints(QLibrary::ResolveAllSymbolsHint);
    if (!loader->load())
        return fail(QCoreApplication::translate("PluginRegistry", "plugin '%1': cannot load: %2")
                        .arg(info.id, loader->errorString()));
    QObject* obj = loader->instance();
    if (!obj)
        return fail(QCoreApplication::translate("PluginRegistry", "plugin '%1': no instance: %2")
                        .arg(info.id, loader->errorString()));

    auto entry = std::make_unique<Entry>();
    entry->info = info;
    if (expectedKind == QLatin1String("scene"))
        entry->scene = qobject_cast<ScenePlugin*>(obj);
    else
        entry->force = qobject_cast<ForcePlugin*>(obj);
    if (!entry->scene && !entry->force)
        return fail(QCoreApplication::translate("PluginRegistry",
                                                "plugin '%1': declares %2 but does not implement "
                                                "it (missing Q_INTERFACES?)")
                        .arg(info.id, iid));
    entry->loader = std::move(loader);
    entries_.push_back(std::move(entry));
    return true;
}

namespace {
QString localized(const QMap<QString, QString>& byLanguage, const QString& text) {
    const QString lang = QLocale().name().section(QLatin1Char('_'), 0, 0);
    if (const auto it = byLanguage.find(lang); it != byLanguage.end() && !it->isEmpty())
        return *it;
    if (text.isEmpty())
        return text;
    // The app's own catalogue may know it (it translates by source text).
    return QCoreApplication::translate("PluginMetadata", text.toUtf8().constData());
}
} // namespace

QString PluginInfo::displayName() const {
    const QString n = localized(names, name);
    return n.isEmpty() ? id : n;
}

QString PluginInfo::displayDescription() const {
    return localized(descriptions, description);
}

QString PluginRegistry::displayName(const QString& kind, const QString& id) const {
    const PluginInfo* i = info(kind, id);
    return i ? i->displayName() : id;
}

QString PluginRegistry::displayDescription(const QString& kind, const QString& id) const {
    const PluginInfo* i = info(kind, id);
    return i ? i->displayDescription() : QString();
}

const ScenePlugin* PluginRegistry::scene(const QString& id) const {
    for (const auto& e : entries_)
        if (e->scene && e->info.id == id)
            return e->scene;
    return nullptr;
}

SimulationSettings PluginRegistry::defaultSimulation(const ScenePlugin* sp) const {
    int api = kPluginApiVersion;
    for (const auto& e : entries_)
        if (e->scene == sp)
            api = e->info.apiVersion;
    SimulationSettings s = sp->defaultSimulation();
    if (api < 6) {
        const SimulationSettings fresh;
        s.selfCollision = fresh.selfCollision;
        s.clothCollision = fresh.clothCollision;
    }
    return s;
}

const ForcePlugin* PluginRegistry::force(const QString& id) const {
    for (const auto& e : entries_)
        if (e->force && e->info.id == id)
            return e->force;
    return nullptr;
}

QList<PluginInfo> PluginRegistry::scenes() const {
    QList<PluginInfo> out;
    for (const auto& e : entries_)
        if (e->scene)
            out << e->info;
    std::sort(out.begin(), out.end(),
              [](const PluginInfo& a, const PluginInfo& b) { return a.id < b.id; });
    return out;
}

QList<PluginInfo> PluginRegistry::forces() const {
    QList<PluginInfo> out;
    for (const auto& e : entries_)
        if (e->force && !e->info.clothModel)
            out << e->info;
    std::sort(out.begin(), out.end(),
              [](const PluginInfo& a, const PluginInfo& b) { return a.id < b.id; });
    return out;
}

QList<PluginInfo> PluginRegistry::clothModels() const {
    QList<PluginInfo> out;
    for (const auto& e : entries_)
        if (e->force && e->info.clothModel)
            out << e->info;
    std::sort(out.begin(), out.end(),
              [](const PluginInfo& a, const PluginInfo& b) { return a.id < b.id; });
    return out;
}

const PluginInfo* PluginRegistry::info(const QString& kind, const QString& id) const {
    for (const auto& e : entries_)
        if (e->info.kind == kind && e->info.id == id)
            return &e->info;
    return nullptr;
}

} // namespace telar
