#include "Document.h"

#include "DescriptionCommand.h"
#include "SetValueCommand.h"
#include "SimulationSchema.h"

#include "params/ParamPath.h"
#include "plugin/PluginRegistry.h"
#include "scene/SceneFile.h"
#include "sdk/ClothParams.h"

#include <algorithm>

#include <QFileInfo>

namespace telar::desktop {

Document::Document(const PluginRegistry& registry, QObject* parent)
    : QObject(parent), registry_(registry) {
    connect(&undo_, &QUndoStack::cleanChanged, this,
            [this](bool clean) { Q_EMIT modifiedChanged(!clean); });
}

QString Document::displayName() const {
    if (!path_.isEmpty())
        return QFileInfo(path_).fileName();
    if (desc_.sceneId.isEmpty())
        return tr("Untitled");
    // The scene type's name in the current language ("Sin título: bandera"), not its id.
    return tr("Untitled %1").arg(registry_.displayName(QStringLiteral("scene"), desc_.sceneId));
}

void Document::adopt(const SceneDescription& d, const QString& path) {
    desc_ = d;
    undo_.clear();
    mergeSerial_ = 0;
    const bool pathChanged = path != path_;
    path_ = path;
    Q_EMIT descriptionReplaced();
    if (pathChanged)
        Q_EMIT filePathChanged(path_);
    Q_EMIT modifiedChanged(false);
}

bool Document::newScene(const QString& sceneId, QString* error) {
    const Result<SceneDescription> d = makeDefaultDescription(registry_, sceneId);
    if (!d)
        return d.into(error);
    adopt(*d, QString());
    return true;
}

bool Document::open(const QString& path, QString* error, QStringList* warnings) {
    const Result<SceneFile::Contents> r = SceneFile::read(path, registry_);
    if (!r)
        return r.into(error);
    if (warnings)
        *warnings = r->warnings;
    adopt(r->description, QFileInfo(path).absoluteFilePath());
    return true;
}

bool Document::save(const QString& path, QString* error) {
    if (!SceneFile::write(path, desc_, registry_).into(error))
        return false;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    const bool changed = absolute != path_;
    path_ = absolute;
    undo_.setClean();
    if (changed)
        Q_EMIT filePathChanged(path_);
    return true;
}

bool Document::revert(QString* error) {
    if (path_.isEmpty())
        return newScene(desc_.sceneId, error);
    return open(path_, error);
}

ParamSchema Document::sceneSchema() const {
    const QString cacheKey = QStringLiteral("scene:") + desc_.sceneId;
    auto it = schemaCache_.find(cacheKey);
    if (it == schemaCache_.end()) {
        const ScenePlugin* p = registry_.scene(desc_.sceneId);
        it = schemaCache_.insert(cacheKey, p ? p->schema() : ParamSchema());
    }
    return *it;
}

ParamSchema Document::forceSchema(const QString& id) const {
    const QString cacheKey = QStringLiteral("force:") + id;
    auto it = schemaCache_.find(cacheKey);
    if (it == schemaCache_.end()) {
        const ForcePlugin* p = registry_.force(id);
        it = schemaCache_.insert(cacheKey, p ? p->schema() : ParamSchema());
    }
    return *it;
}

const ParamSpec* Document::spec(const QString& path) const {
    const Result<ParamPath> p = ParamPath::parse(path);
    if (!p)
        return nullptr;
    switch (p->root()) {
    case ParamPath::Root::Simulation:
        return simulationSchema().find(p->key());
    case ParamPath::Root::Scene:
        sceneSchema(); // fills the cache
        return schemaCache_[QStringLiteral("scene:") + desc_.sceneId].find(p->key());
    case ParamPath::Root::Force:
        break;
    }
    if (p->forceIndex() >= desc_.forces.size())
        return nullptr;
    const QString& id = desc_.forces[p->forceIndex()].id;
    forceSchema(id);
    return schemaCache_[QStringLiteral("force:") + id].find(p->key());
}

QVariant Document::value(const QString& path) const {
    const Result<ParamPath> p = ParamPath::parse(path);
    if (!p)
        return {};
    switch (p->root()) {
    case ParamPath::Root::Scene:
        return desc_.values.value(p->key());
    case ParamPath::Root::Simulation:
        if (p->key() == QLatin1String("seed")) // the schema's seed is a whole double (2^53)
            return static_cast<double>(desc_.simulation.seed);
        return simulationValue(desc_.simulation, p->key());
    case ParamPath::Root::Force:
        break;
    }
    if (p->forceIndex() >= desc_.forces.size())
        return {};
    const ForceInstance& f = desc_.forces[p->forceIndex()];
    if (p->isForceSwitch())
        return f.enabled;
    return f.values.value(p->key());
}

bool Document::setValue(const QString& path, const QVariant& v, QString* error) {
    const Result<ParamPath> p = ParamPath::parse(path);
    if (!p || (p->root() == ParamPath::Root::Force && p->forceIndex() >= desc_.forces.size())) {
        if (error)
            *error = tr("%1: no such parameter").arg(path);
        return false;
    }
    QVariant canonical = v;
    if (p->isForceSwitch()) {
        canonical = v.toBool();
    } else {
        const ParamSpec* s = spec(path);
        if (!s) {
            if (error)
                *error = tr("%1: no such parameter").arg(path);
            return false;
        }
        ParamSchema one;
        one.add(*s);
        const Result<QVariant> valid = one.validate(s->key, v, p->prefix());
        if (!valid)
            return valid.into(error);
        canonical = *valid;
    }
    if (value(path) == canonical)
        return true;
    switch (p->root()) {
    case ParamPath::Root::Scene:
        desc_.values[p->key()] = canonical;
        break;
    case ParamPath::Root::Simulation: {
        // The dock's schema is core's simulation schema, so this only fails on a bug.
        if (const Status set = setSimulationValue(&desc_.simulation, p->key(), canonical); !set)
            return set.into(error);
        break;
    }
    case ParamPath::Root::Force: {
        ForceInstance& f = desc_.forces[p->forceIndex()];
        if (p->isForceSwitch())
            f.enabled = canonical.toBool();
        else
            f.values[p->key()] = canonical;
        break;
    }
    }
    Q_EMIT valueChanged(path, canonical);
    return true;
}

void Document::replaceDescription(const SceneDescription& d) {
    desc_ = d;
    Q_EMIT structureChanged();
}

bool Document::editFabric(const QString& path, const QVariant& v) {
    // A preset chosen shows its values in the custom fields; a custom field edited makes the
    // fabric custom, starting from the preset it was. One undo step each.
    const QString fabricPath = QStringLiteral("scene.fabric");
    if (!spec(fabricPath) || !path.startsWith(fabricPath))
        return false;
    SceneDescription after = desc_;
    const QString current = desc_.values.value(QStringLiteral("fabric")).toString();
    if (path == fabricPath) {
        const ParamValues preset = clothparams::fabricValues(v.toString());
        if (preset.isEmpty())
            return false; // springs or custom: a plain edit
        for (auto it = preset.begin(); it != preset.end(); ++it)
            after.values[it.key()] = it.value();
        after.values[QStringLiteral("fabric")] = v.toString();
    } else {
        if (current == QLatin1String("custom") || current == QLatin1String("springs") ||
            clothparams::fabricValues(current).isEmpty())
            return false;
        const SceneDescription saved = desc_;
        QString error;
        {
            const QSignalBlocker block(this);
            const bool ok = setValue(path, v, &error);
            after = desc_;
            desc_ = saved;
            if (!ok)
                return true; // refused: nothing to undo
        }
        after.values[QStringLiteral("fabric")] = QStringLiteral("custom");
    }
    if (after.values == desc_.values)
        return true;
    const ParamSpec* sp = spec(path);
    pushDescription(after, tr("Change %1").arg(sp ? sp->label : path));
    return true;
}

void Document::editValue(const QString& path, const QVariant& v) {
    if (editFabric(path, v))
        return;
    const QVariant before = value(path);
    // Validate on a copy first, so a bad value never reaches the undo stack.
    SceneDescription saved = desc_;
    QString error;
    {
        const QSignalBlocker block(this);
        if (!setValue(path, v, &error)) {
            desc_ = saved;
            return;
        }
    }
    const QVariant after = value(path);
    desc_ = saved;
    if (after == before)
        return;
    const ParamSpec* s = spec(path);
    const QString label = s ? s->label : tr("Enabled");
    undo_.push(
        new SetValueCommand(this, path, before, after, mergeSerial_, tr("Change %1").arg(label)));
}

void Document::pushDescription(const SceneDescription& after, const QString& text) {
    undo_.push(new DescriptionCommand(this, desc_, after, text));
    ++mergeSerial_;
}

void Document::addForce(const QString& forceId) {
    const ForcePlugin* p = registry_.force(forceId);
    if (!p)
        return;
    SceneDescription d = desc_;
    ForceInstance f;
    f.id = forceId;
    if (const PluginInfo* info = registry_.info(QStringLiteral("force"), forceId))
        f.version = info->version;
    f.values = p->schema().defaults();
    f.enabled = true;
    d.forces.append(f);
    pushDescription(d, tr("Add %1").arg(registry_.displayName(QStringLiteral("force"), forceId)));
}

void Document::removeForce(int index) {
    if (index < 0 || index >= desc_.forces.size())
        return;
    SceneDescription d = desc_;
    d.forces.removeAt(index);
    pushDescription(
        d, tr("Remove %1")
               .arg(registry_.displayName(QStringLiteral("force"), desc_.forces[index].id)));
}

void Document::moveForce(int from, int to) {
    if (from < 0 || from >= desc_.forces.size() || to < 0 || to >= desc_.forces.size() ||
        from == to)
        return;
    SceneDescription d = desc_;
    d.forces.move(from, to);
    pushDescription(
        d, tr("Move %1").arg(registry_.displayName(QStringLiteral("force"), d.forces[to].id)));
}

void Document::setCamera(const CameraSpec& c) {
    SceneDescription d = desc_;
    d.hasCamera = true;
    d.camera = c;
    pushDescription(d, tr("Store camera"));
}

void Document::setPin(int cloth, int column, int row, bool pinned) {
    SceneDescription d = desc_;
    const auto same = [&](const PinEdit& p) {
        return p.cloth == cloth && p.column == column && p.row == row;
    };
    const auto it = std::find_if(d.pins.begin(), d.pins.end(), same);
    const bool undoesEdit = it != d.pins.end() && it->pinned != pinned;
    d.pins.removeIf(same);
    if (!undoesEdit)
        d.pins.append(PinEdit{cloth, column, row, pinned});
    pushDescription(d, pinned ? tr("Pin particle (%1, %2)").arg(column).arg(row)
                              : tr("Unpin particle (%1, %2)").arg(column).arg(row));
}

void Document::addObject(const SceneObject& o) {
    SceneDescription d = desc_;
    d.objects.append(o);
    pushDescription(d, tr("Add %1").arg(o.name.isEmpty() ? objectTypeName(o.type) : o.name));
}

void Document::removeObject(int index) {
    if (index < 0 || index >= desc_.objects.size())
        return;
    SceneDescription d = desc_;
    const SceneObject gone = d.objects.takeAt(index);
    pushDescription(
        d, tr("Remove %1").arg(gone.name.isEmpty() ? objectTypeName(gone.type) : gone.name));
}

void Document::setObject(int index, const SceneObject& o, const QString& field) {
    if (index < 0 || index >= desc_.objects.size() || desc_.objects[index] == o)
        return;
    SceneDescription d = desc_;
    d.objects[index] = o;
    const QString name = o.name.isEmpty() ? objectTypeName(o.type) : o.name;
    undo_.push(new DescriptionCommand(this, desc_, d, tr("Edit %1").arg(name),
                                      QStringLiteral("object.%1.%2").arg(index).arg(field),
                                      mergeSerial_));
}

void Document::setForceEnabled(int index, bool enabled) {
    editValue(QStringLiteral("force.%1.enabled").arg(index), enabled);
    endEdit();
}

} // namespace telar::desktop
