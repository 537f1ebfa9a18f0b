<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="es_ES">
<context>
    <name>Application</name>
    <message>
        <location filename="../app/desktop/Application.cpp" line="37" />
        <source>Cannot open '%1':
%2

An empty scene is open instead.</source>
        <translation>No se puede abrir '%1':
%2

En su lugar se ha abierto una escena vacía.</translation>
    </message>
    <message>
        <location filename="../app/desktop/Application.cpp" line="219" />
        <source>Open</source>
        <translation>Abrir</translation>
    </message>
</context>
<context>
    <name>ClothParams</name>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="54" />
        <source>Areal density</source>
        <translation>Densidad superficial</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="55" />
        <source>Tensile stiffness, warp</source>
        <translation>Rigidez a la tracción, urdimbre</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="56" />
        <source>Tensile stiffness, weft</source>
        <translation>Rigidez a la tracción, trama</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="57" />
        <source>Shear rigidity</source>
        <translation>Rigidez a la cizalla</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="58" />
        <source>Bending rigidity, warp</source>
        <translation>Rigidez a la flexión, urdimbre</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="59" />
        <source>Bending rigidity, weft</source>
        <translation>Rigidez a la flexión, trama</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="60" />
        <source>Damping time</source>
        <translation>Tiempo de amortiguamiento</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="61" />
        <source>Thickness</source>
        <translation>Grosor</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="65" />
        <source>Mass per area of the fabric (its weight, g/m²).</source>
        <translation>Masa por unidad de superficie del tejido (su gramaje, g/m²).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="66" />
        <source>Tension per unit width per unit strain along the warp (the cloth's width, u).</source>
        <translation>Tensión por unidad de anchura y de deformación a lo largo de la urdimbre (el ancho de la tela, u).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="68" />
        <source>Tension per unit width per unit strain along the weft (the cloth's height, v).</source>
        <translation>Tensión por unidad de anchura y de deformación a lo largo de la trama (el alto de la tela, v).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="70" />
        <source>In-plane shear force per unit width per radian.</source>
        <translation>Fuerza de cizalla en el plano por unidad de anchura y por radián.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="71" />
        <source>Moment per unit width per unit curvature for bending along the warp (KES-F B-1, FAST B-1).</source>
        <translation>Momento por unidad de anchura y de curvatura al doblar a lo largo de la urdimbre (KES-F B-1, FAST B-1).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="73" />
        <source>Moment per unit width per unit curvature for bending along the weft (KES-F B-2, FAST B-2).</source>
        <translation>Momento por unidad de anchura y de curvatura al doblar a lo largo de la trama (KES-F B-2, FAST B-2).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="75" />
        <source>Stiffness-proportional damping: each spring's damping is this time × its stiffness.</source>
        <translation>Amortiguamiento proporcional a la rigidez: el de cada muelle es este tiempo × su rigidez.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="77" />
        <source>Thickness of the fabric (for contact).</source>
        <translation>Grosor del tejido (para el contacto).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="207" />
        <source>Structural</source>
        <translation>Estructurales</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="208" />
        <source>Bend</source>
        <translation>Flexión</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="209" />
        <source>Shear</source>
        <translation>Cizalla</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="211" />
        <source>springs to the four neighbours: stretching (seed §3.2.1)</source>
        <translation>muelles a los cuatro vecinos: estiramiento (semilla §3.2.1)</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="213" />
        <source>springs two particles apart: bending (seed §3.2.2)</source>
        <translation>muelles entre partículas separadas por una: flexión (semilla §3.2.2)</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="214" />
        <source>diagonal springs: trellising (seed §3.2.3)</source>
        <translation>muelles diagonales: cizalla (semilla §3.2.3)</translation>
    </message>
</context>
<context>
    <name>Language</name>
    <message>
        <location filename="../app/desktop/Language.cpp" line="118" />
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <location filename="../app/desktop/Language.cpp" line="125" />
        <source>&amp;System</source>
        <translation>&amp;Sistema</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="58" />
        <source>Telar scenes (*.telar);;All files (*)</source>
        <translation>Escenas de Telar (*.telar);;Todos los archivos (*)</translation>
    </message>
</context>
<context>
    <name>PluginRegistry</name>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="94" />
        <source>file does not exist</source>
        <translation>el archivo no existe</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="99" />
        <source>not a Qt plugin (no plugin metadata): %1</source>
        <translation>no es un plugin de Qt (sin metadatos de plugin): %1</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="110" />
        <source>wrong interface IID "%1" (expected "%2" or "%3")</source>
        <translation>IID de interfaz incorrecto "%1" (se esperaba "%2" o "%3")</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="118" />
        <source>no "MetaData" object in the plugin metadata</source>
        <translation>no hay objeto "MetaData" en los metadatos del plugin</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="142" />
        <source>metadata has no "id" string</source>
        <translation>los metadatos no tienen la cadena "id"</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="144" />
        <source>plugin '%1': metadata "kind" is "%2" but its interface is a %3 plugin</source>
        <translation>plugin «%1»: el "kind" de los metadatos es "%2" pero su interfaz es de plugin de %3</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="153" />
        <source>plugin '%1': metadata has no numeric "apiVersion" (this build loads %2)</source>
        <translation>complemento «%1»: los metadatos no tienen un «apiVersion» numérico (esta versión carga %2)</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="160" />
        <source>plugin '%1': wrong API version %2 (this build loads apiVersion %3%4)</source>
        <translation>complemento «%1»: versión de API %2 incorrecta (esta versión carga apiVersion %3%4)</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="165" />
        <source>; the plugin needs a newer Telar</source>
        <translation>; el complemento necesita un Telar más reciente</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="167" />
        <source>; rebuild the plugin against this SDK</source>
        <translation>; recompile el complemento con este SDK</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="170" />
        <source>duplicate %1 plugin id '%2' (already loaded from %3)</source>
        <translation>id de plugin de %1 «%2» duplicado (ya cargado desde %3)</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="178" />
        <source>plugin '%1': cannot load: %2</source>
        <translation>plugin «%1»: no se puede cargar: %2</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="182" />
        <source>plugin '%1': no instance: %2</source>
        <translation>plugin «%1»: sin instancia: %2</translation>
    </message>
    <message>
        <location filename="../core/plugin/PluginRegistry.cpp" line="192" />
        <source>plugin '%1': declares %2 but does not implement it (missing Q_INTERFACES?)</source>
        <translation>plugin «%1»: declara %2 pero no lo implementa (¿falta Q_INTERFACES?)</translation>
    </message>
</context>
<context>
    <name>SimulationSchema</name>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="89" />
        <source>Explicit Euler</source>
        <translation>Euler explícito</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="91" />
        <source>Semi-implicit Euler</source>
        <translation>Euler semiimplícito</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="93" />
        <source>Velocity Verlet</source>
        <translation>Verlet de velocidades</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="95" />
        <source>Runge–Kutta 4</source>
        <translation>Runge–Kutta 4</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="97" />
        <source>Implicit Euler (Baraff–Witkin)</source>
        <translation>Euler implícito (Baraff–Witkin)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="99" />
        <source>XPBD (position based)</source>
        <translation>XPBD (basado en posiciones)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="105" />
        <source>Solver</source>
        <translation>Resolutor</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="106" />
        <source>Health</source>
        <translation>Salud</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="107" />
        <source>Cloth contact</source>
        <translation>Contacto entre telas</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="111" />
        <source>Integrator</source>
        <translation>Integrador</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="112" />
        <source>How each step advances positions and velocities (seed §3.7.1)</source>
        <translation>Cómo avanza cada paso las posiciones y velocidades (semilla §3.7.1)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="115" />
        <source>Time step</source>
        <translation>Paso de tiempo</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="116" />
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="117" />
        <source>Simulated time per step; scene logic runs once per step</source>
        <translation>Tiempo simulado por paso; la lógica de la escena se ejecuta una vez por paso</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="122" />
        <source>Substeps</source>
        <translation>Subpasos</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="123" />
        <source>Physics steps per time step (h = dt / substeps)</source>
        <translation>Pasos de física por paso de tiempo (h = dt / subpasos)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="126" />
        <source>Random seed</source>
        <translation>Semilla aleatoria</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="127" />
        <source>Seeds the random parts of forces (gusts); the same seed gives the same run</source>
        <translation>Inicializa las partes aleatorias de las fuerzas (rachas); la misma semilla da la misma simulación</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="133" />
        <source>Solver substeps</source>
        <translation>Subpasos del resolutor</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="134" />
        <source>XPBD only: substeps per physics step (Macklin et al. 2019); more substeps make the cloth stiffer and the step slower</source>
        <translation>Solo XPBD: subpasos por paso de física (Macklin et al. 2019); con más subpasos la tela es más rígida y el paso más lento</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="138" />
        <source>Solver iterations</source>
        <translation>Iteraciones del resolutor</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="139" />
        <source>XPBD: constraint sweeps per substep (0 = 1); implicit Euler: the most conjugate-gradient iterations per step (0 = 200)</source>
        <translation>XPBD: pasadas de restricciones por subpaso (0 = 1); Euler implícito: máximo de iteraciones de gradiente conjugado por paso (0 = 200)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="144" />
        <source>Long-range attachments</source>
        <translation>Anclajes de largo alcance</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="145" />
        <source>XPBD only: each particle stays within reach of the pins, so a hanging cloth does not stretch under its weight (Kim et al. 2012)</source>
        <translation>Solo XPBD: cada partícula se mantiene al alcance de los puntos fijos, de modo que una tela colgada no se estira por su peso (Kim et al. 2012)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="150" />
        <source>Coarse stretch limits</source>
        <translation>Límites de estiramiento a gran escala</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="151" />
        <source>XPBD only: a cloth without pins may not stretch over long distances either, so it does not tear where it lands on an obstacle (docs/solvers.md)</source>
        <translation>Solo XPBD: una tela sin puntos fijos tampoco puede estirarse a lo largo de grandes distancias, de modo que no se rasga donde cae sobre un obstáculo (docs/solvers.md)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="157" />
        <source>Strain limit</source>
        <translation>Límite de deformación</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="158" />
        <source>Every integrator: after each step, structural springs are shortened to at most (1 + limit) × their rest length (Provot 1995); 0 = off</source>
        <translation>Todos los integradores: tras cada paso, los muelles estructurales se acortan hasta como mucho (1 + límite) × su longitud en reposo (Provot 1995); 0 = desactivado</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="165" />
        <source>Self collision</source>
        <translation>Colisión consigo misma</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="166" />
        <source>Every integrator: each cloth is kept its thickness away from its own surface, so that a fold does not pass through itself. Experimental: slower (several times at 16,000 particles), and a cloth piled on itself can over-stretch (docs/solvers.md)</source>
        <translation>Todos los integradores: cada tela se mantiene separada de su propia superficie por su grosor, para que un pliegue no se atraviese a sí mismo. Experimental: más lento (varias veces con 16.000 partículas), y una tela amontonada sobre sí misma puede estirarse de más (docs/solvers.md)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="174" />
        <source>Every integrator: cloths are kept apart by their thicknesses (the mean of the two), so that one lies on another instead of passing through. Experimental: slower, see docs/solvers.md</source>
        <translation>Todos los integradores: las telas se mantienen separadas por sus grosores (la media de los dos), para que una repose sobre otra en lugar de atravesarla. Experimental: más lento, véase docs/solvers.md</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="173" />
        <source>Cloth on cloth</source>
        <translation>Tela sobre tela</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="181" />
        <source>Strain warning</source>
        <translation>Aviso de deformación</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="182" />
        <source>Above this largest spring strain (0.5 = stretched to 150 %) the status bar, the run summary and the recording's info warn that the cloth is over-stretched; the simulation goes on</source>
        <translation>Por encima de esta deformación máxima de los muelles (0,5 = estirado al 150 %) la barra de estado, el resumen de la ejecución y la información de la grabación avisan de que la tela está demasiado estirada; la simulación sigue</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="190" />
        <source>Unhealthy strain</source>
        <translation>Deformación no sana</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="191" />
        <source>At this largest spring strain (9 = ten times the rest length) the simulation stops as unhealthy</source>
        <translation>Con esta deformación máxima de los muelles (9 = diez veces la longitud en reposo) la simulación se detiene por no estar sana</translation>
    </message>
</context>
<context>
    <name>TimelineDock</name>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="44" />
        <source>Telar recordings (*.telarrec);;All files (*)</source>
        <translation>Grabaciones de Telar (*.telarrec);;Todos los archivos (*)</translation>
    </message>
</context>
<context>
    <name>telar</name>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="39" />
        <source>the scene has no forces</source>
        <translation>la escena no tiene fuerzas</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="40" />
        <source>the scene has %1: %2</source>
        <translation>la escena tiene %1: %2</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="47" />
        <source>%1: expected force.&lt;index&gt;.&lt;key&gt; (%2)</source>
        <translation>%1: se esperaba force.&lt;índice&gt;.&lt;clave&gt; (%2)</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="31" />
        <source>%1: scene "%2" is not loaded</source>
        <translation>%1: la escena «%2» no está cargada</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="35" />
        <source>%1: unknown parameter of scene "%2" (known: %3)</source>
        <translation>%1: parámetro desconocido de la escena "%2" (conocidos: %3)</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="54" />
        <source>force.%1: no such force (%2)</source>
        <translation>force.%1: no existe esa fuerza (%2)</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="59" />
        <source>%1: not true or false</source>
        <translation>%1: no es verdadero ni falso</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="65" />
        <source>force.%1: force plugin "%2" is not loaded</source>
        <translation>force.%1: el plugin de fuerza "%2" no está cargado</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="69" />
        <source>%1: unknown parameter of force "%2" (known: %3)</source>
        <translation>%1: parámetro desconocido de la fuerza "%2" (conocidos: %3)</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="99" />
        <location filename="../core/runner/EditPlan.cpp" line="119" />
        <source>%1: no scene loaded</source>
        <translation>%1: no hay ninguna escena cargada</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="467" />
        <source>--duration %1: not a duration</source>
        <translation>--duration %1: no es una duración</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="472" />
        <source>simulation.dt=%1 s with %2 substeps for %3 s would take %4 physics steps; a run may take at most %5 (raise simulation.dt, lower simulation.substeps or shorten --duration)</source>
        <translation>simulation.dt=%1 s con %2 subpasos durante %3 s costaría %4 pasos de física; una ejecución puede dar como mucho %5 (suba simulation.dt, baje simulation.substeps o acorte --duration)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="79" />
        <source>%1: %2 is not a number (%3)</source>
        <translation>%1: %2 no es un número (%3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="82" />
        <source>%1: %2 is out of range (%3)</source>
        <translation>%1: %2 está fuera de rango (%3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="331" />
        <source>seconds, %1 to %2</source>
        <translation>segundos, de %1 a %2</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="353" />
        <source>0 = off, up to %1</source>
        <translation>0 = desactivado, hasta %1</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="356" />
        <source>a strain, %1 to %2</source>
        <translation>una deformación, de %1 a %2</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="31" />
        <source>%1: unknown key (kept, not used)</source>
        <translation>%1: clave desconocida (se conserva, no se usa)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="68" />
        <source>%1: %2 is not a whole number (%3 to %4)</source>
        <translation>%1: %2 no es un número entero (de %3 a %4)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="70" />
        <source>%1: %2 is out of range (%3 to %4)</source>
        <translation>%1: %2 está fuera de rango (de %3 a %4)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="69" />
        <location filename="../core/scene/SceneDescription.cpp" line="76" />
        <source>none loaded</source>
        <translation>ninguno cargado</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="321" />
        <source>%1: %2 is not a string (one of %3)</source>
        <translation>%1: %2 no es una cadena (una de %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="325" />
        <source>%1: unknown integrator "%2" (one of %3)</source>
        <translation>%1: integrador desconocido "%2" (uno de %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="341" />
        <source>%1: %2 is not true or false</source>
        <translation>%1: %2 no es verdadero ni falso</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="365" />
        <location filename="../core/scene/SimulationSchema.cpp" line="374" />
        <source>%1: %2 is out of range (0 to %3)</source>
        <translation>%1: %2 está fuera de rango (de 0 a %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="372" />
        <source>%1: %2 is not a whole number (0 to %3)</source>
        <translation>%1: %2 no es un número entero (de 0 a %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="316" />
        <source>%1: unknown simulation setting (one of %2)</source>
        <translation>%1: ajuste de simulación desconocido (uno de %2)</translation>
    </message>
    <message>
        <location filename="../core/runner/EditPlan.cpp" line="138" />
        <location filename="../core/scene/SimulationSchema.cpp" line="395" />
        <source>%1: "%2" is not true or false</source>
        <translation>%1: "%2" no es verdadero ni falso</translation>
    </message>
    <message>
        <location filename="../core/scene/SimulationSchema.cpp" line="400" />
        <source>%1: "%2" is not a number</source>
        <translation>%1: "%2" no es un número</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="83" />
        <source>unknown scene "%1" (available: %2)</source>
        <translation>escena desconocida "%1" (disponibles: %2)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="92" />
        <source>scene "%1" needs the force plugin "%2", which is not loaded (available: %3)</source>
        <translation>la escena "%1" necesita el plugin de fuerza "%2", que no está cargado (disponibles: %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="106" />
        <source>scene "%1": its own defaults are invalid: %2</source>
        <translation>escena "%1": sus propios valores por defecto no son válidos: %2</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="117" />
        <source>scene.id: unknown scene "%1" (available: %2)</source>
        <translation>scene.id: escena desconocida "%1" (disponibles: %2)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="122" />
        <source>scene.version: written by scene "%1" %2, loaded is %3: some values may not apply</source>
        <translation>scene.version: escrito por la escena "%1" %2, la cargada es %3: puede que algunos valores no se apliquen</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="138" />
        <source>%1id: unknown force "%2" (available: %3)</source>
        <translation>%1id: fuerza desconocida "%2" (disponibles: %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="142" />
        <source>%1id: "%2" is an internal-force model, chosen per cloth (scene.fabricModel), not a force of the scene's list</source>
        <translation>%1id: «%2» es un modelo de fuerzas internas, que se elige por tela (scene.fabricModel), no una fuerza de la lista de la escena</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="148" />
        <source>%1version: written by force "%2" %3, loaded is %4: some values may not apply</source>
        <translation>%1version: escrito por la fuerza "%2" %3, la cargada es %4: puede que algunos valores no se apliquen</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="165" />
        <source>camera.position: not finite</source>
        <translation>camera.position: no es finita</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="167" />
        <source>camera.target: not finite</source>
        <translation>camera.target: no es finito</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneDescription.cpp" line="169" />
        <source>camera.fov: %1 is out of range (degrees, &gt; 1 and &lt; 179)</source>
        <translation>camera.fov: %1 está fuera de rango (grados, &gt; 1 y &lt; 179)</translation>
    </message>
    <message>
        <location filename="../core/runner/ManualInput.cpp" line="24" />
        <source>%1.cloth: %2 is not a cloth of the scene (it has none)</source>
        <translation>%1.cloth: %2 no es una tela de la escena (no tiene ninguna)</translation>
    </message>
    <message>
        <location filename="../core/runner/ManualInput.cpp" line="25" />
        <source>%1.cloth: %2 is not a cloth of the scene (cloths 0 to %3)</source>
        <translation>%1.cloth: %2 no es una tela de la escena (telas 0 a %3)</translation>
    </message>
    <message>
        <location filename="../core/runner/ManualInput.cpp" line="31" />
        <source>%1.column: %2 is outside cloth %3 (columns 0 to %4)</source>
        <translation>%1.column: %2 queda fuera de la tela %3 (columnas 0 a %4)</translation>
    </message>
    <message>
        <location filename="../core/runner/ManualInput.cpp" line="37" />
        <source>%1.row: %2 is outside cloth %3 (rows 0 to %4)</source>
        <translation>%1.row: %2 queda fuera de la tela %3 (filas 0 a %4)</translation>
    </message>
    <message>
        <location filename="../core/io/ObjMesh.cpp" line="36" />
        <source>%1: a vertex needs three coordinates</source>
        <translation>%1: un vértice necesita tres coordenadas</translation>
    </message>
    <message>
        <location filename="../core/io/ObjMesh.cpp" line="42" />
        <source>%1: '%2' is not a finite number</source>
        <translation>%1: '%2' no es un número finito</translation>
    </message>
    <message>
        <location filename="../core/io/ObjMesh.cpp" line="48" />
        <source>%1: a face needs at least three corners</source>
        <translation>%1: una cara necesita al menos tres vértices</translation>
    </message>
    <message>
        <location filename="../core/io/ObjMesh.cpp" line="57" />
        <source>%1: corner '%2' names no vertex defined so far (there are %3)</source>
        <translation>%1: la esquina '%2' no nombra ningún vértice definido hasta aquí (hay %3)</translation>
    </message>
    <message>
        <location filename="../core/io/ObjMesh.cpp" line="81" />
        <source>%1: every face has zero area (%2 faces)</source>
        <translation>%1: todas las caras tienen área nula (%2 caras)</translation>
    </message>
    <message>
        <location filename="../core/io/ObjMesh.cpp" line="82" />
        <source>%1: no faces (a mesh collider needs triangles: 'f' lines)</source>
        <translation>%1: no hay caras (un colisionador de malla necesita triángulos: líneas 'f')</translation>
    </message>
</context>
<context>
    <name>telar::AttractorForcePlugin</name>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="7" />
        <source>Attractor</source>
        <translation>Atractor</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="8" />
        <source>Centre</source>
        <translation>Centro</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="9" />
        <source>The point that attracts the particles.</source>
        <translation>El punto que atrae las partículas.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="10" />
        <source>Strength</source>
        <translation>Intensidad</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="12" />
        <source>Pull per kg of particle mass at 1 m from the centre; negative repels.</source>
        <translation>Atracción por kg de masa de partícula a 1 m del centro; negativa repele.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="15" />
        <source>Falloff exponent</source>
        <translation>Exponente de caída</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="16" />
        <source>How the pull weakens with distance r: 1/r^n (2 = inverse square, 0 = the same pull everywhere).</source>
        <translation>Cómo se debilita la atracción con la distancia r: 1/r^n (2 = inversa del cuadrado, 0 = la misma atracción en todas partes).</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="21" />
        <source>Softening</source>
        <translation>Suavizado</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="22" />
        <source>ε in 1/(r² + ε²)^(n/2): keeps the pull finite near the centre.</source>
        <translation>ε en 1/(r² + ε²)^(n/2): mantiene finita la atracción cerca del centro.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="24" />
        <source>Maximum radius</source>
        <translation>Radio máximo</translation>
    </message>
    <message>
        <location filename="../plugins/forces/attractor/AttractorForcePlugin.cpp" line="25" />
        <source>Particles farther than this feel no pull.</source>
        <translation>Las partículas más lejanas no sienten atracción.</translation>
    </message>
</context>
<context>
    <name>telar::CantileverScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="28" />
        <source>Strip</source>
        <translation>Tira</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="29" />
        <source>Length</source>
        <translation>Longitud</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="31" />
        <source>Of the whole strip, on the platform and over its edge; rounded to whole cells.</source>
        <translation>De toda la tira, sobre la plataforma y más allá de su borde; redondeada a celdas enteras.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="34" />
        <source>Width</source>
        <translation>Anchura</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="35" />
        <source>ASTM D1388: 25 mm.</source>
        <translation>ASTM D1388: 25 mm.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="37" />
        <source>Spacing</source>
        <translation>Separación</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="39" />
        <source>Distance between neighbouring particles; along the strip it is adjusted slightly so that the overhang is a whole number of cells and a half.</source>
        <translation>Distancia entre partículas vecinas; a lo largo de la tira se ajusta ligeramente para que el voladizo mida un número entero de celdas y media.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="44" />
        <source>Overhang</source>
        <translation>Voladizo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="46" />
        <source>How far the strip reaches beyond the platform's edge (at most the strip's length less a cell and a half). At twice the bending length c = (B / w)^(1/3) its tip lies 41.5° below the edge; the default is that of the default fabric along its warp.</source>
        <translation>Cuánto sobresale la tira del borde de la plataforma (como mucho, la longitud de la tira menos una celda y media). Con el doble de la longitud de flexión c = (B / w)^(1/3) su punta queda 41,5° por debajo del borde; el valor por omisión es el del tejido por omisión a lo largo de su urdimbre.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="52" />
        <source>Cut along</source>
        <translation>Cortada a lo largo de</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="53" />
        <source>Warp</source>
        <translation>Urdimbre</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="53" />
        <source>Weft</source>
        <translation>Trama</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="55" />
        <source>The strip's length along the fabric's warp (its bending rigidity B_warp) or along its weft.</source>
        <translation>La longitud de la tira a lo largo de la urdimbre del tejido (su rigidez a la flexión B_urdimbre) o de su trama.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="58" />
        <source>The fabric the strip is cut from: a preset in physical units (docs/fabrics.md) or the custom values below.</source>
        <translation>El tejido del que se corta la tira: uno predefinido en unidades físicas (docs/fabrics.md) o los valores a medida de abajo.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="61" />
        <source>Look</source>
        <translation>Aspecto</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="62" />
        <source>Strip colour</source>
        <translation>Color de la tira</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="64" />
        <source>Platform colour</source>
        <translation>Color de la plataforma</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="66" />
        <source>41.5° line colour</source>
        <translation>Color de la línea de 41,5°</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="74" />
        <source>Push over the edge</source>
        <translation>Empujar más allá del borde</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="76" />
        <source>Slides the strip one cell further over the platform's edge (the grid's spacing: the edge stays midway between the last two held columns).</source>
        <translation>Desliza la tira una celda más allá del borde de la plataforma (la separación de la malla: el borde sigue a medio camino entre las dos últimas columnas sujetas).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="80" />
        <source>Pull back</source>
        <translation>Retirar</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="82" />
        <source>Slides the strip one cell back onto the platform.</source>
        <translation>Desliza la tira una celda de vuelta sobre la plataforma.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="85" />
        <source>Lay flat again</source>
        <translation>Volver a extender</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/cantilever/CantileverScenePlugin.cpp" line="87" />
        <source>Puts the strip back flat, at rest and at the overhang it was built with, to bend down again.</source>
        <translation>Vuelve a poner la tira plana, en reposo y con el voladizo con que se construyó, para que se doble otra vez.</translation>
    </message>
</context>
<context>
    <name>telar::ConstantForcePlugin</name>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="8" />
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="13" />
        <source>Force</source>
        <translation>Fuerza</translation>
    </message>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="10" />
        <source>The force on every particle: N per kg of its mass when per unit mass, else N per particle.</source>
        <translation>La fuerza sobre cada partícula: N por kg de su masa si es por unidad de masa, si no N por partícula.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="13" />
        <source>Per unit mass</source>
        <translation>Por unidad de masa</translation>
    </message>
    <message>
        <location filename="../plugins/forces/constant/ConstantForcePlugin.cpp" line="14" />
        <source>Scale the force by each particle's mass (an acceleration field), so that the effect does not depend on the grid resolution.</source>
        <translation>Escala la fuerza con la masa de cada partícula (un campo de aceleración), para que el efecto no dependa de la resolución de la malla.</translation>
    </message>
</context>
<context>
    <name>telar::CurtainScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="30" />
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="32" />
        <source>Curtain</source>
        <translation>Telón</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="33" />
        <source>Rail height</source>
        <translation>Altura del riel</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="34" />
        <source>Height of the curtain rail; the curtain hangs from it.</source>
        <translation>Altura del riel del telón; el telón cuelga de él.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="36" />
        <source>Hooks</source>
        <translation>Ganchos</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="37" />
        <source>Number of top particles fixed to the rail, evenly spaced from edge to edge (seed §5.3: "fijamos varias de sus partículas superiores"). Between hooks the top edge sags a little.</source>
        <translation>Número de partículas superiores fijadas al riel, repartidas de borde a borde (semilla §5.3: "fijamos varias de sus partículas superiores"). Entre ganchos el borde superior se comba un poco.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="40" />
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="73" />
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="84" />
        <source>Colour</source>
        <translation>Color</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="41" />
        <source>The curtain's colour, or the tint over its texture.</source>
        <translation>El color del telón, o el tinte sobre su textura.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="42" />
        <source>Texture</source>
        <translation>Textura</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="44" />
        <source>Images (*.png *.jpg *.jpeg)</source>
        <translation>Imágenes (*.png *.jpg *.jpeg)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="45" />
        <source>An image stretched over the curtain; empty for a plain colour.</source>
        <translation>Una imagen extendida sobre el telón; vacío para un color liso.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="48" />
        <source>Sphere</source>
        <translation>Esfera</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="49" />
        <source>Radius</source>
        <translation>Radio</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="51" />
        <source>Mass</source>
        <translation>Masa</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="53" />
        <source>Air drag</source>
        <translation>Rozamiento con el aire</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="55" />
        <source>Friction with the medium, f = −c v (seed §3.5.1: the sphere feels gravity and the medium like a particle). Sets the top speed: push force / drag.</source>
        <translation>Rozamiento con el medio, f = −c v (semilla §3.5.1: la esfera siente la gravedad y el medio como una partícula). Fija la velocidad máxima: fuerza de empuje / rozamiento.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="59" />
        <source>Start position</source>
        <translation>Posición inicial</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="61" />
        <source>Where the sphere starts (the curtain hangs in the plane z = 0, the sphere in front of it at z &gt; 0).</source>
        <translation>Dónde empieza la esfera (el telón cuelga en el plano z = 0, la esfera delante, en z &gt; 0).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="63" />
        <source>Push force</source>
        <translation>Fuerza de empuje</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="64" />
        <source>Horizontal force while an arrow key is held.</source>
        <translation>Fuerza horizontal mientras se mantiene pulsada una flecha.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="66" />
        <source>Lift force</source>
        <translation>Fuerza de elevación</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="67" />
        <source>Upward force while Page Up is held; above mass · g the sphere rises.</source>
        <translation>Fuerza hacia arriba mientras se mantiene Re Pág; por encima de masa · g la esfera sube.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="70" />
        <source>Friction with the cloth</source>
        <translation>Rozamiento con la tela</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="71" />
        <source>Coulomb coefficient between the sphere and the cloth sliding over it.</source>
        <translation>Coeficiente de Coulomb entre la esfera y la tela que se desliza sobre ella.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="76" />
        <source>Floor</source>
        <translation>Suelo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="77" />
        <source>Size</source>
        <translation>Tamaño</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="78" />
        <source>Side of the square floor.</source>
        <translation>Lado del suelo cuadrado.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="80" />
        <source>Friction</source>
        <translation>Rozamiento</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="81" />
        <source>Coulomb coefficient of the floor, for the sphere and the curtain's hem.</source>
        <translation>Coeficiente de Coulomb del suelo, para la esfera y el bajo del telón.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="92" />
        <source>Forward</source>
        <translation>Adelante</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="93" />
        <source>Push the sphere towards the curtain.</source>
        <translation>Empuja la esfera hacia el telón.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="94" />
        <source>Back</source>
        <translation>Atrás</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="95" />
        <source>Push the sphere away from the curtain.</source>
        <translation>Aleja la esfera del telón.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="96" />
        <source>Left</source>
        <translation>Izquierda</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="96" />
        <source>Push the sphere left.</source>
        <translation>Empuja la esfera a la izquierda.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="97" />
        <source>Right</source>
        <translation>Derecha</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="97" />
        <source>Push the sphere right.</source>
        <translation>Empuja la esfera a la derecha.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="98" />
        <source>Up</source>
        <translation>Arriba</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="99" />
        <source>Lift the sphere against gravity.</source>
        <translation>Eleva la esfera contra la gravedad.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="100" />
        <source>Reset sphere</source>
        <translation>Reiniciar esfera</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="101" />
        <source>Put the sphere back at its start position, at rest.</source>
        <translation>Devuelve la esfera a su posición inicial, en reposo.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/curtain/CurtainScenePlugin.cpp" line="151" />
        <source>scene.railHeight: the curtain (%1 m tall) does not fit under a rail %2 m high</source>
        <translation>scene.railHeight: el telón (%1 m de alto) no cabe bajo un riel de %2 m de altura</translation>
    </message>
</context>
<context>
    <name>telar::DragForcePlugin</name>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="9" />
        <source>Coefficient</source>
        <translation>Coeficiente</translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="9" />
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="18" />
        <source>Drag</source>
        <translation>Rozamiento</translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="11" />
        <source>How strongly the medium brakes the cloth: 1/s when mass proportional (dv/dt = -c v), else N·s/m per particle (f = -c v). Near 0: no friction; large: the cloth seems to move in a viscous liquid (seed §3.4).</source>
        <translation>Cuánto frena el medio a la tela: 1/s si es proporcional a la masa (dv/dt = -c v), si no N·s/m por partícula (f = -c v). Cerca de 0: sin rozamiento; grande: la tela parece moverse en un líquido viscoso (semilla §3.4).</translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="18" />
        <source>Proportional to mass</source>
        <translation>Proporcional a la masa</translation>
    </message>
    <message>
        <location filename="../plugins/forces/drag/DragForcePlugin.cpp" line="19" />
        <source>Scale the drag by each particle's mass, so that the braking does not depend on the grid resolution.</source>
        <translation>Escala el rozamiento con la masa de cada partícula, para que el frenado no dependa de la resolución de la malla.</translation>
    </message>
</context>
<context>
    <name>telar::DrapeScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="21" />
        <source>Specimen</source>
        <translation>Probeta</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="22" />
        <source>Specimen diameter</source>
        <translation>Diámetro de la probeta</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="24" />
        <source>The fabric disc (ISO 9073-9: 300 mm): the grid's cells whose centre lies inside it.</source>
        <translation>El disco de tejido (ISO 9073-9: 300 mm): las celdas de la malla cuyo centro queda dentro de él.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="27" />
        <source>Pedestal diameter</source>
        <translation>Diámetro del pedestal</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="33" />
        <source>Spacing</source>
        <translation>Separación</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="29" />
        <source>The disc the specimen is held on (180 mm): the particles nearest the centre whose cells make up its area are held. The specimen must reach beyond it by at least four spacings.</source>
        <translation>El disco sobre el que se sujeta la probeta (180 mm): se sujetan las partículas más cercanas al centro cuyas celdas suman su área. La probeta debe sobresalir de él al menos cuatro espaciados.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="35" />
        <source>Distance between neighbouring particles of the square grid the disc is cut from, adjusted slightly (under 1 % for the 180 mm pedestal up to 15 mm) so that the held cells cover the pedestal's area exactly. The measurement takes 9.6 m/s × (1/120 s) / spacing XPBD substeps (11 at 7.5 mm): set Simulation ▸ Solver substeps to match at another spacing.</source>
        <translation>Distancia entre partículas vecinas de la malla cuadrada de la que se corta el disco, ajustada ligeramente (menos de un 1 % con el pedestal de 180 mm hasta 15 mm) para que las celdas sujetas cubran exactamente el área del pedestal. La medida usa 9,6 m/s × (1/120 s) / espaciado subpasos de XPBD (11 a 7,5 mm): ajuste Simulación ▸ Subpasos del resolutor para que coincida con otro espaciado.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="43" />
        <source>Pedestal height</source>
        <translation>Altura del pedestal</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="44" />
        <source>Height of the specimen above the floor.</source>
        <translation>Altura de la probeta sobre el suelo.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="47" />
        <source>The fabric the specimen is cut from: a preset in physical units (docs/fabrics.md) or the custom values below.</source>
        <translation>El tejido del que se corta la probeta: uno predefinido en unidades físicas (docs/fabrics.md) o los valores a medida de abajo.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="50" />
        <source>Look</source>
        <translation>Aspecto</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="51" />
        <source>Specimen colour</source>
        <translation>Color de la probeta</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="53" />
        <source>Pedestal colour</source>
        <translation>Color del pedestal</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="55" />
        <source>Floor colour</source>
        <translation>Color del suelo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="63" />
        <source>Lay flat again</source>
        <translation>Volver a extender</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drape/DrapeScenePlugin.cpp" line="65" />
        <source>Puts the specimen back flat and at rest, to drape again.</source>
        <translation>Vuelve a poner la probeta plana y en reposo, para que caiga otra vez.</translation>
    </message>
</context>
<context>
    <name>telar::DropScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="32" />
        <source>Cloth</source>
        <translation>Tela</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="33" />
        <source>Columns</source>
        <translation>Columnas</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="34" />
        <source>Particles along x; the rows follow from the depth so that the cells are square (at most 256 per side).</source>
        <translation>Partículas a lo largo de x; las filas se deducen de la profundidad para que las celdas sean cuadradas (como mucho 256 por lado).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="36" />
        <source>Width</source>
        <translation>Anchura</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="37" />
        <source>Along x.</source>
        <translation>A lo largo de x.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="39" />
        <source>Depth</source>
        <translation>Profundidad</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="40" />
        <source>Along z; rounded to whole cells.</source>
        <translation>A lo largo de z; redondeada a celdas enteras.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="42" />
        <source>Mass</source>
        <translation>Masa</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="43" />
        <source>Mass of the whole cloth (a tablecloth: ~125 g/m²).</source>
        <translation>Masa de toda la tela (un mantel: ~125 g/m²).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="46" />
        <source>Drop height</source>
        <translation>Altura de caída</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="47" />
        <source>Height of the flat cloth when it is released.</source>
        <translation>Altura de la tela plana cuando se suelta.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="49" />
        <source>Tilt</source>
        <translation>Inclinación</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="50" />
        <source>Initial tilt of the cloth about the x axis (0 = horizontal, as in the seed).</source>
        <translation>Inclinación inicial de la tela alrededor del eje x (0 = horizontal, como en la semilla).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="58" />
        <source>Spheres</source>
        <translation>Esferas</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="61" />
        <source>Sphere %1</source>
        <translation>Esfera %1</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="62" />
        <source>Sphere %1 centre</source>
        <translation>Centro de la esfera %1</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="64" />
        <source>Sphere %1 radius</source>
        <translation>Radio de la esfera %1</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="67" />
        <source>Sphere %1 colour</source>
        <translation>Color de la esfera %1</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="70" />
        <source>Sphere friction</source>
        <translation>Rozamiento de las esferas</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="71" />
        <source>Coulomb friction of the cloth on the spheres: 0 lets the cloth slide off (the seed's frictionless spheres), higher keeps it draped.</source>
        <translation>Rozamiento de Coulomb de la tela sobre las esferas: 0 deja que la tela resbale (las esferas sin rozamiento de la semilla), más la mantiene posada.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="75" />
        <source>Floor</source>
        <translation>Suelo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="76" />
        <source>Floor height</source>
        <translation>Altura del suelo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="79" />
        <source>Floor size</source>
        <translation>Tamaño del suelo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="80" />
        <source>Side of the square floor; the cloth falls off its edges.</source>
        <translation>Lado del suelo cuadrado; la tela cae por sus bordes.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="82" />
        <source>Floor friction</source>
        <translation>Rozamiento del suelo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="85" />
        <source>Look</source>
        <translation>Aspecto</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="86" />
        <source>Cloth texture</source>
        <translation>Textura de la tela</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="87" />
        <source>Images (*.png *.jpg *.jpeg *.bmp)</source>
        <translation>Imágenes (*.png *.jpg *.jpeg *.bmp)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="88" />
        <source>Cloth tint</source>
        <translation>Tinte de la tela</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="90" />
        <source>Floor colour</source>
        <translation>Color del suelo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="98" />
        <source>Drop again</source>
        <translation>Soltar de nuevo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/drop/DropScenePlugin.cpp" line="101" />
        <source>Puts the cloth back up, flat and at rest, and lets it fall again.</source>
        <translation>Vuelve a subir la tela, plana y en reposo, y la deja caer otra vez.</translation>
    </message>
</context>
<context>
    <name>telar::EnergiesForcePlugin</name>
    <message>
        <location filename="../plugins/forces/energies/EnergiesForcePlugin.cpp" line="31" />
        <source>Fabric damping</source>
        <translation>Amortiguamiento del tejido</translation>
    </message>
    <message>
        <location filename="../plugins/forces/energies/EnergiesForcePlugin.cpp" line="31" />
        <source>Energies</source>
        <translation>Energías</translation>
    </message>
    <message>
        <location filename="../plugins/forces/energies/EnergiesForcePlugin.cpp" line="32" />
        <source>Damp the stretch of each neighbour pair by the fabric's damping time × its tangent stiffness (the study's energies have no dissipation of their own).</source>
        <translation>Amortigua el estiramiento de cada par de vecinas con el tiempo de amortiguamiento del tejido × su rigidez tangente (las energías del estudio no disipan por sí mismas).</translation>
    </message>
</context>
<context>
    <name>telar::Exporters</name>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="91" />
        <source>not a resource of this program</source>
        <translation>no es un recurso de este programa</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="95" />
        <source>cannot be read</source>
        <translation>no se puede leer</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="98" />
        <source>too large (%1 bytes; at most %2)</source>
        <translation>demasiado grande (%1 bytes; como mucho %2)</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="206" />
        <source>no recording is open</source>
        <translation>no hay ninguna grabación abierta</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="208" />
        <source>%1: the recording has no frames to export</source>
        <translation>%1: la grabación no tiene fotogramas que exportar</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="210" />
        <source>%1: the recording has no cloth to export</source>
        <translation>%1: la grabación no tiene tela que exportar</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="212" />
        <source>%1: too many frames for a PC2 file</source>
        <translation>%1: demasiados fotogramas para un archivo PC2</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="216" />
        <source>%1: cannot create the folder</source>
        <translation>%1: no se puede crear la carpeta</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="257" />
        <source>%1: the texture '%2' was not exported (%3); the material has the cloth's colour only</source>
        <translation>%1: la textura «%2» no se ha exportado (%3); el material solo tiene el color de la tela</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="275" />
        <source>%1: not an embedded resource</source>
        <translation>%1: no es un recurso integrado</translation>
    </message>
    <message>
        <location filename="../core/recording/Exporters.cpp" line="282" />
        <source>%1: cannot copy the texture '%2'%3</source>
        <translation>%1: no se puede copiar la textura '%2'%3</translation>
    </message>
</context>
<context>
    <name>telar::FlagScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="15" />
        <source>Flag</source>
        <translation>Bandera</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="16" />
        <source>Columns</source>
        <translation>Columnas</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="17" />
        <source>Particles along the flag's length; the rows follow from the height so that the cells are square (at most 256 per side).</source>
        <translation>Partículas a lo largo de la bandera; las filas se deducen de la altura para que las celdas sean cuadradas (como mucho 256 por lado).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="19" />
        <source>Length</source>
        <translation>Longitud</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="20" />
        <source>From the pole (hoist) to the free edge (fly).</source>
        <translation>Del mástil (grátil) al borde libre (batiente).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="22" />
        <source>Height</source>
        <translation>Altura</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="23" />
        <source>Along the pole; rounded to whole cells.</source>
        <translation>A lo largo del mástil; redondeada a celdas enteras.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="25" />
        <source>Mass</source>
        <translation>Masa</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="27" />
        <source>Mass of the whole flag (flag fabric weighs about 130 g/m²).</source>
        <translation>Masa de toda la bandera (la tela de bandera pesa unos 130 g/m²).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="29" />
        <source>Pinned points</source>
        <translation>Puntos fijos</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="30" />
        <source>Points of the pole edge tied to the pole, top and bottom included (the seed uses four).</source>
        <translation>Puntos del borde del mástil atados a él, incluidos el superior y el inferior (la semilla usa cuatro).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="32" />
        <source>Initial angle</source>
        <translation>Ángulo inicial</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="34" />
        <source>Angle of the still flag about the pole at the start, from the wind direction (a little breaks the symmetry).</source>
        <translation>Ángulo de la bandera quieta alrededor del mástil al empezar, respecto a la dirección del viento (un poco rompe la simetría).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="40" />
        <source>Pole</source>
        <translation>Mástil</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="41" />
        <source>Pole height</source>
        <translation>Altura del mástil</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="42" />
        <source>The flag's top edge sits just below the pole's top.</source>
        <translation>El borde superior de la bandera queda justo debajo de la punta del mástil.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="44" />
        <source>Pole radius</source>
        <translation>Radio del mástil</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="48" />
        <source>Look</source>
        <translation>Aspecto</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="49" />
        <source>Texture</source>
        <translation>Textura</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="50" />
        <source>Images (*.png *.jpg *.jpeg *.bmp)</source>
        <translation>Imágenes (*.png *.jpg *.jpeg *.bmp)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="51" />
        <source>Image on the flag: left edge at the pole, top edge at the top.</source>
        <translation>Imagen de la bandera: borde izquierdo en el mástil, borde superior arriba.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="52" />
        <source>Tint</source>
        <translation>Tinte</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="53" />
        <source>Multiplies the texture (the colour of the flag when there is none).</source>
        <translation>Multiplica la textura (el color de la bandera cuando no hay textura).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="55" />
        <source>Pole colour</source>
        <translation>Color del mástil</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="57" />
        <source>Ground colour</source>
        <translation>Color del suelo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="65" />
        <source>Cut wind</source>
        <translation>Cortar el viento</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flag/FlagScenePlugin.cpp" line="68" />
        <source>While held there is no wind and the flag drops; on release the wind comes back at once.</source>
        <translation>Mientras se mantiene no hay viento y la bandera cae; al soltar, el viento vuelve enseguida.</translation>
    </message>
</context>
<context>
    <name>telar::FlagsScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="17" />
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="18" />
        <source>Flags</source>
        <translation>Banderas</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="19" />
        <source>How many poles stand in the row.</source>
        <translation>Cuántos mástiles hay en la fila.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="20" />
        <source>Columns</source>
        <translation>Columnas</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="21" />
        <source>Particles along each flag's length; the rows follow from the height so that the cells are square (at most 256 per side).</source>
        <translation>Partículas a lo largo de cada bandera; las filas se deducen de la altura para que las celdas sean cuadradas (como mucho 256 por lado).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="23" />
        <source>Length</source>
        <translation>Longitud</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="24" />
        <source>From the pole (hoist) to the free edge (fly).</source>
        <translation>Del mástil (grátil) al borde libre (batiente).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="26" />
        <source>Height</source>
        <translation>Altura</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="27" />
        <source>Along the pole; rounded to whole cells.</source>
        <translation>A lo largo del mástil; redondeada a celdas enteras.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="29" />
        <source>Mass of each flag</source>
        <translation>Masa de cada bandera</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="30" />
        <source>Flag fabric weighs about 130 g/m².</source>
        <translation>La tela de bandera pesa unos 130 g/m².</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="32" />
        <source>Pinned points</source>
        <translation>Puntos fijos</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="33" />
        <source>Points of each pole edge tied to the pole, top and bottom included.</source>
        <translation>Puntos del borde de cada mástil atados a él, incluidos el superior y el inferior.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="34" />
        <source>Initial angle</source>
        <translation>Ángulo inicial</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="36" />
        <source>Angle of the still flags about their poles at the start, from the wind direction.</source>
        <translation>Ángulo de las banderas quietas alrededor de sus mástiles al empezar, respecto a la dirección del viento.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="42" />
        <source>Poles</source>
        <translation>Mástiles</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="43" />
        <source>Pole height</source>
        <translation>Altura del mástil</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="46" />
        <source>Pole radius</source>
        <translation>Radio del mástil</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="49" />
        <source>Pole spacing</source>
        <translation>Separación entre mástiles</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="51" />
        <source>Distance between neighbouring poles, along the wind; more than a flag's length keeps the flags apart.</source>
        <translation>Distancia entre mástiles vecinos, a lo largo del viento; más que la longitud de una bandera las mantiene separadas.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="55" />
        <source>Wind at start</source>
        <translation>Viento al empezar</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="55" />
        <source>Wind</source>
        <translation>Viento</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="56" />
        <source>Whether the wind blows from the start; "toggle-wind" (W) switches it. The seed starts calm and lets the user call the wind.</source>
        <translation>Si el viento sopla desde el principio; "toggle-wind" (W) lo activa o desactiva. La semilla empieza en calma y deja que el usuario llame al viento.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="59" />
        <source>Look</source>
        <translation>Aspecto</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="61" />
        <source>Flag %1 texture</source>
        <translation>Textura de la bandera %1</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="63" />
        <source>Images (*.png *.jpg *.jpeg *.bmp)</source>
        <translation>Imágenes (*.png *.jpg *.jpeg *.bmp)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="64" />
        <source>Image on the flag: left edge at the pole, top edge at the top.</source>
        <translation>Imagen de la bandera: borde izquierdo en el mástil, borde superior arriba.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="65" />
        <source>Pole colour</source>
        <translation>Color del mástil</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="67" />
        <source>Ground colour</source>
        <translation>Color del suelo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="68" />
        <source>The square the poles stand on.</source>
        <translation>El cuadrado sobre el que están los mástiles.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="75" />
        <source>Wind on/off</source>
        <translation>Viento sí/no</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/flags/FlagsScenePlugin.cpp" line="78" />
        <source>Switches the wind on all the flags off, or on again: it then grows from calm over its ramp-up time.</source>
        <translation>Apaga el viento sobre todas las banderas, o lo vuelve a encender: entonces crece desde la calma durante su tiempo de subida.</translation>
    </message>
</context>
<context>
    <name>telar::GravityForcePlugin</name>
    <message>
        <location filename="../plugins/forces/gravity/GravityForcePlugin.cpp" line="7" />
        <source>Gravity</source>
        <translation>Gravedad</translation>
    </message>
    <message>
        <location filename="../plugins/forces/gravity/GravityForcePlugin.cpp" line="7" />
        <source>Acceleration</source>
        <translation>Aceleración</translation>
    </message>
    <message>
        <location filename="../plugins/forces/gravity/GravityForcePlugin.cpp" line="9" />
        <source>Gravitational acceleration; y is up (Earth: 0, -9.81, 0).</source>
        <translation>Aceleración de la gravedad; y hacia arriba (Tierra: 0, -9.81, 0).</translation>
    </message>
</context>
<context>
    <name>telar::ParamPath</name>
    <message>
        <location filename="../core/params/ParamPath.cpp" line="14" />
        <source>use scene.&lt;key&gt;, force.&lt;index&gt;.&lt;key&gt;, force.&lt;index&gt;.enabled or simulation.&lt;key&gt;</source>
        <translation>use scene.&lt;clave&gt;, force.&lt;índice&gt;.&lt;clave&gt;, force.&lt;índice&gt;.enabled o simulation.&lt;clave&gt;</translation>
    </message>
    <message>
        <location filename="../core/params/ParamPath.cpp" line="33" />
        <source>%1: expected force.&lt;index&gt;.&lt;key&gt;</source>
        <translation>%1: se esperaba force.&lt;índice&gt;.&lt;clave&gt;</translation>
    </message>
    <message>
        <location filename="../core/params/ParamPath.cpp" line="36" />
        <source>%1: unknown setting (%2)</source>
        <translation>%1: ajuste desconocido (%2)</translation>
    </message>
</context>
<context>
    <name>telar::RecordingCodec</name>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="58" />
        <source>the META chunk is too short</source>
        <translation>el bloque META es demasiado corto</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="60" />
        <source>the frame rate %1 is not a positive number</source>
        <translation>la frecuencia de fotogramas %1 no es un número positivo</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="125" />
        <source>the topology chunk (%1 bytes) ends before %2</source>
        <translation>el bloque de topología (%1 bytes) termina antes de %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="129" />
        <source>its cloth count</source>
        <translation>su número de telas</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="131" />
        <source>the topology announces %1 cloths, more than its %2 bytes can hold</source>
        <translation>la topología anuncia %1 telas, más de las que caben en sus %2 bytes</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="144" />
        <source>the triangle count of cloth %1</source>
        <translation>el número de triángulos de la tela %1</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="146" />
        <source>cloth %1 has no vertices</source>
        <translation>la tela %1 no tiene vértices</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="148" />
        <source>cloth %1: %2 triangles do not fit in the topology chunk</source>
        <translation>tela %1: %2 triángulos no caben en el bloque de topología</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="155" />
        <source>cloth %1: a triangle refers to a vertex past its %2 vertices</source>
        <translation>tela %1: un triángulo se refiere a un vértice más allá de sus %2 vértices</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="161" />
        <source>cloth %1: %2 UVs do not fit in the topology chunk</source>
        <translation>tela %1: %2 UV no caben en el bloque de topología</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="172" />
        <source>its body count</source>
        <translation>su número de cuerpos</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="175" />
        <source>the topology announces %1 bodies, more than it can hold</source>
        <translation>la topología anuncia %1 cuerpos, más de los que caben</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="185" />
        <source>its prop count</source>
        <translation>su número de objetos de atrezo</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="187" />
        <source>the topology announces %1 props, more than it can hold</source>
        <translation>la topología anuncia %1 objetos de decorado, más de los que caben</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="204" />
        <source>the topology chunk ends early</source>
        <translation>el bloque de topología termina antes de tiempo</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="208" />
        <source>one frame would take %1 bytes, more than a chunk can hold</source>
        <translation>un fotograma ocuparía %1 bytes, más de lo que cabe en un bloque</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="227" />
        <source>%1 actions do not fit in their chunk</source>
        <translation>%1 acciones no caben en su bloque</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="234" />
        <source>the actions chunk ends early</source>
        <translation>el bloque de acciones termina antes de tiempo</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="258" />
        <source>%1 drag events do not fit in their chunk</source>
        <translation>%1 eventos de arrastre no caben en su bloque</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="267" />
        <source>the drag chunk ends early</source>
        <translation>el bloque de arrastres termina antes de tiempo</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="269" />
        <source>drag event %1 has an unknown kind %2</source>
        <translation>el evento de arrastre %1 es de un tipo desconocido %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="271" />
        <source>drag event %1 names particle (%2, %3) of cloth %4, past any grid</source>
        <translation>el evento de arrastre %1 nombra la partícula (%2, %3) de la tela %4, más allá de cualquier malla</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="278" />
        <source>drag event %1 has a time or target that is not a finite number</source>
        <translation>el evento de arrastre %1 tiene un tiempo o un destino que no es un número finito</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="290" />
        <source>the frame has %1 cloths, the recording %2</source>
        <translation>el fotograma tiene %1 telas, la grabación %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="295" />
        <source>cloth %1 has %2 coordinates in the frame, %3 expected</source>
        <translation>la tela %1 tiene %2 coordenadas en el fotograma, se esperaban %3</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingCodec.cpp" line="300" />
        <source>the frame has %1 bodies, the recording %2</source>
        <translation>el fotograma tiene %1 cuerpos, la grabación %2</translation>
    </message>
</context>
<context>
    <name>telar::RecordingReader</name>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="84" />
        <source>cannot read: not a random-access device open for reading</source>
        <translation>no se puede leer: no es un dispositivo de acceso aleatorio abierto para lectura</translation>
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
        <translation>no es una grabación de Telar (no empieza por TELARREC)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="129" />
        <source>cut off inside the file header (%1 of %2 bytes)</source>
        <translation>cortado dentro de la cabecera del archivo (%1 de %2 bytes)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="132" />
        <source>the file header is corrupted (checksum mismatch)</source>
        <translation>la cabecera del archivo está dañada (la suma de comprobación no coincide)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="134" />
        <source>written in big-endian byte order; Telar recordings are little-endian</source>
        <translation>escrito en orden de bytes big-endian; las grabaciones de Telar son little-endian</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="136" />
        <source>unknown byte-order marker 0x%1</source>
        <translation>marcador de orden de bytes desconocido 0x%1</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="140" />
        <source>recording format version %1.%2 is not supported (this Telar reads %3.x)</source>
        <translation>la versión %1.%2 del formato de grabación no es compatible (este Telar lee la %3.x)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="145" />
        <source>positions are stored as %1-byte floats; this Telar reads 4-byte floats</source>
        <translation>las posiciones se guardan como flotantes de %1 bytes; este Telar lee flotantes de 4 bytes</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="148" />
        <source>invalid header size %1</source>
        <translation>tamaño de cabecera no válido %1</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="160" />
        <source>corrupted at byte %1 (%2): frames from #%3 on are ignored (%4 bytes, about %5 frames)</source>
        <translation>dañado en el byte %1 (%2): se ignoran los fotogramas desde el n.º %3 (%4 bytes, unos %5 fotogramas)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="179" />
        <source>#%1 (%2)</source>
        <translation>n.º %1 (%2)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="180" />
        <source>#%1-#%2 (%3)</source>
        <translation>n.º %1-%2 (%3)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="205" />
        <source>checksum mismatch</source>
        <translation>la suma de comprobación no coincide</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="210" />
        <source>time %1 s does not follow %2 s</source>
        <translation>el tiempo %1 s no sigue a %2 s</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="225" />
        <source>corrupted at byte %1: frame #%2 (in the frame chunk at byte %3): %4</source>
        <translation>dañado en el byte %1: fotograma n.º %2 (en el bloque de fotogramas del byte %3): %4</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="255" />
        <source>cut off at byte %1 inside a chunk header: %2 bytes ignored; the frames being written then are lost</source>
        <translation>cortado en el byte %1 dentro de una cabecera de bloque: se ignoran %2 bytes; se pierden los fotogramas que se estaban escribiendo</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="263" />
        <location filename="../core/recording/RecordingReader.cpp" line="324" />
        <location filename="../core/recording/RecordingReader.cpp" line="359" />
        <location filename="../core/recording/RecordingReader.cpp" line="372" />
        <source>read error at byte %1: %2</source>
        <translation>error de lectura en el byte %1: %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="268" />
        <source>chunk header checksum mismatch</source>
        <translation>la suma de comprobación de la cabecera del bloque no coincide</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="275" />
        <source>corrupted at byte %1 (chunk header checksum mismatch): %2 bytes up to the next chunk at byte %3 skipped</source>
        <translation>dañado en el byte %1 (la suma de comprobación de la cabecera del bloque no coincide): se saltan %2 bytes hasta el bloque siguiente, en el byte %3</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="281" />
        <source>%1: corrupted chunk header at byte %2: %3 bytes skipped</source>
        <translation>%1: cabecera de bloque dañada en el byte %2: se saltan %3 bytes</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="286" />
        <source>in a damaged chunk, about</source>
        <translation>en un bloque dañado, unos</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="300" />
        <source>chunk number %1 where %2 was expected (duplicated, reordered or spliced chunks)</source>
        <translation>bloque número %1 donde se esperaba el %2 (bloques duplicados, reordenados o empalmados)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="362" />
        <source>frame chunk checksum mismatch</source>
        <translation>la suma de comprobación del bloque de fotogramas no coincide</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="308" />
        <source>frames at byte %1 come before the topology</source>
        <translation>hay fotogramas en el byte %1 antes de la topología</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="310" />
        <source>a frame chunk of %1 bytes cannot hold %2 frames of %3 bytes</source>
        <translation>un bloque de fotogramas de %1 bytes no puede contener %2 fotogramas de %3 bytes</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="331" />
        <source>cut off at byte %1: the last frame chunk (byte %2) has %3 of its %4 frames complete; %5 frames lost, %6 bytes ignored</source>
        <translation>cortado en el byte %1: el último bloque de fotogramas (byte %2) tiene completos %3 de sus %4 fotogramas; se pierden %5 fotogramas, se ignoran %6 bytes</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="343" />
        <source>cut off at byte %1 inside the %2 chunk at byte %3: %4 bytes ignored</source>
        <translation>cortado en el byte %1 dentro del bloque %2 del byte %3: se ignoran %4 bytes</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="367" />
        <source>a %1 chunk of %2 bytes</source>
        <translation>un bloque %1 de %2 bytes</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="375" />
        <source>%1 chunk checksum mismatch</source>
        <translation>la suma de comprobación del bloque %1 no coincide</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="380" />
        <source>the scene description is lost</source>
        <translation>la descripción de la escena se ha perdido</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="381" />
        <source>%1 recorded actions are lost</source>
        <translation>se han perdido %1 acciones grabadas</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="382" />
        <source>%1 recorded drag events are lost</source>
        <translation>se pierden %1 eventos de arrastre grabados</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="383" />
        <source>skipped</source>
        <translation>saltados</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="386" />
        <source>corrupted at byte %1 (%2 chunk checksum mismatch): %3; the frames after it are kept</source>
        <translation>dañado en el byte %1 (la suma de comprobación del bloque %2 no coincide): %3; se conservan los fotogramas posteriores</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="391" />
        <source>%1: corrupted %2 chunk at byte %3: %4</source>
        <translation>%1: bloque %2 dañado en el byte %3: %4</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="408" />
        <source>the topology comes before the META chunk</source>
        <translation>la topología aparece antes del bloque META</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="410" />
        <source>a second topology chunk at byte %1</source>
        <translation>un segundo bloque de topología en el byte %1</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="430" />
        <source>%1: %2 bytes after the end of the recording are ignored</source>
        <translation>%1: se ignoran %2 bytes tras el final de la grabación</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="436" />
        <source>%1: unknown chunk '%2' at byte %3 skipped (written by a newer Telar?)</source>
        <translation>%1: se omite el bloque desconocido «%2» en el byte %3 (¿escrito por un Telar más reciente?)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="447" />
        <source>, ...</source>
        <translation>, ...</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="448" />
        <source>%1: %2 of %3 frames lost: %4; the %5 others are kept</source>
        <translation>%1: se han perdido %2 de %3 fotogramas: %4; se conservan los otros %5</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="456" />
        <source>%1: %2 frames out of time order (duplicated or reordered) dropped</source>
        <translation>%1: se descartan %2 fotogramas fuera de orden temporal (duplicados o reordenados)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="461" />
        <source>no META chunk</source>
        <translation>no hay bloque META</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="461" />
        <source>no topology chunk</source>
        <translation>no hay bloque de topología</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="462" />
        <source>%1; %2</source>
        <translation>%1; %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="467" />
        <source>the recording was not finished (no end marker): its %1 frames are intact, later ones may be missing</source>
        <translation>la grabación no se terminó (sin marca de fin): sus %1 fotogramas están intactos, pueden faltar los posteriores</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="472" />
        <source>read error: %1</source>
        <translation>error de lectura: %1</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="512" />
        <source>%1: no frame %2 (the recording has %3)</source>
        <translation>%1: no existe el fotograma %2 (la grabación tiene %3)</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingReader.cpp" line="521" />
        <source>%1: frame %2 at byte %3 cannot be read or changed since the file was opened</source>
        <translation>%1: el fotograma %2 del byte %3 no se puede leer o ha cambiado desde que se abrió el archivo</translation>
    </message>
</context>
<context>
    <name>telar::RecordingWriter</name>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="218" />
        <source>%1: cannot write: %2</source>
        <translation>%1: no se puede escribir: %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="114" />
        <location filename="../core/recording/RecordingWriter.cpp" line="122" />
        <location filename="../core/recording/RecordingWriter.cpp" line="154" />
        <location filename="../core/recording/RecordingWriter.cpp" line="173" />
        <source>the recording is not open</source>
        <translation>la grabación no está abierta</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="159" />
        <source>frame %1 does not fit the recording: %2</source>
        <translation>el fotograma %1 no encaja con la grabación: %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="197" />
        <source>%1; the finished recording is kept as %2</source>
        <translation>%1; la grabación terminada se conserva como %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="214" />
        <source>the recording</source>
        <translation>la grabación</translation>
    </message>
    <message>
        <location filename="../core/recording/RecordingWriter.cpp" line="217" />
        <source>%1: cannot write: short write (disk full or file too large)</source>
        <translation>%1: no se puede escribir: escritura incompleta (disco lleno o archivo demasiado grande)</translation>
    </message>
</context>
<context>
    <name>telar::RunRecorder</name>
    <message>
        <location filename="../core/recording/RunRecorder.cpp" line="129" />
        <source>%1: its scene description cannot be used: %2</source>
        <translation>%1: su descripción de escena no se puede usar: %2</translation>
    </message>
    <message>
        <location filename="../core/recording/RunRecorder.cpp" line="141" />
        <source>%1: recorded %2</source>
        <translation>%1: grabado: %2</translation>
    </message>
</context>
<context>
    <name>telar::Runner</name>
    <message>
        <location filename="../core/runner/Runner.cpp" line="126" />
        <location filename="../core/runner/Runner.cpp" line="378" />
        <source>no scene loaded</source>
        <translation>no hay ninguna escena cargada</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="247" />
        <source>unknown action "%1" (scene "%2" has no actions)</source>
        <translation>acción desconocida "%1" (la escena "%2" no tiene acciones)</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="249" />
        <source>unknown action "%1" (scene "%2" has: %3)</source>
        <translation>acción desconocida "%1" (la escena "%2" tiene: %3)</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="260" />
        <source>action "%1": time %2 is not a time &gt;= 0 s</source>
        <translation>acción "%1": el tiempo %2 no es un tiempo &gt;= 0 s</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="311" />
        <location filename="../core/runner/Runner.cpp" line="320" />
        <source>%1: no scene loaded</source>
        <translation>%1: no hay ninguna escena cargada</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="386" />
        <source>grab: the target is not a finite point</source>
        <translation>agarre: el destino no es un punto finito</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="395" />
        <location filename="../core/runner/Runner.cpp" line="421" />
        <source>drag: the target is not a finite point</source>
        <translation>arrastre: el destino no es un punto finito</translation>
    </message>
    <message>
        <location filename="../core/runner/Runner.cpp" line="419" />
        <source>drag: time %1 is not a time &gt;= 0 s</source>
        <translation>arrastre: el tiempo %1 no es un tiempo &gt;= 0 s</translation>
    </message>
</context>
<context>
    <name>telar::SafeFile</name>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="34" />
        <location filename="../core/io/SafeFile.cpp" line="90" />
        <location filename="../core/io/SafeFile.cpp" line="108" />
        <source>cannot open: %1</source>
        <translation>no se puede abrir: %1</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="32" />
        <location filename="../core/io/SafeFile.cpp" line="47" />
        <location filename="../core/io/SafeFile.cpp" line="94" />
        <source>is a folder, not a file</source>
        <translation>es una carpeta, no un archivo</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="42" />
        <source>cannot read: %1</source>
        <translation>no se puede leer: %1</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="48" />
        <location filename="../core/io/SafeFile.cpp" line="95" />
        <source>not a regular file (%1); only regular files are read</source>
        <translation>no es un archivo normal (%1); solo se leen archivos normales</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="73" />
        <source>a folder</source>
        <translation>una carpeta</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="75" />
        <source>a FIFO</source>
        <translation>una FIFO</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="77" />
        <source>a character device</source>
        <translation>un dispositivo de caracteres</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="79" />
        <source>a block device</source>
        <translation>un dispositivo de bloques</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="81" />
        <source>a socket</source>
        <translation>un socket</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="83" />
        <source>a symbolic link</source>
        <translation>un enlace simbólico</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="84" />
        <source>a regular file</source>
        <translation>un archivo normal</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="121" />
        <source>%1: file too large (%2%3 bytes; at most %4 are read)</source>
        <translation>%1: archivo demasiado grande (%2%3 bytes; se leen como mucho %4)</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="122" />
        <source>more than </source>
        <translation>más de </translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="140" />
        <location filename="../core/io/SafeFile.cpp" line="250" />
        <source>%1: cannot read: %2</source>
        <translation>%1: no se puede leer: %2</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="154" />
        <source>no file name given</source>
        <translation>no se ha dado ningún nombre de archivo</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="159" />
        <source>%1: is a folder; give a file name</source>
        <translation>%1: es una carpeta; dé un nombre de archivo</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="161" />
        <source>%1: is %2, not a regular file; give another file name</source>
        <translation>%1: es %2, no un archivo normal; dé otro nombre de archivo</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="168" />
        <source>%1: folder %2 cannot be used: %3</source>
        <translation>%1: no se puede usar la carpeta %2: %3</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="174" />
        <source>%1: %2 is not a folder</source>
        <translation>%1: %2 no es una carpeta</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="177" />
        <source>%1: cannot write in folder %2: %3</source>
        <translation>%1: no se puede escribir en la carpeta %2: %3</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="200" />
        <location filename="../core/io/SafeFile.cpp" line="205" />
        <location filename="../core/io/SafeFile.cpp" line="277" />
        <source>%1: cannot write: %2</source>
        <translation>%1: no se puede escribir: %2</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="212" />
        <source>%1: cannot write: no free temporary name</source>
        <translation>%1: no se puede escribir: no queda ningún nombre temporal libre</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="221" />
        <source>%1: cannot create a folder: %2</source>
        <translation>%1: no se puede crear una carpeta: %2</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="223" />
        <source>%1: cannot create a folder: no free temporary name</source>
        <translation>%1: no se puede crear una carpeta: no queda ningún nombre temporal libre</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="228" />
        <source>%1: cannot move into place: %2</source>
        <translation>%1: no se puede poner en su sitio: %2</translation>
    </message>
    <message>
        <location filename="../core/io/SafeFile.cpp" line="279" />
        <source>short write (disk full or file too large)</source>
        <translation>escritura incompleta (disco lleno o archivo demasiado grande)</translation>
    </message>
</context>
<context>
    <name>telar::SceneAssembly</name>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="51" />
        <source>force.%1: unknown force "%2" (available: %3)</source>
        <translation>force.%1: fuerza desconocida "%2" (disponibles: %3)</translation>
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
        <translation>force.%1 (%2): el plugin ha fallado</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="69" />
        <source>force.%1 (%2): the plugin created no force</source>
        <translation>force.%1 (%2): el plugin no ha creado ninguna fuerza</translation>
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
        <translation>scene.id: escena desconocida "%1" (disponibles: %2)</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="219" />
        <location filename="../core/runner/SceneAssembly.cpp" line="229" />
        <source>scene "%1": %2</source>
        <translation>escena "%1": %2</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="221" />
        <location filename="../core/runner/SceneAssembly.cpp" line="228" />
        <source>scene "%1": the plugin failed to build it</source>
        <translation>escena "%1": el plugin no ha podido construirla</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="254" />
        <source>simulation.integrator: unknown integrator "%1" (one of %2)</source>
        <translation>simulation.integrator: integrador desconocido "%1" (uno de %2)</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="273" />
        <source>simulation.integrator: cloth "%1" has the internal-force model "%2", whose forces only the explicit integrators (euler, symplectic, verlet, rk4) take; "%3" needs Jacobians or constraints the model does not give. Choose one of them first, with a small simulation.dt (0.0002 s for a 3 cm grid)</source>
        <translation>simulation.integrator: la tela «%1» tiene el modelo de fuerzas internas «%2», cuyas fuerzas solo admiten los integradores explícitos (euler, symplectic, verlet, rk4); «%3» necesita jacobianos o restricciones que el modelo no da. Elija primero uno de ellos, con un simulation.dt pequeño (0,0002 s para una malla de 3 cm)</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="293" />
        <source>unknown internal-force model "%1" (available: %2)</source>
        <translation>modelo de fuerzas internas «%1» desconocido (disponibles: %2)</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="309" />
        <source>the internal-force model "%1" failed: %2</source>
        <translation>el modelo de fuerzas internas «%1» falló: %2</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="325" />
        <source>cloth "%1": %2</source>
        <translation>tela «%1»: %2</translation>
    </message>
    <message>
        <location filename="../core/runner/SceneAssembly.cpp" line="310" />
        <source>it created no force</source>
        <translation>no creó ninguna fuerza</translation>
    </message>
</context>
<context>
    <name>telar::SceneFile</name>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="50" />
        <source>a list</source>
        <translation>una lista</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="52" />
        <source>an object</source>
        <translation>un objeto</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="56" />
        <source>nothing</source>
        <translation>nada</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="63" />
        <source>expected ',' or '}'</source>
        <translation>se esperaba ',' o '}'</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="65" />
        <source>expected ':'</source>
        <translation>se esperaba ':'</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="67" />
        <source>expected ',' or ']'</source>
        <translation>se esperaba ',' o ']'</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="69" />
        <source>expected ','</source>
        <translation>se esperaba ','</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="71" />
        <source>expected a value (number, string, true, false, null, [ or {)</source>
        <translation>se esperaba un valor (número, cadena, true, false, null, [ o {)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="73" />
        <source>unexpected end of file after a number</source>
        <translation>fin de archivo inesperado tras un número</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="75" />
        <source>invalid number</source>
        <translation>número no válido</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="77" />
        <source>invalid escape sequence in a string</source>
        <translation>secuencia de escape no válida en una cadena</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="79" />
        <source>invalid UTF-8 in a string</source>
        <translation>UTF-8 no válido en una cadena</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="81" />
        <source>unterminated string</source>
        <translation>cadena sin terminar</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="83" />
        <source>expected an object</source>
        <translation>se esperaba un objeto</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="85" />
        <source>nested too deeply</source>
        <translation>anidamiento demasiado profundo</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="87" />
        <source>document too large</source>
        <translation>documento demasiado grande</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="89" />
        <source>unexpected text after the end of the document</source>
        <translation>texto inesperado tras el final del documento</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="732" />
        <source>%1: file too large (%2 bytes; a scene file is at most %3)</source>
        <translation>%1: archivo demasiado grande (%2 bytes; un archivo de escena tiene como mucho %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="746" />
        <source>%1: not a Telar scene file (the top level is not a JSON object)</source>
        <translation>%1: no es un archivo de escena de Telar (el nivel superior no es un objeto JSON)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="754" />
        <source>%1:%2:%3: duplicate key "%4" (each key may appear once in an object)</source>
        <translation>%1:%2:%3: clave «%4» repetida (cada clave puede aparecer una sola vez en un objeto)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="762" />
        <source>%1: not a Telar scene file (no "format": "telar-scene")</source>
        <translation>%1: no es un archivo de escena de Telar (no hay "format": "telar-scene")</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="763" />
        <source>%1: format: %2 is not "telar-scene"</source>
        <translation>%1: format: %2 no es "telar-scene"</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="772" />
        <source>%1: app: %2 is not a version string (ignored)</source>
        <translation>%1: app: %2 no es una cadena de versión (se ignora)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="784" />
        <source>%1: scene.id: unknown scene "%2" (available: %3)</source>
        <translation>%1: scene.id: escena desconocida "%2" (disponibles: %3)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="889" />
        <location filename="../core/scene/SceneFile.cpp" line="891" />
        <location filename="../core/scene/SceneFile.cpp" line="899" />
        <source>%1: cannot write: %2</source>
        <translation>%1: no se puede escribir: %2</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="893" />
        <source>short write (disk full or file too large)</source>
        <translation>escritura incompleta (disco lleno o archivo demasiado grande)</translation>
    </message>
</context>
<context>
    <name>telar::SceneFile::Reader</name>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="127" />
        <source>%1: %2: unknown key (kept, not used)</source>
        <translation>%1: %2: clave desconocida (se conserva, no se usa)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="135" />
        <source>missing (expected a string)</source>
        <translation>falta (se esperaba una cadena)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="139" />
        <source>%1 is not a string</source>
        <translation>%1 no es una cadena</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="148" />
        <location filename="../core/scene/SceneFile.cpp" line="204" />
        <location filename="../core/scene/SceneFile.cpp" line="239" />
        <location filename="../core/scene/SceneFile.cpp" line="275" />
        <location filename="../core/scene/SceneFile.cpp" line="325" />
        <location filename="../core/scene/SceneFile.cpp" line="555" />
        <source>%1 is not an object</source>
        <translation>%1 no es un objeto</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="155" />
        <source>%1 is not a list of 3 numbers</source>
        <translation>%1 no es una lista de 3 números</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="159" />
        <location filename="../core/scene/SceneFile.cpp" line="288" />
        <location filename="../core/scene/SceneFile.cpp" line="417" />
        <location filename="../core/scene/SceneFile.cpp" line="568" />
        <source>%1 is not a number</source>
        <translation>%1 no es un número</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="162" />
        <source>not a finite number</source>
        <translation>no es un número finito</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="177" />
        <source>missing (expected e.g. "%1.%2")</source>
        <translation>falta (se esperaba p. ej. "%1.%2")</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="179" />
        <source>%1 is not a version</source>
        <translation>%1 no es una versión</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="183" />
        <source>"%1" is not a version like "%2.%3"</source>
        <translation>"%1" no es una versión como "%2.%3"</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="187" />
        <source>written by a newer Telar (scene format %1; this build reads format %2.x): update Telar to open it</source>
        <translation>escrito por un Telar más reciente (formato de escena %1; esta versión lee el formato %2.x): actualice Telar para abrirlo</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="192" />
        <source>"%1" is not a known scene format version</source>
        <translation>"%1" no es una versión conocida del formato de escena</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="201" />
        <source>missing (expected {"id": ..., "values": {...}})</source>
        <translation>falta (se esperaba {"id": ..., "values": {...}})</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="234" />
        <location filename="../core/scene/SceneFile.cpp" line="320" />
        <source>%1 is not a list</source>
        <translation>%1 no es una lista</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="251" />
        <location filename="../core/scene/SceneFile.cpp" line="344" />
        <location filename="../core/scene/SceneFile.cpp" line="430" />
        <source>%1 is not true or false</source>
        <translation>%1 no es verdadero ni falso</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="299" />
        <source>missing (expected a whole number &gt;= 0)</source>
        <translation>falta (se esperaba un número entero &gt;= 0)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="302" />
        <source>%1 is not a whole number &gt;= 0</source>
        <translation>%1 no es un número entero &gt;= 0</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="368" />
        <source>missing (expected "grab", "move" or "release")</source>
        <translation>falta (se esperaba "grab", "move" o "release")</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="371" />
        <source>%1 is not "grab", "move" or "release"</source>
        <translation>%1 no es "grab", "move" ni "release"</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="375" />
        <source>missing (expected a time &gt;= 0 s)</source>
        <translation>falta (se esperaba un tiempo &gt;= 0 s)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="376" />
        <source>%1 is not a time &gt;= 0 s</source>
        <translation>%1 no es un tiempo &gt;= 0 s</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="380" />
        <source>%1 s comes before the previous drag event (%2 s): drags are listed in time order</source>
        <translation>%1 s va antes del evento de arrastre anterior (%2 s): los arrastres se listan en orden de tiempo</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="396" />
        <source>missing (expected [x, y, z] in m)</source>
        <translation>falta (se esperaba [x, y, z] en m)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="419" />
        <source>%1 is out of range (%2 to %3 %4)</source>
        <translation>%1 está fuera de rango (de %2 a %3 %4)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="443" />
        <source>%1 m is farther than 10 km from the origin</source>
        <translation>%1 m está a más de 10 km del origen</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="452" />
        <source>missing (expected sphere, box, capsule, mesh or cloth)</source>
        <translation>falta (se esperaba sphere, box, capsule, mesh o cloth)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="455" />
        <source>%1 is not sphere, box, capsule, mesh or cloth</source>
        <translation>%1 no es sphere, box, capsule, mesh ni cloth</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="466" />
        <source>longer than 200 characters</source>
        <translation>más de 200 caracteres</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="470" />
        <source>"%1" is not a colour like "#8fb3d9"</source>
        <translation>"%1" no es un color como "#8fb3d9"</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="484" />
        <source>every half extent must be at least 1 mm</source>
        <translation>cada semieje debe medir al menos 1 mm</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="494" />
        <source>missing (expected the path of an OBJ file)</source>
        <translation>falta (se esperaba la ruta de un archivo OBJ)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="495" />
        <source>%1 is not the path of an OBJ file</source>
        <translation>%1 no es la ruta de un archivo OBJ</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="515" />
        <source>columns and rows are whole numbers</source>
        <translation>las columnas y las filas son números enteros</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="518" />
        <source>"%1" is not springs or a fabric preset (telar-cli fabrics lists them)</source>
        <translation>«%1» no es springs ni un tejido predefinido (telar-cli fabrics los enumera)</translation>
    </message>
    <message>
        <location filename="../core/scene/SceneFile.cpp" line="540" />
        <source>%1 objects: a scene holds at most 256</source>
        <translation>%1 objetos: una escena admite como mucho 256</translation>
    </message>
</context>
<context>
    <name>telar::StripsScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="36" />
        <source>Strips</source>
        <translation>Tiras</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="36" />
        <source>Mass per strip</source>
        <translation>Masa por tira</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="38" />
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="39" />
        <source>Poles</source>
        <translation>Mástiles</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="40" />
        <source>Horizontal poles, one behind the other, each a little higher.</source>
        <translation>Barras horizontales, una detrás de otra, cada una un poco más alta.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="41" />
        <source>Strips per pole</source>
        <translation>Tiras por barra</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="42" />
        <source>Pole length</source>
        <translation>Longitud de la barra</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="44" />
        <source>Height of the front pole</source>
        <translation>Altura de la barra delantera</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="47" />
        <source>Rise per pole</source>
        <translation>Subida por barra</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="48" />
        <source>Each pole further back hangs this much higher, so that every strip is in view.</source>
        <translation>Cada barra más atrás cuelga así de más alta, para que se vean todas las tiras.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="51" />
        <source>Spacing</source>
        <translation>Separación</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="52" />
        <source>Distance between neighbouring poles, front to back.</source>
        <translation>Distancia entre barras vecinas, de delante hacia atrás.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="54" />
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="83" />
        <source>Colour</source>
        <translation>Color</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="57" />
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="99" />
        <source>Release</source>
        <translation>Soltar</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="58" />
        <source>Strips per press</source>
        <translation>Tiras por pulsación</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="58" />
        <source>strips</source>
        <translation>tiras</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="59" />
        <source>How many strips each press of Release lets go.</source>
        <translation>Cuántas tiras suelta cada pulsación de Soltar.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="60" />
        <source>Order</source>
        <translation>Orden</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="61" />
        <source>Shuffled</source>
        <translation>Al azar</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="62" />
        <source>Front pole first</source>
        <translation>Primero la barra delantera</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="63" />
        <source>Left to right</source>
        <translation>De izquierda a derecha</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="64" />
        <source>Which strips go first.</source>
        <translation>Qué tiras se sueltan primero.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="65" />
        <source>Shuffle seed</source>
        <translation>Semilla del orden</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="66" />
        <source>The same seed gives the same shuffled order.</source>
        <translation>La misma semilla da el mismo orden al azar.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="68" />
        <source>Floor</source>
        <translation>Suelo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="69" />
        <source>Width (x)</source>
        <translation>Anchura (x)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="70" />
        <source>The floor is a finite rectangle: past its edges there is nothing.</source>
        <translation>El suelo es un rectángulo finito: más allá de sus bordes no hay nada.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="72" />
        <source>Downwind shift</source>
        <translation>Desplazamiento a sotavento</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="74" />
        <source>x of the floor's centre: the strips drift downwind (+x) as they fall.</source>
        <translation>x del centro del suelo: las tiras derivan a sotavento (+x) al caer.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="76" />
        <source>Depth (z)</source>
        <translation>Profundidad (z)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="78" />
        <source>Friction</source>
        <translation>Rozamiento</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="79" />
        <source>Coulomb coefficient: the wind must beat it to drag the strips across (seed §5.5).</source>
        <translation>Coeficiente de Coulomb: el viento debe vencerlo para arrastrar las tiras (semilla §5.5).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="86" />
        <source>Look</source>
        <translation>Aspecto</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="87" />
        <source>Strip tint</source>
        <translation>Tinte de las tiras</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="88" />
        <source>Multiplies the strips' icon textures.</source>
        <translation>Multiplica las texturas de icono de las tiras.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="89" />
        <source>Sky, top</source>
        <translation>Cielo, arriba</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="91" />
        <source>Sky, bottom</source>
        <translation>Cielo, abajo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="92" />
        <source>The void under the floor.</source>
        <translation>El vacío bajo el suelo.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="100" />
        <source>Let the next strips go.</source>
        <translation>Suelta las siguientes tiras.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="101" />
        <source>Release all</source>
        <translation>Soltar todas</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="102" />
        <source>Let every strip still hanging go.</source>
        <translation>Suelta todas las tiras que aún cuelgan.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="146" />
        <source>scene: %1 poles × %2 strips × %3×%4 particles is %5 particles, above the maximum %6</source>
        <translation>escena: %1 barras × %2 tiras × %3×%4 partículas son %5 partículas, por encima del máximo %6</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/strips/StripsScenePlugin.cpp" line="160" />
        <source>scene.width: %1 strips %2 m wide do not fit side by side on a %3 m pole</source>
        <translation>scene.width: %1 tiras de %2 m de ancho no caben una al lado de otra en una barra de %3 m</translation>
    </message>
</context>
<context>
    <name>telar::TheatreScenePlugin</name>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="41" />
        <source>Curtain (each half)</source>
        <translation>Telón (cada mitad)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="41" />
        <source>Mass of each half</source>
        <translation>Masa de cada mitad</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="43" />
        <source>Stage</source>
        <translation>Escenario</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="44" />
        <source>Rail height</source>
        <translation>Altura del riel</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="45" />
        <source>Height of the curtain rail above the stage floor.</source>
        <translation>Altura del riel del telón sobre el suelo del escenario.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="47" />
        <source>Gather when closed</source>
        <translation>Frunce cerrado</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="48" />
        <source>Pin spacing over the cloth's rest spacing when the curtain is closed: below 1 the cloth hangs in folds (seed §5.4: "a una distancia menor que la que les correspondería si la tela estuviese estirada").</source>
        <translation>Separación de los enganches respecto a la separación en reposo de la tela con el telón cerrado: por debajo de 1 la tela cuelga en pliegues (semilla §5.4: "a una distancia menor que la que les correspondería si la tela estuviese estirada").</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="52" />
        <source>Gather when open</source>
        <translation>Frunce abierto</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="53" />
        <source>Pin spacing over the rest spacing when the curtain is fully open.</source>
        <translation>Separación de los enganches respecto a la de reposo con el telón del todo abierto.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="55" />
        <source>Pin speed v</source>
        <translation>Velocidad de enganche v</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="56" />
        <source>Speed of the second pin; the others move at 0, v, 2v, 4v and 8v from the outer edge inwards (seed §5.4).</source>
        <translation>Velocidad del segundo enganche; los demás se mueven a 0, v, 2v, 4v y 8v desde el borde exterior hacia dentro (semilla §5.4).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="60" />
        <source>Centre overlap</source>
        <translation>Solape en el centro</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="61" />
        <source>How far each closed half reaches past the centre line; the halves hang one behind the other.</source>
        <translation>Cuánto pasa cada mitad cerrada más allá de la línea central; las mitades cuelgan una detrás de otra.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="64" />
        <source>Floor friction</source>
        <translation>Rozamiento del suelo</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="65" />
        <source>Coulomb coefficient of the stage floor for the hem.</source>
        <translation>Coeficiente de Coulomb del suelo del escenario para el bajo.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="68" />
        <source>Look</source>
        <translation>Aspecto</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="69" />
        <source>Curtain texture</source>
        <translation>Textura del telón</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="71" />
        <source>Images (*.png *.jpg *.jpeg)</source>
        <translation>Imágenes (*.png *.jpg *.jpeg)</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="72" />
        <source>Image over each half; empty for a plain colour.</source>
        <translation>Imagen sobre cada mitad; vacío para un color liso.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="73" />
        <source>Curtain colour</source>
        <translation>Color del telón</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="74" />
        <source>Tint over the texture, or the colour when there is no texture (e.g. #8b0a1a).</source>
        <translation>Tinte sobre la textura, o el color cuando no hay textura (p. ej. #8b0a1a).</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="77" />
        <source>Proscenium colour</source>
        <translation>Color del proscenio</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="79" />
        <source>Trim colour</source>
        <translation>Color de los adornos</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="87" />
        <source>Open</source>
        <translation>Abrir</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="88" />
        <source>Draw both halves apart, towards the wings.</source>
        <translation>Separa las dos mitades hacia los laterales.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="89" />
        <source>Close</source>
        <translation>Cerrar</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="90" />
        <source>Draw both halves together.</source>
        <translation>Junta las dos mitades.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="91" />
        <source>Stop</source>
        <translation>Detener</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="92" />
        <source>Stop the curtain where it is.</source>
        <translation>Detiene el telón donde está.</translation>
    </message>
    <message>
        <location filename="../plugins/scenes/theatre/TheatreScenePlugin.cpp" line="130" />
        <source>scene.railHeight: each half (%1 m tall) does not fit under a rail %2 m high</source>
        <translation>scene.railHeight: cada mitad (%1 m de alto) no cabe bajo un riel de %2 m de altura</translation>
    </message>
</context>
<context>
    <name>telar::WindForcePlugin</name>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="9" />
        <source>Wind</source>
        <translation>Viento</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="10" />
        <source>Air</source>
        <translation>Aire</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="11" />
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="37" />
        <source>Gusts</source>
        <translation>Rachas</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="12" />
        <source>Velocity</source>
        <translation>Velocidad</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="14" />
        <source>Full wind velocity once ramped up (6 m/s is a moderate breeze).</source>
        <translation>Velocidad del viento una vez alcanzada (6 m/s es una brisa moderada).</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="16" />
        <source>Ramp-up time</source>
        <translation>Tiempo de subida</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="18" />
        <source>Time for the wind to grow smoothly from calm to full speed (seed §5.1: "un viento gradual"); 0 = at once.</source>
        <translation>Tiempo para que el viento crezca suavemente de la calma a toda velocidad (semilla §5.1: "un viento gradual"); 0 = de golpe.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="22" />
        <source>Turbulence</source>
        <translation>Turbulencia</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="23" />
        <source>Relative amplitude of the slow, smooth wobble of wind speed and direction.</source>
        <translation>Amplitud relativa de la oscilación lenta y suave de la velocidad y dirección del viento.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="26" />
        <source>Pressure coefficient</source>
        <translation>Coeficiente de presión</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="28" />
        <source>c_n in f = A c_n |w·n| (w·n) n: about ½ ρ_air C_d (0.6 for air).</source>
        <translation>c_n en f = A c_n |w·n| (w·n) n: aproximadamente ½ ρ_aire C_d (0.6 para el aire).</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="31" />
        <source>Skin friction coefficient</source>
        <translation>Coeficiente de rozamiento superficial</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="33" />
        <source>c_t of the friction of the wind sliding along the cloth: pulls a flag taut downwind.</source>
        <translation>c_t del rozamiento del viento que se desliza por la tela: tensa una bandera a sotavento.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="38" />
        <source>Random lulls now and then, different for every cloth (seed §5.1, §5.1.2: "viento racheado").</source>
        <translation>Calmas aleatorias de vez en cuando, distintas para cada tela (semilla §5.1, §5.1.2: "viento racheado").</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="41" />
        <source>Mean interval</source>
        <translation>Intervalo medio</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="42" />
        <source>Average time between two lulls.</source>
        <translation>Tiempo medio entre dos calmas.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="45" />
        <source>Lull duration</source>
        <translation>Duración de la calma</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="46" />
        <source>Average length of a lull.</source>
        <translation>Duración media de una calma.</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="48" />
        <source>Lull strength</source>
        <translation>Intensidad de la calma</translation>
    </message>
    <message>
        <location filename="../plugins/forces/wind/WindForcePlugin.cpp" line="49" />
        <source>Fraction of the wind left at the bottom of a lull (0 = calm).</source>
        <translation>Fracción del viento que queda en lo más hondo de una calma (0 = calma total).</translation>
    </message>
</context>
<context>
    <name>telar::cli</name>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="151" />
        <source>recording: %1 (%2 bytes, format %3.%4, written by Telar %5)
</source>
        <translation>grabación: %1 (%2 bytes, formato %3.%4, escrita por Telar %5)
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
        <translation>integrador %1, %2 subpasos, semilla %3, %4 fuerzas; </translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="167" />
        <source>scene: %1 (%2description: %3 bytes)
</source>
        <translation>escena: %1 (%2descripción: %3 bytes)
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="170" />
        <source>frames: %1 at %2 fps, %3 s (t = %4 to %5 s), %6 bytes each; dt %7 s
</source>
        <translation>fotogramas: %1 a %2 fps, %3 s (t = %4 a %5 s), %6 bytes cada uno; dt %7 s
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="177" />
        <source>largest strain: %1 %%2
</source>
        <translation>mayor deformación: %1 %%2
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="179" />
        <source>  WARNING: above the warning level of %1 % (simulation.warnStrain)</source>
        <translation>  AVISO: por encima del nivel de aviso del %1 % (simulation.warnStrain)</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="183" />
        <source>cloths: %1
</source>
        <translation>telas: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="187" />
        <source>, texture %1</source>
        <translation>, textura %1</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="189" />
        <source>  %1: %2x%3 grid, %4 vertices, %5 triangles%6
</source>
        <translation>  %1: malla de %2x%3, %4 vértices, %5 triángulos%6
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="200" />
        <source>bodies: %1%2
</source>
        <translation>cuerpos: %1%2
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="203" />
        <source>actions: %1
</source>
        <translation>acciones: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="206" />
        <source> (off)</source>
        <translation> (desactivada)</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="207" />
        <source>drag events: %1
</source>
        <translation>eventos de arrastre: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="208" />
        <source>damage: %1
</source>
        <translation>daños: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="209" />
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <location filename="../app/cli/RecordingCommands.cpp" line="213" />
        <source>warning: %1
</source>
        <translation>aviso: %1
</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="78" />
        <source> (%1 plugin file(s) failed to load: see telar-cli plugins)</source>
        <translation> (%1 archivo(s) de plugin no se han podido cargar: vea telar-cli plugins)</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="204" />
        <source>unknown plugin "%1" (scenes: %2; forces: %3)%4</source>
        <translation>plugin desconocido "%1" (escenas: %2; fuerzas: %3)%4</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="343" />
        <source>"%1" is neither a scene id (available: %2) nor a scene file%3</source>
        <translation>"%1" no es ni un id de escena (disponibles: %2) ni un archivo de escena%3</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="362" />
        <source>--action %1: expected T:ID or T:ID:on|off (e.g. 2.5:cut-wind)</source>
        <translation>--action %1: se esperaba T:ID o T:ID:on|off (p. ej. 2.5:cut-wind)</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="365" />
        <source>--action %1: "%2" is not a time in seconds &gt;= 0</source>
        <translation>--action %1: "%2" no es un tiempo en segundos &gt;= 0</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="373" />
        <source>--action %1: "%2" is not on or off</source>
        <translation>--action %1: "%2" no es on ni off</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="391" />
        <source>--set %1: expected KEY=VALUE (e.g. scene.columns=32, simulation.dt=0.001, force.2.velocity=[8,0,0] for the flag's wind; telar-cli schema SCENE lists a scene's keys and forces)</source>
        <translation>--set %1: se esperaba CLAVE=VALOR (p. ej. scene.columns=32, simulation.dt=0.001, force.2.velocity=[8,0,0] para el viento de la bandera; telar-cli schema ESCENA lista las claves y fuerzas de una escena)</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="407" />
        <source>--set %1: %2</source>
        <translation>--set %1: %2</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="599" />
        <source>--action %1: at %2 s, after the last step of the run starts (%3 s: --duration %4 s ends at %5 s, in steps of simulation.dt = %6 s); it would never happen</source>
        <translation>--action %1: a los %2 s, después de que empiece el último paso de la ejecución (%3 s: --duration %4 s termina a los %5 s, en pasos de simulation.dt = %6 s); nunca ocurriría</translation>
    </message>
    <message>
        <location filename="../app/cli/SceneCommands.cpp" line="678" />
        <source>the cloth stretched to %1 % strain, above the warning level of %2 % (simulation.warnStrain): the result is not a believable cloth</source>
        <translation>la tela se estiró hasta una deformación del %1 %, por encima del nivel de aviso del %2 % (simulation.warnStrain): el resultado no es una tela creíble</translation>
    </message>
</context>
<context>
    <name>telar::clothparams</name>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="185" />
        <location filename="../core/sdk/ClothParams.cpp" line="186" />
        <source>particles</source>
        <translation>partículas</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="185" />
        <source>Particles along the cloth's width.</source>
        <translation>Partículas a lo ancho de la tela.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="184" />
        <source>Columns</source>
        <translation>Columnas</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="96" />
        <location filename="../core/sdk/ClothParams.cpp" line="103" />
        <location filename="../core/sdk/ClothParams.cpp" line="105" />
        <source>Fabric</source>
        <translation>Tejido</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="86" />
        <source>Springs (per-spring constants)</source>
        <translation>Muelles (constantes por muelle)</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="90" />
        <source>Custom fabric</source>
        <translation>Tejido a medida</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="98" />
        <source>What the cloth is made of: a preset in physical units (its mass from the fabric), or the per-spring constants and the mass above.</source>
        <translation>De qué está hecha la tela: un tejido predefinido en unidades físicas (su masa sale del tejido), o las constantes por muelle y la masa de arriba.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="106" />
        <source>What the cloth is made of. A fabric is in physical units and behaves the same at every resolution; its values and their sources are in docs/fabrics.md and `telar-cli fabrics`. "Springs" uses the per-spring constants and the total mass; "Custom fabric" the values below.</source>
        <translation>De qué está hecha la tela. Un tejido está en unidades físicas y se comporta igual a cualquier resolución; sus valores y sus fuentes están en docs/fabrics.md y en `telar-cli fabrics`. «Muelles» usa las constantes por muelle y la masa total; «Tejido a medida», los valores de abajo.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="110" />
        <source>Internal forces</source>
        <translation>Fuerzas internas</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="111" />
        <source>Springs and bending elements</source>
        <translation>Muelles y elementos de flexión</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="112" />
        <source>The study's energies (§2)</source>
        <translation>Las energías del estudio (§2)</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="114" />
        <source>How a fabric's internal forces are made: springs and bending elements for the actual cells, or the study's particle energies (repel, stretch, bend, trellis; Breen, House &amp; Wozny 1994), which need an explicit integrator and a small time step. Not used with "Springs" as the fabric.</source>
        <translation>Cómo se forman las fuerzas internas de un tejido: muelles y elementos de flexión para las celdas reales, o las energías de partículas del estudio (repulsión, estiramiento, flexión, cizalla; Breen, House y Wozny 1994), que necesitan un integrador explícito y un paso de tiempo pequeño. No se usa con «Muelles» como tejido.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="129" />
        <source>Used when the fabric is "Custom fabric".</source>
        <translation>Se usa cuando el tejido es «Tejido a medida».</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="175" />
        <source>fabricModel: "%1" needs a fabric in physical units (fabric is "springs")</source>
        <translation>fabricModel: «%1» necesita un tejido en unidades físicas (el tejido es «springs»)</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="186" />
        <source>Rows</source>
        <translation>Filas</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="187" />
        <source>Particles along the cloth's height.</source>
        <translation>Partículas a lo alto de la tela.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="188" />
        <source>Width</source>
        <translation>Anchura</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="189" />
        <source>Rest width of the cloth.</source>
        <translation>Anchura en reposo de la tela.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="191" />
        <source>Height</source>
        <translation>Altura</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="193" />
        <source>Rest height of the cloth. Cells are best kept near square: width / (columns − 1) ≈ height / (rows − 1).</source>
        <translation>Altura en reposo de la tela. Conviene que las celdas sean casi cuadradas: anchura / (columnas − 1) ≈ altura / (filas − 1).</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="196" />
        <source>Total mass</source>
        <translation>Masa total</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="198" />
        <source>Mass of the cloth, spread evenly over its particles.</source>
        <translation>Masa de la tela, repartida por igual entre sus partículas.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="205" />
        <source>Springs</source>
        <translation>Muelles</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="218" />
        <source>%1 stiffness</source>
        <translation>Rigidez de %1</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="220" />
        <source>Hooke constant k of the %1. Per spring: a finer grid needs stiffer springs for the same fabric, and a smaller time step.</source>
        <translation>Constante de Hooke k de los muelles: %1. Por muelle: una malla más fina necesita muelles más rígidos para el mismo tejido, y un paso de tiempo menor.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="229" />
        <source>Damping along the spring axis of the %1: takes out vibration.</source>
        <translation>Amortiguamiento a lo largo del eje del muelle: %1; quita la vibración.</translation>
    </message>
    <message>
        <location filename="../core/sdk/ClothParams.cpp" line="227" />
        <source>%1 damping</source>
        <translation>Amortiguamiento de %1</translation>
    </message>
</context>
<context>
    <name>telar::desktop</name>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="59" />
        <source>Scene plugin '%1' is not installed: showing the look stored in the recording</source>
        <translation>El plugin de escena «%1» no está instalado: se muestra el aspecto guardado en la grabación</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="69" />
        <source>The scene '%1' could not be rebuilt (%2): showing the look stored in the recording</source>
        <translation>No se ha podido reconstruir la escena «%1» (%2): se muestra el aspecto guardado en la grabación</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="77" />
        <source>The installed '%1' plugin builds a different mesh: showing the look stored in the recording</source>
        <translation>El plugin «%1» instalado construye otra malla: se muestra el aspecto guardado en la grabación</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="175" />
        <source>cannot resume: the scene now has %1 cloth(s), the recording %2</source>
        <translation>no se puede continuar: la escena tiene ahora %1 tela(s), la grabación %2</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="192" />
        <source>cannot resume: cloth %1 now has %2 particles, the recording %3 (a mesh-size parameter changed)</source>
        <translation>no se puede continuar: la tela %1 tiene ahora %2 partículas, la grabación %3 (ha cambiado un parámetro del tamaño de la malla)</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="221" />
        <source>Resumed with a rebuilt scene: state copied from the frame</source>
        <translation>Continuado con la escena reconstruida: estado copiado del fotograma</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingScene.cpp" line="222" />
        <source>The recording does not re-run to this frame (it had live edits): velocities estimated from the frames</source>
        <translation>La grabación no se puede volver a simular hasta este fotograma (tuvo cambios en vivo): velocidades estimadas a partir de los fotogramas</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="38" />
        <source>texture '%1' does not exist</source>
        <translation>la textura '%1' no existe</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="43" />
        <source>texture '%1': %2</source>
        <translation>textura '%1': %2</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="45" />
        <source>texture '%1' is not a regular file</source>
        <translation>la textura '%1' no es un archivo normal</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="47" />
        <source>texture '%1' cannot be read (permissions)</source>
        <translation>la textura '%1' no se puede leer (permisos)</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="49" />
        <source>texture '%1' is too large (%2 MB; at most %3 MB)</source>
        <translation>la textura '%1' es demasiado grande (%2 MB; como mucho %3 MB)</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="55" />
        <source>texture '%1' is not an image Qt can read (%2)</source>
        <translation>la textura '%1' no es una imagen que Qt pueda leer (%2)</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="58" />
        <source>texture '%1' is %2×%3 pixels; at most %4 a side</source>
        <translation>la textura '%1' mide %2×%3 píxeles; como mucho %4 por lado</translation>
    </message>
    <message>
        <location filename="../app/desktop/TextureCheck.cpp" line="64" />
        <source>texture '%1' has no pixels</source>
        <translation>la textura '%1' no tiene píxeles</translation>
    </message>
</context>
<context>
    <name>telar::desktop::ClothMesh</name>
    <message>
        <location filename="../app/desktop/ClothMesh.cpp" line="273" />
        <source>texture '%1' could not be decoded</source>
        <translation>la textura '%1' no se pudo descodificar</translation>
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
        <translation>uso: telar [ARCHIVO] [--scene ID] [--grab PNG [--after SEGUNDOS]] [--size AxA]
             [--set CLAVE=VALOR]... [--paused] [--measure SEGUNDOS]
     telar --help | --version
  ARCHIVO           un archivo de escena .telar que abrir, o una grabación .telarrec que reproducir
  --scene ID        empezar una escena nueva de este tipo (por defecto: flag)
  --grab PNG        simular, guardar una captura de la vista en PNG y salir
  --after SEGUNDOS  tiempo simulado de la captura (exacto, no de reloj; por defecto 0)
  --size AxA        tamaño de la vista de la captura / de la ventana, p. ej. 1280x720
  --set CLAVE=VALOR fijar antes un parámetro, p. ej. --set scene.columns=40
                    (telar-cli schema ID_ESCENA lista las claves)
  --paused          no empezar reproduciendo
  --measure SEGUNDOS reproducir SEGUNDOS, imprimir las tasas de fotogramas y pasos en JSON, salir
  --hide-cloths     con --grab: omitir las telas (para medir su cobertura)
  --view MODO       dibujar las telas sombreadas (shaded, por defecto), en alambre (wireframe),
                    como partículas (particles), muelles (springs) o deformación (strain)
  --play GRAB       mostrar una grabación (.telarrec); con --grab, capturarla
  --at SEGUNDOS     con --play: el tiempo de la grabación que mostrar (por defecto: el inicio)
  --export GRAB --format png|mp4|obj-pc2 -o SALIDA
                    exportar una grabación (png: una carpeta nueva de fotogramas) y salir
códigos de salida: 0 hecho, 2 entrada incorrecta (o ninguna pantalla en la que abrir la ventana),
                   3 la simulación dejó de estar sana, 4 no se pudo dibujar o escribir un archivo
</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="51" />
        <source>%1 needs a value</source>
        <translation>%1 necesita un valor</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="60" />
        <source>%1: '%2' is not a number of seconds &gt;= 0</source>
        <translation>%1: «%2» no es un número de segundos &gt;= 0</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="79" />
        <source>--scene: empty scene id</source>
        <translation>--scene: id de escena vacío</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="85" />
        <source>--view: "%1" is not shaded, wireframe, particles, springs or strain</source>
        <translation>--view: "%1" no es shaded, wireframe, particles, springs ni strain</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="91" />
        <source>--grab: empty file name</source>
        <translation>--grab: nombre de archivo vacío</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="103" />
        <location filename="../app/desktop/CommandLine.cpp" line="122" />
        <source>%1: empty file name</source>
        <translation>%1: nombre de archivo vacío</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="116" />
        <source>--format: '%1' is not png, mp4 or obj-pc2</source>
        <translation>--format: «%1» no es png, mp4 ni obj-pc2</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="130" />
        <source>--measure: needs a duration &gt; 0</source>
        <translation>--measure: necesita una duración &gt; 0</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="139" />
        <source>--size: '%1' is not WxH with 16..8192 pixels each (e.g. 1280x720)</source>
        <translation>--size: «%1» no es AxA con 16..8192 píxeles cada uno (p. ej. 1280x720)</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="146" />
        <source>--set: '%1' is not KEY=VALUE</source>
        <translation>--set: «%1» no es CLAVE=VALOR</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="149" />
        <source>unknown option '%1'</source>
        <translation>opción desconocida «%1»</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="152" />
        <source>more than one file given ('%1' and '%2')</source>
        <translation>se ha dado más de un archivo («%1» y «%2»)</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="163" />
        <source>give either a FILE or --scene, not both</source>
        <translation>indique un ARCHIVO o --scene, no ambos</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="165" />
        <source>--at only makes sense with --play</source>
        <translation>--at solo tiene sentido con --play</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="167" />
        <source>--export needs --format png|mp4|obj-pc2 and -o OUT</source>
        <translation>--export necesita --format png|mp4|obj-pc2 y -o SALIDA</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="169" />
        <source>--format and -o only make sense with --export</source>
        <translation>--format y -o solo tienen sentido con --export</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="171" />
        <source>give either --play REC or a scene, not both</source>
        <translation>indique --play GRAB o una escena, no ambos</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="173" />
        <source>--after only makes sense with --grab</source>
        <translation>--after solo tiene sentido con --grab</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="175" />
        <source>--hide-cloths only makes sense with --grab</source>
        <translation>--hide-cloths solo tiene sentido con --grab</translation>
    </message>
    <message>
        <location filename="../app/desktop/CommandLine.cpp" line="177" />
        <source>--grab and --measure cannot be combined</source>
        <translation>--grab y --measure no se pueden combinar</translation>
    </message>
</context>
<context>
    <name>telar::desktop::DiagnosticsDock</name>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="87" />
        <source>Diagnostics</source>
        <translation>Diagnóstico</translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="88" />
        <source>Kinetic energy (J)</source>
        <translation>Energía cinética (J)</translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="89" />
        <source>Largest strain</source>
        <translation>Mayor deformación</translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="90" />
        <source>Steps per second (not recorded)</source>
        <translation>Pasos por segundo (no se graban)</translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="91" />
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="101" />
        <source>Steps per second</source>
        <translation>Pasos por segundo</translation>
    </message>
    <message>
        <location filename="../app/desktop/DiagnosticsDock.cpp" line="92" />
        <source>Plotted against simulated time (s)</source>
        <translation>Representado frente al tiempo simulado (s)</translation>
    </message>
</context>
<context>
    <name>telar::desktop::Document</name>
    <message>
        <location filename="../app/desktop/Document.cpp" line="28" />
        <source>Untitled</source>
        <translation>Sin título</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="30" />
        <source>Untitled %1</source>
        <translation>Sin título %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="147" />
        <location filename="../app/desktop/Document.cpp" line="157" />
        <source>%1: no such parameter</source>
        <translation>%1: no existe ese parámetro</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="254" />
        <source>Enabled</source>
        <translation>Activada</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="231" />
        <location filename="../app/desktop/Document.cpp" line="256" />
        <source>Change %1</source>
        <translation>Cambiar %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="276" />
        <location filename="../app/desktop/Document.cpp" line="323" />
        <source>Add %1</source>
        <translation>Añadir %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="285" />
        <location filename="../app/desktop/Document.cpp" line="332" />
        <source>Remove %1</source>
        <translation>Quitar %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="296" />
        <source>Move %1</source>
        <translation>Mover %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="303" />
        <source>Store camera</source>
        <translation>Guardar cámara</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="316" />
        <source>Pin particle (%1, %2)</source>
        <translation>Fijar la partícula (%1, %2)</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="317" />
        <source>Unpin particle (%1, %2)</source>
        <translation>Soltar la partícula (%1, %2)</translation>
    </message>
    <message>
        <location filename="../app/desktop/Document.cpp" line="341" />
        <source>Edit %1</source>
        <translation>Editar %1</translation>
    </message>
</context>
<context>
    <name>telar::desktop::ExportDialog</name>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="34" />
        <location filename="../app/desktop/ExportDialog.cpp" line="94" />
        <location filename="../app/desktop/ExportDialog.cpp" line="189" />
        <source>Export Recording</source>
        <translation>Exportar grabación</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="38" />
        <source>OBJ + PC2 point cache (Blender, Maya, 3ds Max)</source>
        <translation>OBJ + caché de puntos PC2 (Blender, Maya, 3ds Max)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="40" />
        <source>PNG image sequence</source>
        <translation>Secuencia de imágenes PNG</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="41" />
        <source>MP4 video (ffmpeg)</source>
        <translation>Vídeo MP4 (ffmpeg)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="42" />
        <source>Format:</source>
        <translation>Formato:</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="46" />
        <source>Browse…</source>
        <translation>Examinar…</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="49" />
        <source>Output:</source>
        <translation>Salida:</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="59" />
        <source>Image size:</source>
        <translation>Tamaño de imagen:</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="64" />
        <source>Export</source>
        <translation>Exportar</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="73" />
        <source>Export Video</source>
        <translation>Exportar vídeo</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="75" />
        <source>MP4 video (*.mp4)</source>
        <translation>Vídeo MP4 (*.mp4)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="76" />
        <source>Export to Folder</source>
        <translation>Exportar a una carpeta</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="79" />
        <source>%1 frames</source>
        <translation>%1 fotogramas</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/ExportDialog.cpp" line="103" />
        <source>Exported %1: %n file(s) in %2.</source>
        <translation>
            <numerusform>Exportada %1: %n archivo en %2.</numerusform>
            <numerusform>Exportada %1: %n archivos en %2.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="95" />
        <source>Open Folder</source>
        <translation>Abrir carpeta</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="106" />
        <source>Warning: %1.</source>
        <translation>Aviso: %1.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="151" />
        <source>recording</source>
        <translation>grabación</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="168" />
        <source>One OBJ (the mesh at frame 0) and one PC2 (every frame) per cloth, into the output folder.</source>
        <translation>Un OBJ (la malla en el fotograma 0) y un PC2 (todos los fotogramas) por tela, en la carpeta de salida.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="171" />
        <source>One PNG per frame into a new folder (created at the end).</source>
        <translation>Un PNG por fotograma en una carpeta nueva (creada al final).</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="173" />
        <source>ffmpeg is not installed: MP4 export is not available. Export a PNG sequence instead.</source>
        <translation>ffmpeg no está instalado: la exportación a MP4 no está disponible. Exporte una secuencia PNG.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="176" />
        <source>H.264 video at the recording's frame rate, encoded by ffmpeg.</source>
        <translation>Vídeo H.264 a la frecuencia de fotogramas de la grabación, codificado con ffmpeg.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="199" />
        <source>choose where to export to</source>
        <translation>elija dónde exportar</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="200" />
        <source>Exporting %1…</source>
        <translation>Exportando %1…</translation>
    </message>
    <message>
        <location filename="../app/desktop/ExportDialog.cpp" line="200" />
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
</context>
<context>
    <name>telar::desktop::FileEditor</name>
    <message>
        <location filename="../app/desktop/FileEditor.cpp" line="17" />
        <source>No file</source>
        <translation>Ningún archivo</translation>
    </message>
    <message>
        <location filename="../app/desktop/FileEditor.cpp" line="19" />
        <source>…</source>
        <translation>…</translation>
    </message>
    <message>
        <location filename="../app/desktop/FileEditor.cpp" line="20" />
        <source>Choose a file</source>
        <translation>Elija un archivo</translation>
    </message>
</context>
<context>
    <name>telar::desktop::ForceListWidget</name>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="116" />
        <source>Add</source>
        <translation>Añadir</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="117" />
        <source>Add a force from any loaded force plugin</source>
        <translation>Añade una fuerza de cualquier plugin de fuerza cargado</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="41" />
        <source>No force plugins loaded</source>
        <translation>No hay plugins de fuerza cargados</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="118" />
        <source>Remove the selected force</source>
        <translation>Quita la fuerza seleccionada</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="119" />
        <source>Move the selected force up (forces are summed; order matters only for display and files)</source>
        <translation>Sube la fuerza seleccionada (las fuerzas se suman; el orden solo importa para la vista y los archivos)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="121" />
        <source>Move the selected force down</source>
        <translation>Baja la fuerza seleccionada</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="122" />
        <source>Forces acting on the scene; untick one to switch it off</source>
        <translation>Fuerzas que actúan sobre la escena; desmarque una para desactivarla</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="145" />
        <source>%1 (not loaded)</source>
        <translation>%1 (no cargado)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="149" />
        <source>The plugin of this force is not loaded</source>
        <translation>El plugin de esta fuerza no está cargado</translation>
    </message>
    <message>
        <location filename="../app/desktop/ForceListWidget.cpp" line="170" />
        <source>Add a force with the Add button.</source>
        <translation>Añada una fuerza con el botón Añadir.</translation>
    </message>
</context>
<context>
    <name>telar::desktop::MainWindow</name>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="151" />
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="138" />
        <source>&amp;Pause</source>
        <translation>&amp;Pausa</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="151" />
        <location filename="../app/desktop/MainWindow.cpp" line="215" />
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="138" />
        <source>&amp;Play</source>
        <translation>&amp;Reproducir</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="189" />
        <source>&amp;Open…</source>
        <translation>&amp;Abrir…</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="196" />
        <source>&amp;Save</source>
        <translation>&amp;Guardar</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="199" />
        <source>Save &amp;As…</source>
        <translation>Guardar &amp;como…</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="201" />
        <source>&amp;Revert</source>
        <translation>Re&amp;vertir</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="203" />
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="206" />
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="210" />
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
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
        <translation>Reproduce o pausa la simulación (F5)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="221" />
        <source>S&amp;tep</source>
        <translation>&amp;Paso</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="223" />
        <source>Pause and advance by one time step (F6)</source>
        <translation>Pausa y avanza un paso de tiempo (F6)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="228" />
        <source>&amp;Reset</source>
        <translation>Re&amp;iniciar</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="228" />
        <source>Ctrl+R</source>
        <translation>Ctrl+R</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="230" />
        <source>Restart the scene from time 0 with the current parameters (Ctrl+R)</source>
        <translation>Reinicia la escena desde el tiempo 0 con los parámetros actuales (Ctrl+R)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="236" />
        <source>Reset &amp;View</source>
        <translation>Restablecer &amp;vista</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="237" />
        <source>Ctrl+0</source>
        <translation>Ctrl+0</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="238" />
        <source>Back to the scene's camera (Ctrl+0)</source>
        <translation>Vuelve a la cámara de la escena (Ctrl+0)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="241" />
        <source>&amp;Frame All</source>
        <translation>&amp;Encuadrar todo</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="242" />
        <source>Look at everything in the scene from the current direction (F)</source>
        <translation>Mirar todo lo que hay en la escena desde la dirección actual (F)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="245" />
        <source>Show &amp;Forces</source>
        <translation>Mostrar las &amp;fuerzas</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="248" />
        <source>Arrows for the wind, constant forces and attractors</source>
        <translation>Flechas para el viento, las fuerzas constantes y los atractores</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="250" />
        <source>Frame &amp;Selected</source>
        <translation>Encuadrar la &amp;selección</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="251" />
        <source>Shift+F</source>
        <translation>Shift+F</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="253" />
        <source>Look at the object selected in the Objects dock from the current direction (Shift+F)</source>
        <translation>Mirar el objeto seleccionado en el panel Objetos desde la dirección actual (Shift+F)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="256" />
        <source>&amp;Grab Cloth</source>
        <translation>&amp;Agarrar la tela</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="259" />
        <source>Drag the cloth with the left button while the simulation plays; a drag beside the cloth still orbits. Ctrl+click pins or unpins a particle. (G)</source>
        <translation>Arrastrar la tela con el botón izquierdo mientras la simulación avanza; un arrastre fuera de la tela sigue girando la vista. Ctrl+clic fija o suelta una partícula. (G)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="265" />
        <source>&amp;Shaded</source>
        <translation>&amp;Sombreada</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="266" />
        <source>&amp;Wireframe</source>
        <translation>&amp;Alambre</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="267" />
        <source>&amp;Particles</source>
        <translation>&amp;Partículas</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="268" />
        <source>Sp&amp;rings</source>
        <translation>&amp;Muelles</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="269" />
        <source>S&amp;train Map</source>
        <translation>Mapa de &amp;deformación</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="281" />
        <source>&amp;Store Camera in Scene</source>
        <translation>&amp;Guardar la cámara en la escena</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="282" />
        <source>Save the current view with the scene as its starting camera</source>
        <translation>Guarda la vista actual con la escena como su cámara inicial</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="284" />
        <source>&amp;Plugins…</source>
        <translation>&amp;Plugins…</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="286" />
        <source>&amp;About Telar</source>
        <translation>&amp;Acerca de Telar</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="291" />
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="292" />
        <source>&amp;New from Template</source>
        <translation>&amp;Nuevo a partir de plantilla</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="307" />
        <source>No scene plugins loaded</source>
        <translation>No hay plugins de escena cargados</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="309" />
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;reciente</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="318" />
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="322" />
        <source>&amp;Simulation</source>
        <translation>&amp;Simulación</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="327" />
        <source>S&amp;cene</source>
        <translation>Es&amp;cena</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="330" />
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="336" />
        <source>&amp;Draw Cloth As</source>
        <translation>&amp;Dibujar la tela como</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="346" />
        <source>&amp;Help</source>
        <translation>A&amp;yuda</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="350" />
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="357" />
        <source>Start a new scene of any type</source>
        <translation>Empezar una escena nueva de cualquier tipo</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="374" />
        <source>Scene Actions</source>
        <translation>Acciones de la escena</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="381" />
        <location filename="../app/desktop/MainWindow.cpp" line="639" />
        <location filename="../app/desktop/MainWindow.cpp" line="653" />
        <source>Scene</source>
        <translation>Escena</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="391" />
        <source>Objects</source>
        <translation>Objetos</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="400" />
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="152" />
        <source>Forces</source>
        <translation>Fuerzas</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="406" />
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="149" />
        <source>Simulation</source>
        <translation>Simulación</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="461" />
        <source>Simulated time</source>
        <translation>Tiempo simulado</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="462" />
        <source>Frames drawn per second</source>
        <translation>Fotogramas dibujados por segundo</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="463" />
        <location filename="../app/desktop/MainWindow.cpp" line="886" />
        <source>Simulation steps per second</source>
        <translation>Pasos de simulación por segundo</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="464" />
        <source>Particles simulated</source>
        <translation>Partículas simuladas</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="355" />
        <location filename="../app/desktop/MainWindow.cpp" line="478" />
        <source>New Scene</source>
        <translation>Escena nueva</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="141" />
        <source>The cloth follows the mouse while the simulation plays (F5)</source>
        <translation>La tela sigue al ratón mientras la simulación avanza (F5)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="490" />
        <source>Open</source>
        <translation>Abrir</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="504" />
        <source>Save</source>
        <translation>Guardar</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="507" />
        <location filename="../app/desktop/MainWindow.cpp" line="524" />
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="519" />
        <source>Save As</source>
        <translation>Guardar como</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="533" />
        <location filename="../app/desktop/MainWindow.cpp" line="576" />
        <source>Revert</source>
        <translation>Revertir</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="555" />
        <source>Unsaved Changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="556" />
        <source>%1 has unsaved changes. Save them first?</source>
        <translation>%1 tiene cambios sin guardar. ¿Guardarlos antes?</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="564" />
        <source>Open Scene</source>
        <translation>Abrir escena</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="571" />
        <source>Save Scene</source>
        <translation>Guardar escena</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="577" />
        <source>Discard every change since %1 was last saved?</source>
        <translation>¿Descartar todos los cambios desde que se guardó %1 por última vez?</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="612" />
        <source>No recent files</source>
        <translation>No hay archivos recientes</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="615" />
        <source>&amp;Clear List</source>
        <translation>&amp;Vaciar la lista</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="638" />
        <source>Scene: %1</source>
        <translation>Escena: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="681" />
        <source>%1. It is drawn in its plain colour until the texture is fixed.</source>
        <translation>%1. Se dibuja en su color liso hasta que se corrija la textura.</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="692" />
        <source>Texture</source>
        <translation>Textura</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="693" />
        <source>%1.

The surface is drawn in its plain colour until the texture is fixed.</source>
        <translation>%1.

La superficie se dibuja en su color liso hasta que se corrija la textura.</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="771" />
        <source>This scene has no actions</source>
        <translation>Esta escena no tiene acciones</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="858" />
        <source>⚠ Simulation stopped: %1 — change a parameter or Reset</source>
        <translation>⚠ Simulación detenida: %1 — cambie un parámetro o reinicie</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="873" />
        <source>⚠ stretched %1 % (warning above %2 %)</source>
        <translation>⚠ estirada un %1 % (aviso por encima del %2 %)</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="876" />
        <source>The largest spring strain is above simulation.warnStrain: no real cloth stretches this far</source>
        <translation>La mayor deformación de los muelles supera simulation.warnStrain: ninguna tela real se estira tanto</translation>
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
        <translation>%1 pasos/s</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="885" />
        <source>Simulation steps per second — slower than real time</source>
        <translation>Pasos de simulación por segundo — más lento que el tiempo real</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/MainWindow.cpp" line="888" />
        <source>%n particle(s)</source>
        <translation>
            <numerusform>%n partícula</numerusform>
            <numerusform>%n partículas</numerusform>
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
        <translation>Seleccione antes un objeto añadido en el panel Objetos</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="969" />
        <source>Unpinned particle (%1, %2)</source>
        <translation>Partícula (%1, %2) soltada</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="970" />
        <source>Pinned particle (%1, %2)</source>
        <translation>Partícula (%1, %2) fijada</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="1032" />
        <source>About Telar</source>
        <translation>Acerca de Telar</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindow.cpp" line="1033" />
        <source>&lt;h3&gt;Telar %1&lt;/h3&gt;&lt;p&gt;Author and simulate cloth scenes: flags, curtains, strips and cloth dropped on spheres, as mass-spring systems (Provot 1995; Baraff &amp;amp; Witkin 1998).&lt;/p&gt;&lt;p&gt;Built with Qt %2 and Qt 3D.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Telar %1&lt;/h3&gt;&lt;p&gt;Crea y simula escenas de tela: banderas, telones, tiras y telas que caen sobre esferas, como sistemas masa-muelle (Provot 1995; Baraff &amp;amp; Witkin 1998).&lt;/p&gt;&lt;p&gt;Hecho con Qt %2 y Qt 3D.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="59" />
        <source>Open Rec&amp;ording…</source>
        <translation>Abrir gra&amp;bación…</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="61" />
        <source>Ctrl+Shift+O</source>
        <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="63" />
        <source>Save Recording &amp;As…</source>
        <translation>Guardar grabación c&amp;omo…</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="66" />
        <source>&amp;Export Recording…</source>
        <translation>&amp;Exportar grabación…</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="69" />
        <source>&amp;Record</source>
        <translation>&amp;Grabar</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="71" />
        <source>Ctrl+Shift+R</source>
        <translation>Ctrl+Shift+R</translation>
    </message>
    <message>
        <location filename="../app/desktop/MainWindowTimeline.cpp" line="103" />
        <source>Recording %1</source>
        <translation>Grabación %1</translation>
    </message>
</context>
<context>
    <name>telar::desktop::ObjectsDock</name>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="29" />
        <source>Sphere</source>
        <translation>Esfera</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="31" />
        <source>Box</source>
        <translation>Caja</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="33" />
        <source>Capsule</source>
        <translation>Cápsula</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="35" />
        <source>Mesh (OBJ)</source>
        <translation>Malla (OBJ)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="39" />
        <location filename="../app/desktop/ObjectsDock.cpp" line="255" />
        <source>Cloth</source>
        <translation>Tela</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="54" />
        <source>Shape</source>
        <translation>Forma</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="54" />
        <source>Contact</source>
        <translation>Contacto</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="55" />
        <source>Look</source>
        <translation>Aspecto</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="59" />
        <location filename="../app/desktop/ObjectsDock.cpp" line="64" />
        <location filename="../app/desktop/ObjectsDock.cpp" line="86" />
        <source>Centre</source>
        <translation>Centro</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="61" />
        <location filename="../app/desktop/ObjectsDock.cpp" line="74" />
        <source>Radius</source>
        <translation>Radio</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="66" />
        <source>Half extents</source>
        <translation>Semiejes</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="70" />
        <source>End A</source>
        <translation>Extremo A</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="72" />
        <source>End B</source>
        <translation>Extremo B</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="77" />
        <source>Offset</source>
        <translation>Desplazamiento</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="79" />
        <source>Added to every vertex of the file</source>
        <translation>Se suma a cada vértice del archivo</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="80" />
        <source>Scale</source>
        <translation>Escala</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="81" />
        <source>Metres per unit of the file</source>
        <translation>Metros por unidad del archivo</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="82" />
        <source>Thickness</source>
        <translation>Grosor</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="83" />
        <source>The cloth stays this far from the mesh's triangles</source>
        <translation>La tela se mantiene a esta distancia de los triángulos de la malla</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="88" />
        <source>Width</source>
        <translation>Anchura</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="89" />
        <source>Height</source>
        <translation>Altura</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="90" />
        <source>Columns</source>
        <translation>Columnas</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="91" />
        <source>Rows</source>
        <translation>Filas</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="92" />
        <source>Horizontal</source>
        <translation>Horizontal</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="93" />
        <source>In the xz plane (else upright, in xy)</source>
        <translation>En el plano xz (si no, vertical, en xy)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="94" />
        <source>Mass</source>
        <translation>Masa</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="96" />
        <source>Pin first row</source>
        <translation>Fijar la primera fila</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="101" />
        <source>Friction μ</source>
        <translation>Rozamiento μ</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="102" />
        <source>Coulomb friction of cloth on it</source>
        <translation>Rozamiento de Coulomb de la tela sobre él</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="103" />
        <source>Colour</source>
        <translation>Color</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="175" />
        <source>Add</source>
        <translation>Añadir</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="176" />
        <source>Add an object to the scene</source>
        <translation>Añadir un objeto a la escena</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="185" />
        <source>Mesh from OBJ File…</source>
        <translation>Malla desde un archivo OBJ…</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="188" />
        <source>Add a Mesh Collider</source>
        <translation>Añadir un colisionador de malla</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="189" />
        <source>Wavefront OBJ (*.obj)</source>
        <translation>Wavefront OBJ (*.obj)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="192" />
        <source>Mesh</source>
        <translation>Malla</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="195" />
        <source>Remove</source>
        <translation>Quitar</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="197" />
        <source>Remove the selected object (the scene's own cannot be removed)</source>
        <translation>Quitar el objeto seleccionado (los propios de la escena no se pueden quitar)</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="210" />
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="210" />
        <source>Type</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="214" />
        <source>In the scene</source>
        <translation>En la escena</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="215" />
        <source>Added</source>
        <translation>Añadidos</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="259" />
        <source>%1 × %2 particles</source>
        <translation>%1 × %2 partículas</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="266" />
        <source>Sphere %1</source>
        <translation>Esfera %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="266" />
        <source>Body</source>
        <translation>Cuerpo</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="270" />
        <source>Floor</source>
        <translation>Suelo</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="271" />
        <source>Pole</source>
        <translation>Poste</translation>
    </message>
    <message>
        <location filename="../app/desktop/ObjectsDock.cpp" line="273" />
        <source>Obstacle</source>
        <translation>Obstáculo</translation>
    </message>
</context>
<context>
    <name>telar::desktop::ParamEditor</name>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="49" />
        <source>Range: %1 to %2%3</source>
        <translation>Rango: de %1 a %2%3</translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="52" />
        <source>Unit: %1</source>
        <translation>Unidad: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="56" />
        <source>Applies to the running simulation at once.</source>
        <translation>Se aplica en el acto a la simulación en marcha.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="59" />
        <source>Applies at once: the forces are made again, the cloth keeps its motion.</source>
        <translation>Se aplica en el acto: las fuerzas se crean de nuevo y la tela conserva su movimiento.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="62" />
        <source>Applies at once: the solver is made again, the cloth keeps its motion.</source>
        <translation>Se aplica en el acto: el resolutor se crea de nuevo y la tela conserva su movimiento.</translation>
    </message>
    <message>
        <location filename="../app/desktop/ParamEditor.cpp" line="65" />
        <source>Changing it restarts the scene.</source>
        <translation>Cambiarlo reinicia la escena.</translation>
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
        <translation>Sin parámetros.</translation>
    </message>
</context>
<context>
    <name>telar::desktop::PlaybackController</name>
    <message>
        <location filename="../app/desktop/PlaybackController.cpp" line="32" />
        <source>%1: the recording has no frames</source>
        <translation>%1: la grabación no tiene fotogramas</translation>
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
        <translation>Versión</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="21" />
        <source>File / reason</source>
        <translation>Archivo / motivo</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="26" />
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="37" />
        <source>Scenes</source>
        <translation>Escenas</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="38" />
        <source>Forces</source>
        <translation>Fuerzas</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="40" />
        <source>Failed (%1)</source>
        <translation>Fallidos (%1)</translation>
    </message>
    <message>
        <location filename="../app/desktop/PluginsDialog.cpp" line="53" />
        <source>Searched: %1</source>
        <translation>Buscado en: %1</translation>
    </message>
</context>
<context>
    <name>telar::desktop::RecordingExport</name>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="47" />
        <source>the recording has no scene to show</source>
        <translation>la grabación no tiene ninguna escena que mostrar</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="65" />
        <source>no frame was rendered (Qt 3D needs an OpenGL-capable display, e.g. xvfb-run)</source>
        <translation>no se dibujó ningún fotograma (Qt 3D necesita una pantalla con OpenGL, p. ej. xvfb-run)</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="111" />
        <source>folder '%1' does not exist</source>
        <translation>la carpeta '%1' no existe</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="116" />
        <source>'%1' is a file, not a folder</source>
        <translation>'%1' es un archivo, no una carpeta</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="118" />
        <source>folder '%1' is not empty</source>
        <translation>la carpeta '%1' no está vacía</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="134" />
        <source>cannot rename '%1' to '%2'</source>
        <translation>no se puede renombrar '%1' como '%2'</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="144" />
        <source>ffmpeg is not installed: MP4 export needs it (export a PNG sequence instead)</source>
        <translation>ffmpeg no está instalado: la exportación a MP4 lo necesita (exporte una secuencia PNG en su lugar)</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="147" />
        <source>'%1' is a folder, not a file</source>
        <translation>'%1' es una carpeta, no un archivo</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="150" />
        <source>cannot create a temporary folder: %1</source>
        <translation>no se puede crear una carpeta temporal: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="173" />
        <source>cannot start ffmpeg (%1)</source>
        <translation>no se puede iniciar ffmpeg (%1)</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingExport.cpp" line="186" />
        <source>ffmpeg failed: %1</source>
        <translation>ffmpeg falló: %1</translation>
    </message>
</context>
<context>
    <name>telar::desktop::RecordingSession</name>
    <message>
        <location filename="../app/desktop/RecordingSession.cpp" line="32" />
        <source>cannot create a temporary folder for the recording: %1</source>
        <translation>no se puede crear una carpeta temporal para la grabación: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/RecordingSession.cpp" line="139" />
        <source>there is no finished recording to save</source>
        <translation>no hay ninguna grabación terminada que guardar</translation>
    </message>
</context>
<context>
    <name>telar::desktop::TimelineDock</name>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="107" />
        <source>Save Recording As</source>
        <translation>Guardar grabación como</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="110" />
        <source>Open Recording</source>
        <translation>Abrir grabación</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="115" />
        <source>Unsaved Recordings</source>
        <translation>Grabaciones sin guardar</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/TimelineDock.cpp" line="116" />
        <source>%n recording(s) of this session were never saved and will be lost. Close anyway?</source>
        <translation>
            <numerusform>%n grabación de esta sesión no se ha guardado y se perderá. ¿Cerrar de todos modos?</numerusform>
            <numerusform>%n grabaciones de esta sesión no se han guardado y se perderán. ¿Cerrar de todos modos?</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="179" />
        <source>Timeline</source>
        <translation>Línea de tiempo</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="180" />
        <location filename="../app/desktop/TimelineDock.cpp" line="237" />
        <source>Record</source>
        <translation>Grabar</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="181" />
        <source>Record the simulation to a temporary recording; stop to keep it</source>
        <translation>Graba la simulación en una grabación temporal; deténgala para conservarla</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="182" />
        <source>Play or pause (the recording when one is shown, else the simulation)</source>
        <translation>Reproduce o pausa (la grabación cuando se muestra una, si no la simulación)</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="183" />
        <source>Scrub through the recording</source>
        <translation>Recorre la grabación</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="184" />
        <source>Speed:</source>
        <translation>Velocidad:</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="185" />
        <source>Playback speed</source>
        <translation>Velocidad de reproducción</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="186" />
        <source>Loop</source>
        <translation>Bucle</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="187" />
        <source>Start again at the end of the recording</source>
        <translation>Vuelve a empezar al final de la grabación</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="188" />
        <location filename="../app/desktop/TimelineDock.cpp" line="389" />
        <source>Resume Here</source>
        <translation>Continuar desde aquí</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="189" />
        <source>Resume the simulation from this frame with the current parameters (and record the new run)</source>
        <translation>Continúa la simulación desde este fotograma con los parámetros actuales (y graba la nueva ejecución)</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="191" />
        <source>Live</source>
        <translation>En vivo</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="192" />
        <source>Back to the live simulation</source>
        <translation>Vuelve a la simulación en vivo</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="193" />
        <source>The recordings of this session: choose one to show it</source>
        <translation>Las grabaciones de esta sesión: elija una para mostrarla</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="203" />
        <source>Recording %1</source>
        <translation>Grabación %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="204" />
        <source>Recording %1 (from %2 at %3 s)</source>
        <translation>Grabación %1 (desde la %2 en %3 s)</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/TimelineDock.cpp" line="208" />
        <source>%n frame(s)</source>
        <translation>
            <numerusform>%n fotograma</numerusform>
            <numerusform>%n fotogramas</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="210" />
        <source>not saved</source>
        <translation>sin guardar</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="233" />
        <source>Pause</source>
        <translation>Pausa</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="233" />
        <source>Play</source>
        <translation>Reproducir</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="237" />
        <source>Stop</source>
        <translation>Detener</translation>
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
        <translation>fotograma %1 / %2</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/TimelineDock.cpp" line="264" />
        <source>● %n frame(s)</source>
        <translation>
            <numerusform>● %n fotograma</numerusform>
            <numerusform>● %n fotogramas</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="265" />
        <source>live</source>
        <translation>en vivo</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="273" />
        <location filename="../app/desktop/TimelineDock.cpp" line="438" />
        <source>Cannot record: %1</source>
        <translation>No se puede grabar: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="277" />
        <source>Recording…</source>
        <translation>Grabando…</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="286" />
        <source>The recording failed: %1</source>
        <translation>La grabación ha fallado: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../app/desktop/TimelineDock.cpp" line="294" />
        <source>Recorded %n frame(s) — File ▸ Save Recording As… keeps it</source>
        <translation>
            <numerusform>Grabado %n fotograma — Archivo ▸ Guardar grabación como… la conserva</numerusform>
            <numerusform>Grabados %n fotogramas — Archivo ▸ Guardar grabación como… la conserva</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="308" />
        <source>Cannot open the recording: %1</source>
        <translation>No se puede abrir la grabación: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="331" />
        <source>There is no recording to save: record one first</source>
        <translation>No hay grabación que guardar: grabe una primero</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="350" />
        <source>Cannot save the recording: %1</source>
        <translation>No se puede guardar la grabación: %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="354" />
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="371" />
        <location filename="../app/desktop/TimelineDock.cpp" line="423" />
        <source>Cannot resume from frame %1: %2</source>
        <translation>No se puede continuar desde el fotograma %1: %2</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="386" />
        <source>Re-simulating the recording up to frame %1 (t = %2 s)…</source>
        <translation>Volviendo a simular la grabación hasta el fotograma %1 (t = %2 s)…</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="428" />
        <source>recording %1 is kept</source>
        <translation>se conserva la grabación %1</translation>
    </message>
    <message>
        <location filename="../app/desktop/TimelineDock.cpp" line="430" />
        <source>Resumed from frame %1 (t = %2 s)</source>
        <translation>Continuado desde el fotograma %1 (t = %2 s)</translation>
    </message>
</context>
<context>
    <name>telar::desktop::Viewport</name>
    <message>
        <location filename="../app/desktop/Viewport.cpp" line="98" />
        <source>Each particle coloured by the largest strain (stretch beyond rest length) of its structural springs</source>
        <translation>Cada partícula coloreada según la mayor deformación (estiramiento más allá de la longitud en reposo) de sus muelles estructurales</translation>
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
        <translation>Deformación</translation>
    </message>
</context>
</TS>