#pragma once
#include "Authoring.h"
#include "physics/SolverSettings.h"
#include "physics/Types.h"
#include "scene/SimulationSchema.h"
#include "sdk/SceneLook.h"
#include "sdk/ScenePlugin.h"
#include "util/Result.h"

#include <QString>
#include <QStringList>
#include <QVariantMap>

namespace telar {

/// A force instance in a scene document.
struct ForceInstance {
    QString id;         ///< force plugin id
    QString version;    ///< plugin version that wrote it ("" if unknown)
    ParamValues values; ///< complete after validation
    bool enabled = true;
    bool operator==(const ForceInstance&) const = default;
};

/// What the user edits and saves: the scene type and its values, the force instances,
/// the simulation settings and the camera. It never holds simulation state.
struct SceneDescription {
    QString sceneId;
    QString sceneVersion;
    ParamValues values;
    QList<ForceInstance> forces;
    SimulationSettings simulation;
    bool hasCamera = false;
    CameraSpec camera;
    /// Pins set or cleared by hand on top of the scene's own, in the order given (a later
    /// edit of the same particle wins).
    QList<PinEdit> pins;
    /// Scripted drags (events in time order), replayed in every run of the description.
    QList<DragEvent> drags;
    /// Objects added on top of the scene's own (spheres, boxes, capsules, meshes, cloths).
    QList<SceneObject> objects;
    /// The folder of the file it was read from ("" when none): relative mesh files are found
    /// from there. Not saved, not compared.
    QString folder;
    /// Unknown keys found when reading, kept so that saving does not lose them (JSON path → value).
    QVariantMap unknown;

    bool operator==(const SceneDescription& o) const;
};

class PluginRegistry;

/// A new description of scene `sceneId` with the plugin's defaults and default forces.
/// A failure if the plugin (or one of its forces) is missing.
Result<SceneDescription> makeDefaultDescription(const PluginRegistry& reg, const QString& sceneId);

/// Validates every value of d against the plugins' schemas (filling missing keys with
/// defaults); error messages name the JSON path: "forces[1].strength: ...". On failure *d
/// is left as it was.
Status validateDescription(const PluginRegistry& reg, SceneDescription* d,
                           QStringList* warnings = nullptr);

/// "a, b, c" of the loaded scene / force plugin ids, for "available: ..." messages.
QString availableScenes(const PluginRegistry& reg);
QString availableForces(const PluginRegistry& reg);

/// One key as a segment of the dotted JSON paths that name unknown keys
/// ("forces[1].values.foo"): '\\', '.', '[' and ']' are escaped with a backslash, so that
/// a key such as "a.b" or "x[2]" round-trips through SceneDescription::unknown.
QString jsonPathKey(const QString& key);

} // namespace telar
