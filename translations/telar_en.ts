<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>ClothParams</name>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="46"/>
        <source>Structural</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="47"/>
        <source>Bend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="48"/>
        <source>Shear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="50"/>
        <source>springs to the four neighbours: stretching (seed §3.2.1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="52"/>
        <source>springs two particles apart: bending (seed §3.2.2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="53"/>
        <source>diagonal springs: trellising (seed §3.2.3)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Exporters</name>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="46"/>
        <source>the recording has no scene to show</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="63"/>
        <source>no frame was rendered (Qt 3D needs an OpenGL-capable display, e.g. xvfb-run)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="68"/>
        <source>cannot write &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="106"/>
        <source>folder &apos;%1&apos; does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="111"/>
        <source>&apos;%1&apos; is a file, not a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="113"/>
        <source>folder &apos;%1&apos; is not empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="117"/>
        <source>cannot create &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="127"/>
        <location filename="../app/desktop/RecordingExport.cpp" line="179"/>
        <source>cannot rename &apos;%1&apos; to &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="137"/>
        <source>ffmpeg is not installed: MP4 export needs it (export a PNG sequence instead)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="140"/>
        <source>&apos;%1&apos; is a folder, not a file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="143"/>
        <source>cannot create a temporary folder: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="161"/>
        <source>cannot start ffmpeg (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="172"/>
        <source>ffmpeg failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Language</name>
    <message>
        <location filename="../app/desktop/Language.cpp" line="54"/>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/Language.cpp" line="61"/>
        <source>&amp;System</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="48"/>
        <source>Telar scenes (*.telar);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>PluginRegistry</name>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="82"/>
        <source>file does not exist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="87"/>
        <source>not a Qt plugin (no plugin metadata): %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="98"/>
        <source>wrong interface IID &quot;%1&quot; (expected &quot;%2&quot; or &quot;%3&quot;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="106"/>
        <source>no &quot;MetaData&quot; object in the plugin metadata</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="120"/>
        <source>metadata has no &quot;id&quot; string</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="122"/>
        <source>plugin &apos;%1&apos;: metadata &quot;kind&quot; is &quot;%2&quot; but its interface is a %3 plugin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="127"/>
        <source>plugin &apos;%1&apos;: metadata has no numeric &quot;apiVersion&quot; (this build needs %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="134"/>
        <source>plugin &apos;%1&apos;: wrong API version %2 (this build needs apiVersion %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="140"/>
        <source>duplicate %1 plugin id &apos;%2&apos; (already loaded from %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="148"/>
        <source>plugin &apos;%1&apos;: cannot load: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="152"/>
        <source>plugin &apos;%1&apos;: no instance: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="168"/>
        <source>plugin &apos;%1&apos;: declares %2 but does not implement it (missing Q_INTERFACES?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="173"/>
        <source>plugin id mismatch: metadata says &apos;%1&apos; but id() returns &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SimulationSchema</name>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="12"/>
        <source>Explicit Euler</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="14"/>
        <source>Semi-implicit Euler</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="16"/>
        <source>Velocity Verlet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="18"/>
        <source>Runge–Kutta 4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="20"/>
        <source>Implicit Euler (Baraff–Witkin)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="22"/>
        <source>XPBD (position based)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>TimelineDock</name>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="36"/>
        <source>Telar recordings (*.telarrec);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>std</name>
    <message>
        <location filename="../core/runner/Runner.cpp" line="97"/>
        <source>force.%1: unknown force &quot;%2&quot; (available: %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="106"/>
        <source>force.%1 (%2): %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="109"/>
        <source>force.%1 (%2): the plugin failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="113"/>
        <source>force.%1 (%2): the plugin created no force</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar</name>
    <message>
        <location filename="../core/runner/Runner.cpp" line="60"/>
        <source>the scene has no forces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="61"/>
        <source>the scene has %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="400"/>
        <source>%1: expected force.&lt;index&gt;.&lt;key&gt; (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="402"/>
        <source>force.%1: no such force (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="40"/>
        <source>a list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="42"/>
        <source>an object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="63"/>
        <source>%1: unknown key (kept, not used)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="88"/>
        <location filename="../core/scene/SceneDescription.cpp" line="95"/>
        <source>none loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="125"/>
        <source>%1: %2 is not a string (one of %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="129"/>
        <source>%1: unknown integrator &quot;%2&quot; (one of %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="136"/>
        <source>%1: %2 is not a number (seconds, &gt; 0 and &lt;= %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="140"/>
        <source>%1: %2 is out of range (seconds, &gt; 0 and &lt;= %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="148"/>
        <source>%1: %2 is not a whole number (1 to %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="153"/>
        <source>%1: %2 is out of range (1 to %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="161"/>
        <location filename="../core/scene/SceneDescription.cpp" line="173"/>
        <source>%1: %2 is out of range (0 to %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="170"/>
        <source>%1: %2 is not a whole number (0 to %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="178"/>
        <source>%1: unknown simulation setting (one of %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="198"/>
        <source>%1: &quot;%2&quot; is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="207"/>
        <source>unknown scene &quot;%1&quot; (available: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="216"/>
        <source>scene &quot;%1&quot; needs the force plugin &quot;%2&quot;, which is not loaded (available: %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="230"/>
        <source>scene &quot;%1&quot;: its own defaults are invalid: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="242"/>
        <source>scene.id: unknown scene &quot;%1&quot; (available: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="247"/>
        <source>scene.version: written by scene &quot;%1&quot; %2, loaded is %3: some values may not apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="263"/>
        <source>%1id: unknown force &quot;%2&quot; (available: %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="268"/>
        <source>%1version: written by force &quot;%2&quot; %3, loaded is %4: some values may not apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="285"/>
        <source>camera.position: not finite</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="287"/>
        <source>camera.target: not finite</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="289"/>
        <source>camera.fov: %1 is out of range (degrees, &gt; 1 and &lt; 179)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::AttractorForcePlugin</name>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="8"/>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="17"/>
        <source>Attractor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="12"/>
        <source>A point that pulls (or pushes) particles, the seed&apos;s Atraccion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="18"/>
        <source>Centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="19"/>
        <source>The point that attracts the particles.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="20"/>
        <source>Strength</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="22"/>
        <source>Pull per kg of particle mass at 1 m from the centre; negative repels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="25"/>
        <source>Falloff exponent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="26"/>
        <source>How the pull weakens with distance r: 1/r^n (2 = inverse square, 0 = the same pull everywhere).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="31"/>
        <source>Softening</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="32"/>
        <source>ε in 1/(r² + ε²)^(n/2): keeps the pull finite near the centre.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="34"/>
        <source>Maximum radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="35"/>
        <source>Particles farther than this feel no pull.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::ConstantForcePlugin</name>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="8"/>
        <source>Constant force</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="12"/>
        <source>The same force on every particle, the seed&apos;s FuerzaExterna (§3.7.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="18"/>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="23"/>
        <source>Force</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="20"/>
        <source>The force on every particle: N per kg of its mass when per unit mass, else N per particle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="23"/>
        <source>Per unit mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="24"/>
        <source>Scale the force by each particle&apos;s mass (an acceleration field), so that the effect does not depend on the grid resolution.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::CurtainScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="22"/>
        <source>Curtain and sphere</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="26"/>
        <source>A curtain hangs from its rail and moves in the wind; steer the sphere into it with the arrow keys and Page Up (seed §5.3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="41"/>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="43"/>
        <source>Curtain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="44"/>
        <source>Rail height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="45"/>
        <source>Height of the curtain rail; the curtain hangs from it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="47"/>
        <source>Hooks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="48"/>
        <source>Number of top particles fixed to the rail, evenly spaced from edge to edge (seed §5.3: &quot;fijamos varias de sus partículas superiores&quot;). Between hooks the top edge sags a little.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="51"/>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="83"/>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="94"/>
        <source>Colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="52"/>
        <source>The curtain&apos;s colour, or the tint over its texture.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="53"/>
        <source>Texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="54"/>
        <source>Images (*.png *.jpg *.jpeg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="55"/>
        <source>An image stretched over the curtain; empty for a plain colour.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="58"/>
        <source>Sphere</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="59"/>
        <source>Radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="61"/>
        <source>Mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="63"/>
        <source>Air drag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="65"/>
        <source>Friction with the medium, f = −c v (seed §3.5.1: the sphere feels gravity and the medium like a particle). Sets the top speed: push force / drag.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="69"/>
        <source>Start position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="71"/>
        <source>Where the sphere starts (the curtain hangs in the plane z = 0, the sphere in front of it at z &gt; 0).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="73"/>
        <source>Push force</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="74"/>
        <source>Horizontal force while an arrow key is held.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="76"/>
        <source>Lift force</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="77"/>
        <source>Upward force while Page Up is held; above mass · g the sphere rises.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="80"/>
        <source>Friction with the cloth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="81"/>
        <source>Coulomb coefficient between the sphere and the cloth sliding over it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="86"/>
        <source>Floor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="87"/>
        <source>Size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="88"/>
        <source>Side of the square floor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="90"/>
        <source>Friction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="91"/>
        <source>Coulomb coefficient of the floor, for the sphere and the curtain&apos;s hem.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="102"/>
        <source>Forward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="103"/>
        <source>Push the sphere towards the curtain.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="104"/>
        <source>Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="105"/>
        <source>Push the sphere away from the curtain.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="106"/>
        <source>Left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="106"/>
        <source>Push the sphere left.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="107"/>
        <source>Right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="107"/>
        <source>Push the sphere right.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="108"/>
        <source>Up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="109"/>
        <source>Lift the sphere against gravity.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="110"/>
        <source>Reset sphere</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="111"/>
        <source>Put the sphere back at its start position, at rest.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="161"/>
        <source>scene.railHeight: the curtain (%1 m tall) does not fit under a rail %2 m high</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::DragForcePlugin</name>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="8"/>
        <source>Air drag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="12"/>
        <source>Linear drag against the motion of every particle, the seed&apos;s rozamiento (§3.4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="19"/>
        <source>Coefficient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="19"/>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="28"/>
        <source>Drag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="21"/>
        <source>How strongly the medium brakes the cloth: 1/s when mass proportional (dv/dt = -c v), else N·s/m per particle (f = -c v). Near 0: no friction; large: the cloth seems to move in a viscous liquid (seed §3.4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="28"/>
        <source>Proportional to mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="29"/>
        <source>Scale the drag by each particle&apos;s mass, so that the braking does not depend on the grid resolution.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::DropScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="33"/>
        <source>Cloth on spheres</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="37"/>
        <source>A horizontal cloth falls freely onto fixed spheres at different heights and drapes over them (seed §5.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="43"/>
        <source>Cloth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="44"/>
        <source>Columns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="45"/>
        <source>Particles along x; the rows follow from the depth so that the cells are square (at most 256 per side).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="47"/>
        <source>Width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="48"/>
        <source>Along x.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="50"/>
        <source>Depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="51"/>
        <source>Along z; rounded to whole cells.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="53"/>
        <source>Mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="54"/>
        <source>Mass of the whole cloth (a tablecloth: ~125 g/m²).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="57"/>
        <source>Drop height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="58"/>
        <source>Height of the flat cloth when it is released.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="60"/>
        <source>Tilt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="61"/>
        <source>Initial tilt of the cloth about the x axis (0 = horizontal, as in the seed).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="71"/>
        <source>Spheres</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="74"/>
        <source>Sphere %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="75"/>
        <source>Sphere %1 centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="77"/>
        <source>Sphere %1 radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="80"/>
        <source>Sphere %1 colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="83"/>
        <source>Sphere friction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="84"/>
        <source>Coulomb friction of the cloth on the spheres: 0 lets the cloth slide off (the seed&apos;s frictionless spheres), higher keeps it draped.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="88"/>
        <source>Floor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="89"/>
        <source>Floor height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="92"/>
        <source>Floor size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="93"/>
        <source>Side of the square floor; the cloth falls off its edges.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="95"/>
        <source>Floor friction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="98"/>
        <source>Look</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="99"/>
        <source>Cloth texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="100"/>
        <source>Images (*.png *.jpg *.jpeg *.bmp)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="101"/>
        <source>Cloth tint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="103"/>
        <source>Floor colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="111"/>
        <source>Drop again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="114"/>
        <source>Puts the cloth back up, flat and at rest, and lets it fall again.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::Exporters</name>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="141"/>
        <source>no recording is open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="145"/>
        <source>%1: the recording has no frames to export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="149"/>
        <source>%1: the recording has no cloth to export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="153"/>
        <source>%1: too many frames for a PC2 file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="159"/>
        <source>%1: cannot create the folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="176"/>
        <location filename="../core/recording/Exporters.cpp" line="206"/>
        <location filename="../core/recording/Exporters.cpp" line="224"/>
        <source>%1: cannot write: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::Exporters::PendingFiles</name>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="29"/>
        <location filename="../core/recording/Exporters.cpp" line="39"/>
        <source>%1: cannot write: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="47"/>
        <source>%1: cannot move into place</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::FlagScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="14"/>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="23"/>
        <source>Flag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="18"/>
        <source>A flag on a pole in a gusty wind; hold Space to cut the wind (seed §5.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="24"/>
        <source>Columns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="25"/>
        <source>Particles along the flag&apos;s length; the rows follow from the height so that the cells are square (at most 256 per side).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="27"/>
        <source>Length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="28"/>
        <source>From the pole (hoist) to the free edge (fly).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="30"/>
        <source>Height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="31"/>
        <source>Along the pole; rounded to whole cells.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="33"/>
        <source>Mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="35"/>
        <source>Mass of the whole flag (flag fabric weighs about 130 g/m²).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="37"/>
        <source>Pinned points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="38"/>
        <source>Points of the pole edge tied to the pole, top and bottom included (the seed uses four).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="40"/>
        <source>Initial angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="42"/>
        <source>Angle of the still flag about the pole at the start, from the wind direction (a little breaks the symmetry).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="47"/>
        <source>Pole</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="48"/>
        <source>Pole height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="49"/>
        <source>The flag&apos;s top edge sits just below the pole&apos;s top.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="51"/>
        <source>Pole radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="55"/>
        <source>Look</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="56"/>
        <source>Texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="57"/>
        <source>Images (*.png *.jpg *.jpeg *.bmp)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="58"/>
        <source>Image on the flag: left edge at the pole, top edge at the top.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="59"/>
        <source>Tint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="60"/>
        <source>Multiplies the texture (the colour of the flag when there is none).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="62"/>
        <source>Pole colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="64"/>
        <source>Ground colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="72"/>
        <source>Cut wind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="75"/>
        <source>While held there is no wind and the flag drops; on release the wind comes back at once.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::FlagsScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="16"/>
        <source>Row of flags</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="20"/>
        <source>Five different flags on five poles in a gusty wind, each with its own gusts; W switches the wind (seed §5.1.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="26"/>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="27"/>
        <source>Flags</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="28"/>
        <source>How many poles stand in the row.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="29"/>
        <source>Columns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="30"/>
        <source>Particles along each flag&apos;s length; the rows follow from the height so that the cells are square (at most 256 per side).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="32"/>
        <source>Length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="33"/>
        <source>From the pole (hoist) to the free edge (fly).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="35"/>
        <source>Height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="36"/>
        <source>Along the pole; rounded to whole cells.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="38"/>
        <source>Mass of each flag</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="39"/>
        <source>Flag fabric weighs about 130 g/m².</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="41"/>
        <source>Pinned points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="42"/>
        <source>Points of each pole edge tied to the pole, top and bottom included.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="43"/>
        <source>Initial angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="45"/>
        <source>Angle of the still flags about their poles at the start, from the wind direction.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="50"/>
        <source>Poles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="51"/>
        <source>Pole height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="54"/>
        <source>Pole radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="57"/>
        <source>Pole spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="59"/>
        <source>Distance between neighbouring poles, along the wind; more than a flag&apos;s length keeps the flags apart.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="63"/>
        <source>Wind at start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="63"/>
        <source>Wind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="64"/>
        <source>Whether the wind blows from the start; &quot;toggle-wind&quot; (W) switches it. The seed starts calm and lets the user call the wind.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="67"/>
        <source>Look</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="69"/>
        <source>Flag %1 texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="71"/>
        <source>Images (*.png *.jpg *.jpeg *.bmp)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="72"/>
        <source>Image on the flag: left edge at the pole, top edge at the top.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="73"/>
        <source>Pole colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="75"/>
        <source>Ground colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="76"/>
        <source>The square the poles stand on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="83"/>
        <source>Wind on/off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="86"/>
        <source>Switches the wind on all the flags on and off.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::GravityForcePlugin</name>
    <message>
        <location filename="../plugins/forces/gravity/GravityForcePlugin.cpp" line="8"/>
        <location filename="../plugins/forces/gravity/GravityForcePlugin.cpp" line="17"/>
        <source>Gravity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/gravity/GravityForcePlugin.cpp" line="12"/>
        <source>Uniform gravitational acceleration, f = m g (seed §2.5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/gravity/GravityForcePlugin.cpp" line="17"/>
        <source>Acceleration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/gravity/GravityForcePlugin.cpp" line="19"/>
        <source>Gravitational acceleration; y is up (Earth: 0, -9.81, 0).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::RecordingCodec</name>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="57"/>
        <source>the META chunk is too short</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="61"/>
        <source>the frame rate %1 is not a positive number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="127"/>
        <source>the topology announces %1 cloths, more than its %2 bytes can hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="143"/>
        <source>cloth %1: %2 triangles do not fit in the topology chunk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="150"/>
        <source>cloth %1: a triangle refers to a vertex past its %2 vertices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="158"/>
        <source>cloth %1: %2 UVs do not fit in the topology chunk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="171"/>
        <source>the topology announces %1 bodies, more than it can hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="183"/>
        <source>the topology announces %1 props, more than it can hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="202"/>
        <source>the topology chunk ends early</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="208"/>
        <source>one frame would take %1 bytes, more than a chunk can hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="229"/>
        <source>%1 actions do not fit in their chunk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="238"/>
        <source>the actions chunk ends early</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="248"/>
        <source>the frame has %1 cloths, the recording %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="253"/>
        <source>cloth %1 has %2 coordinates in the frame, %3 expected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="258"/>
        <source>the frame has %1 bodies, the recording %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::RecordingReader</name>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="55"/>
        <source>cannot open: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="71"/>
        <source>cannot read: not a random-access device open for reading</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="81"/>
        <location filename="../core/recording/RecordingReader.cpp" line="98"/>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="122"/>
        <source>not a Telar recording (it does not start with TELARREC)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="125"/>
        <source>cut off inside the file header (%1 of %2 bytes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="128"/>
        <source>the file header is corrupted (checksum mismatch)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="130"/>
        <source>written in big-endian byte order; Telar recordings are little-endian</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="132"/>
        <source>unknown byte-order marker 0x%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="136"/>
        <source>recording format version %1.%2 is not supported (this Telar reads %3.x)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="141"/>
        <source>positions are stored as %1-byte floats; this Telar reads 4-byte floats</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="144"/>
        <source>invalid header size %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="156"/>
        <source>corrupted at byte %1 (%2): frames from #%3 on are ignored (%4 bytes, about %5 frames)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="171"/>
        <source>cut off at byte %1 inside a chunk header: %2 bytes ignored; the frames being written then are lost</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="179"/>
        <location filename="../core/recording/RecordingReader.cpp" line="247"/>
        <location filename="../core/recording/RecordingReader.cpp" line="279"/>
        <source>read error at byte %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="181"/>
        <source>chunk header checksum mismatch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="189"/>
        <source>chunk number %1 where %2 was expected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="194"/>
        <source>frames at byte %1 come before the topology</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="196"/>
        <source>a frame chunk of %1 bytes cannot hold %2 frames of %3 bytes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="211"/>
        <source>cut off at byte %1: the last frame chunk (byte %2) has %3 of its %4 frames complete; %5 frames lost, %6 bytes ignored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="221"/>
        <source>cut off at byte %1 inside the %2 chunk at byte %3: %4 bytes ignored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="257"/>
        <source>corrupted frame #%1 at byte %2 (in the frame chunk at byte %3): the %1 frames before it are kept, the rest (%4 bytes, about %5 frames) ignored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="274"/>
        <source>a %1 chunk of %2 bytes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="281"/>
        <source>%1 chunk checksum mismatch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="291"/>
        <source>the topology comes before the META chunk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="293"/>
        <source>a second topology chunk at byte %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="308"/>
        <source>%1: %2 bytes after the end of the recording are ignored</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="314"/>
        <source>%1: unknown chunk &apos;%2&apos; at byte %3 skipped (written by a newer Telar?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="323"/>
        <source>no META chunk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="323"/>
        <source>no topology chunk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="324"/>
        <source>%1; %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="329"/>
        <source>the recording was not finished (no end marker): its %1 frames are intact, later ones may be missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="334"/>
        <source>read error: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="358"/>
        <source>%1: no frame %2 (the recording has %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="370"/>
        <source>%1: frame %2 at byte %3 cannot be read or changed since the file was opened</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::RecordingWriter</name>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="44"/>
        <source>%1: cannot write: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="75"/>
        <location filename="../core/recording/RecordingWriter.cpp" line="100"/>
        <location filename="../core/recording/RecordingWriter.cpp" line="174"/>
        <source>cannot write the recording: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="111"/>
        <location filename="../core/recording/RecordingWriter.cpp" line="135"/>
        <location filename="../core/recording/RecordingWriter.cpp" line="157"/>
        <source>the recording is not open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="141"/>
        <source>frame %1 does not fit the recording: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="182"/>
        <source>%1: cannot move the finished recording into place</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::RunRecorder</name>
    <message>
        <location filename="../core/recording/RunRecorder.cpp" line="111"/>
        <source>%1: its scene description cannot be used: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::Runner</name>
    <message>
        <location filename="../core/runner/Runner.cpp" line="248"/>
        <source>no scene loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="366"/>
        <source>unknown action &quot;%1&quot; (scene &quot;%2&quot; has no actions)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="367"/>
        <source>unknown action &quot;%1&quot; (scene &quot;%2&quot; has: %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="378"/>
        <source>action &quot;%1&quot;: time %2 is not a time &gt;= 0 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="411"/>
        <location filename="../core/runner/Runner.cpp" line="496"/>
        <source>%1: no scene loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="420"/>
        <source>%1: unknown parameter of scene &quot;%2&quot; (known: %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="451"/>
        <source>%1: not true or false</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="457"/>
        <source>force.%1: force plugin &quot;%2&quot; is not loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="461"/>
        <source>%1: unknown parameter of force &quot;%2&quot; (known: %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="491"/>
        <source>%1: unknown setting (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="519"/>
        <source>%1: &quot;%2&quot; is not true or false</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::Runner::Impl</name>
    <message>
        <location filename="../core/runner/Runner.cpp" line="134"/>
        <source>scene.id: unknown scene &quot;%1&quot; (available: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="141"/>
        <source>scene &quot;%1&quot;: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="143"/>
        <source>scene &quot;%1&quot;: the plugin failed to build it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="146"/>
        <source>scene &quot;%1&quot;: the plugin built no world</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="155"/>
        <source>simulation.integrator: unknown integrator &quot;%1&quot; (one of %2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::SceneFile</name>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="42"/>
        <source>a list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="44"/>
        <source>an object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="48"/>
        <source>nothing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="55"/>
        <source>expected &apos;,&apos; or &apos;}&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="57"/>
        <source>expected &apos;:&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="59"/>
        <source>expected &apos;,&apos; or &apos;]&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="61"/>
        <source>expected &apos;,&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="63"/>
        <source>expected a value (number, string, true, false, null, [ or {)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="65"/>
        <source>unexpected end of file after a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="67"/>
        <source>invalid number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="69"/>
        <source>invalid escape sequence in a string</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="71"/>
        <source>invalid UTF-8 in a string</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="73"/>
        <source>unterminated string</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="75"/>
        <source>expected an object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="77"/>
        <source>nested too deeply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="79"/>
        <source>document too large</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="81"/>
        <source>unexpected text after the end of the document</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="386"/>
        <source>%1: file too large (%2 bytes; a scene file is at most %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="402"/>
        <source>%1: not a Telar scene file (the top level is not a JSON object)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="409"/>
        <source>%1: not a Telar scene file (no &quot;format&quot;: &quot;telar-scene&quot;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="410"/>
        <source>%1: format: %2 is not &quot;telar-scene&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="421"/>
        <source>%1: app: %2 is not a version string (ignored)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="432"/>
        <source>%1: scene.id: unknown scene &quot;%2&quot; (available: %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="460"/>
        <source>%1: is a folder, not a scene file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="464"/>
        <source>%1: cannot open: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="468"/>
        <source>%1: file too large (%2 bytes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="525"/>
        <location filename="../core/scene/SceneFile.cpp" line="530"/>
        <location filename="../core/scene/SceneFile.cpp" line="539"/>
        <source>%1: cannot write: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="531"/>
        <source>short write (disk full or file too large)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::SceneFile::Reader</name>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="118"/>
        <source>%1: %2: unknown key (kept, not used)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="126"/>
        <source>missing (expected a string)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="130"/>
        <source>%1 is not a string</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="139"/>
        <location filename="../core/scene/SceneFile.cpp" line="195"/>
        <location filename="../core/scene/SceneFile.cpp" line="230"/>
        <location filename="../core/scene/SceneFile.cpp" line="260"/>
        <location filename="../core/scene/SceneFile.cpp" line="283"/>
        <source>%1 is not an object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="146"/>
        <source>%1 is not a list of 3 numbers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="150"/>
        <location filename="../core/scene/SceneFile.cpp" line="270"/>
        <location filename="../core/scene/SceneFile.cpp" line="296"/>
        <source>%1 is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="153"/>
        <source>not a finite number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="168"/>
        <source>missing (expected e.g. &quot;%1.%2&quot;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="170"/>
        <source>%1 is not a version</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="174"/>
        <source>&quot;%1&quot; is not a version like &quot;%2.%3&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="179"/>
        <source>written by a newer Telar (scene format %1; this build reads format %2.x): update Telar to open it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="185"/>
        <source>&quot;%1&quot; is not a known scene format version</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="192"/>
        <source>missing (expected {&quot;id&quot;: ..., &quot;values&quot;: {...}})</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="225"/>
        <source>%1 is not a list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="242"/>
        <source>%1 is not true or false</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::StripsScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="27"/>
        <source>Strips in the wind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="31"/>
        <source>Strips with icons hang from poles above a white floor with nothing beneath; press R to let the next ones go and watch the wind carry them over the edge (seed §5.5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="48"/>
        <source>Strips</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="48"/>
        <source>Mass per strip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="50"/>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="51"/>
        <source>Poles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="52"/>
        <source>Horizontal poles, one behind the other, each a little higher.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="53"/>
        <source>Strips per pole</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="54"/>
        <source>Pole length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="56"/>
        <source>Height of the front pole</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="59"/>
        <source>Rise per pole</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="60"/>
        <source>Each pole further back hangs this much higher, so that every strip is in view.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="63"/>
        <source>Spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="64"/>
        <source>Distance between neighbouring poles, front to back.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="66"/>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="95"/>
        <source>Colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="69"/>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="111"/>
        <source>Release</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="70"/>
        <source>Strips per press</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="70"/>
        <source>strips</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="71"/>
        <source>How many strips each press of Release lets go.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="72"/>
        <source>Order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="73"/>
        <source>Shuffled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="74"/>
        <source>Front pole first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="75"/>
        <source>Left to right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="76"/>
        <source>Which strips go first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="77"/>
        <source>Shuffle seed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="78"/>
        <source>The same seed gives the same shuffled order.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="80"/>
        <source>Floor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="81"/>
        <source>Width (x)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="82"/>
        <source>The floor is a finite rectangle: past its edges there is nothing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="84"/>
        <source>Downwind shift</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="86"/>
        <source>x of the floor&apos;s centre: the strips drift downwind (+x) as they fall.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="88"/>
        <source>Depth (z)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="90"/>
        <source>Friction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="91"/>
        <source>Coulomb coefficient: the wind must beat it to drag the strips across (seed §5.5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="98"/>
        <source>Look</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="99"/>
        <source>Strip tint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="100"/>
        <source>Multiplies the strips&apos; icon textures.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="101"/>
        <source>Sky, top</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="103"/>
        <source>Sky, bottom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="104"/>
        <source>The void under the floor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="112"/>
        <source>Let the next strips go.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="113"/>
        <source>Release all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="114"/>
        <source>Let every strip still hanging go.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="157"/>
        <source>scene: %1 poles × %2 strips × %3×%4 particles is %5 particles, above the maximum %6</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="171"/>
        <source>scene.clothWidth: %1 strips %2 m wide do not fit side by side on a %3 m pole</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::TheatreScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="33"/>
        <source>Theatre curtain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="37"/>
        <source>A gathered velvet stage curtain in two halves: press O to open it and C to close it (seed §5.4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="52"/>
        <source>Curtain (each half)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="52"/>
        <source>Mass of each half</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="54"/>
        <source>Stage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="55"/>
        <source>Rail height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="56"/>
        <source>Height of the curtain rail above the stage floor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="58"/>
        <source>Gather when closed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="59"/>
        <source>Pin spacing over the cloth&apos;s rest spacing when the curtain is closed: below 1 the cloth hangs in folds (seed §5.4: &quot;a una distancia menor que la que les correspondería si la tela estuviese estirada&quot;).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="63"/>
        <source>Gather when open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="64"/>
        <source>Pin spacing over the rest spacing when the curtain is fully open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="66"/>
        <source>Pin speed v</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="67"/>
        <source>Speed of the second pin; the others move at 0, v, 2v, 4v and 8v from the outer edge inwards (seed §5.4).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="71"/>
        <source>Centre overlap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="72"/>
        <source>How far each closed half reaches past the centre line; the halves hang one behind the other.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="75"/>
        <source>Floor friction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="76"/>
        <source>Coulomb coefficient of the stage floor for the hem.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="79"/>
        <source>Look</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="80"/>
        <source>Curtain texture</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="82"/>
        <source>Images (*.png *.jpg *.jpeg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="83"/>
        <source>Image over each half; empty for a plain colour.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="84"/>
        <source>Curtain colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="85"/>
        <source>Tint over the texture, or the colour when there is no texture (e.g. #8b0a1a).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="88"/>
        <source>Proscenium colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="90"/>
        <source>Trim colour</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="98"/>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="99"/>
        <source>Draw both halves apart, towards the wings.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="100"/>
        <source>Close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="101"/>
        <source>Draw both halves together.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="102"/>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="103"/>
        <source>Stop the curtain where it is.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="137"/>
        <source>scene.railHeight: each half (%1 m tall) does not fit under a rail %2 m high</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::WindForcePlugin</name>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="8"/>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="20"/>
        <source>Wind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="12"/>
        <source>Gusty wind acting through the cloth&apos;s normals, the seed&apos;s FuerzaViento (§3.7.2, §5.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="21"/>
        <source>Air</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="22"/>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="48"/>
        <source>Gusts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="23"/>
        <source>Velocity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="25"/>
        <source>Full wind velocity once ramped up (6 m/s is a moderate breeze).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="27"/>
        <source>Ramp-up time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="29"/>
        <source>Time for the wind to grow smoothly from calm to full speed (seed §5.1: &quot;un viento gradual&quot;); 0 = at once.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="33"/>
        <source>Turbulence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="34"/>
        <source>Relative amplitude of the slow, smooth wobble of wind speed and direction.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="37"/>
        <source>Pressure coefficient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="39"/>
        <source>c_n in f = A c_n |w·n| (w·n) n: about ½ ρ_air C_d (0.6 for air).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="42"/>
        <source>Skin friction coefficient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="44"/>
        <source>c_t of the friction of the wind sliding along the cloth: pulls a flag taut downwind.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="49"/>
        <source>Random lulls now and then, different for every cloth (seed §5.1, §5.1.2: &quot;viento racheado&quot;).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="52"/>
        <source>Mean interval</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="53"/>
        <source>Average time between two lulls.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="56"/>
        <source>Lull duration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="57"/>
        <source>Average length of a lull.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="59"/>
        <source>Lull strength</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="60"/>
        <source>Fraction of the wind left at the bottom of a lull (0 = calm).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::cli</name>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="124"/>
        <source>recording: %1 (%2 bytes, format %3.%4, written by Telar %5)
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="129"/>
        <location filename="../app/cli/RecordingCommands.cpp" line="141"/>
        <source>?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="135"/>
        <source>integrator %1, %2 substeps, seed %3, %4 forces; </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="140"/>
        <source>scene: %1 (%2description: %3 bytes)
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="143"/>
        <source>frames: %1 at %2 fps, %3 s (t = %4 to %5 s), %6 bytes each; dt %7 s
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="149"/>
        <source>cloths: %1
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="153"/>
        <source>, texture %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="155"/>
        <source>  %1: %2x%3 grid, %4 vertices, %5 triangles%6
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="166"/>
        <source>bodies: %1%2
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="169"/>
        <source>actions: %1
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="172"/>
        <source> (off)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="173"/>
        <source>damage: %1
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="174"/>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="178"/>
        <source>warning: %1
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="70"/>
        <source> (%1 plugin file(s) failed to load: see telar-cli plugins)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="172"/>
        <source>unknown plugin &quot;%1&quot; (scenes: %2; forces: %3)%4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="269"/>
        <source>&quot;%1&quot; is neither a scene id (available: %2) nor a scene file%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="287"/>
        <source>--action %1: expected T:ID or T:ID:on|off (e.g. 2.5:cut-wind)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="290"/>
        <source>--action %1: &quot;%2&quot; is not a time in seconds &gt;= 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="298"/>
        <source>--action %1: &quot;%2&quot; is not on or off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="396"/>
        <source>--set %1: expected KEY=VALUE (e.g. scene.gridWidth=32, force.0.strength=2, simulation.dt=0.001)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::clothparams</name>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="31"/>
        <source>Grid width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="32"/>
        <location filename="../core/plugin/ClothParams.cpp" line="34"/>
        <source>particles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="32"/>
        <source>Particles along the cloth&apos;s width.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="33"/>
        <source>Grid height</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="35"/>
        <source>Particles along the cloth&apos;s height. Cells are square: the height is width · (grid height − 1) / (grid width − 1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="37"/>
        <source>Width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="38"/>
        <source>Rest width of the cloth.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="40"/>
        <source>Total mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="42"/>
        <source>Mass of the cloth, spread evenly over its particles.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="44"/>
        <source>Springs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="56"/>
        <source>%1 stiffness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="58"/>
        <source>Hooke constant k of the %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="60"/>
        <source>%1 damping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../core/plugin/ClothParams.cpp" line="62"/>
        <source>Damping along the spring axis of the %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop</name>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="58"/>
        <source>Scene plugin &apos;%1&apos; is not installed: showing the look stored in the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="68"/>
        <source>The scene &apos;%1&apos; could not be rebuilt (%2): showing the look stored in the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="77"/>
        <source>The installed &apos;%1&apos; plugin builds a different mesh: showing the look stored in the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="147"/>
        <source>cannot resume: the scene now has %1 cloth(s), the recording %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="164"/>
        <source>cannot resume: cloth %1 now has %2 particles, the recording %3 (a mesh-size parameter changed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="193"/>
        <source>Resumed with a rebuilt scene: state copied from the frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="194"/>
        <source>The recording does not re-run to this frame (it had live edits): velocities estimated from the frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="32"/>
        <source>Integrator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="32"/>
        <location filename="../app/desktop/SimulationSchema.cpp" line="36"/>
        <location filename="../app/desktop/SimulationSchema.cpp" line="42"/>
        <location filename="../app/desktop/SimulationSchema.cpp" line="44"/>
        <source>Solver</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="34"/>
        <source>How each step advances positions and velocities (seed §3.7.1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="36"/>
        <source>Time step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="37"/>
        <source>s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="38"/>
        <source>Simulated time per step; scene logic runs once per step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="42"/>
        <source>Substeps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="43"/>
        <source>Physics steps per time step (h = dt / substeps)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="44"/>
        <source>Random seed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/SimulationSchema.cpp" line="45"/>
        <source>Seeds the random parts of forces (gusts); the same seed gives the same run</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::CommandLine</name>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="15"/>
        <source>usage: telar [FILE] [--scene ID] [--grab PNG [--after SECONDS]] [--size WxH]
             [--set KEY=VALUE]... [--paused] [--measure SECONDS]
  FILE              a .telar scene file to open
  --scene ID        start a new scene of this type (default: flag)
  --grab PNG        simulate, save a capture of the viewport to PNG and quit
  --after SECONDS   simulated time of the capture (exact, not wall-clock; default 0)
  --size WxH        viewport size of the capture / window size, e.g. 1280x720
  --set KEY=VALUE   set a parameter first, e.g. --set scene.gridWidth=64
  --paused          do not start playing
  --measure SECONDS play for SECONDS, print frame and step rates as JSON, quit
  --hide-cloths     with --grab: leave the cloths out (to measure their coverage)
  --play REC        show a recording (.telarrec); with --grab, capture it
  --at SECONDS      with --play: the recording&apos;s time to show (default: start)
  --export REC --format png|mp4|obj-pc2 -o OUT
                    export a recording (png: a new folder of frames) and quit
exit codes: 0 done, 1 could not render or write, 2 bad input,
            3 the simulation became unhealthy
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="44"/>
        <source>%1 needs a value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="52"/>
        <source>%1: &apos;%2&apos; is not a number of seconds &gt;= 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="71"/>
        <source>--scene: empty scene id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="77"/>
        <source>--grab: empty file name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="89"/>
        <location filename="../app/desktop/CommandLine.cpp" line="108"/>
        <source>%1: empty file name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="102"/>
        <source>--format: &apos;%1&apos; is not png, mp4 or obj-pc2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="116"/>
        <source>--measure: needs a duration &gt; 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="125"/>
        <source>--size: &apos;%1&apos; is not WxH with 16..8192 pixels each (e.g. 1280x720)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="132"/>
        <source>--set: &apos;%1&apos; is not KEY=VALUE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="135"/>
        <source>unknown option &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="138"/>
        <source>more than one file given (&apos;%1&apos; and &apos;%2&apos;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="143"/>
        <source>give either a FILE or --scene, not both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="145"/>
        <source>--at only makes sense with --play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="147"/>
        <source>--export needs --format png|mp4|obj-pc2 and -o OUT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="149"/>
        <source>--format and -o only make sense with --export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="151"/>
        <source>give either --play REC or a scene, not both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="153"/>
        <source>--after only makes sense with --grab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="155"/>
        <source>--hide-cloths only makes sense with --grab</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="157"/>
        <source>--grab and --measure cannot be combined</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::DiagnosticsDock</name>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="80"/>
        <source>Diagnostics</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="81"/>
        <source>Kinetic energy (J)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="82"/>
        <source>Largest strain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="83"/>
        <source>Steps per second</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="85"/>
        <source>simulated time (s)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::Document</name>
    <message>
        <location filename="../app/desktop/Document.cpp" line="52"/>
        <source>Untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="53"/>
        <source>Untitled %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="174"/>
        <location filename="../app/desktop/Document.cpp" line="184"/>
        <source>%1: no such parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="242"/>
        <source>Enabled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="244"/>
        <source>Change %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="264"/>
        <source>Add %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="273"/>
        <source>Remove %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="283"/>
        <source>Move %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="290"/>
        <source>Store camera</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::ExportDialog</name>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="27"/>
        <location filename="../app/desktop/ExportDialog.cpp" line="106"/>
        <source>Export Recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="31"/>
        <source>OBJ + PC2 point cache (Blender, Maya, 3ds Max)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="33"/>
        <source>PNG image sequence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="34"/>
        <source>MP4 video (ffmpeg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="35"/>
        <source>Format:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="39"/>
        <source>Browse…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="42"/>
        <source>Output:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="52"/>
        <source>Image size:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="57"/>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="67"/>
        <source>Export Video</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="68"/>
        <source>MP4 video (*.mp4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="69"/>
        <source>Export to Folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="90"/>
        <source>One OBJ (the mesh at frame 0) and one PC2 (every frame) per cloth, into the output folder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="93"/>
        <source>One PNG per frame into a new folder (created at the end).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="95"/>
        <source>ffmpeg is not installed: MP4 export is not available. Export a PNG sequence instead.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="98"/>
        <source>H.264 video at the recording&apos;s frame rate, encoded by ffmpeg.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="119"/>
        <source>choose where to export to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="122"/>
        <source>Exporting %1…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="123"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::FileEditor</name>
    <message>
        <location filename="../app/desktop/FileEditor.cpp" line="17"/>
        <source>No file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/FileEditor.cpp" line="19"/>
        <source>…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/FileEditor.cpp" line="20"/>
        <source>Choose a file</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::ForceListWidget</name>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="25"/>
        <source>Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="29"/>
        <source>Add a force from any loaded force plugin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="42"/>
        <source>No force plugins loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="46"/>
        <source>Remove the selected force</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="49"/>
        <source>Move the selected force up (forces are summed; order matters only for display and files)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="52"/>
        <source>Move the selected force down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="63"/>
        <source>Forces acting on the scene; untick one to switch it off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="119"/>
        <source>%1 (not loaded)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="122"/>
        <source>The plugin of this force is not loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="142"/>
        <source>Add a force with the Add button.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::MainWindow</name>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="106"/>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="121"/>
        <source>&amp;Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="106"/>
        <location filename="../app/desktop/MainWindow.cpp" line="166"/>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="121"/>
        <source>&amp;Play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="140"/>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="147"/>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="150"/>
        <source>Save &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="152"/>
        <source>&amp;Revert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="154"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="157"/>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="161"/>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="163"/>
        <source>Ctrl+Y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="168"/>
        <source>Ctrl+Space</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="170"/>
        <source>Play or pause the simulation (F5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="172"/>
        <source>S&amp;tep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="174"/>
        <source>Pause and advance by one time step (F6)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="179"/>
        <source>&amp;Reset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="179"/>
        <source>Ctrl+R</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="181"/>
        <source>Restart the scene from time 0 with the current parameters (Ctrl+R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="187"/>
        <source>Reset &amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="188"/>
        <source>Ctrl+0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="189"/>
        <source>Back to the scene&apos;s camera (Ctrl+0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="191"/>
        <source>&amp;Store Camera in Scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="193"/>
        <source>Save the current view with the scene as its starting camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="195"/>
        <source>&amp;Plugins…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="197"/>
        <source>&amp;About Telar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="202"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="203"/>
        <source>&amp;New from Template</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="215"/>
        <source>No scene plugins loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="217"/>
        <source>Open &amp;Recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="226"/>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="230"/>
        <source>&amp;Simulation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="235"/>
        <source>S&amp;cene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="238"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="245"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="249"/>
        <source>Main</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="261"/>
        <source>Scene Actions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="268"/>
        <location filename="../app/desktop/MainWindow.cpp" line="494"/>
        <location filename="../app/desktop/MainWindow.cpp" line="502"/>
        <source>Scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="276"/>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="133"/>
        <source>Forces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="282"/>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="130"/>
        <source>Simulation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="322"/>
        <source>Simulated time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="323"/>
        <source>Frames drawn per second</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="324"/>
        <source>Simulation steps per second</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="325"/>
        <source>Particles simulated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="337"/>
        <source>New Scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="349"/>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="363"/>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="366"/>
        <location filename="../app/desktop/MainWindow.cpp" line="383"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="378"/>
        <source>Save As</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="392"/>
        <location filename="../app/desktop/MainWindow.cpp" line="434"/>
        <source>Revert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="414"/>
        <source>Unsaved Changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="415"/>
        <source>%1 has unsaved changes. Save them first?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="423"/>
        <source>Open Scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="430"/>
        <source>Save Scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="435"/>
        <source>Discard every change since %1 was last saved?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="470"/>
        <source>No recent files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="473"/>
        <source>&amp;Clear List</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="494"/>
        <source>Scene: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="587"/>
        <source>This scene has no actions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="640"/>
        <source>⚠ Simulation stopped: %1 — change a parameter or Reset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="650"/>
        <source>t = %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="651"/>
        <source>%1 fps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="652"/>
        <source>%1 steps/s</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/MainWindow.cpp" line="654"/>
        <source>%n particle(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="658"/>
        <source>%1[*] — Telar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="698"/>
        <source>About Telar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="699"/>
        <source>&lt;h3&gt;Telar %1&lt;/h3&gt;&lt;p&gt;Author and simulate cloth scenes: flags, curtains, strips and cloth dropped on spheres, as mass-spring systems (Provot 1995; Baraff &amp;amp; Witkin 1998).&lt;/p&gt;&lt;p&gt;Built with Qt %2 and Qt 3D.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="44"/>
        <source>Open Rec&amp;ording…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="46"/>
        <source>Ctrl+Shift+O</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="48"/>
        <source>Save Recording &amp;As…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="51"/>
        <source>&amp;Export Recording…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="54"/>
        <source>&amp;Record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="56"/>
        <source>Ctrl+Shift+R</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::ParamEditor</name>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="49"/>
        <source>Range: %1 to %2%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="52"/>
        <source>Unit: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="54"/>
        <source>Applies to the running simulation at once.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="55"/>
        <source>Changing it restarts the scene.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::ParamForm</name>
    <message>
        <location filename="../app/desktop/ParamForm.cpp" line="18"/>
        <source>General</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamForm.cpp" line="42"/>
        <source>No parameters.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::PlaybackController</name>
    <message>
        <location filename="../app/desktop/PlaybackController.cpp" line="29"/>
        <source>%1: the recording has no frames</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::PluginsDialog</name>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="14"/>
        <source>Plugins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="19"/>
        <source>Plugin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="19"/>
        <source>Id</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="19"/>
        <source>Version</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="19"/>
        <source>File / reason</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="23"/>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="32"/>
        <source>Scenes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="33"/>
        <source>Forces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="35"/>
        <source>Failed (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="48"/>
        <source>Searched: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::RecordingSession</name>
    <message>
        <location filename="../app/desktop/RecordingSession.cpp" line="29"/>
        <source>cannot create a temporary folder for the recording: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingSession.cpp" line="102"/>
        <source>there is no finished recording to save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingSession.cpp" line="110"/>
        <source>cannot write &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingSession.cpp" line="116"/>
        <source>cannot rename &apos;%1&apos; to &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::desktop::TimelineDock</name>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="89"/>
        <source>Save Recording As</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="94"/>
        <source>Open Recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="98"/>
        <source>Recording Stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="99"/>
        <source>Save the recording now? (It can also be saved later with File ▸ Save Recording As.)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="150"/>
        <source>Timeline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="151"/>
        <location filename="../app/desktop/TimelineDock.cpp" line="177"/>
        <source>Record</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="152"/>
        <source>Record the simulation to a temporary recording; stop to keep it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="153"/>
        <source>Play or pause (the recording when one is shown, else the simulation)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="154"/>
        <source>Scrub through the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="155"/>
        <source>Speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="156"/>
        <source>Playback speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="157"/>
        <source>Loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="158"/>
        <source>Start again at the end of the recording</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="159"/>
        <source>Resume Here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="160"/>
        <source>Resume the simulation from this frame with the current parameters (and record the new run)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="162"/>
        <source>Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="163"/>
        <source>Back to the live simulation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="173"/>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="173"/>
        <source>Play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="177"/>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="194"/>
        <location filename="../app/desktop/TimelineDock.cpp" line="203"/>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="195"/>
        <source>frame %1 / %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/TimelineDock.cpp" line="205"/>
        <source>● %n frame(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="206"/>
        <source>live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="214"/>
        <source>Cannot record: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="218"/>
        <source>Recording…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="227"/>
        <source>The recording failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/TimelineDock.cpp" line="233"/>
        <source>Recorded %n frame(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="248"/>
        <source>Cannot open the recording: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="270"/>
        <source>There is no recording to save: record one first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="292"/>
        <source>cannot write &apos;%1&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="298"/>
        <source>Cannot save the recording: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="301"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="323"/>
        <source>Cannot resume from frame %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="328"/>
        <source>Resumed from frame %1 (t = %2 s)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>telar::scenes</name>
    <message>
        <location filename="../plugins/scenes/common/SpringSchema.h" line="29"/>
        <source>Springs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/common/SpringSchema.h" line="38"/>
        <source>Structural</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/common/SpringSchema.h" line="39"/>
        <source>Springs to the four neighbours: resist stretching and compression (seed §2.1, §2.2, §3.2.1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/common/SpringSchema.h" line="43"/>
        <source>Bend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/common/SpringSchema.h" line="44"/>
        <source>Springs two particles apart: resist folding; stiffer = stiffer fabric (seed §2.3, §3.2.2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/common/SpringSchema.h" line="47"/>
        <source>Shear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/common/SpringSchema.h" line="48"/>
        <source>Diagonal springs: resist trellising, the cells turning into rhombi (seed §2.4, §3.2.3).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/common/SpringSchema.h" line="55"/>
        <source> stiffness</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/common/SpringSchema.h" line="58"/>
        <source>Per spring: a finer grid needs stiffer springs for the same fabric, and a smaller time step.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/common/SpringSchema.h" line="64"/>
        <source> damping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../plugins/scenes/common/SpringSchema.h" line="66"/>
        <source>Damping along the spring axis: takes out vibration.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
