<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="en_US">
<context>
    <name>Application</name>
    <message>
        <location filename="../app/desktop/Application.cpp" line="37" />
        <source>Cannot open '%1':
%2

An empty scene is open instead.</source>
        <translation>Cannot open '%1':
%2

An empty scene is open instead.</translation>
    </message>
    <message>
        <location filename="../app/desktop/Application.cpp" line="219" />
        <source>Open</source>
        <translation>Open</translation>
    </message>
</context>
<context>
    <name>ClothParams</name>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="54" />
        <source>Areal density</source>
        <translation>Areal density</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="55" />
        <source>Tensile stiffness, warp</source>
        <translation>Tensile stiffness, warp</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="56" />
        <source>Tensile stiffness, weft</source>
        <translation>Tensile stiffness, weft</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="57" />
        <source>Shear rigidity</source>
        <translation>Shear rigidity</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="58" />
        <source>Bending rigidity, warp</source>
        <translation>Bending rigidity, warp</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="59" />
        <source>Bending rigidity, weft</source>
        <translation>Bending rigidity, weft</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="60" />
        <source>Damping time</source>
        <translation>Damping time</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="61" />
        <source>Thickness</source>
        <translation>Thickness</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="65" />
        <source>Mass per area of the fabric (its weight, g/m²).</source>
        <translation>Mass per area of the fabric (its weight, g/m²).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="66" />
        <source>Tension per unit width per unit strain along the warp (the cloth's width, u).</source>
        <translation>Tension per unit width per unit strain along the warp (the cloth's width, u).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="68" />
        <source>Tension per unit width per unit strain along the weft (the cloth's height, v).</source>
        <translation>Tension per unit width per unit strain along the weft (the cloth's height, v).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="70" />
        <source>In-plane shear force per unit width per radian.</source>
        <translation>In-plane shear force per unit width per radian.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="71" />
        <source>Moment per unit width per unit curvature for bending along the warp (KES-F B-1, FAST B-1).</source>
        <translation>Moment per unit width per unit curvature for bending along the warp (KES-F B-1, FAST B-1).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="73" />
        <source>Moment per unit width per unit curvature for bending along the weft (KES-F B-2, FAST B-2).</source>
        <translation>Moment per unit width per unit curvature for bending along the weft (KES-F B-2, FAST B-2).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="75" />
        <source>Stiffness-proportional damping: each spring's damping is this time × its stiffness.</source>
        <translation>Stiffness-proportional damping: each spring's damping is this time × its stiffness.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="77" />
        <source>Thickness of the fabric (for contact).</source>
        <translation>Thickness of the fabric (for contact).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="207" />
        <source>Structural</source>
        <translation>Structural</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="208" />
        <source>Bend</source>
        <translation>Bend</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="209" />
        <source>Shear</source>
        <translation>Shear</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="211" />
        <source>springs to the four neighbours: stretching (seed §3.2.1)</source>
        <translation>springs to the four neighbours: stretching (seed §3.2.1)</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="213" />
        <source>springs two particles apart: bending (seed §3.2.2)</source>
        <translation>springs two particles apart: bending (seed §3.2.2)</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="214" />
        <source>diagonal springs: trellising (seed §3.2.3)</source>
        <translation>diagonal springs: trellising (seed §3.2.3)</translation>
    </message>
</context>
<context>
    <name>Language</name>
    <message>
        <location filename="../app/desktop/Language.cpp" line="118" />
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <location filename="../app/desktop/Language.cpp" line="125" />
        <source>&amp;System</source>
        <translation>&amp;System</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="58" />
        <source>Telar scenes (*.telar);;All files (*)</source>
        <translation>Telar scenes (*.telar);;All files (*)</translation>
    </message>
</context>
<context>
    <name>PluginRegistry</name>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="94" />
        <source>file does not exist</source>
        <translation>file does not exist</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="99" />
        <source>not a Qt plugin (no plugin metadata): %1</source>
        <translation>not a Qt plugin (no plugin metadata): %1</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="110" />
        <source>wrong interface IID "%1" (expected "%2" or "%3")</source>
        <translation>wrong interface IID "%1" (expected "%2" or "%3")</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="118" />
        <source>no "MetaData" object in the plugin metadata</source>
        <translation>no "MetaData" object in the plugin metadata</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="142" />
        <source>metadata has no "id" string</source>
        <translation>metadata has no "id" string</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="144" />
        <source>plugin '%1': metadata "kind" is "%2" but its interface is a %3 plugin</source>
        <translation>plugin '%1': metadata "kind" is "%2" but its interface is a %3 plugin</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="153" />
        <source>plugin '%1': metadata has no numeric "apiVersion" (this build loads %2)</source>
        <translation>plugin '%1': metadata has no numeric "apiVersion" (this build loads %2)</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="160" />
        <source>plugin '%1': wrong API version %2 (this build loads apiVersion %3%4)</source>
        <translation>plugin '%1': wrong API version %2 (this build loads apiVersion %3%4)</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="165" />
        <source>; the plugin needs a newer Telar</source>
        <translation>; the plugin needs a newer Telar</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="167" />
        <source>; rebuild the plugin against this SDK</source>
        <translation>; rebuild the plugin against this SDK</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="170" />
        <source>duplicate %1 plugin id '%2' (already loaded from %3)</source>
        <translation>duplicate %1 plugin id '%2' (already loaded from %3)</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="178" />
        <source>plugin '%1': cannot load: %2</source>
        <translation>plugin '%1': cannot load: %2</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="182" />
        <source>plugin '%1': no instance: %2</source>
        <translation>plugin '%1': no instance: %2</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="192" />
        <source>plugin '%1': declares %2 but does not implement it (missing Q_INTERFACES?)</source>
        <translation>plugin '%1': declares %2 but does not implement it (missing Q_INTERFACES?)</translation>
    </message>
</context>
<context>
    <name>SimulationSchema</name>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="89" />
        <source>Explicit Euler</source>
        <translation>Explicit Euler</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="91" />
        <source>Semi-implicit Euler</source>
        <translation>Semi-implicit Euler</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="93" />
        <source>Velocity Verlet</source>
        <translation>Velocity Verlet</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="95" />
        <source>Runge–Kutta 4</source>
        <translation>Runge–Kutta 4</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="97" />
        <source>Implicit Euler (Baraff–Witkin)</source>
        <translation>Implicit Euler (Baraff–Witkin)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="99" />
        <source>XPBD (position based)</source>
        <translation>XPBD (position based)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="105" />
        <source>Solver</source>
        <translation>Solver</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="106" />
        <source>Health</source>
        <translation>Health</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="107" />
        <source>Cloth contact</source>
        <translation>Cloth contact</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="111" />
        <source>Integrator</source>
        <translation>Integrator</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="112" />
        <source>How each step advances positions and velocities (seed §3.7.1)</source>
        <translation>How each step advances positions and velocities (seed §3.7.1)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="115" />
        <source>Time step</source>
        <translation>Time step</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="116" />
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="117" />
        <source>Simulated time per step; scene logic runs once per step</source>
        <translation>Simulated time per step; scene logic runs once per step</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="122" />
        <source>Substeps</source>
        <translation>Substeps</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="123" />
        <source>Physics steps per time step (h = dt / substeps)</source>
        <translation>Physics steps per time step (h = dt / substeps)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="126" />
        <source>Random seed</source>
        <translation>Random seed</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="127" />
        <source>Seeds the random parts of forces (gusts); the same seed gives the same run</source>
        <translation>Seeds the random parts of forces (gusts); the same seed gives the same run</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="133" />
        <source>Solver substeps</source>
        <translation>Solver substeps</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="134" />
        <source>XPBD only: substeps per physics step (Macklin et al. 2019); more substeps make the cloth stiffer and the step slower</source>
        <translation>XPBD only: substeps per physics step (Macklin et al. 2019); more substeps make the cloth stiffer and the step slower</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="138" />
        <source>Solver iterations</source>
        <translation>Solver iterations</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="139" />
        <source>XPBD: constraint sweeps per substep (0 = 1); implicit Euler: the most conjugate-gradient iterations per step (0 = 200)</source>
        <translation>XPBD: constraint sweeps per substep (0 = 1); implicit Euler: the most conjugate-gradient iterations per step (0 = 200)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="144" />
        <source>Long-range attachments</source>
        <translation>Long-range attachments</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="145" />
        <source>XPBD only: each particle stays within reach of the pins, so a hanging cloth does not stretch under its weight (Kim et al. 2012)</source>
        <translation>XPBD only: each particle stays within reach of the pins, so a hanging cloth does not stretch under its weight (Kim et al. 2012)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="150" />
        <source>Coarse stretch limits</source>
        <translation>Coarse stretch limits</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="151" />
        <source>XPBD only: a cloth without pins may not stretch over long distances either, so it does not tear where it lands on an obstacle (docs/solvers.md)</source>
        <translation>XPBD only: a cloth without pins may not stretch over long distances either, so it does not tear where it lands on an obstacle (docs/solvers.md)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="157" />
        <source>Strain limit</source>
        <translation>Strain limit</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="158" />
        <source>Every integrator: after each step, structural springs are shortened to at most (1 + limit) × their rest length (Provot 1995); 0 = off</source>
        <translation>Every integrator: after each step, structural springs are shortened to at most (1 + limit) × their rest length (Provot 1995); 0 = off</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="165" />
        <source>Self collision</source>
        <translation>Self collision</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="166" />
        <source>Every integrator: each cloth is kept its thickness away from its own surface, so that a fold does not pass through itself. Experimental: slower (several times at 16,000 particles), and a cloth piled on itself can over-stretch (docs/solvers.md)</source>
        <translation>Every integrator: each cloth is kept its thickness away from its own surface, so that a fold does not pass through itself. Experimental: slower (several times at 16,000 particles), and a cloth piled on itself can over-stretch (docs/solvers.md)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="174" />
        <source>Every integrator: cloths are kept apart by their thicknesses (the mean of the two), so that one lies on another instead of passing through. Experimental: slower, see docs/solvers.md</source>
        <translation>Every integrator: cloths are kept apart by their thicknesses (the mean of the two), so that one lies on another instead of passing through. Experimental: slower, see docs/solvers.md</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="173" />
        <source>Cloth on cloth</source>
        <translation>Cloth on cloth</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="181" />
        <source>Strain warning</source>
        <translation>Strain warning</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="182" />
        <source>Above this largest spring strain (0.5 = stretched to 150 %) the status bar, the run summary and the recording's info warn that the cloth is over-stretched; the simulation goes on</source>
        <translation>Above this largest spring strain (0.5 = stretched to 150 %) the status bar, the run summary and the recording's info warn that the cloth is over-stretched; the simulation goes on</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="190" />
        <source>Unhealthy strain</source>
        <translation>Unhealthy strain</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="191" />
        <source>At this largest spring strain (9 = ten times the rest length) the simulation stops as unhealthy</source>
        <translation>At this largest spring strain (9 = ten times the rest length) the simulation stops as unhealthy</translation>
    </message>
</context>
<context>
    <name>TimelineDock</name>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="44" />
        <source>Telar recordings (*.telarrec);;All files (*)</source>
        <translation>Telar recordings (*.telarrec);;All files (*)</translation>
    </message>
</context>
<context>
    <name>telar</name>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="39" />
        <source>the scene has no forces</source>
        <translation>the scene has no forces</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="40" />
        <source>the scene has %1: %2</source>
        <translation>the scene has %1: %2</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="47" />
        <source>%1: expected force.&lt;index&gt;.&lt;key&gt; (%2)</source>
        <translation>%1: expected force.&lt;index&gt;.&lt;key&gt; (%2)</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="31" />
        <source>%1: scene "%2" is not loaded</source>
        <translation>%1: scene "%2" is not loaded</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="35" />
        <source>%1: unknown parameter of scene "%2" (known: %3)</source>
        <translation>%1: unknown parameter of scene "%2" (known: %3)</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="54" />
        <source>force.%1: no such force (%2)</source>
        <translation>force.%1: no such force (%2)</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="59" />
        <source>%1: not true or false</source>
        <translation>%1: not true or false</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="65" />
        <source>force.%1: force plugin "%2" is not loaded</source>
        <translation>force.%1: force plugin "%2" is not loaded</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="69" />
        <source>%1: unknown parameter of force "%2" (known: %3)</source>
        <translation>%1: unknown parameter of force "%2" (known: %3)</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="99" />
        <location filename="../core/runner/EditPlan.cpp" line="119" />
        <source>%1: no scene loaded</source>
        <translation>%1: no scene loaded</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="467" />
        <source>--duration %1: not a duration</source>
        <translation>--duration %1: not a duration</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="472" />
        <source>simulation.dt=%1 s with %2 substeps for %3 s would take %4 physics steps; a run may take at most %5 (raise simulation.dt, lower simulation.substeps or shorten --duration)</source>
        <translation>simulation.dt=%1 s with %2 substeps for %3 s would take %4 physics steps; a run may take at most %5 (raise simulation.dt, lower simulation.substeps or shorten --duration)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="79" />
        <source>%1: %2 is not a number (%3)</source>
        <translation>%1: %2 is not a number (%3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="82" />
        <source>%1: %2 is out of range (%3)</source>
        <translation>%1: %2 is out of range (%3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="331" />
        <source>seconds, %1 to %2</source>
        <translation>seconds, %1 to %2</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="353" />
        <source>0 = off, up to %1</source>
        <translation>0 = off, up to %1</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="356" />
        <source>a strain, %1 to %2</source>
        <translation>a strain, %1 to %2</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="31" />
        <source>%1: unknown key (kept, not used)</source>
        <translation>%1: unknown key (kept, not used)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="68" />
        <source>%1: %2 is not a whole number (%3 to %4)</source>
        <translation>%1: %2 is not a whole number (%3 to %4)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="70" />
        <source>%1: %2 is out of range (%3 to %4)</source>
        <translation>%1: %2 is out of range (%3 to %4)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="69" />
        <location filename="../core/scene/SceneDescription.cpp" line="76" />
        <source>none loaded</source>
        <translation>none loaded</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="321" />
        <source>%1: %2 is not a string (one of %3)</source>
        <translation>%1: %2 is not a string (one of %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="325" />
        <source>%1: unknown integrator "%2" (one of %3)</source>
        <translation>%1: unknown integrator "%2" (one of %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="341" />
        <source>%1: %2 is not true or false</source>
        <translation>%1: %2 is not true or false</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="365" />
        <location filename="../core/scene/SimulationSchema.cpp" line="374" />
        <source>%1: %2 is out of range (0 to %3)</source>
        <translation>%1: %2 is out of range (0 to %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="372" />
        <source>%1: %2 is not a whole number (0 to %3)</source>
        <translation>%1: %2 is not a whole number (0 to %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="316" />
        <source>%1: unknown simulation setting (one of %2)</source>
        <translation>%1: unknown simulation setting (one of %2)</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="138" />
        <location filename="../core/scene/SimulationSchema.cpp" line="395" />
        <source>%1: "%2" is not true or false</source>
        <translation>%1: "%2" is not true or false</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="400" />
        <source>%1: "%2" is not a number</source>
        <translation>%1: "%2" is not a number</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="83" />
        <source>unknown scene "%1" (available: %2)</source>
        <translation>unknown scene "%1" (available: %2)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="92" />
        <source>scene "%1" needs the force plugin "%2", which is not loaded (available: %3)</source>
        <translation>scene "%1" needs the force plugin "%2", which is not loaded (available: %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="106" />
        <source>scene "%1": its own defaults are invalid: %2</source>
        <translation>scene "%1": its own defaults are invalid: %2</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="117" />
        <source>scene.id: unknown scene "%1" (available: %2)</source>
        <translation>scene.id: unknown scene "%1" (available: %2)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="122" />
        <source>scene.version: written by scene "%1" %2, loaded is %3: some values may not apply</source>
        <translation>scene.version: written by scene "%1" %2, loaded is %3: some values may not apply</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="138" />
        <source>%1id: unknown force "%2" (available: %3)</source>
        <translation>%1id: unknown force "%2" (available: %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="142" />
        <source>%1id: "%2" is an internal-force model, chosen per cloth (scene.fabricModel), not a force of the scene's list</source>
        <translation>%1id: "%2" is an internal-force model, chosen per cloth (scene.fabricModel), not a force of the scene's list</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="148" />
        <source>%1version: written by force "%2" %3, loaded is %4: some values may not apply</source>
        <translation>%1version: written by force "%2" %3, loaded is %4: some values may not apply</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="165" />
        <source>camera.position: not finite</source>
        <translation>camera.position: not finite</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="167" />
        <source>camera.target: not finite</source>
        <translation>camera.target: not finite</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="169" />
        <source>camera.fov: %1 is out of range (degrees, &gt; 1 and &lt; 179)</source>
        <translation>camera.fov: %1 is out of range (degrees, &gt; 1 and &lt; 179)</translation>
    </message>
    <message>
        <location filename="../core/runner/ManualInput.cpp" line="24" />
        <source>%1.cloth: %2 is not a cloth of the scene (it has none)</source>
        <translation>%1.cloth: %2 is not a cloth of the scene (it has none)</translation>
    </message>
    <message>
        <location filename="../core/runner/ManualInput.cpp" line="25" />
        <source>%1.cloth: %2 is not a cloth of the scene (cloths 0 to %3)</source>
        <translation>%1.cloth: %2 is not a cloth of the scene (cloths 0 to %3)</translation>
    </message>
    <message>
        <location filename="../core/runner/ManualInput.cpp" line="31" />
        <source>%1.column: %2 is outside cloth %3 (columns 0 to %4)</source>
        <translation>%1.column: %2 is outside cloth %3 (columns 0 to %4)</translation>
    </message>
    <message>
        <location filename="../core/runner/ManualInput.cpp" line="37" />
        <source>%1.row: %2 is outside cloth %3 (rows 0 to %4)</source>
        <translation>%1.row: %2 is outside cloth %3 (rows 0 to %4)</translation>
    </message>
    <message>
        <location filename="../core/io/ObjMesh.cpp" line="36" />
        <source>%1: a vertex needs three coordinates</source>
        <translation>%1: a vertex needs three coordinates</translation>
    </message>
    <message>
        <location filename="../core/io/ObjMesh.cpp" line="42" />
        <source>%1: '%2' is not a finite number</source>
        <translation>%1: '%2' is not a finite number</translation>
    </message>
    <message>
        <location filename="../core/io/ObjMesh.cpp" line="48" />
        <source>%1: a face needs at least three corners</source>
        <translation>%1: a face needs at least three corners</translation>
    </message>
    <message>
        <location filename="../core/io/ObjMesh.cpp" line="57" />
        <source>%1: corner '%2' names no vertex defined so far (there are %3)</source>
        <translation>%1: corner '%2' names no vertex defined so far (there are %3)</translation>
    </message>
    <message>
        <location filename="../core/io/ObjMesh.cpp" line="81" />
        <source>%1: every face has zero area (%2 faces)</source>
        <translation>%1: every face has zero area (%2 faces)</translation>
    </message>
    <message>
        <location filename="../core/io/ObjMesh.cpp" line="82" />
        <source>%1: no faces (a mesh collider needs triangles: 'f' lines)</source>
        <translation>%1: no faces (a mesh collider needs triangles: 'f' lines)</translation>
    </message>
</context>
<context>
    <name>telar::AttractorForcePlugin</name>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="7" />
        <source>Attractor</source>
        <translation>Attractor</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="8" />
        <source>Centre</source>
        <translation>Centre</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="9" />
        <source>The point that attracts the particles.</source>
        <translation>The point that attracts the particles.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="10" />
        <source>Strength</source>
        <translation>Strength</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="12" />
        <source>Pull per kg of particle mass at 1 m from the centre; negative repels.</source>
        <translation>Pull per kg of particle mass at 1 m from the centre; negative repels.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="15" />
        <source>Falloff exponent</source>
        <translation>Falloff exponent</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="16" />
        <source>How the pull weakens with distance r: 1/r^n (2 = inverse square, 0 = the same pull everywhere).</source>
        <translation>How the pull weakens with distance r: 1/r^n (2 = inverse square, 0 = the same pull everywhere).</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="21" />
        <source>Softening</source>
        <translation>Softening</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="22" />
        <source>ε in 1/(r² + ε²)^(n/2): keeps the pull finite near the centre.</source>
        <translation>ε in 1/(r² + ε²)^(n/2): keeps the pull finite near the centre.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="24" />
        <source>Maximum radius</source>
        <translation>Maximum radius</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="25" />
        <source>Particles farther than this feel no pull.</source>
        <translation>Particles farther than this feel no pull.</translation>
    </message>
</context>
<context>
    <name>telar::CantileverScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="28" />
        <source>Strip</source>
        <translation>Strip</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="29" />
        <source>Length</source>
        <translation>Length</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="31" />
        <source>Of the whole strip, on the platform and over its edge; rounded to whole cells.</source>
        <translation>Of the whole strip, on the platform and over its edge; rounded to whole cells.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="34" />
        <source>Width</source>
        <translation>Width</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="35" />
        <source>ASTM D1388: 25 mm.</source>
        <translation>ASTM D1388: 25 mm.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="37" />
        <source>Spacing</source>
        <translation>Spacing</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="39" />
        <source>Distance between neighbouring particles; along the strip it is adjusted slightly so that the overhang is a whole number of cells and a half.</source>
        <translation>Distance between neighbouring particles; along the strip it is adjusted slightly so that the overhang is a whole number of cells and a half.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="44" />
        <source>Overhang</source>
        <translation>Overhang</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="46" />
        <source>How far the strip reaches beyond the platform's edge (at most the strip's length less a cell and a half). At twice the bending length c = (B / w)^(1/3) its tip lies 41.5° below the edge; the default is that of the default fabric along its warp.</source>
        <translation>How far the strip reaches beyond the platform's edge (at most the strip's length less a cell and a half). At twice the bending length c = (B / w)^(1/3) its tip lies 41.5° below the edge; the default is that of the default fabric along its warp.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="52" />
        <source>Cut along</source>
        <translation>Cut along</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="53" />
        <source>Warp</source>
        <translation>Warp</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="53" />
        <source>Weft</source>
        <translation>Weft</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="55" />
        <source>The strip's length along the fabric's warp (its bending rigidity B_warp) or along its weft.</source>
        <translation>The strip's length along the fabric's warp (its bending rigidity B_warp) or along its weft.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="58" />
        <source>The fabric the strip is cut from: a preset in physical units (docs/fabrics.md) or the custom values below.</source>
        <translation>The fabric the strip is cut from: a preset in physical units (docs/fabrics.md) or the custom values below.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="61" />
        <source>Look</source>
        <translation>Look</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="62" />
        <source>Strip colour</source>
        <translation>Strip colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="64" />
        <source>Platform colour</source>
        <translation>Platform colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="66" />
        <source>41.5° line colour</source>
        <translation>41.5° line colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="74" />
        <source>Push over the edge</source>
        <translation>Push over the edge</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="76" />
        <source>Slides the strip one cell further over the platform's edge (the grid's spacing: the edge stays midway between the last two held columns).</source>
        <translation>Slides the strip one cell further over the platform's edge (the grid's spacing: the edge stays midway between the last two held columns).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="80" />
        <source>Pull back</source>
        <translation>Pull back</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="82" />
        <source>Slides the strip one cell back onto the platform.</source>
        <translation>Slides the strip one cell back onto the platform.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="85" />
        <source>Lay flat again</source>
        <translation>Lay flat again</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="87" />
        <source>Puts the strip back flat, at rest and at the overhang it was built with, to bend down again.</source>
        <translation>Puts the strip back flat, at rest and at the overhang it was built with, to bend down again.</translation>
    </message>
</context>
<context>
    <name>telar::ConstantForcePlugin</name>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="8" />
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="13" />
        <source>Force</source>
        <translation>Force</translation>
    </message>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="10" />
        <source>The force on every particle: N per kg of its mass when per unit mass, else N per particle.</source>
        <translation>The force on every particle: N per kg of its mass when per unit mass, else N per particle.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="13" />
        <source>Per unit mass</source>
        <translation>Per unit mass</translation>
    </message>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="14" />
        <source>Scale the force by each particle's mass (an acceleration field), so that the effect does not depend on the grid resolution.</source>
        <translation>Scale the force by each particle's mass (an acceleration field), so that the effect does not depend on the grid resolution.</translation>
    </message>
</context>
<context>
    <name>telar::CurtainScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="30" />
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="32" />
        <source>Curtain</source>
        <translation>Curtain</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="33" />
        <source>Rail height</source>
        <translation>Rail height</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="34" />
        <source>Height of the curtain rail; the curtain hangs from it.</source>
        <translation>Height of the curtain rail; the curtain hangs from it.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="36" />
        <source>Hooks</source>
        <translation>Hooks</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="37" />
        <source>Number of top particles fixed to the rail, evenly spaced from edge to edge (seed §5.3: "fijamos varias de sus partículas superiores"). Between hooks the top edge sags a little.</source>
        <translation>Number of top particles fixed to the rail, evenly spaced from edge to edge (seed §5.3: "fijamos varias de sus partículas superiores"). Between hooks the top edge sags a little.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="40" />
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="73" />
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="84" />
        <source>Colour</source>
        <translation>Colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="41" />
        <source>The curtain's colour, or the tint over its texture.</source>
        <translation>The curtain's colour, or the tint over its texture.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="42" />
        <source>Texture</source>
        <translation>Texture</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="44" />
        <source>Images (*.png *.jpg *.jpeg)</source>
        <translation>Images (*.png *.jpg *.jpeg)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="45" />
        <source>An image stretched over the curtain; empty for a plain colour.</source>
        <translation>An image stretched over the curtain; empty for a plain colour.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="48" />
        <source>Sphere</source>
        <translation>Sphere</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="49" />
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="51" />
        <source>Mass</source>
        <translation>Mass</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="53" />
        <source>Air drag</source>
        <translation>Air drag</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="55" />
        <source>Friction with the medium, f = −c v (seed §3.5.1: the sphere feels gravity and the medium like a particle). Sets the top speed: push force / drag.</source>
        <translation>Friction with the medium, f = −c v (seed §3.5.1: the sphere feels gravity and the medium like a particle). Sets the top speed: push force / drag.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="59" />
        <source>Start position</source>
        <translation>Start position</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="61" />
        <source>Where the sphere starts (the curtain hangs in the plane z = 0, the sphere in front of it at z &gt; 0).</source>
        <translation>Where the sphere starts (the curtain hangs in the plane z = 0, the sphere in front of it at z &gt; 0).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="63" />
        <source>Push force</source>
        <translation>Push force</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="64" />
        <source>Horizontal force while an arrow key is held.</source>
        <translation>Horizontal force while an arrow key is held.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="66" />
        <source>Lift force</source>
        <translation>Lift force</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="67" />
        <source>Upward force while Page Up is held; above mass · g the sphere rises.</source>
        <translation>Upward force while Page Up is held; above mass · g the sphere rises.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="70" />
        <source>Friction with the cloth</source>
        <translation>Friction with the cloth</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="71" />
        <source>Coulomb coefficient between the sphere and the cloth sliding over it.</source>
        <translation>Coulomb coefficient between the sphere and the cloth sliding over it.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="76" />
        <source>Floor</source>
        <translation>Floor</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="77" />
        <source>Size</source>
        <translation>Size</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="78" />
        <source>Side of the square floor.</source>
        <translation>Side of the square floor.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="80" />
        <source>Friction</source>
        <translation>Friction</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="81" />
        <source>Coulomb coefficient of the floor, for the sphere and the curtain's hem.</source>
        <translation>Coulomb coefficient of the floor, for the sphere and the curtain's hem.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="92" />
        <source>Forward</source>
        <translation>Forward</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="93" />
        <source>Push the sphere towards the curtain.</source>
        <translation>Push the sphere towards the curtain.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="94" />
        <source>Back</source>
        <translation>Back</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="95" />
        <source>Push the sphere away from the curtain.</source>
        <translation>Push the sphere away from the curtain.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="96" />
        <source>Left</source>
        <translation>Left</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="96" />
        <source>Push the sphere left.</source>
        <translation>Push the sphere left.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="97" />
        <source>Right</source>
        <translation>Right</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="97" />
        <source>Push the sphere right.</source>
        <translation>Push the sphere right.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="98" />
        <source>Up</source>
        <translation>Up</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="99" />
        <source>Lift the sphere against gravity.</source>
        <translation>Lift the sphere against gravity.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="100" />
        <source>Reset sphere</source>
        <translation>Reset sphere</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="101" />
        <source>Put the sphere back at its start position, at rest.</source>
        <translation>Put the sphere back at its start position, at rest.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="151" />
        <source>scene.railHeight: the curtain (%1 m tall) does not fit under a rail %2 m high</source>
        <translation>scene.railHeight: the curtain (%1 m tall) does not fit under a rail %2 m high</translation>
    </message>
</context>
<context>
    <name>telar::DragForcePlugin</name>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="9" />
        <source>Coefficient</source>
        <translation>Coefficient</translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="9" />
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="18" />
        <source>Drag</source>
        <translation>Drag</translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="11" />
        <source>How strongly the medium brakes the cloth: 1/s when mass proportional (dv/dt = -c v), else N·s/m per particle (f = -c v). Near 0: no friction; large: the cloth seems to move in a viscous liquid (seed §3.4).</source>
        <translation>How strongly the medium brakes the cloth: 1/s when mass proportional (dv/dt = -c v), else N·s/m per particle (f = -c v). Near 0: no friction; large: the cloth seems to move in a viscous liquid (seed §3.4).</translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="18" />
        <source>Proportional to mass</source>
        <translation>Proportional to mass</translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="19" />
        <source>Scale the drag by each particle's mass, so that the braking does not depend on the grid resolution.</source>
        <translation>Scale the drag by each particle's mass, so that the braking does not depend on the grid resolution.</translation>
    </message>
</context>
<context>
    <name>telar::DrapeScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="21" />
        <source>Specimen</source>
        <translation>Specimen</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="22" />
        <source>Specimen diameter</source>
        <translation>Specimen diameter</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="24" />
        <source>The fabric disc (ISO 9073-9: 300 mm): the grid's cells whose centre lies inside it.</source>
        <translation>The fabric disc (ISO 9073-9: 300 mm): the grid's cells whose centre lies inside it.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="27" />
        <source>Pedestal diameter</source>
        <translation>Pedestal diameter</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="33" />
        <source>Spacing</source>
        <translation>Spacing</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="29" />
        <source>The disc the specimen is held on (180 mm): the particles nearest the centre whose cells make up its area are held. The specimen must reach beyond it by at least four spacings.</source>
        <translation>The disc the specimen is held on (180 mm): the particles nearest the centre whose cells make up its area are held. The specimen must reach beyond it by at least four spacings.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="35" />
        <source>Distance between neighbouring particles of the square grid the disc is cut from, adjusted slightly (under 1 % for the 180 mm pedestal up to 15 mm) so that the held cells cover the pedestal's area exactly. The measurement takes 9.6 m/s × (1/120 s) / spacing XPBD substeps (11 at 7.5 mm): set Simulation ▸ Solver substeps to match at another spacing.</source>
        <translation>Distance between neighbouring particles of the square grid the disc is cut from, adjusted slightly (under 1 % for the 180 mm pedestal up to 15 mm) so that the held cells cover the pedestal's area exactly. The measurement takes 9.6 m/s × (1/120 s) / spacing XPBD substeps (11 at 7.5 mm): set Simulation ▸ Solver substeps to match at another spacing.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="43" />
        <source>Pedestal height</source>
        <translation>Pedestal height</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="44" />
        <source>Height of the specimen above the floor.</source>
        <translation>Height of the specimen above the floor.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="47" />
        <source>The fabric the specimen is cut from: a preset in physical units (docs/fabrics.md) or the custom values below.</source>
        <translation>The fabric the specimen is cut from: a preset in physical units (docs/fabrics.md) or the custom values below.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="50" />
        <source>Look</source>
        <translation>Look</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="51" />
        <source>Specimen colour</source>
        <translation>Specimen colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="53" />
        <source>Pedestal colour</source>
        <translation>Pedestal colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="55" />
        <source>Floor colour</source>
        <translation>Floor colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="63" />
        <source>Lay flat again</source>
        <translation>Lay flat again</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="65" />
        <source>Puts the specimen back flat and at rest, to drape again.</source>
        <translation>Puts the specimen back flat and at rest, to drape again.</translation>
    </message>
</context>
<context>
    <name>telar::DropScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="32" />
        <source>Cloth</source>
        <translation>Cloth</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="33" />
        <source>Columns</source>
        <translation>Columns</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="34" />
        <source>Particles along x; the rows follow from the depth so that the cells are square (at most 256 per side).</source>
        <translation>Particles along x; the rows follow from the depth so that the cells are square (at most 256 per side).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="36" />
        <source>Width</source>
        <translation>Width</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="37" />
        <source>Along x.</source>
        <translation>Along x.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="39" />
        <source>Depth</source>
        <translation>Depth</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="40" />
        <source>Along z; rounded to whole cells.</source>
        <translation>Along z; rounded to whole cells.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="42" />
        <source>Mass</source>
        <translation>Mass</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="43" />
        <source>Mass of the whole cloth (a tablecloth: ~125 g/m²).</source>
        <translation>Mass of the whole cloth (a tablecloth: ~125 g/m²).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="46" />
        <source>Drop height</source>
        <translation>Drop height</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="47" />
        <source>Height of the flat cloth when it is released.</source>
        <translation>Height of the flat cloth when it is released.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="49" />
        <source>Tilt</source>
        <translation>Tilt</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="50" />
        <source>Initial tilt of the cloth about the x axis (0 = horizontal, as in the seed).</source>
        <translation>Initial tilt of the cloth about the x axis (0 = horizontal, as in the seed).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="58" />
        <source>Spheres</source>
        <translation>Spheres</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="61" />
        <source>Sphere %1</source>
        <translation>Sphere %1</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="62" />
        <source>Sphere %1 centre</source>
        <translation>Sphere %1 centre</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="64" />
        <source>Sphere %1 radius</source>
        <translation>Sphere %1 radius</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="67" />
        <source>Sphere %1 colour</source>
        <translation>Sphere %1 colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="70" />
        <source>Sphere friction</source>
        <translation>Sphere friction</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="71" />
        <source>Coulomb friction of the cloth on the spheres: 0 lets the cloth slide off (the seed's frictionless spheres), higher keeps it draped.</source>
        <translation>Coulomb friction of the cloth on the spheres: 0 lets the cloth slide off (the seed's frictionless spheres), higher keeps it draped.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="75" />
        <source>Floor</source>
        <translation>Floor</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="76" />
        <source>Floor height</source>
        <translation>Floor height</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="79" />
        <source>Floor size</source>
        <translation>Floor size</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="80" />
        <source>Side of the square floor; the cloth falls off its edges.</source>
        <translation>Side of the square floor; the cloth falls off its edges.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="82" />
        <source>Floor friction</source>
        <translation>Floor friction</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="85" />
        <source>Look</source>
        <translation>Look</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="86" />
        <source>Cloth texture</source>
        <translation>Cloth texture</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="87" />
        <source>Images (*.png *.jpg *.jpeg *.bmp)</source>
        <translation>Images (*.png *.jpg *.jpeg *.bmp)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="88" />
        <source>Cloth tint</source>
        <translation>Cloth tint</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="90" />
        <source>Floor colour</source>
        <translation>Floor colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="98" />
        <source>Drop again</source>
        <translation>Drop again</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="101" />
        <source>Puts the cloth back up, flat and at rest, and lets it fall again.</source>
        <translation>Puts the cloth back up, flat and at rest, and lets it fall again.</translation>
    </message>
</context>
<context>
    <name>telar::EnergiesForcePlugin</name>
    <message>
        <location filename="../plugins/forces/energies/EnergiesForcePlugin.cpp" line="31" />
        <source>Fabric damping</source>
        <translation>Fabric damping</translation>
    </message>
    <message>
        <location filename="../plugins/forces/energies/EnergiesForcePlugin.cpp" line="31" />
        <source>Energies</source>
        <translation>Energies</translation>
    </message>
    <message>
        <location filename="../plugins/forces/energies/EnergiesForcePlugin.cpp" line="32" />
        <source>Damp the stretch of each neighbour pair by the fabric's damping time × its tangent stiffness (the study's energies have no dissipation of their own).</source>
        <translation>Damp the stretch of each neighbour pair by the fabric's damping time × its tangent stiffness (the study's energies have no dissipation of their own).</translation>
    </message>
</context>
<context>
    <name>telar::Exporters</name>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="91" />
        <source>not a resource of this program</source>
        <translation>not a resource of this program</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="95" />
        <source>cannot be read</source>
        <translation>cannot be read</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="98" />
        <source>too large (%1 bytes; at most %2)</source>
        <translation>too large (%1 bytes; at most %2)</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="206" />
        <source>no recording is open</source>
        <translation>no recording is open</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="208" />
        <source>%1: the recording has no frames to export</source>
        <translation>%1: the recording has no frames to export</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="210" />
        <source>%1: the recording has no cloth to export</source>
        <translation>%1: the recording has no cloth to export</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="212" />
        <source>%1: too many frames for a PC2 file</source>
        <translation>%1: too many frames for a PC2 file</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="216" />
        <source>%1: cannot create the folder</source>
        <translation>%1: cannot create the folder</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="257" />
        <source>%1: the texture '%2' was not exported (%3); the material has the cloth's colour only</source>
        <translation>%1: the texture '%2' was not exported (%3); the material has the cloth's colour only</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="275" />
        <source>%1: not an embedded resource</source>
        <translation>%1: not an embedded resource</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="282" />
        <source>%1: cannot copy the texture '%2'%3</source>
        <translation>%1: cannot copy the texture '%2'%3</translation>
    </message>
</context>
<context>
    <name>telar::FlagScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="15" />
        <source>Flag</source>
        <translation>Flag</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="16" />
        <source>Columns</source>
        <translation>Columns</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="17" />
        <source>Particles along the flag's length; the rows follow from the height so that the cells are square (at most 256 per side).</source>
        <translation>Particles along the flag's length; the rows follow from the height so that the cells are square (at most 256 per side).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="19" />
        <source>Length</source>
        <translation>Length</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="20" />
        <source>From the pole (hoist) to the free edge (fly).</source>
        <translation>From the pole (hoist) to the free edge (fly).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="22" />
        <source>Height</source>
        <translation>Height</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="23" />
        <source>Along the pole; rounded to whole cells.</source>
        <translation>Along the pole; rounded to whole cells.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="25" />
        <source>Mass</source>
        <translation>Mass</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="27" />
        <source>Mass of the whole flag (flag fabric weighs about 130 g/m²).</source>
        <translation>Mass of the whole flag (flag fabric weighs about 130 g/m²).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="29" />
        <source>Pinned points</source>
        <translation>Pinned points</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="30" />
        <source>Points of the pole edge tied to the pole, top and bottom included (the seed uses four).</source>
        <translation>Points of the pole edge tied to the pole, top and bottom included (the seed uses four).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="32" />
        <source>Initial angle</source>
        <translation>Initial angle</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="34" />
        <source>Angle of the still flag about the pole at the start, from the wind direction (a little breaks the symmetry).</source>
        <translation>Angle of the still flag about the pole at the start, from the wind direction (a little breaks the symmetry).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="40" />
        <source>Pole</source>
        <translation>Pole</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="41" />
        <source>Pole height</source>
        <translation>Pole height</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="42" />
        <source>The flag's top edge sits just below the pole's top.</source>
        <translation>The flag's top edge sits just below the pole's top.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="44" />
        <source>Pole radius</source>
        <translation>Pole radius</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="48" />
        <source>Look</source>
        <translation>Look</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="49" />
        <source>Texture</source>
        <translation>Texture</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="50" />
        <source>Images (*.png *.jpg *.jpeg *.bmp)</source>
        <translation>Images (*.png *.jpg *.jpeg *.bmp)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="51" />
        <source>Image on the flag: left edge at the pole, top edge at the top.</source>
        <translation>Image on the flag: left edge at the pole, top edge at the top.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="52" />
        <source>Tint</source>
        <translation>Tint</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="53" />
        <source>Multiplies the texture (the colour of the flag when there is none).</source>
        <translation>Multiplies the texture (the colour of the flag when there is none).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="55" />
        <source>Pole colour</source>
        <translation>Pole colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="57" />
        <source>Ground colour</source>
        <translation>Ground colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="65" />
        <source>Cut wind</source>
        <translation>Cut wind</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="68" />
        <source>While held there is no wind and the flag drops; on release the wind comes back at once.</source>
        <translation>While held there is no wind and the flag drops; on release the wind comes back at once.</translation>
    </message>
</context>
<context>
    <name>telar::FlagsScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="17" />
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="18" />
        <source>Flags</source>
        <translation>Flags</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="19" />
        <source>How many poles stand in the row.</source>
        <translation>How many poles stand in the row.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="20" />
        <source>Columns</source>
        <translation>Columns</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="21" />
        <source>Particles along each flag's length; the rows follow from the height so that the cells are square (at most 256 per side).</source>
        <translation>Particles along each flag's length; the rows follow from the height so that the cells are square (at most 256 per side).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="23" />
        <source>Length</source>
        <translation>Length</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="24" />
        <source>From the pole (hoist) to the free edge (fly).</source>
        <translation>From the pole (hoist) to the free edge (fly).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="26" />
        <source>Height</source>
        <translation>Height</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="27" />
        <source>Along the pole; rounded to whole cells.</source>
        <translation>Along the pole; rounded to whole cells.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="29" />
        <source>Mass of each flag</source>
        <translation>Mass of each flag</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="30" />
        <source>Flag fabric weighs about 130 g/m².</source>
        <translation>Flag fabric weighs about 130 g/m².</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="32" />
        <source>Pinned points</source>
        <translation>Pinned points</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="33" />
        <source>Points of each pole edge tied to the pole, top and bottom included.</source>
        <translation>Points of each pole edge tied to the pole, top and bottom included.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="34" />
        <source>Initial angle</source>
        <translation>Initial angle</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="36" />
        <source>Angle of the still flags about their poles at the start, from the wind direction.</source>
        <translation>Angle of the still flags about their poles at the start, from the wind direction.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="42" />
        <source>Poles</source>
        <translation>Poles</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="43" />
        <source>Pole height</source>
        <translation>Pole height</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="46" />
        <source>Pole radius</source>
        <translation>Pole radius</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="49" />
        <source>Pole spacing</source>
        <translation>Pole spacing</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="51" />
        <source>Distance between neighbouring poles, along the wind; more than a flag's length keeps the flags apart.</source>
        <translation>Distance between neighbouring poles, along the wind; more than a flag's length keeps the flags apart.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="55" />
        <source>Wind at start</source>
        <translation>Wind at start</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="55" />
        <source>Wind</source>
        <translation>Wind</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="56" />
        <source>Whether the wind blows from the start; "toggle-wind" (W) switches it. The seed starts calm and lets the user call the wind.</source>
        <translation>Whether the wind blows from the start; "toggle-wind" (W) switches it. The seed starts calm and lets the user call the wind.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="59" />
        <source>Look</source>
        <translation>Look</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="61" />
        <source>Flag %1 texture</source>
        <translation>Flag %1 texture</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="63" />
        <source>Images (*.png *.jpg *.jpeg *.bmp)</source>
        <translation>Images (*.png *.jpg *.jpeg *.bmp)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="64" />
        <source>Image on the flag: left edge at the pole, top edge at the top.</source>
        <translation>Image on the flag: left edge at the pole, top edge at the top.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="65" />
        <source>Pole colour</source>
        <translation>Pole colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="67" />
        <source>Ground colour</source>
        <translation>Ground colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="68" />
        <source>The square the poles stand on.</source>
        <translation>The square the poles stand on.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="75" />
        <source>Wind on/off</source>
        <translation>Wind on/off</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="78" />
        <source>Switches the wind on all the flags off, or on again: it then grows from calm over its ramp-up time.</source>
        <translation>Switches the wind on all the flags off, or on again: it then grows from calm over its ramp-up time.</translation>
    </message>
</context>
<context>
    <name>telar::GravityForcePlugin</name>
    <message>
        <location filename="../plugins/forces/gravity/GravityForcePlugin.cpp" line="7" />
        <source>Gravity</source>
        <translation>Gravity</translation>
    </message>
    <message>
        <location filename="../plugins/forces/gravity/GravityForcePlugin.cpp" line="7" />
        <source>Acceleration</source>
        <translation>Acceleration</translation>
    </message>
    <message>
        <location filename="../plugins/forces/gravity/GravityForcePlugin.cpp" line="9" />
        <source>Gravitational acceleration; y is up (Earth: 0, -9.81, 0).</source>
        <translation>Gravitational acceleration; y is up (Earth: 0, -9.81, 0).</translation>
    </message>
</context>
<context>
    <name>telar::ParamPath</name>
    <message>
        <location filename="../core/params/ParamPath.cpp" line="14" />
        <source>use scene.&lt;key&gt;, force.&lt;index&gt;.&lt;key&gt;, force.&lt;index&gt;.enabled or simulation.&lt;key&gt;</source>
        <translation>use scene.&lt;key&gt;, force.&lt;index&gt;.&lt;key&gt;, force.&lt;index&gt;.enabled or simulation.&lt;key&gt;</translation>
    </message>
    <message>
        <location filename="../core/params/ParamPath.cpp" line="33" />
        <source>%1: expected force.&lt;index&gt;.&lt;key&gt;</source>
        <translation>%1: expected force.&lt;index&gt;.&lt;key&gt;</translation>
    </message>
    <message>
        <location filename="../core/params/ParamPath.cpp" line="36" />
        <source>%1: unknown setting (%2)</source>
        <translation>%1: unknown setting (%2)</translation>
    </message>
</context>
<context>
    <name>telar::RecordingCodec</name>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="58" />
        <source>the META chunk is too short</source>
        <translation>the META chunk is too short</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="60" />
        <source>the frame rate %1 is not a positive number</source>
        <translation>the frame rate %1 is not a positive number</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="125" />
        <source>the topology chunk (%1 bytes) ends before %2</source>
        <translation>the topology chunk (%1 bytes) ends before %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="129" />
        <source>its cloth count</source>
        <translation>its cloth count</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="131" />
        <source>the topology announces %1 cloths, more than its %2 bytes can hold</source>
        <translation>the topology announces %1 cloths, more than its %2 bytes can hold</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="144" />
        <source>the triangle count of cloth %1</source>
        <translation>the triangle count of cloth %1</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="146" />
        <source>cloth %1 has no vertices</source>
        <translation>cloth %1 has no vertices</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="148" />
        <source>cloth %1: %2 triangles do not fit in the topology chunk</source>
        <translation>cloth %1: %2 triangles do not fit in the topology chunk</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="155" />
        <source>cloth %1: a triangle refers to a vertex past its %2 vertices</source>
        <translation>cloth %1: a triangle refers to a vertex past its %2 vertices</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="161" />
        <source>cloth %1: %2 UVs do not fit in the topology chunk</source>
        <translation>cloth %1: %2 UVs do not fit in the topology chunk</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="172" />
        <source>its body count</source>
        <translation>its body count</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="175" />
        <source>the topology announces %1 bodies, more than it can hold</source>
        <translation>the topology announces %1 bodies, more than it can hold</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="185" />
        <source>its prop count</source>
        <translation>its prop count</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="187" />
        <source>the topology announces %1 props, more than it can hold</source>
        <translation>the topology announces %1 props, more than it can hold</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="204" />
        <source>the topology chunk ends early</source>
        <translation>the topology chunk ends early</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="208" />
        <source>one frame would take %1 bytes, more than a chunk can hold</source>
        <translation>one frame would take %1 bytes, more than a chunk can hold</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="227" />
        <source>%1 actions do not fit in their chunk</source>
        <translation>%1 actions do not fit in their chunk</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="234" />
        <source>the actions chunk ends early</source>
        <translation>the actions chunk ends early</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="258" />
        <source>%1 drag events do not fit in their chunk</source>
        <translation>%1 drag events do not fit in their chunk</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="267" />
        <source>the drag chunk ends early</source>
        <translation>the drag chunk ends early</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="269" />
        <source>drag event %1 has an unknown kind %2</source>
        <translation>drag event %1 has an unknown kind %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="271" />
        <source>drag event %1 names particle (%2, %3) of cloth %4, past any grid</source>
        <translation>drag event %1 names particle (%2, %3) of cloth %4, past any grid</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="278" />
        <source>drag event %1 has a time or target that is not a finite number</source>
        <translation>drag event %1 has a time or target that is not a finite number</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="290" />
        <source>the frame has %1 cloths, the recording %2</source>
        <translation>the frame has %1 cloths, the recording %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="295" />
        <source>cloth %1 has %2 coordinates in the frame, %3 expected</source>
        <translation>cloth %1 has %2 coordinates in the frame, %3 expected</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="300" />
        <source>the frame has %1 bodies, the recording %2</source>
        <translation>the frame has %1 bodies, the recording %2</translation>
    </message>
</context>
<context>
    <name>telar::RecordingReader</name>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="84" />
        <source>cannot read: not a random-access device open for reading</source>
        <translation>cannot read: not a random-access device open for reading</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="94" />
        <location filename="../core/recording/RecordingReader.cpp" line="116" />
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="126" />
        <source>not a Telar recording (it does not start with TELARREC)</source>
        <translation>not a Telar recording (it does not start with TELARREC)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="129" />
        <source>cut off inside the file header (%1 of %2 bytes)</source>
        <translation>cut off inside the file header (%1 of %2 bytes)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="132" />
        <source>the file header is corrupted (checksum mismatch)</source>
        <translation>the file header is corrupted (checksum mismatch)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="134" />
        <source>written in big-endian byte order; Telar recordings are little-endian</source>
        <translation>written in big-endian byte order; Telar recordings are little-endian</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="136" />
        <source>unknown byte-order marker 0x%1</source>
        <translation>unknown byte-order marker 0x%1</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="140" />
        <source>recording format version %1.%2 is not supported (this Telar reads %3.x)</source>
        <translation>recording format version %1.%2 is not supported (this Telar reads %3.x)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="145" />
        <source>positions are stored as %1-byte floats; this Telar reads 4-byte floats</source>
        <translation>positions are stored as %1-byte floats; this Telar reads 4-byte floats</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="148" />
        <source>invalid header size %1</source>
        <translation>invalid header size %1</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="160" />
        <source>corrupted at byte %1 (%2): frames from #%3 on are ignored (%4 bytes, about %5 frames)</source>
        <translation>corrupted at byte %1 (%2): frames from #%3 on are ignored (%4 bytes, about %5 frames)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="179" />
        <source>#%1 (%2)</source>
        <translation>#%1 (%2)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="180" />
        <source>#%1-#%2 (%3)</source>
        <translation>#%1-#%2 (%3)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="205" />
        <source>checksum mismatch</source>
        <translation>checksum mismatch</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="210" />
        <source>time %1 s does not follow %2 s</source>
        <translation>time %1 s does not follow %2 s</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="225" />
        <source>corrupted at byte %1: frame #%2 (in the frame chunk at byte %3): %4</source>
        <translation>corrupted at byte %1: frame #%2 (in the frame chunk at byte %3): %4</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="255" />
        <source>cut off at byte %1 inside a chunk header: %2 bytes ignored; the frames being written then are lost</source>
        <translation>cut off at byte %1 inside a chunk header: %2 bytes ignored; the frames being written then are lost</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="263" />
        <location filename="../core/recording/RecordingReader.cpp" line="324" />
        <location filename="../core/recording/RecordingReader.cpp" line="359" />
        <location filename="../core/recording/RecordingReader.cpp" line="372" />
        <source>read error at byte %1: %2</source>
        <translation>read error at byte %1: %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="268" />
        <source>chunk header checksum mismatch</source>
        <translation>chunk header checksum mismatch</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="275" />
        <source>corrupted at byte %1 (chunk header checksum mismatch): %2 bytes up to the next chunk at byte %3 skipped</source>
        <translation>corrupted at byte %1 (chunk header checksum mismatch): %2 bytes up to the next chunk at byte %3 skipped</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="281" />
        <source>%1: corrupted chunk header at byte %2: %3 bytes skipped</source>
        <translation>%1: corrupted chunk header at byte %2: %3 bytes skipped</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="286" />
        <source>in a damaged chunk, about</source>
        <translation>in a damaged chunk, about</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="300" />
        <source>chunk number %1 where %2 was expected (duplicated, reordered or spliced chunks)</source>
        <translation>chunk number %1 where %2 was expected (duplicated, reordered or spliced chunks)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="362" />
        <source>frame chunk checksum mismatch</source>
        <translation>frame chunk checksum mismatch</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="308" />
        <source>frames at byte %1 come before the topology</source>
        <translation>frames at byte %1 come before the topology</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="310" />
        <source>a frame chunk of %1 bytes cannot hold %2 frames of %3 bytes</source>
        <translation>a frame chunk of %1 bytes cannot hold %2 frames of %3 bytes</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="331" />
        <source>cut off at byte %1: the last frame chunk (byte %2) has %3 of its %4 frames complete; %5 frames lost, %6 bytes ignored</source>
        <translation>cut off at byte %1: the last frame chunk (byte %2) has %3 of its %4 frames complete; %5 frames lost, %6 bytes ignored</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="343" />
        <source>cut off at byte %1 inside the %2 chunk at byte %3: %4 bytes ignored</source>
        <translation>cut off at byte %1 inside the %2 chunk at byte %3: %4 bytes ignored</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="367" />
        <source>a %1 chunk of %2 bytes</source>
        <translation>a %1 chunk of %2 bytes</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="375" />
        <source>%1 chunk checksum mismatch</source>
        <translation>%1 chunk checksum mismatch</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="380" />
        <source>the scene description is lost</source>
        <translation>the scene description is lost</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="381" />
        <source>%1 recorded actions are lost</source>
        <translation>%1 recorded actions are lost</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="382" />
        <source>%1 recorded drag events are lost</source>
        <translation>%1 recorded drag events are lost</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="383" />
        <source>skipped</source>
        <translation>skipped</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="386" />
        <source>corrupted at byte %1 (%2 chunk checksum mismatch): %3; the frames after it are kept</source>
        <translation>corrupted at byte %1 (%2 chunk checksum mismatch): %3; the frames after it are kept</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="391" />
        <source>%1: corrupted %2 chunk at byte %3: %4</source>
        <translation>%1: corrupted %2 chunk at byte %3: %4</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="408" />
        <source>the topology comes before the META chunk</source>
        <translation>the topology comes before the META chunk</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="410" />
        <source>a second topology chunk at byte %1</source>
        <translation>a second topology chunk at byte %1</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="430" />
        <source>%1: %2 bytes after the end of the recording are ignored</source>
        <translation>%1: %2 bytes after the end of the recording are ignored</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="436" />
        <source>%1: unknown chunk '%2' at byte %3 skipped (written by a newer Telar?)</source>
        <translation>%1: unknown chunk '%2' at byte %3 skipped (written by a newer Telar?)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="447" />
        <source>, ...</source>
        <translation>, ...</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="448" />
        <source>%1: %2 of %3 frames lost: %4; the %5 others are kept</source>
        <translation>%1: %2 of %3 frames lost: %4; the %5 others are kept</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="456" />
        <source>%1: %2 frames out of time order (duplicated or reordered) dropped</source>
        <translation>%1: %2 frames out of time order (duplicated or reordered) dropped</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="461" />
        <source>no META chunk</source>
        <translation>no META chunk</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="461" />
        <source>no topology chunk</source>
        <translation>no topology chunk</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="462" />
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="467" />
        <source>the recording was not finished (no end marker): its %1 frames are intact, later ones may be missing</source>
        <translation>the recording was not finished (no end marker): its %1 frames are intact, later ones may be missing</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="472" />
        <source>read error: %1</source>
        <translation>read error: %1</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="512" />
        <source>%1: no frame %2 (the recording has %3)</source>
        <translation>%1: no frame %2 (the recording has %3)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="521" />
        <source>%1: frame %2 at byte %3 cannot be read or changed since the file was opened</source>
        <translation>%1: frame %2 at byte %3 cannot be read or changed since the file was opened</translation>
    </message>
</context>
<context>
    <name>telar::RecordingWriter</name>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="218" />
        <source>%1: cannot write: %2</source>
        <translation>%1: cannot write: %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="114" />
        <location filename="../core/recording/RecordingWriter.cpp" line="122" />
        <location filename="../core/recording/RecordingWriter.cpp" line="154" />
        <location filename="../core/recording/RecordingWriter.cpp" line="173" />
        <source>the recording is not open</source>
        <translation>the recording is not open</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="159" />
        <source>frame %1 does not fit the recording: %2</source>
        <translation>frame %1 does not fit the recording: %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="197" />
        <source>%1; the finished recording is kept as %2</source>
        <translation>%1; the finished recording is kept as %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="214" />
        <source>the recording</source>
        <translation>the recording</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="217" />
        <source>%1: cannot write: short write (disk full or file too large)</source>
        <translation>%1: cannot write: short write (disk full or file too large)</translation>
    </message>
</context>
<context>
    <name>telar::RunRecorder</name>
    <message>
        <location filename="../core/recording/RunRecorder.cpp" line="129" />
        <source>%1: its scene description cannot be used: %2</source>
        <translation>%1: its scene description cannot be used: %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RunRecorder.cpp" line="141" />
        <source>%1: recorded %2</source>
        <translation>%1: recorded %2</translation>
    </message>
</context>
<context>
    <name>telar::Runner</name>
    <message>
        <location filename="../core/runner/Runner.cpp" line="126" />
        <location filename="../core/runner/Runner.cpp" line="378" />
        <source>no scene loaded</source>
        <translation>no scene loaded</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="247" />
        <source>unknown action "%1" (scene "%2" has no actions)</source>
        <translation>unknown action "%1" (scene "%2" has no actions)</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="249" />
        <source>unknown action "%1" (scene "%2" has: %3)</source>
        <translation>unknown action "%1" (scene "%2" has: %3)</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="260" />
        <source>action "%1": time %2 is not a time &gt;= 0 s</source>
        <translation>action "%1": time %2 is not a time &gt;= 0 s</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="311" />
        <location filename="../core/runner/Runner.cpp" line="320" />
        <source>%1: no scene loaded</source>
        <translation>%1: no scene loaded</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="386" />
        <source>grab: the target is not a finite point</source>
        <translation>grab: the target is not a finite point</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="395" />
        <location filename="../core/runner/Runner.cpp" line="421" />
        <source>drag: the target is not a finite point</source>
        <translation>drag: the target is not a finite point</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="419" />
        <source>drag: time %1 is not a time &gt;= 0 s</source>
        <translation>drag: time %1 is not a time &gt;= 0 s</translation>
    </message>
</context>
<context>
    <name>telar::SafeFile</name>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="34" />
        <location filename="../core/io/SafeFile.cpp" line="90" />
        <location filename="../core/io/SafeFile.cpp" line="108" />
        <source>cannot open: %1</source>
        <translation>cannot open: %1</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="32" />
        <location filename="../core/io/SafeFile.cpp" line="47" />
        <location filename="../core/io/SafeFile.cpp" line="94" />
        <source>is a folder, not a file</source>
        <translation>is a folder, not a file</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="42" />
        <source>cannot read: %1</source>
        <translation>cannot read: %1</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="48" />
        <location filename="../core/io/SafeFile.cpp" line="95" />
        <source>not a regular file (%1); only regular files are read</source>
        <translation>not a regular file (%1); only regular files are read</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="73" />
        <source>a folder</source>
        <translation>a folder</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="75" />
        <source>a FIFO</source>
        <translation>a FIFO</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="77" />
        <source>a character device</source>
        <translation>a character device</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="79" />
        <source>a block device</source>
        <translation>a block device</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="81" />
        <source>a socket</source>
        <translation>a socket</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="83" />
        <source>a symbolic link</source>
        <translation>a symbolic link</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="84" />
        <source>a regular file</source>
        <translation>a regular file</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="121" />
        <source>%1: file too large (%2%3 bytes; at most %4 are read)</source>
        <translation>%1: file too large (%2%3 bytes; at most %4 are read)</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="122" />
        <source>more than </source>
        <translation>more than </translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="140" />
        <location filename="../core/io/SafeFile.cpp" line="250" />
        <source>%1: cannot read: %2</source>
        <translation>%1: cannot read: %2</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="154" />
        <source>no file name given</source>
        <translation>no file name given</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="159" />
        <source>%1: is a folder; give a file name</source>
        <translation>%1: is a folder; give a file name</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="161" />
        <source>%1: is %2, not a regular file; give another file name</source>
        <translation>%1: is %2, not a regular file; give another file name</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="168" />
        <source>%1: folder %2 cannot be used: %3</source>
        <translation>%1: folder %2 cannot be used: %3</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="174" />
        <source>%1: %2 is not a folder</source>
        <translation>%1: %2 is not a folder</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="177" />
        <source>%1: cannot write in folder %2: %3</source>
        <translation>%1: cannot write in folder %2: %3</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="200" />
        <location filename="../core/io/SafeFile.cpp" line="205" />
        <location filename="../core/io/SafeFile.cpp" line="277" />
        <source>%1: cannot write: %2</source>
        <translation>%1: cannot write: %2</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="212" />
        <source>%1: cannot write: no free temporary name</source>
        <translation>%1: cannot write: no free temporary name</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="221" />
        <source>%1: cannot create a folder: %2</source>
        <translation>%1: cannot create a folder: %2</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="223" />
        <source>%1: cannot create a folder: no free temporary name</source>
        <translation>%1: cannot create a folder: no free temporary name</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="228" />
        <source>%1: cannot move into place: %2</source>
        <translation>%1: cannot move into place: %2</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="279" />
        <source>short write (disk full or file too large)</source>
        <translation>short write (disk full or file too large)</translation>
    </message>
</context>
<context>
    <name>telar::SceneAssembly</name>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="51" />
        <source>force.%1: unknown force "%2" (available: %3)</source>
        <translation>force.%1: unknown force "%2" (available: %3)</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="59" />
        <location filename="../core/runner/SceneAssembly.cpp" line="65" />
        <source>force.%1 (%2): %3</source>
        <translation>force.%1 (%2): %3</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="61" />
        <location filename="../core/runner/SceneAssembly.cpp" line="67" />
        <source>force.%1 (%2): the plugin failed</source>
        <translation>force.%1 (%2): the plugin failed</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="69" />
        <source>force.%1 (%2): the plugin created no force</source>
        <translation>force.%1 (%2): the plugin created no force</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="127" />
        <location filename="../core/runner/SceneAssembly.cpp" line="196" />
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="165" />
        <location filename="../core/runner/SceneAssembly.cpp" line="174" />
        <source>%1.file: %2</source>
        <translation>%1.file: %2</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="209" />
        <source>scene.id: unknown scene "%1" (available: %2)</source>
        <translation>scene.id: unknown scene "%1" (available: %2)</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="219" />
        <location filename="../core/runner/SceneAssembly.cpp" line="229" />
        <source>scene "%1": %2</source>
        <translation>scene "%1": %2</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="221" />
        <location filename="../core/runner/SceneAssembly.cpp" line="228" />
        <source>scene "%1": the plugin failed to build it</source>
        <translation>scene "%1": the plugin failed to build it</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="254" />
        <source>simulation.integrator: unknown integrator "%1" (one of %2)</source>
        <translation>simulation.integrator: unknown integrator "%1" (one of %2)</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="273" />
        <source>simulation.integrator: cloth "%1" has the internal-force model "%2", whose forces only the explicit integrators (euler, symplectic, verlet, rk4) take; "%3" needs Jacobians or constraints the model does not give. Choose one of them first, with a small simulation.dt (0.0002 s for a 3 cm grid)</source>
        <translation>simulation.integrator: cloth "%1" has the internal-force model "%2", whose forces only the explicit integrators (euler, symplectic, verlet, rk4) take; "%3" needs Jacobians or constraints the model does not give. Choose one of them first, with a small simulation.dt (0.0002 s for a 3 cm grid)</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="293" />
        <source>unknown internal-force model "%1" (available: %2)</source>
        <translation>unknown internal-force model "%1" (available: %2)</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="309" />
        <source>the internal-force model "%1" failed: %2</source>
        <translation>the internal-force model "%1" failed: %2</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="325" />
        <source>cloth "%1": %2</source>
        <translation>cloth "%1": %2</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="310" />
        <source>it created no force</source>
        <translation>it created no force</translation>
    </message>
</context>
<context>
    <name>telar::SceneFile</name>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="50" />
        <source>a list</source>
        <translation>a list</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="52" />
        <source>an object</source>
        <translation>an object</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="56" />
        <source>nothing</source>
        <translation>nothing</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="63" />
        <source>expected ',' or '}'</source>
        <translation>expected ',' or '}'</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="65" />
        <source>expected ':'</source>
        <translation>expected ':'</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="67" />
        <source>expected ',' or ']'</source>
        <translation>expected ',' or ']'</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="69" />
        <source>expected ','</source>
        <translation>expected ','</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="71" />
        <source>expected a value (number, string, true, false, null, [ or {)</source>
        <translation>expected a value (number, string, true, false, null, [ or {)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="73" />
        <source>unexpected end of file after a number</source>
        <translation>unexpected end of file after a number</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="75" />
        <source>invalid number</source>
        <translation>invalid number</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="77" />
        <source>invalid escape sequence in a string</source>
        <translation>invalid escape sequence in a string</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="79" />
        <source>invalid UTF-8 in a string</source>
        <translation>invalid UTF-8 in a string</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="81" />
        <source>unterminated string</source>
        <translation>unterminated string</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="83" />
        <source>expected an object</source>
        <translation>expected an object</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="85" />
        <source>nested too deeply</source>
        <translation>nested too deeply</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="87" />
        <source>document too large</source>
        <translation>document too large</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="89" />
        <source>unexpected text after the end of the document</source>
        <translation>unexpected text after the end of the document</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="732" />
        <source>%1: file too large (%2 bytes; a scene file is at most %3)</source>
        <translation>%1: file too large (%2 bytes; a scene file is at most %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="746" />
        <source>%1: not a Telar scene file (the top level is not a JSON object)</source>
        <translation>%1: not a Telar scene file (the top level is not a JSON object)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="754" />
        <source>%1:%2:%3: duplicate key "%4" (each key may appear once in an object)</source>
        <translation>%1:%2:%3: duplicate key "%4" (each key may appear once in an object)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="762" />
        <source>%1: not a Telar scene file (no "format": "telar-scene")</source>
        <translation>%1: not a Telar scene file (no "format": "telar-scene")</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="763" />
        <source>%1: format: %2 is not "telar-scene"</source>
        <translation>%1: format: %2 is not "telar-scene"</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="772" />
        <source>%1: app: %2 is not a version string (ignored)</source>
        <translation>%1: app: %2 is not a version string (ignored)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="784" />
        <source>%1: scene.id: unknown scene "%2" (available: %3)</source>
        <translation>%1: scene.id: unknown scene "%2" (available: %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="889" />
        <location filename="../core/scene/SceneFile.cpp" line="891" />
        <location filename="../core/scene/SceneFile.cpp" line="899" />
        <source>%1: cannot write: %2</source>
        <translation>%1: cannot write: %2</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="893" />
        <source>short write (disk full or file too large)</source>
        <translation>short write (disk full or file too large)</translation>
    </message>
</context>
<context>
    <name>telar::SceneFile::Reader</name>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="127" />
        <source>%1: %2: unknown key (kept, not used)</source>
        <translation>%1: %2: unknown key (kept, not used)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="135" />
        <source>missing (expected a string)</source>
        <translation>missing (expected a string)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="139" />
        <source>%1 is not a string</source>
        <translation>%1 is not a string</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="148" />
        <location filename="../core/scene/SceneFile.cpp" line="204" />
        <location filename="../core/scene/SceneFile.cpp" line="239" />
        <location filename="../core/scene/SceneFile.cpp" line="275" />
        <location filename="../core/scene/SceneFile.cpp" line="325" />
        <location filename="../core/scene/SceneFile.cpp" line="555" />
        <source>%1 is not an object</source>
        <translation>%1 is not an object</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="155" />
        <source>%1 is not a list of 3 numbers</source>
        <translation>%1 is not a list of 3 numbers</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="159" />
        <location filename="../core/scene/SceneFile.cpp" line="288" />
        <location filename="../core/scene/SceneFile.cpp" line="417" />
        <location filename="../core/scene/SceneFile.cpp" line="568" />
        <source>%1 is not a number</source>
        <translation>%1 is not a number</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="162" />
        <source>not a finite number</source>
        <translation>not a finite number</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="177" />
        <source>missing (expected e.g. "%1.%2")</source>
        <translation>missing (expected e.g. "%1.%2")</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="179" />
        <source>%1 is not a version</source>
        <translation>%1 is not a version</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="183" />
        <source>"%1" is not a version like "%2.%3"</source>
        <translation>"%1" is not a version like "%2.%3"</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="187" />
        <source>written by a newer Telar (scene format %1; this build reads format %2.x): update Telar to open it</source>
        <translation>written by a newer Telar (scene format %1; this build reads format %2.x): update Telar to open it</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="192" />
        <source>"%1" is not a known scene format version</source>
        <translation>"%1" is not a known scene format version</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="201" />
        <source>missing (expected {"id": ..., "values": {...}})</source>
        <translation>missing (expected {"id": ..., "values": {...}})</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="234" />
        <location filename="../core/scene/SceneFile.cpp" line="320" />
        <source>%1 is not a list</source>
        <translation>%1 is not a list</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="251" />
        <location filename="../core/scene/SceneFile.cpp" line="344" />
        <location filename="../core/scene/SceneFile.cpp" line="430" />
        <source>%1 is not true or false</source>
        <translation>%1 is not true or false</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="299" />
        <source>missing (expected a whole number &gt;= 0)</source>
        <translation>missing (expected a whole number &gt;= 0)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="302" />
        <source>%1 is not a whole number &gt;= 0</source>
        <translation>%1 is not a whole number &gt;= 0</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="368" />
        <source>missing (expected "grab", "move" or "release")</source>
        <translation>missing (expected "grab", "move" or "release")</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="371" />
        <source>%1 is not "grab", "move" or "release"</source>
        <translation>%1 is not "grab", "move" or "release"</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="375" />
        <source>missing (expected a time &gt;= 0 s)</source>
        <translation>missing (expected a time &gt;= 0 s)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="376" />
        <source>%1 is not a time &gt;= 0 s</source>
        <translation>%1 is not a time &gt;= 0 s</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="380" />
        <source>%1 s comes before the previous drag event (%2 s): drags are listed in time order</source>
        <translation>%1 s comes before the previous drag event (%2 s): drags are listed in time order</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="396" />
        <source>missing (expected [x, y, z] in m)</source>
        <translation>missing (expected [x, y, z] in m)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="419" />
        <source>%1 is out of range (%2 to %3 %4)</source>
        <translation>%1 is out of range (%2 to %3 %4)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="443" />
        <source>%1 m is farther than 10 km from the origin</source>
        <translation>%1 m is farther than 10 km from the origin</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="452" />
        <source>missing (expected sphere, box, capsule, mesh or cloth)</source>
        <translation>missing (expected sphere, box, capsule, mesh or cloth)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="455" />
        <source>%1 is not sphere, box, capsule, mesh or cloth</source>
        <translation>%1 is not sphere, box, capsule, mesh or cloth</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="466" />
        <source>longer than 200 characters</source>
        <translation>longer than 200 characters</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="470" />
        <source>"%1" is not a colour like "#8fb3d9"</source>
        <translation>"%1" is not a colour like "#8fb3d9"</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="484" />
        <source>every half extent must be at least 1 mm</source>
        <translation>every half extent must be at least 1 mm</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="494" />
        <source>missing (expected the path of an OBJ file)</source>
        <translation>missing (expected the path of an OBJ file)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="495" />
        <source>%1 is not the path of an OBJ file</source>
        <translation>%1 is not the path of an OBJ file</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="515" />
        <source>columns and rows are whole numbers</source>
        <translation>columns and rows are whole numbers</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="518" />
        <source>"%1" is not springs or a fabric preset (telar-cli fabrics lists them)</source>
        <translation>"%1" is not springs or a fabric preset (telar-cli fabrics lists them)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="540" />
        <source>%1 objects: a scene holds at most 256</source>
        <translation>%1 objects: a scene holds at most 256</translation>
    </message>
</context>
<context>
    <name>telar::StripsScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="36" />
        <source>Strips</source>
        <translation>Strips</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="36" />
        <source>Mass per strip</source>
        <translation>Mass per strip</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="38" />
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="39" />
        <source>Poles</source>
        <translation>Poles</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="40" />
        <source>Horizontal poles, one behind the other, each a little higher.</source>
        <translation>Horizontal poles, one behind the other, each a little higher.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="41" />
        <source>Strips per pole</source>
        <translation>Strips per pole</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="42" />
        <source>Pole length</source>
        <translation>Pole length</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="44" />
        <source>Height of the front pole</source>
        <translation>Height of the front pole</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="47" />
        <source>Rise per pole</source>
        <translation>Rise per pole</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="48" />
        <source>Each pole further back hangs this much higher, so that every strip is in view.</source>
        <translation>Each pole further back hangs this much higher, so that every strip is in view.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="51" />
        <source>Spacing</source>
        <translation>Spacing</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="52" />
        <source>Distance between neighbouring poles, front to back.</source>
        <translation>Distance between neighbouring poles, front to back.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="54" />
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="83" />
        <source>Colour</source>
        <translation>Colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="57" />
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="99" />
        <source>Release</source>
        <translation>Release</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="58" />
        <source>Strips per press</source>
        <translation>Strips per press</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="58" />
        <source>strips</source>
        <translation>strips</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="59" />
        <source>How many strips each press of Release lets go.</source>
        <translation>How many strips each press of Release lets go.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="60" />
        <source>Order</source>
        <translation>Order</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="61" />
        <source>Shuffled</source>
        <translation>Shuffled</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="62" />
        <source>Front pole first</source>
        <translation>Front pole first</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="63" />
        <source>Left to right</source>
        <translation>Left to right</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="64" />
        <source>Which strips go first.</source>
        <translation>Which strips go first.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="65" />
        <source>Shuffle seed</source>
        <translation>Shuffle seed</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="66" />
        <source>The same seed gives the same shuffled order.</source>
        <translation>The same seed gives the same shuffled order.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="68" />
        <source>Floor</source>
        <translation>Floor</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="69" />
        <source>Width (x)</source>
        <translation>Width (x)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="70" />
        <source>The floor is a finite rectangle: past its edges there is nothing.</source>
        <translation>The floor is a finite rectangle: past its edges there is nothing.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="72" />
        <source>Downwind shift</source>
        <translation>Downwind shift</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="74" />
        <source>x of the floor's centre: the strips drift downwind (+x) as they fall.</source>
        <translation>x of the floor's centre: the strips drift downwind (+x) as they fall.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="76" />
        <source>Depth (z)</source>
        <translation>Depth (z)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="78" />
        <source>Friction</source>
        <translation>Friction</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="79" />
        <source>Coulomb coefficient: the wind must beat it to drag the strips across (seed §5.5).</source>
        <translation>Coulomb coefficient: the wind must beat it to drag the strips across (seed §5.5).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="86" />
        <source>Look</source>
        <translation>Look</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="87" />
        <source>Strip tint</source>
        <translation>Strip tint</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="88" />
        <source>Multiplies the strips' icon textures.</source>
        <translation>Multiplies the strips' icon textures.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="89" />
        <source>Sky, top</source>
        <translation>Sky, top</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="91" />
        <source>Sky, bottom</source>
        <translation>Sky, bottom</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="92" />
        <source>The void under the floor.</source>
        <translation>The void under the floor.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="100" />
        <source>Let the next strips go.</source>
        <translation>Let the next strips go.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="101" />
        <source>Release all</source>
        <translation>Release all</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="102" />
        <source>Let every strip still hanging go.</source>
        <translation>Let every strip still hanging go.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="146" />
        <source>scene: %1 poles × %2 strips × %3×%4 particles is %5 particles, above the maximum %6</source>
        <translation>scene: %1 poles × %2 strips × %3×%4 particles is %5 particles, above the maximum %6</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="160" />
        <source>scene.width: %1 strips %2 m wide do not fit side by side on a %3 m pole</source>
        <translation>scene.width: %1 strips %2 m wide do not fit side by side on a %3 m pole</translation>
    </message>
</context>
<context>
    <name>telar::TheatreScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="41" />
        <source>Curtain (each half)</source>
        <translation>Curtain (each half)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="41" />
        <source>Mass of each half</source>
        <translation>Mass of each half</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="43" />
        <source>Stage</source>
        <translation>Stage</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="44" />
        <source>Rail height</source>
        <translation>Rail height</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="45" />
        <source>Height of the curtain rail above the stage floor.</source>
        <translation>Height of the curtain rail above the stage floor.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="47" />
        <source>Gather when closed</source>
        <translation>Gather when closed</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="48" />
        <source>Pin spacing over the cloth's rest spacing when the curtain is closed: below 1 the cloth hangs in folds (seed §5.4: "a una distancia menor que la que les correspondería si la tela estuviese estirada").</source>
        <translation>Pin spacing over the cloth's rest spacing when the curtain is closed: below 1 the cloth hangs in folds (seed §5.4: "a una distancia menor que la que les correspondería si la tela estuviese estirada").</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="52" />
        <source>Gather when open</source>
        <translation>Gather when open</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="53" />
        <source>Pin spacing over the rest spacing when the curtain is fully open.</source>
        <translation>Pin spacing over the rest spacing when the curtain is fully open.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="55" />
        <source>Pin speed v</source>
        <translation>Pin speed v</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="56" />
        <source>Speed of the second pin; the others move at 0, v, 2v, 4v and 8v from the outer edge inwards (seed §5.4).</source>
        <translation>Speed of the second pin; the others move at 0, v, 2v, 4v and 8v from the outer edge inwards (seed §5.4).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="60" />
        <source>Centre overlap</source>
        <translation>Centre overlap</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="61" />
        <source>How far each closed half reaches past the centre line; the halves hang one behind the other.</source>
        <translation>How far each closed half reaches past the centre line; the halves hang one behind the other.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="64" />
        <source>Floor friction</source>
        <translation>Floor friction</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="65" />
        <source>Coulomb coefficient of the stage floor for the hem.</source>
        <translation>Coulomb coefficient of the stage floor for the hem.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="68" />
        <source>Look</source>
        <translation>Look</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="69" />
        <source>Curtain texture</source>
        <translation>Curtain texture</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="71" />
        <source>Images (*.png *.jpg *.jpeg)</source>
        <translation>Images (*.png *.jpg *.jpeg)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="72" />
        <source>Image over each half; empty for a plain colour.</source>
        <translation>Image over each half; empty for a plain colour.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="73" />
        <source>Curtain colour</source>
        <translation>Curtain colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="74" />
        <source>Tint over the texture, or the colour when there is no texture (e.g. #8b0a1a).</source>
        <translation>Tint over the texture, or the colour when there is no texture (e.g. #8b0a1a).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="77" />
        <source>Proscenium colour</source>
        <translation>Proscenium colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="79" />
        <source>Trim colour</source>
        <translation>Trim colour</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="87" />
        <source>Open</source>
        <translation>Open</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="88" />
        <source>Draw both halves apart, towards the wings.</source>
        <translation>Draw both halves apart, towards the wings.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="89" />
        <source>Close</source>
        <translation>Close</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="90" />
        <source>Draw both halves together.</source>
        <translation>Draw both halves together.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="91" />
        <source>Stop</source>
        <translation>Stop</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="92" />
        <source>Stop the curtain where it is.</source>
        <translation>Stop the curtain where it is.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="130" />
        <source>scene.railHeight: each half (%1 m tall) does not fit under a rail %2 m high</source>
        <translation>scene.railHeight: each half (%1 m tall) does not fit under a rail %2 m high</translation>
    </message>
</context>
<context>
    <name>telar::WindForcePlugin</name>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="9" />
        <source>Wind</source>
        <translation>Wind</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="10" />
        <source>Air</source>
        <translation>Air</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="11" />
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="37" />
        <source>Gusts</source>
        <translation>Gusts</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="12" />
        <source>Velocity</source>
        <translation>Velocity</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="14" />
        <source>Full wind velocity once ramped up (6 m/s is a moderate breeze).</source>
        <translation>Full wind velocity once ramped up (6 m/s is a moderate breeze).</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="16" />
        <source>Ramp-up time</source>
        <translation>Ramp-up time</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="18" />
        <source>Time for the wind to grow smoothly from calm to full speed (seed §5.1: "un viento gradual"); 0 = at once.</source>
        <translation>Time for the wind to grow smoothly from calm to full speed (seed §5.1: "un viento gradual"); 0 = at once.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="22" />
        <source>Turbulence</source>
        <translation>Turbulence</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="23" />
        <source>Relative amplitude of the slow, smooth wobble of wind speed and direction.</source>
        <translation>Relative amplitude of the slow, smooth wobble of wind speed and direction.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="26" />
        <source>Pressure coefficient</source>
        <translation>Pressure coefficient</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="28" />
        <source>c_n in f = A c_n |w·n| (w·n) n: about ½ ρ_air C_d (0.6 for air).</source>
        <translation>c_n in f = A c_n |w·n| (w·n) n: about ½ ρ_air C_d (0.6 for air).</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="31" />
        <source>Skin friction coefficient</source>
        <translation>Skin friction coefficient</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="33" />
        <source>c_t of the friction of the wind sliding along the cloth: pulls a flag taut downwind.</source>
        <translation>c_t of the friction of the wind sliding along the cloth: pulls a flag taut downwind.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="38" />
        <source>Random lulls now and then, different for every cloth (seed §5.1, §5.1.2: "viento racheado").</source>
        <translation>Random lulls now and then, different for every cloth (seed §5.1, §5.1.2: "viento racheado").</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="41" />
        <source>Mean interval</source>
        <translation>Mean interval</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="42" />
        <source>Average time between two lulls.</source>
        <translation>Average time between two lulls.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="45" />
        <source>Lull duration</source>
        <translation>Lull duration</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="46" />
        <source>Average length of a lull.</source>
        <translation>Average length of a lull.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="48" />
        <source>Lull strength</source>
        <translation>Lull strength</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="49" />
        <source>Fraction of the wind left at the bottom of a lull (0 = calm).</source>
        <translation>Fraction of the wind left at the bottom of a lull (0 = calm).</translation>
    </message>
</context>
<context>
    <name>telar::cli</name>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="151" />
        <source>recording: %1 (%2 bytes, format %3.%4, written by Telar %5)
</source>
        <translation>recording: %1 (%2 bytes, format %3.%4, written by Telar %5)
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="156" />
        <location filename="../app/cli/RecordingCommands.cpp" line="168" />
        <source>?</source>
        <translation>?</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="162" />
        <source>integrator %1, %2 substeps, seed %3, %4 forces; </source>
        <translation>integrator %1, %2 substeps, seed %3, %4 forces; </translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="167" />
        <source>scene: %1 (%2description: %3 bytes)
</source>
        <translation>scene: %1 (%2description: %3 bytes)
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="170" />
        <source>frames: %1 at %2 fps, %3 s (t = %4 to %5 s), %6 bytes each; dt %7 s
</source>
        <translation>frames: %1 at %2 fps, %3 s (t = %4 to %5 s), %6 bytes each; dt %7 s
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="177" />
        <source>largest strain: %1 %%2
</source>
        <translation>largest strain: %1 %%2
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="179" />
        <source>  WARNING: above the warning level of %1 % (simulation.warnStrain)</source>
        <translation>  WARNING: above the warning level of %1 % (simulation.warnStrain)</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="183" />
        <source>cloths: %1
</source>
        <translation>cloths: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="187" />
        <source>, texture %1</source>
        <translation>, texture %1</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="189" />
        <source>  %1: %2x%3 grid, %4 vertices, %5 triangles%6
</source>
        <translation>  %1: %2x%3 grid, %4 vertices, %5 triangles%6
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="200" />
        <source>bodies: %1%2
</source>
        <translation>bodies: %1%2
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="203" />
        <source>actions: %1
</source>
        <translation>actions: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="206" />
        <source> (off)</source>
        <translation> (off)</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="207" />
        <source>drag events: %1
</source>
        <translation>drag events: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="208" />
        <source>damage: %1
</source>
        <translation>damage: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="209" />
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="213" />
        <source>warning: %1
</source>
        <translation>warning: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="78" />
        <source> (%1 plugin file(s) failed to load: see telar-cli plugins)</source>
        <translation> (%1 plugin file(s) failed to load: see telar-cli plugins)</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="204" />
        <source>unknown plugin "%1" (scenes: %2; forces: %3)%4</source>
        <translation>unknown plugin "%1" (scenes: %2; forces: %3)%4</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="343" />
        <source>"%1" is neither a scene id (available: %2) nor a scene file%3</source>
        <translation>"%1" is neither a scene id (available: %2) nor a scene file%3</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="362" />
        <source>--action %1: expected T:ID or T:ID:on|off (e.g. 2.5:cut-wind)</source>
        <translation>--action %1: expected T:ID or T:ID:on|off (e.g. 2.5:cut-wind)</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="365" />
        <source>--action %1: "%2" is not a time in seconds &gt;= 0</source>
        <translation>--action %1: "%2" is not a time in seconds &gt;= 0</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="373" />
        <source>--action %1: "%2" is not on or off</source>
        <translation>--action %1: "%2" is not on or off</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="391" />
        <source>--set %1: expected KEY=VALUE (e.g. scene.columns=32, simulation.dt=0.001, force.2.velocity=[8,0,0] for the flag's wind; telar-cli schema SCENE lists a scene's keys and forces)</source>
        <translation>--set %1: expected KEY=VALUE (e.g. scene.columns=32, simulation.dt=0.001, force.2.velocity=[8,0,0] for the flag's wind; telar-cli schema SCENE lists a scene's keys and forces)</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="407" />
        <source>--set %1: %2</source>
        <translation>--set %1: %2</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="599" />
        <source>--action %1: at %2 s, after the last step of the run starts (%3 s: --duration %4 s ends at %5 s, in steps of simulation.dt = %6 s); it would never happen</source>
        <translation>--action %1: at %2 s, after the last step of the run starts (%3 s: --duration %4 s ends at %5 s, in steps of simulation.dt = %6 s); it would never happen</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="678" />
        <source>the cloth stretched to %1 % strain, above the warning level of %2 % (simulation.warnStrain): the result is not a believable cloth</source>
        <translation>the cloth stretched to %1 % strain, above the warning level of %2 % (simulation.warnStrain): the result is not a believable cloth</translation>
    </message>
</context>
<context>
    <name>telar::clothparams</name>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="185" />
        <location filename="../core/sdk/ClothParams.cpp" line="186" />
        <source>particles</source>
        <translation>particles</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="185" />
        <source>Particles along the cloth's width.</source>
        <translation>Particles along the cloth's width.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="184" />
        <source>Columns</source>
        <translation>Columns</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="96" />
        <location filename="../core/sdk/ClothParams.cpp" line="103" />
        <location filename="../core/sdk/ClothParams.cpp" line="105" />
        <source>Fabric</source>
        <translation>Fabric</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="86" />
        <source>Springs (per-spring constants)</source>
        <translation>Springs (per-spring constants)</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="90" />
        <source>Custom fabric</source>
        <translation>Custom fabric</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="98" />
        <source>What the cloth is made of: a preset in physical units (its mass from the fabric), or the per-spring constants and the mass above.</source>
        <translation>What the cloth is made of: a preset in physical units (its mass from the fabric), or the per-spring constants and the mass above.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="106" />
        <source>What the cloth is made of. A fabric is in physical units and behaves the same at every resolution; its values and their sources are in docs/fabrics.md and `telar-cli fabrics`. "Springs" uses the per-spring constants and the total mass; "Custom fabric" the values below.</source>
        <translation>What the cloth is made of. A fabric is in physical units and behaves the same at every resolution; its values and their sources are in docs/fabrics.md and `telar-cli fabrics`. "Springs" uses the per-spring constants and the total mass; "Custom fabric" the values below.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="110" />
        <source>Internal forces</source>
        <translation>Internal forces</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="111" />
        <source>Springs and bending elements</source>
        <translation>Springs and bending elements</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="112" />
        <source>The study's energies (§2)</source>
        <translation>The study's energies (§2)</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="114" />
        <source>How a fabric's internal forces are made: springs and bending elements for the actual cells, or the study's particle energies (repel, stretch, bend, trellis; Breen, House &amp; Wozny 1994), which need an explicit integrator and a small time step. Not used with "Springs" as the fabric.</source>
        <translation>How a fabric's internal forces are made: springs and bending elements for the actual cells, or the study's particle energies (repel, stretch, bend, trellis; Breen, House &amp; Wozny 1994), which need an explicit integrator and a small time step. Not used with "Springs" as the fabric.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="129" />
        <source>Used when the fabric is "Custom fabric".</source>
        <translation>Used when the fabric is "Custom fabric".</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="175" />
        <source>fabricModel: "%1" needs a fabric in physical units (fabric is "springs")</source>
        <translation>fabricModel: "%1" needs a fabric in physical units (fabric is "springs")</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="186" />
        <source>Rows</source>
        <translation>Rows</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="187" />
        <source>Particles along the cloth's height.</source>
        <translation>Particles along the cloth's height.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="188" />
        <source>Width</source>
        <translation>Width</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="189" />
        <source>Rest width of the cloth.</source>
        <translation>Rest width of the cloth.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="191" />
        <source>Height</source>
        <translation>Height</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="193" />
        <source>Rest height of the cloth. Cells are best kept near square: width / (columns − 1) ≈ height / (rows − 1).</source>
        <translation>Rest height of the cloth. Cells are best kept near square: width / (columns − 1) ≈ height / (rows − 1).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="196" />
        <source>Total mass</source>
        <translation>Total mass</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="198" />
        <source>Mass of the cloth, spread evenly over its particles.</source>
        <translation>Mass of the cloth, spread evenly over its particles.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="205" />
        <source>Springs</source>
        <translation>Springs</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="218" />
        <source>%1 stiffness</source>
        <translation>%1 stiffness</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="220" />
        <source>Hooke constant k of the %1. Per spring: a finer grid needs stiffer springs for the same fabric, and a smaller time step.</source>
        <translation>Hooke constant k of the %1. Per spring: a finer grid needs stiffer springs for the same fabric, and a smaller time step.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="229" />
        <source>Damping along the spring axis of the %1: takes out vibration.</source>
        <translation>Damping along the spring axis of the %1: takes out vibration.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="227" />
        <source>%1 damping</source>
        <translation>%1 damping</translation>
    </message>
</context>
<context>
    <name>telar::desktop</name>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="59" />
        <source>Scene plugin '%1' is not installed: showing the look stored in the recording</source>
        <translation>Scene plugin '%1' is not installed: showing the look stored in the recording</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="69" />
        <source>The scene '%1' could not be rebuilt (%2): showing the look stored in the recording</source>
        <translation>The scene '%1' could not be rebuilt (%2): showing the look stored in the recording</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="77" />
        <source>The installed '%1' plugin builds a different mesh: showing the look stored in the recording</source>
        <translation>The installed '%1' plugin builds a different mesh: showing the look stored in the recording</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="175" />
        <source>cannot resume: the scene now has %1 cloth(s), the recording %2</source>
        <translation>cannot resume: the scene now has %1 cloth(s), the recording %2</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="192" />
        <source>cannot resume: cloth %1 now has %2 particles, the recording %3 (a mesh-size parameter changed)</source>
        <translation>cannot resume: cloth %1 now has %2 particles, the recording %3 (a mesh-size parameter changed)</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="221" />
        <source>Resumed with a rebuilt scene: state copied from the frame</source>
        <translation>Resumed with a rebuilt scene: state copied from the frame</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="222" />
        <source>The recording does not re-run to this frame (it had live edits): velocities estimated from the frames</source>
        <translation>The recording does not re-run to this frame (it had live edits): velocities estimated from the frames</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="38" />
        <source>texture '%1' does not exist</source>
        <translation>texture '%1' does not exist</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="43" />
        <source>texture '%1': %2</source>
        <translation>texture '%1': %2</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="45" />
        <source>texture '%1' is not a regular file</source>
        <translation>texture '%1' is not a regular file</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="47" />
        <source>texture '%1' cannot be read (permissions)</source>
        <translation>texture '%1' cannot be read (permissions)</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="49" />
        <source>texture '%1' is too large (%2 MB; at most %3 MB)</source>
        <translation>texture '%1' is too large (%2 MB; at most %3 MB)</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="55" />
        <source>texture '%1' is not an image Qt can read (%2)</source>
        <translation>texture '%1' is not an image Qt can read (%2)</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="58" />
        <source>texture '%1' is %2×%3 pixels; at most %4 a side</source>
        <translation>texture '%1' is %2×%3 pixels; at most %4 a side</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="64" />
        <source>texture '%1' has no pixels</source>
        <translation>texture '%1' has no pixels</translation>
    </message>
</context>
<context>
    <name>telar::desktop::ClothMesh</name>
    <message>
        <location filename="../app/desktop/ClothMesh.cpp" line="273" />
        <source>texture '%1' could not be decoded</source>
        <translation>texture '%1' could not be decoded</translation>
    </message>
</context>
<context>
    <name>telar::desktop::CommandLine</name>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="17" />
        <source>usage: telar [FILE] [--scene ID] [--grab PNG [--after SECONDS]] [--size WxH]
             [--set KEY=VALUE]... [--paused] [--measure SECONDS]
       telar --help | --version
  FILE              a .telar scene file to open, or a .telarrec recording to play
  --scene ID        start a new scene of this type (default: flag)
  --grab PNG        simulate, save a capture of the viewport to PNG and quit
  --after SECONDS   simulated time of the capture (exact, not wall-clock; default 0)
  --size WxH        viewport size of the capture / window size, e.g. 1280x720
  --set KEY=VALUE   set a parameter first, e.g. --set scene.columns=40
                    (telar-cli schema SCENE_ID lists the keys)
  --paused          do not start playing
  --measure SECONDS play for SECONDS, print frame and step rates as JSON, quit
  --hide-cloths     with --grab: leave the cloths out (to measure their coverage)
  --view MODE       draw cloths as shaded (default), wireframe, particles, springs
                    or strain (a heat map of the springs' stretch)
  --play REC        show a recording (.telarrec); with --grab, capture it
  --at SECONDS      with --play: the recording's time to show (default: start)
  --export REC --format png|mp4|obj-pc2 -o OUT
                    export a recording (png: a new folder of frames) and quit
exit codes: 0 done, 2 bad input (or no display to open the window on),
            3 the simulation became unhealthy, 4 could not render or write a file
</source>
        <translation>usage: telar [FILE] [--scene ID] [--grab PNG [--after SECONDS]] [--size WxH]
             [--set KEY=VALUE]... [--paused] [--measure SECONDS]
       telar --help | --version
  FILE              a .telar scene file to open, or a .telarrec recording to play
  --scene ID        start a new scene of this type (default: flag)
  --grab PNG        simulate, save a capture of the viewport to PNG and quit
  --after SECONDS   simulated time of the capture (exact, not wall-clock; default 0)
  --size WxH        viewport size of the capture / window size, e.g. 1280x720
  --set KEY=VALUE   set a parameter first, e.g. --set scene.columns=40
                    (telar-cli schema SCENE_ID lists the keys)
  --paused          do not start playing
  --measure SECONDS play for SECONDS, print frame and step rates as JSON, quit
  --hide-cloths     with --grab: leave the cloths out (to measure their coverage)
  --view MODE       draw cloths as shaded (default), wireframe, particles, springs
                    or strain (a heat map of the springs' stretch)
  --play REC        show a recording (.telarrec); with --grab, capture it
  --at SECONDS      with --play: the recording's time to show (default: start)
  --export REC --format png|mp4|obj-pc2 -o OUT
                    export a recording (png: a new folder of frames) and quit
exit codes: 0 done, 2 bad input (or no display to open the window on),
            3 the simulation became unhealthy, 4 could not render or write a file
</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="51" />
        <source>%1 needs a value</source>
        <translation>%1 needs a value</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="60" />
        <source>%1: '%2' is not a number of seconds &gt;= 0</source>
        <translation>%1: '%2' is not a number of seconds &gt;= 0</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="79" />
        <source>--scene: empty scene id</source>
        <translation>--scene: empty scene id</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="85" />
        <source>--view: "%1" is not shaded, wireframe, particles, springs or strain</source>
        <translation>--view: "%1" is not shaded, wireframe, particles, springs or strain</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="91" />
        <source>--grab: empty file name</source>
        <translation>--grab: empty file name</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="103" />
        <location filename="../app/desktop/CommandLine.cpp" line="122" />
        <source>%1: empty file name</source>
        <translation>%1: empty file name</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="116" />
        <source>--format: '%1' is not png, mp4 or obj-pc2</source>
        <translation>--format: '%1' is not png, mp4 or obj-pc2</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="130" />
        <source>--measure: needs a duration &gt; 0</source>
        <translation>--measure: needs a duration &gt; 0</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="139" />
        <source>--size: '%1' is not WxH with 16..8192 pixels each (e.g. 1280x720)</source>
        <translation>--size: '%1' is not WxH with 16..8192 pixels each (e.g. 1280x720)</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="146" />
        <source>--set: '%1' is not KEY=VALUE</source>
        <translation>--set: '%1' is not KEY=VALUE</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="149" />
        <source>unknown option '%1'</source>
        <translation>unknown option '%1'</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="152" />
        <source>more than one file given ('%1' and '%2')</source>
        <translation>more than one file given ('%1' and '%2')</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="163" />
        <source>give either a FILE or --scene, not both</source>
        <translation>give either a FILE or --scene, not both</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="165" />
        <source>--at only makes sense with --play</source>
        <translation>--at only makes sense with --play</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="167" />
        <source>--export needs --format png|mp4|obj-pc2 and -o OUT</source>
        <translation>--export needs --format png|mp4|obj-pc2 and -o OUT</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="169" />
        <source>--format and -o only make sense with --export</source>
        <translation>--format and -o only make sense with --export</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="171" />
        <source>give either --play REC or a scene, not both</source>
        <translation>give either --play REC or a scene, not both</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="173" />
        <source>--after only makes sense with --grab</source>
        <translation>--after only makes sense with --grab</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="175" />
        <source>--hide-cloths only makes sense with --grab</source>
        <translation>--hide-cloths only makes sense with --grab</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="177" />
        <source>--grab and --measure cannot be combined</source>
        <translation>--grab and --measure cannot be combined</translation>
    </message>
</context>
<context>
    <name>telar::desktop::DiagnosticsDock</name>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="87" />
        <source>Diagnostics</source>
        <translation>Diagnostics</translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="88" />
        <source>Kinetic energy (J)</source>
        <translation>Kinetic energy (J)</translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="89" />
        <source>Largest strain</source>
        <translation>Largest strain</translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="90" />
        <source>Steps per second (not recorded)</source>
        <translation>Steps per second (not recorded)</translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="91" />
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="101" />
        <source>Steps per second</source>
        <translation>Steps per second</translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="92" />
        <source>Plotted against simulated time (s)</source>
        <translation>Plotted against simulated time (s)</translation>
    </message>
</context>
<context>
    <name>telar::desktop::Document</name>
    <message>
        <location filename="../app/desktop/Document.cpp" line="28" />
        <source>Untitled</source>
        <translation>Untitled</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="30" />
        <source>Untitled %1</source>
        <translation>Untitled %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="147" />
        <location filename="../app/desktop/Document.cpp" line="157" />
        <source>%1: no such parameter</source>
        <translation>%1: no such parameter</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="254" />
        <source>Enabled</source>
        <translation>Enabled</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="231" />
        <location filename="../app/desktop/Document.cpp" line="256" />
        <source>Change %1</source>
        <translation>Change %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="276" />
        <location filename="../app/desktop/Document.cpp" line="323" />
        <source>Add %1</source>
        <translation>Add %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="285" />
        <location filename="../app/desktop/Document.cpp" line="332" />
        <source>Remove %1</source>
        <translation>Remove %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="296" />
        <source>Move %1</source>
        <translation>Move %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="303" />
        <source>Store camera</source>
        <translation>Store camera</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="316" />
        <source>Pin particle (%1, %2)</source>
        <translation>Pin particle (%1, %2)</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="317" />
        <source>Unpin particle (%1, %2)</source>
        <translation>Unpin particle (%1, %2)</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="341" />
        <source>Edit %1</source>
        <translation>Edit %1</translation>
    </message>
</context>
<context>
    <name>telar::desktop::ExportDialog</name>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="34" />
        <location filename="../app/desktop/ExportDialog.cpp" line="94" />
        <location filename="../app/desktop/ExportDialog.cpp" line="189" />
        <source>Export Recording</source>
        <translation>Export Recording</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="38" />
        <source>OBJ + PC2 point cache (Blender, Maya, 3ds Max)</source>
        <translation>OBJ + PC2 point cache (Blender, Maya, 3ds Max)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="40" />
        <source>PNG image sequence</source>
        <translation>PNG image sequence</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="41" />
        <source>MP4 video (ffmpeg)</source>
        <translation>MP4 video (ffmpeg)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="42" />
        <source>Format:</source>
        <translation>Format:</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="46" />
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="49" />
        <source>Output:</source>
        <translation>Output:</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="59" />
        <source>Image size:</source>
        <translation>Image size:</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="64" />
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="73" />
        <source>Export Video</source>
        <translation>Export Video</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="75" />
        <source>MP4 video (*.mp4)</source>
        <translation>MP4 video (*.mp4)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="76" />
        <source>Export to Folder</source>
        <translation>Export to Folder</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="79" />
        <source>%1 frames</source>
        <translation>%1 frames</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/ExportDialog.cpp" line="103" />
        <source>Exported %1: %n file(s) in %2.</source>
        <translation>
            <numerusform>Exported %1: %n file(s) in %2.</numerusform>
            <numerusform>Exported %1: %n file(s) in %2.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="95" />
        <source>Open Folder</source>
        <translation>Open Folder</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="106" />
        <source>Warning: %1.</source>
        <translation>Warning: %1.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="151" />
        <source>recording</source>
        <translation>recording</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="168" />
        <source>One OBJ (the mesh at frame 0) and one PC2 (every frame) per cloth, into the output folder.</source>
        <translation>One OBJ (the mesh at frame 0) and one PC2 (every frame) per cloth, into the output folder.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="171" />
        <source>One PNG per frame into a new folder (created at the end).</source>
        <translation>One PNG per frame into a new folder (created at the end).</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="173" />
        <source>ffmpeg is not installed: MP4 export is not available. Export a PNG sequence instead.</source>
        <translation>ffmpeg is not installed: MP4 export is not available. Export a PNG sequence instead.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="176" />
        <source>H.264 video at the recording's frame rate, encoded by ffmpeg.</source>
        <translation>H.264 video at the recording's frame rate, encoded by ffmpeg.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="199" />
        <source>choose where to export to</source>
        <translation>choose where to export to</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="200" />
        <source>Exporting %1…</source>
        <translation>Exporting %1…</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="200" />
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
</context>
<context>
    <name>telar::desktop::FileEditor</name>
    <message>
        <location filename="../app/desktop/FileEditor.cpp" line="17" />
        <source>No file</source>
        <translation>No file</translation>
    </message>
    <message>
        <location filename="../app/desktop/FileEditor.cpp" line="19" />
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <location filename="../app/desktop/FileEditor.cpp" line="20" />
        <source>Choose a file</source>
        <translation>Choose a file</translation>
    </message>
</context>
<context>
    <name>telar::desktop::ForceListWidget</name>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="116" />
        <source>Add</source>
        <translation>Add</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="117" />
        <source>Add a force from any loaded force plugin</source>
        <translation>Add a force from any loaded force plugin</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="41" />
        <source>No force plugins loaded</source>
        <translation>No force plugins loaded</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="118" />
        <source>Remove the selected force</source>
        <translation>Remove the selected force</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="119" />
        <source>Move the selected force up (forces are summed; order matters only for display and files)</source>
        <translation>Move the selected force up (forces are summed; order matters only for display and files)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="121" />
        <source>Move the selected force down</source>
        <translation>Move the selected force down</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="122" />
        <source>Forces acting on the scene; untick one to switch it off</source>
        <translation>Forces acting on the scene; untick one to switch it off</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="145" />
        <source>%1 (not loaded)</source>
        <translation>%1 (not loaded)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="149" />
        <source>The plugin of this force is not loaded</source>
        <translation>The plugin of this force is not loaded</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="170" />
        <source>Add a force with the Add button.</source>
        <translation>Add a force with the Add button.</translation>
    </message>
</context>
<context>
    <name>telar::desktop::MainWindow</name>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="151" />
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="138" />
        <source>&amp;Pause</source>
        <translation>&amp;Pause</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="151" />
        <location filename="../app/desktop/MainWindow.cpp" line="215" />
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="138" />
        <source>&amp;Play</source>
        <translation>&amp;Play</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="189" />
        <source>&amp;Open…</source>
        <translation>&amp;Open…</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="196" />
        <source>&amp;Save</source>
        <translation>&amp;Save</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="199" />
        <source>Save &amp;As…</source>
        <translation>Save &amp;As…</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="201" />
        <source>&amp;Revert</source>
        <translation>&amp;Revert</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="203" />
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="206" />
        <source>&amp;Undo</source>
        <translation>&amp;Undo</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="210" />
        <source>&amp;Redo</source>
        <translation>&amp;Redo</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="212" />
        <source>Ctrl+Y</source>
        <translation>Ctrl+Y</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="217" />
        <source>Ctrl+Space</source>
        <translation>Ctrl+Space</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="219" />
        <source>Play or pause the simulation (F5)</source>
        <translation>Play or pause the simulation (F5)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="221" />
        <source>S&amp;tep</source>
        <translation>S&amp;tep</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="223" />
        <source>Pause and advance by one time step (F6)</source>
        <translation>Pause and advance by one time step (F6)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="228" />
        <source>&amp;Reset</source>
        <translation>&amp;Reset</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="228" />
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="230" />
        <source>Restart the scene from time 0 with the current parameters (Ctrl+R)</source>
        <translation>Restart the scene from time 0 with the current parameters (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="236" />
        <source>Reset &amp;View</source>
        <translation>Reset &amp;View</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="237" />
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="238" />
        <source>Back to the scene's camera (Ctrl+0)</source>
        <translation>Back to the scene's camera (Ctrl+0)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="241" />
        <source>&amp;Frame All</source>
        <translation>&amp;Frame All</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="242" />
        <source>Look at everything in the scene from the current direction (F)</source>
        <translation>Look at everything in the scene from the current direction (F)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="245" />
        <source>Show &amp;Forces</source>
        <translation>Show &amp;Forces</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="248" />
        <source>Arrows for the wind, constant forces and attractors</source>
        <translation>Arrows for the wind, constant forces and attractors</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="250" />
        <source>Frame &amp;Selected</source>
        <translation>Frame &amp;Selected</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="251" />
        <source>Shift+F</source>
        <translation>Shift+F</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="253" />
        <source>Look at the object selected in the Objects dock from the current direction (Shift+F)</source>
        <translation>Look at the object selected in the Objects dock from the current direction (Shift+F)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="256" />
        <source>&amp;Grab Cloth</source>
        <translation>&amp;Grab Cloth</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="259" />
        <source>Drag the cloth with the left button while the simulation plays; a drag beside the cloth still orbits. Ctrl+click pins or unpins a particle. (G)</source>
        <translation>Drag the cloth with the left button while the simulation plays; a drag beside the cloth still orbits. Ctrl+click pins or unpins a particle. (G)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="265" />
        <source>&amp;Shaded</source>
        <translation>&amp;Shaded</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="266" />
        <source>&amp;Wireframe</source>
        <translation>&amp;Wireframe</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="267" />
        <source>&amp;Particles</source>
        <translation>&amp;Particles</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="268" />
        <source>Sp&amp;rings</source>
        <translation>Sp&amp;rings</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="269" />
        <source>S&amp;train Map</source>
        <translation>S&amp;train Map</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="281" />
        <source>&amp;Store Camera in Scene</source>
        <translation>&amp;Store Camera in Scene</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="282" />
        <source>Save the current view with the scene as its starting camera</source>
        <translation>Save the current view with the scene as its starting camera</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="284" />
        <source>&amp;Plugins…</source>
        <translation>&amp;Plugins…</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="286" />
        <source>&amp;About Telar</source>
        <translation>&amp;About Telar</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="291" />
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="292" />
        <source>&amp;New from Template</source>
        <translation>&amp;New from Template</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="307" />
        <source>No scene plugins loaded</source>
        <translation>No scene plugins loaded</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="309" />
        <source>Open &amp;Recent</source>
        <translation>Open &amp;Recent</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="318" />
        <source>&amp;Edit</source>
        <translation>&amp;Edit</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="322" />
        <source>&amp;Simulation</source>
        <translation>&amp;Simulation</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="327" />
        <source>S&amp;cene</source>
        <translation>S&amp;cene</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="330" />
        <source>&amp;View</source>
        <translation>&amp;View</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="336" />
        <source>&amp;Draw Cloth As</source>
        <translation>&amp;Draw Cloth As</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="346" />
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="350" />
        <source>Main</source>
        <translation>Main</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="357" />
        <source>Start a new scene of any type</source>
        <translation>Start a new scene of any type</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="374" />
        <source>Scene Actions</source>
        <translation>Scene Actions</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="381" />
        <location filename="../app/desktop/MainWindow.cpp" line="639" />
        <location filename="../app/desktop/MainWindow.cpp" line="653" />
        <source>Scene</source>
        <translation>Scene</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="391" />
        <source>Objects</source>
        <translation>Objects</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="400" />
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="152" />
        <source>Forces</source>
        <translation>Forces</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="406" />
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="149" />
        <source>Simulation</source>
        <translation>Simulation</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="461" />
        <source>Simulated time</source>
        <translation>Simulated time</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="462" />
        <source>Frames drawn per second</source>
        <translation>Frames drawn per second</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="463" />
        <location filename="../app/desktop/MainWindow.cpp" line="886" />
        <source>Simulation steps per second</source>
        <translation>Simulation steps per second</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="464" />
        <source>Particles simulated</source>
        <translation>Particles simulated</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="355" />
        <location filename="../app/desktop/MainWindow.cpp" line="478" />
        <source>New Scene</source>
        <translation>New Scene</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="141" />
        <source>The cloth follows the mouse while the simulation plays (F5)</source>
        <translation>The cloth follows the mouse while the simulation plays (F5)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="490" />
        <source>Open</source>
        <translation>Open</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="504" />
        <source>Save</source>
        <translation>Save</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="507" />
        <location filename="../app/desktop/MainWindow.cpp" line="524" />
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="519" />
        <source>Save As</source>
        <translation>Save As</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="533" />
        <location filename="../app/desktop/MainWindow.cpp" line="576" />
        <source>Revert</source>
        <translation>Revert</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="555" />
        <source>Unsaved Changes</source>
        <translation>Unsaved Changes</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="556" />
        <source>%1 has unsaved changes. Save them first?</source>
        <translation>%1 has unsaved changes. Save them first?</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="564" />
        <source>Open Scene</source>
        <translation>Open Scene</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="571" />
        <source>Save Scene</source>
        <translation>Save Scene</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="577" />
        <source>Discard every change since %1 was last saved?</source>
        <translation>Discard every change since %1 was last saved?</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="612" />
        <source>No recent files</source>
        <translation>No recent files</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="615" />
        <source>&amp;Clear List</source>
        <translation>&amp;Clear List</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="638" />
        <source>Scene: %1</source>
        <translation>Scene: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="681" />
        <source>%1. It is drawn in its plain colour until the texture is fixed.</source>
        <translation>%1. It is drawn in its plain colour until the texture is fixed.</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="692" />
        <source>Texture</source>
        <translation>Texture</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="693" />
        <source>%1.

The surface is drawn in its plain colour until the texture is fixed.</source>
        <translation>%1.

The surface is drawn in its plain colour until the texture is fixed.</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="771" />
        <source>This scene has no actions</source>
        <translation>This scene has no actions</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="858" />
        <source>⚠ Simulation stopped: %1 — change a parameter or Reset</source>
        <translation>⚠ Simulation stopped: %1 — change a parameter or Reset</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="873" />
        <source>⚠ stretched %1 % (warning above %2 %)</source>
        <translation>⚠ stretched %1 % (warning above %2 %)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="876" />
        <source>The largest spring strain is above simulation.warnStrain: no real cloth stretches this far</source>
        <translation>The largest spring strain is above simulation.warnStrain: no real cloth stretches this far</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="879" />
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="880" />
        <source>%1 fps</source>
        <translation>%1 fps</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="881" />
        <source>%1 steps/s</source>
        <translation>%1 steps/s</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="885" />
        <source>Simulation steps per second — slower than real time</source>
        <translation>Simulation steps per second — slower than real time</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/MainWindow.cpp" line="888" />
        <source>%n particle(s)</source>
        <translation>
            <numerusform>%n particle</numerusform>
            <numerusform>%n particles</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="892" />
        <source>%1[*] — Telar</source>
        <translation>%1[*] — Telar</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="921" />
        <source>Select an added object in the Objects dock first</source>
        <translation>Select an added object in the Objects dock first</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="969" />
        <source>Unpinned particle (%1, %2)</source>
        <translation>Unpinned particle (%1, %2)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="970" />
        <source>Pinned particle (%1, %2)</source>
        <translation>Pinned particle (%1, %2)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="1032" />
        <source>About Telar</source>
        <translation>About Telar</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="1033" />
        <source>&lt;h3&gt;Telar %1&lt;/h3&gt;&lt;p&gt;Author and simulate cloth scenes: flags, curtains, strips and cloth dropped on spheres, as mass-spring systems (Provot 1995; Baraff &amp;amp; Witkin 1998).&lt;/p&gt;&lt;p&gt;Built with Qt %2 and Qt 3D.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Telar %1&lt;/h3&gt;&lt;p&gt;Author and simulate cloth scenes: flags, curtains, strips and cloth dropped on spheres, as mass-spring systems (Provot 1995; Baraff &amp;amp; Witkin 1998).&lt;/p&gt;&lt;p&gt;Built with Qt %2 and Qt 3D.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="59" />
        <source>Open Rec&amp;ording…</source>
        <translation>Open Rec&amp;ording…</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="61" />
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="63" />
        <source>Save Recording &amp;As…</source>
        <translation>Save Recording &amp;As…</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="66" />
        <source>&amp;Export Recording…</source>
        <translation>&amp;Export Recording…</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="69" />
        <source>&amp;Record</source>
        <translation>&amp;Record</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="71" />
        <source>Ctrl+Shift+R</source>
        <translation>Ctrl+Shift+R</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="103" />
        <source>Recording %1</source>
        <translation>Recording %1</translation>
    </message>
</context>
<context>
    <name>telar::desktop::ObjectsDock</name>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="29" />
        <source>Sphere</source>
        <translation>Sphere</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="31" />
        <source>Box</source>
        <translation>Box</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="33" />
        <source>Capsule</source>
        <translation>Capsule</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="35" />
        <source>Mesh (OBJ)</source>
        <translation>Mesh (OBJ)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="39" />
        <location filename="../app/desktop/ObjectsDock.cpp" line="255" />
        <source>Cloth</source>
        <translation>Cloth</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="54" />
        <source>Shape</source>
        <translation>Shape</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="54" />
        <source>Contact</source>
        <translation>Contact</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="55" />
        <source>Look</source>
        <translation>Look</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="59" />
        <location filename="../app/desktop/ObjectsDock.cpp" line="64" />
        <location filename="../app/desktop/ObjectsDock.cpp" line="86" />
        <source>Centre</source>
        <translation>Centre</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="61" />
        <location filename="../app/desktop/ObjectsDock.cpp" line="74" />
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="66" />
        <source>Half extents</source>
        <translation>Half extents</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="70" />
        <source>End A</source>
        <translation>End A</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="72" />
        <source>End B</source>
        <translation>End B</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="77" />
        <source>Offset</source>
        <translation>Offset</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="79" />
        <source>Added to every vertex of the file</source>
        <translation>Added to every vertex of the file</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="80" />
        <source>Scale</source>
        <translation>Scale</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="81" />
        <source>Metres per unit of the file</source>
        <translation>Metres per unit of the file</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="82" />
        <source>Thickness</source>
        <translation>Thickness</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="83" />
        <source>The cloth stays this far from the mesh's triangles</source>
        <translation>The cloth stays this far from the mesh's triangles</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="88" />
        <source>Width</source>
        <translation>Width</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="89" />
        <source>Height</source>
        <translation>Height</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="90" />
        <source>Columns</source>
        <translation>Columns</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="91" />
        <source>Rows</source>
        <translation>Rows</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="92" />
        <source>Horizontal</source>
        <translation>Horizontal</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="93" />
        <source>In the xz plane (else upright, in xy)</source>
        <translation>In the xz plane (else upright, in xy)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="94" />
        <source>Mass</source>
        <translation>Mass</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="96" />
        <source>Pin first row</source>
        <translation>Pin first row</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="101" />
        <source>Friction μ</source>
        <translation>Friction μ</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="102" />
        <source>Coulomb friction of cloth on it</source>
        <translation>Coulomb friction of cloth on it</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="103" />
        <source>Colour</source>
        <translation>Colour</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="175" />
        <source>Add</source>
        <translation>Add</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="176" />
        <source>Add an object to the scene</source>
        <translation>Add an object to the scene</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="185" />
        <source>Mesh from OBJ File…</source>
        <translation>Mesh from OBJ File…</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="188" />
        <source>Add a Mesh Collider</source>
        <translation>Add a Mesh Collider</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="189" />
        <source>Wavefront OBJ (*.obj)</source>
        <translation>Wavefront OBJ (*.obj)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="192" />
        <source>Mesh</source>
        <translation>Mesh</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="195" />
        <source>Remove</source>
        <translation>Remove</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="197" />
        <source>Remove the selected object (the scene's own cannot be removed)</source>
        <translation>Remove the selected object (the scene's own cannot be removed)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="210" />
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="210" />
        <source>Type</source>
        <translation>Type</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="214" />
        <source>In the scene</source>
        <translation>In the scene</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="215" />
        <source>Added</source>
        <translation>Added</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="259" />
        <source>%1 × %2 particles</source>
        <translation>%1 × %2 particles</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="266" />
        <source>Sphere %1</source>
        <translation>Sphere %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="266" />
        <source>Body</source>
        <translation>Body</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="270" />
        <source>Floor</source>
        <translation>Floor</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="271" />
        <source>Pole</source>
        <translation>Pole</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="273" />
        <source>Obstacle</source>
        <translation>Obstacle</translation>
    </message>
</context>
<context>
    <name>telar::desktop::ParamEditor</name>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="49" />
        <source>Range: %1 to %2%3</source>
        <translation>Range: %1 to %2%3</translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="52" />
        <source>Unit: %1</source>
        <translation>Unit: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="56" />
        <source>Applies to the running simulation at once.</source>
        <translation>Applies to the running simulation at once.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="59" />
        <source>Applies at once: the forces are made again, the cloth keeps its motion.</source>
        <translation>Applies at once: the forces are made again, the cloth keeps its motion.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="62" />
        <source>Applies at once: the solver is made again, the cloth keeps its motion.</source>
        <translation>Applies at once: the solver is made again, the cloth keeps its motion.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="65" />
        <source>Changing it restarts the scene.</source>
        <translation>Changing it restarts the scene.</translation>
    </message>
</context>
<context>
    <name>telar::desktop::ParamForm</name>
    <message>
        <location filename="../app/desktop/ParamForm.cpp" line="21" />
        <source>General</source>
        <translation>General</translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamForm.cpp" line="47" />
        <source>No parameters.</source>
        <translation>No parameters.</translation>
    </message>
</context>
<context>
    <name>telar::desktop::PlaybackController</name>
    <message>
        <location filename="../app/desktop/PlaybackController.cpp" line="32" />
        <source>%1: the recording has no frames</source>
        <translation>%1: the recording has no frames</translation>
    </message>
</context>
<context>
    <name>telar::desktop::PluginsDialog</name>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="16" />
        <source>Plugins</source>
        <translation>Plugins</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="21" />
        <source>Plugin</source>
        <translation>Plugin</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="21" />
        <source>Id</source>
        <translation>Id</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="21" />
        <source>Version</source>
        <translation>Version</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="21" />
        <source>File / reason</source>
        <translation>File / reason</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="26" />
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="37" />
        <source>Scenes</source>
        <translation>Scenes</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="38" />
        <source>Forces</source>
        <translation>Forces</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="40" />
        <source>Failed (%1)</source>
        <translation>Failed (%1)</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="53" />
        <source>Searched: %1</source>
        <translation>Searched: %1</translation>
    </message>
</context>
<context>
    <name>telar::desktop::RecordingExport</name>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="47" />
        <source>the recording has no scene to show</source>
        <translation>the recording has no scene to show</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="65" />
        <source>no frame was rendered (Qt 3D needs an OpenGL-capable display, e.g. xvfb-run)</source>
        <translation>no frame was rendered (Qt 3D needs an OpenGL-capable display, e.g. xvfb-run)</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="111" />
        <source>folder '%1' does not exist</source>
        <translation>folder '%1' does not exist</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="116" />
        <source>'%1' is a file, not a folder</source>
        <translation>'%1' is a file, not a folder</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="118" />
        <source>folder '%1' is not empty</source>
        <translation>folder '%1' is not empty</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="134" />
        <source>cannot rename '%1' to '%2'</source>
        <translation>cannot rename '%1' to '%2'</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="144" />
        <source>ffmpeg is not installed: MP4 export needs it (export a PNG sequence instead)</source>
        <translation>ffmpeg is not installed: MP4 export needs it (export a PNG sequence instead)</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="147" />
        <source>'%1' is a folder, not a file</source>
        <translation>'%1' is a folder, not a file</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="150" />
        <source>cannot create a temporary folder: %1</source>
        <translation>cannot create a temporary folder: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="173" />
        <source>cannot start ffmpeg (%1)</source>
        <translation>cannot start ffmpeg (%1)</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="186" />
        <source>ffmpeg failed: %1</source>
        <translation>ffmpeg failed: %1</translation>
    </message>
</context>
<context>
    <name>telar::desktop::RecordingSession</name>
    <message>
        <location filename="../app/desktop/RecordingSession.cpp" line="32" />
        <source>cannot create a temporary folder for the recording: %1</source>
        <translation>cannot create a temporary folder for the recording: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingSession.cpp" line="139" />
        <source>there is no finished recording to save</source>
        <translation>there is no finished recording to save</translation>
    </message>
</context>
<context>
    <name>telar::desktop::TimelineDock</name>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="107" />
        <source>Save Recording As</source>
        <translation>Save Recording As</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="110" />
        <source>Open Recording</source>
        <translation>Open Recording</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="115" />
        <source>Unsaved Recordings</source>
        <translation>Unsaved Recordings</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/TimelineDock.cpp" line="116" />
        <source>%n recording(s) of this session were never saved and will be lost. Close anyway?</source>
        <translation>
            <numerusform>%n recording(s) of this session were never saved and will be lost. Close anyway?</numerusform>
            <numerusform>%n recording(s) of this session were never saved and will be lost. Close anyway?</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="179" />
        <source>Timeline</source>
        <translation>Timeline</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="180" />
        <location filename="../app/desktop/TimelineDock.cpp" line="237" />
        <source>Record</source>
        <translation>Record</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="181" />
        <source>Record the simulation to a temporary recording; stop to keep it</source>
        <translation>Record the simulation to a temporary recording; stop to keep it</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="182" />
        <source>Play or pause (the recording when one is shown, else the simulation)</source>
        <translation>Play or pause (the recording when one is shown, else the simulation)</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="183" />
        <source>Scrub through the recording</source>
        <translation>Scrub through the recording</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="184" />
        <source>Speed:</source>
        <translation>Speed:</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="185" />
        <source>Playback speed</source>
        <translation>Playback speed</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="186" />
        <source>Loop</source>
        <translation>Loop</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="187" />
        <source>Start again at the end of the recording</source>
        <translation>Start again at the end of the recording</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="188" />
        <location filename="../app/desktop/TimelineDock.cpp" line="389" />
        <source>Resume Here</source>
        <translation>Resume Here</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="189" />
        <source>Resume the simulation from this frame with the current parameters (and record the new run)</source>
        <translation>Resume the simulation from this frame with the current parameters (and record the new run)</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="191" />
        <source>Live</source>
        <translation>Live</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="192" />
        <source>Back to the live simulation</source>
        <translation>Back to the live simulation</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="193" />
        <source>The recordings of this session: choose one to show it</source>
        <translation>The recordings of this session: choose one to show it</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="203" />
        <source>Recording %1</source>
        <translation>Recording %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="204" />
        <source>Recording %1 (from %2 at %3 s)</source>
        <translation>Recording %1 (from %2 at %3 s)</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/TimelineDock.cpp" line="208" />
        <source>%n frame(s)</source>
        <translation>
            <numerusform>%n frame(s)</numerusform>
            <numerusform>%n frame(s)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="210" />
        <source>not saved</source>
        <translation>not saved</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="233" />
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="233" />
        <source>Play</source>
        <translation>Play</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="237" />
        <source>Stop</source>
        <translation>Stop</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="255" />
        <location filename="../app/desktop/TimelineDock.cpp" line="263" />
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="257" />
        <source>frame %1 / %2</source>
        <translation>frame %1 / %2</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/TimelineDock.cpp" line="264" />
        <source>● %n frame(s)</source>
        <translation>
            <numerusform>● %n frame</numerusform>
            <numerusform>● %n frames</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="265" />
        <source>live</source>
        <translation>live</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="273" />
        <location filename="../app/desktop/TimelineDock.cpp" line="438" />
        <source>Cannot record: %1</source>
        <translation>Cannot record: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="277" />
        <source>Recording…</source>
        <translation>Recording…</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="286" />
        <source>The recording failed: %1</source>
        <translation>The recording failed: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/TimelineDock.cpp" line="294" />
        <source>Recorded %n frame(s) — File ▸ Save Recording As… keeps it</source>
        <translation>
            <numerusform>Recorded %n frame(s) — File ▸ Save Recording As… keeps it</numerusform>
            <numerusform>Recorded %n frame(s) — File ▸ Save Recording As… keeps it</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="308" />
        <source>Cannot open the recording: %1</source>
        <translation>Cannot open the recording: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="331" />
        <source>There is no recording to save: record one first</source>
        <translation>There is no recording to save: record one first</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="350" />
        <source>Cannot save the recording: %1</source>
        <translation>Cannot save the recording: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="354" />
        <source>Saved %1</source>
        <translation>Saved %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="371" />
        <location filename="../app/desktop/TimelineDock.cpp" line="423" />
        <source>Cannot resume from frame %1: %2</source>
        <translation>Cannot resume from frame %1: %2</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="386" />
        <source>Re-simulating the recording up to frame %1 (t = %2 s)…</source>
        <translation>Re-simulating the recording up to frame %1 (t = %2 s)…</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="428" />
        <source>recording %1 is kept</source>
        <translation>recording %1 is kept</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="430" />
        <source>Resumed from frame %1 (t = %2 s)</source>
        <translation>Resumed from frame %1 (t = %2 s)</translation>
    </message>
</context>
<context>
    <name>telar::desktop::Viewport</name>
    <message>
        <location filename="../app/desktop/Viewport.cpp" line="98" />
        <source>Each particle coloured by the largest strain (stretch beyond rest length) of its structural springs</source>
        <translation>Each particle coloured by the largest strain (stretch beyond rest length) of its structural springs</translation>
    </message>
    <message>
        <location filename="../app/desktop/Viewport.cpp" line="107" />
        <source>0 %</source>
        <translation>0 %</translation>
    </message>
    <message>
        <location filename="../app/desktop/Viewport.cpp" line="108" />
        <source>≥ %1 %</source>
        <translation>≥ %1 %</translation>
    </message>
    <message>
        <location filename="../app/desktop/Viewport.cpp" line="109" />
        <source>Strain</source>
        <translation>Strain</translation>
    </message>
</context>
</TS>