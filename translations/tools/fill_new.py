# Fills the translations lupdate added as unfinished: Spanish from NEW (add new strings there),
# English = the source. Run from the repository root after lupdate (see translations/CMakeLists.txt).
import sys, xml.etree.ElementTree as E
NEW = {
 'Coarse stretch limits': 'Límites de estiramiento a gran escala',
 'XPBD only: a cloth without pins may not stretch over long distances either, so it does not tear where it lands on an obstacle (docs/solvers.md)': 'Solo XPBD: una tela sin puntos fijos tampoco puede estirarse a lo largo de grandes distancias, de modo que no se rasga donde cae sobre un obstáculo (docs/solvers.md)',
 '%1: %2 is not a whole number (%3 to %4)': '%1: %2 no es un número entero (de %3 a %4)',
 '%1: %2 is out of range (%3 to %4)': '%1: %2 está fuera de rango (de %3 a %4)',
 '%1: %2 is not true or false': '%1: %2 no es verdadero ni falso',
 '%1: %2 is not a number (0 = off, up to %3)': '%1: %2 no es un número (0 = desactivado, hasta %3)',
 '%1: %2 is out of range (0 = off, up to %3)': '%1: %2 está fuera de rango (0 = desactivado, hasta %3)',
 '%1: "%2" is not true or false': '%1: "%2" no es verdadero ni falso',
 'Solver substeps': 'Subpasos del resolutor',
 'XPBD only: substeps per physics step (Macklin et al. 2019); more substeps make the cloth stiffer and the step slower': 'Solo XPBD: subpasos por paso de física (Macklin et al. 2019); con más subpasos la tela es más rígida y el paso más lento',
 'Solver iterations': 'Iteraciones del resolutor',
 'XPBD: constraint sweeps per substep (0 = 1); implicit Euler: the most conjugate-gradient iterations per step (0 = 200)': 'XPBD: pasadas de restricciones por subpaso (0 = 1); Euler implícito: máximo de iteraciones de gradiente conjugado por paso (0 = 200)',
 'Long-range attachments': 'Anclajes de largo alcance',
 'XPBD only: each particle stays within reach of the pins, so a hanging cloth does not stretch under its weight (Kim et al. 2012)': 'Solo XPBD: cada partícula se mantiene al alcance de los puntos fijos, de modo que una tela colgada no se estira por su peso (Kim et al. 2012)',
 'Strain limit': 'Límite de deformación',
 'Every integrator: after each step, structural springs are shortened to at most (1 + limit) × their rest length (Provot 1995); 0 = off': 'Todos los integradores: tras cada paso, los muelles estructurales se acortan hasta como mucho (1 + límite) × su longitud en reposo (Provot 1995); 0 = desactivado',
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
