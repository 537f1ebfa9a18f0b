#pragma once
// Edit routing, a part of the runner: what an edit of one value, or the replacement of the
// whole description, changes and needs (applied live, new forces, a new solver, a rebuilt
// scene). Pure: it reads the plugins' schemas and the simulation schema, and touches no world;
// the runner carries the plan out.
#include "params/ParamPath.h"
#include "scene/SceneDescription.h"
#include "util/Result.h"

namespace telar {

class PluginRegistry;

/// What an edit did, from the cheapest to the dearest: applied to the running world, the force
/// objects made again, the solver made again (state kept), the scene rebuilt (time back to 0).
/// When both the forces and the solver are made again, SolverRebuilt.
enum class EditEffect { Live, ForcesReplaced, SolverRebuilt, SceneRebuilt };

/// One value's edit, validated.
struct EditPlan {
    SceneDescription next; ///< the description after the edit
    EditEffect effect = EditEffect::Live;
    /// A scene parameter the controller may take live (effect Live); when it refuses, the
    /// scene is rebuilt instead.
    QString liveSceneKey;
};

/// Validates `value` for `path` in `current` (the messages name the path and the allowed
/// values, or the known keys and forces).
Result<EditPlan> planEdit(const PluginRegistry& reg, const SceneDescription& current,
                          const ParamPath& path, const QVariant& value);
/// Same from text typed on a command line ("0.5", "on", "[1,2,3]", "rk4").
Result<EditPlan> planEditText(const PluginRegistry& reg, const SceneDescription& current,
                              const ParamPath& path, const QString& text);

/// What replacing description `old` by `next` (same scene type, both validated) needs.
struct DescriptionChange {
    bool rebuild = false;  ///< a rebuild parameter changed
    bool forces = false;   ///< the forces, or a setting that seeds them, changed
    bool solver = false;   ///< the integrator or one of its knobs changed
    bool pins = false;     ///< the pins set by hand changed (applied live)
    QStringList liveScene; ///< live scene parameters that changed (the controller may refuse)
    EditEffect effect() const;
};
DescriptionChange planDescriptionChange(const PluginRegistry& reg, const SceneDescription& old,
                                        const SceneDescription& next);

} // namespace telar
