#pragma once
// The plugin interface ids, each kept in exactly one constant with its version. Used by
// Q_DECLARE_INTERFACE and by every plugin's Q_PLUGIN_METADATA: never retype them.
#define TELAR_SCENE_PLUGIN_IID "org.telar.ScenePlugin/2"
#define TELAR_FORCE_PLUGIN_IID "org.telar.ForcePlugin/1"

namespace telar {
/// The plugin API version a plugin's metadata must declare as "apiVersion".
/// 2: ScenePlugin::toggleState() (a new virtual, so plugins built for 1 are refused).
inline constexpr int kPluginApiVersion = 2;
} // namespace telar
