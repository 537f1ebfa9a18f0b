# Fills the translations lupdate added as unfinished: Spanish from NEW (add new strings there),
# English = the source. Run from the repository root after lupdate (see translations/CMakeLists.txt).
import sys, xml.etree.ElementTree as E
NEW = {
 'Switches the wind on all the flags off, or on again: it then grows from calm over its ramp-up time.': 'Apaga el viento sobre todas las banderas, o lo vuelve a encender: entonces crece desde la calma durante su tiempo de subida.',
 'scene.width: %1 strips %2 m wide do not fit side by side on a %3 m pole': 'scene.width: %1 tiras de %2 m de ancho no caben una al lado de otra en una barra de %3 m',
 'Columns': 'Columnas',
 'Rows': 'Filas',
 "Particles along the cloth's height.": 'Partículas a lo alto de la tela.',
 'Height': 'Altura',
 'Rest height of the cloth. Cells are best kept near square: width / (columns − 1) ≈ height / (rows − 1).': 'Altura en reposo de la tela. Conviene que las celdas sean casi cuadradas: anchura / (columnas − 1) ≈ altura / (filas − 1).',
 'Simulation steps per second — slower than real time': 'Pasos de simulación por segundo — más lento que el tiempo real',
 'Steps per second (not recorded)': 'Pasos por segundo (no se graban)',
 'Plotted against simulated time (s)': 'Representado frente al tiempo simulado (s)',
}
for path, lang in (('translations/telar_es.ts','es'),('translations/telar_en.ts','en')):
    t=E.parse(path)
    for m in t.getroot().iter('message'):
        tr=m.find('translation'); s=m.find('source').text or ''
        if tr.get('type')=='unfinished' or not (tr.text or list(tr)):
            if lang=='es' and s not in NEW: print('MISSING', repr(s)); continue
            tr.attrib.pop('type',None)
            txt = NEW[s] if lang=='es' else s
            if m.get('numerus')=='yes':
                for k in list(tr): tr.remove(k)
                for _ in range(2): E.SubElement(tr,'numerusform').text=txt
            else: tr.text=txt
    t.write(path, encoding='utf-8', xml_declaration=True)
