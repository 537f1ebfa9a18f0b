#pragma once
// The plugin interface ids, each kept in exactly one constant with its version. Used by
// Q_DECLARE_INTERFACE and by every plugin's Q_PLUGIN_METADATA: never retype them.
#define TELAR_SCENE_PLUGIN_IID "org.telar.ScenePlugin/3"
#define TELAR_FORCE_PLUGIN_IID "org.telar.ForcePlugin/2"

namespace telar {
/// The plugin API a plugin was built against, declared in its metadata as "apiVersion". The
/// host loads plugins from kPluginCompatVersion to kPluginApiVersion (Qt Creator's
/// version/compatVersion): a change that breaks older plugins raises both, an addition that
/// older plugins do not see raises only the first.
/// 2: ScenePlugin::toggleState() (a new virtual, so plugins built for 1 are refused).
/// 3: ApplyMode::Forces and ApplyMode::Solver (Live and Rebuild keep their values).
/// 4: the SDK (core/sdk): plugins build through SceneBuilder, steer through SceneContext and
///    make forces through ForceSink; identity from the metadata only. Breaks 2 and 3.
/// 5: fabrics in physical units (sdk/FabricDesc.h, SceneBuilder::addFabricCloth, appended
///    after every member of 4, and clothparams' fabric keys); internal-force models (force
///    plugins with "clothModel": true, FabricClothOptions, ForceInput::materials appended).
///    Plugins built for 4 still load.
/// 6: cloth contact, SimulationSettings::selfCollision and clothCollision appended; the host
///    takes a plugin's defaultSimulation() through PluginRegistry::defaultSimulation(), which
///    gives a plugin built for 4 or 5 (a smaller struct) the members' defaults (off).
inline constexpr int kPluginApiVersion = 6;
inline constexpr int kPluginCompatVersion = 4;
} // namespace telar
