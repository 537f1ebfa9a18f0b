#pragma once
// Scene building, the runner's first part: a description made into a world through the
// plugins (the scene's cloths and bodies, the description's forces, the integrator and its
// knobs), and the force objects made again when they are edited.
#include "plugin/SceneHost.h"
#include "scene/SceneDescription.h"
#include "util/Result.h"

#include <memory>

namespace telar {

class PluginRegistry;

/// A world made from a description, with what came with it.
/// Its forces are the description's enabled ones, in order (a scene plugin adds none).
struct BuiltScene {
    std::unique_ptr<physics::World> world;
    std::unique_ptr<WorldContext> context; ///< the plugin's handles into world
    SceneLook look;
    std::unique_ptr<SceneController> controller; ///< may be null
    /// Drops the controller, then the context, then the world.
    void clear() {
        controller.reset();
        context.reset();
        world.reset();
    }
};

class SceneAssembly {
public:
    explicit SceneAssembly(const PluginRegistry& registry) : reg_(registry) {}

    /// Builds d (validated). A plugin's exception becomes a message naming the scene or force.
    Result<BuiltScene> build(const SceneDescription& d) const;
    /// Replaces the description forces in s (made from `old`) by fresh ones made from nd, at
    /// the same place; a force that is still the same one keeps the on/off state its
    /// controller gave it. On failure s is unchanged.
    Status replaceForces(BuiltScene& s, const SceneDescription& old,
                         const SceneDescription& nd) const;
    /// The world force slot of description force `index`; -1 when disabled or out of range.
    static int forceSlot(const SceneDescription& d, int index);
    /// The integrator the settings name, with its knobs; null for an unknown id.
    static std::unique_ptr<physics::Integrator> makeIntegrator(const SimulationSettings& s);
    /// Adds d's objects (spheres, boxes, capsules, meshes, cloths) to a scene just built by
    /// its plugin; a failure names the object ("objects[2].file: …").
    static Status addObjects(const SceneDescription& d, WorldBuilder& builder, BuiltScene& out);
    /// Where a mesh object's file is: relative paths from the scene file's folder.
    static QString meshPath(const SceneDescription& d, const QString& file);
    /// The force of internal-force model `id` (a force plugin with "clothModel": true), made
    /// with its defaults overridden by `set`; fails naming an unknown model or its failure.
    static Result<std::unique_ptr<physics::Force>> makeClothModel(const PluginRegistry& reg,
                                                                  const QString& id,
                                                                  const ParamValues& set = {},
                                                                  quint64 seed = 0);
    /// Refuses an integrator that cannot take the forces of w's internal-force models (the
    /// implicit and XPBD solvers, which need Jacobians or constraints); names the cloth.
    static Status checkIntegrator(const physics::World& w, const SimulationSettings& s);
    /// Sets the world's settings that are not the solver (strain limit, unhealthy level,
    /// cloth contact).
    static void applyWorldSettings(physics::World& w, const SimulationSettings& s);

private:
    Result<std::unique_ptr<physics::Force>> createForce(const SceneDescription& d, int i) const;
    Result<std::vector<std::unique_ptr<physics::Force>>>
    createForces(const SceneDescription& d) const;
    /// Adds the force of each internal-force model the built cloths name (after the scene's
    /// forces, so replaceForces never touches them); refuses an unknown model and an
    /// integrator that cannot take a model's forces.
    Status addClothModels(const SceneDescription& d, const QStringList& models,
                          physics::World& w) const;

    const PluginRegistry& reg_;
};

/// "the scene has 2: 0 gravity, 1 wind" (messages about force paths).
QString forceListText(const SceneDescription& d);

} // namespace telar
