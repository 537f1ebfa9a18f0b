# Fills the translations lupdate added as unfinished: Spanish from NEW (add new strings there),
# English = the source. Run from the repository root after lupdate (see translations/CMakeLists.txt).
import sys, xml.etree.ElementTree as E
# The desktop app's usage text in Spanish is kept beside this script (it is long).
USAGE_ES = open('translations/tools/usage_es.txt', encoding='utf-8').read()
NEW = {
 '%1.cloth: %2 is not a cloth of the scene (it has none)': '%1.cloth: %2 no es una tela de la escena (no tiene ninguna)',
 '%1.cloth: %2 is not a cloth of the scene (cloths 0 to %3)': '%1.cloth: %2 no es una tela de la escena (telas 0 a %3)',
 '%1.column: %2 is outside cloth %3 (columns 0 to %4)': '%1.column: %2 queda fuera de la tela %3 (columnas 0 a %4)',
 '%1.row: %2 is outside cloth %3 (rows 0 to %4)': '%1.row: %2 queda fuera de la tela %3 (filas 0 a %4)',
 'cloth %1 has no vertices': 'la tela %1 no tiene vértices',
 '%1 drag events do not fit in their chunk': '%1 eventos de arrastre no caben en su bloque',
 'the drag chunk ends early': 'el bloque de arrastres termina antes de tiempo',
 'drag event %1 has an unknown kind %2': 'el evento de arrastre %1 es de un tipo desconocido %2',
 'drag event %1 names particle (%2, %3) of cloth %4, past any grid': 'el evento de arrastre %1 nombra la partícula (%2, %3) de la tela %4, más allá de cualquier malla',
 'drag event %1 has a time or target that is not a finite number': 'el evento de arrastre %1 tiene un tiempo o un destino que no es un número finito',
 '%1 recorded drag events are lost': 'se pierden %1 eventos de arrastre grabados',
 '%1: recorded %2': '%1: grabado: %2',
 'grab: the target is not a finite point': 'agarre: el destino no es un punto finito',
 'drag: the target is not a finite point': 'arrastre: el destino no es un punto finito',
 'drag: time %1 is not a time >= 0 s': 'arrastre: el tiempo %1 no es un tiempo >= 0 s',
 'missing (expected a whole number >= 0)': 'falta (se esperaba un número entero >= 0)',
 '%1 is not a whole number >= 0': '%1 no es un número entero >= 0',
 'missing (expected "grab", "move" or "release")': 'falta (se esperaba "grab", "move" o "release")',
 '%1 is not "grab", "move" or "release"': '%1 no es "grab", "move" ni "release"',
 'missing (expected a time >= 0 s)': 'falta (se esperaba un tiempo >= 0 s)',
 '%1 is not a time >= 0 s': '%1 no es un tiempo >= 0 s',
 '%1 s comes before the previous drag event (%2 s): drags are listed in time order': '%1 s va antes del evento de arrastre anterior (%2 s): los arrastres se listan en orden de tiempo',
 'missing (expected [x, y, z] in m)': 'falta (se esperaba [x, y, z] en m)',
 'drag events: %1\n': 'eventos de arrastre: %1\n',
 '--view: "%1" is not shaded, wireframe, particles, springs or strain': '--view: "%1" no es shaded, wireframe, particles, springs ni strain',
 'Pin particle (%1, %2)': 'Fijar la partícula (%1, %2)',
 'Unpin particle (%1, %2)': 'Soltar la partícula (%1, %2)',
 '&Frame All': '&Encuadrar todo',
 'Look at everything in the scene from the current direction (F)': 'Mirar todo lo que hay en la escena desde la dirección actual (F)',
 '&Grab Cloth': '&Agarrar la tela',
 'Drag the cloth with the left button while the simulation plays; a drag beside the cloth still orbits. Ctrl+click pins or unpins a particle. (G)': 'Arrastrar la tela con el botón izquierdo mientras la simulación avanza; un arrastre fuera de la tela sigue girando la vista. Ctrl+clic fija o suelta una partícula. (G)',
 '&Shaded': '&Sombreada',
 '&Wireframe': '&Alambre',
 '&Particles': '&Partículas',
 'Sp&rings': '&Muelles',
 'S&train Map': 'Mapa de &deformación',
 '&Draw Cloth As': '&Dibujar la tela como',
 'The cloth follows the mouse while the simulation plays (F5)': 'La tela sigue al ratón mientras la simulación avanza (F5)',
 'Unpinned particle (%1, %2)': 'Partícula (%1, %2) soltada',
 'Pinned particle (%1, %2)': 'Partícula (%1, %2) fijada',
 'the recording has no scene to show': 'la grabación no tiene ninguna escena que mostrar',
 'no frame was rendered (Qt 3D needs an OpenGL-capable display, e.g. xvfb-run)': 'no se dibujó ningún fotograma (Qt 3D necesita una pantalla con OpenGL, p. ej. xvfb-run)',
 "folder '%1' does not exist": "la carpeta '%1' no existe",
 "'%1' is a file, not a folder": "'%1' es un archivo, no una carpeta",
 "folder '%1' is not empty": "la carpeta '%1' no está vacía",
 "cannot rename '%1' to '%2'": "no se puede renombrar '%1' como '%2'",
 'ffmpeg is not installed: MP4 export needs it (export a PNG sequence instead)': 'ffmpeg no está instalado: la exportación a MP4 lo necesita (exporte una secuencia PNG en su lugar)',
 "'%1' is a folder, not a file": "'%1' es una carpeta, no un archivo",
 'cannot create a temporary folder: %1': 'no se puede crear una carpeta temporal: %1',
 'cannot start ffmpeg (%1)': 'no se puede iniciar ffmpeg (%1)',
 'ffmpeg failed: %1': 'ffmpeg falló: %1',
 'Each particle coloured by the largest strain (stretch beyond rest length) of its structural springs': 'Cada partícula coloreada según la mayor deformación (estiramiento más allá de la longitud en reposo) de sus muelles estructurales',
 '0 %': '0 %',
 '≥ %1 %': '≥ %1 %',
 'Strain': 'Deformación',
}
def spanish(s):
    return USAGE_ES if s.startswith('usage: telar [FILE]') else NEW.get(s)
for path, lang in (('translations/telar_es.ts','es'),('translations/telar_en.ts','en')):
    t=E.parse(path)
    for m in t.getroot().iter('message'):
        tr=m.find('translation'); s=m.find('source').text or ''
        if tr.get('type')=='unfinished' or not (tr.text or list(tr)):
            if lang=='es' and spanish(s) is None: print('MISSING', repr(s)); continue
            tr.attrib.pop('type',None)
            txt = spanish(s) if lang=='es' else s
            if m.get('numerus')=='yes':
                for k in list(tr): tr.remove(k)
                for _ in range(2): E.SubElement(tr,'numerusform').text=txt
            else: tr.text=txt
    t.write(path, encoding='utf-8', xml_declaration=True)
