#!/usr/bin/env python3
"""The goals of issue 14 as a report: for every fabric preset, the cantilever's bending length
at 10 and 5 mm against (B/w)^(1/3) (warp and weft), and the drape coefficient and nodes at 10,
7.5 and 5 mm. Prints Markdown tables (docs/fabrics.md) and writes every run as a JSON line.

    python3 scripts/fabrics-report.py build/bin/telar-cli docs/fabrics-report.jsonl
"""
import json, subprocess, sys, time

cli = sys.argv[1] if len(sys.argv) > 1 else 'build/bin/telar-cli'
out = sys.argv[2] if len(sys.argv) > 2 else 'fabrics-report.jsonl'

def run(args):
    t = time.monotonic()
    p = subprocess.run([cli] + args + ['--json'], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit('%s: exit %d: %s' % (' '.join(args), p.returncode, p.stderr.strip()))
    o = json.loads(p.stdout)
    o['wall_s'] = time.monotonic() - t
    return o

fabrics = json.loads(subprocess.run([cli, 'fabrics', '--json'], capture_output=True, text=True,
                                    check=True).stdout)['fabrics']
rows = []
with open(out, 'w') as f:
    for fab in fabrics:
        r = {'fabric': fab, 'cantilever': {}, 'drape': {}}
        for d in ('warp', 'weft'):
            for sp in (10, 5):
                o = run(['measure', 'cantilever', '--fabric', fab['id'], '--spacing', str(sp),
                         '--direction', d])
                r['cantilever'][(d, sp)] = o
                f.write(json.dumps(o) + '\n')
        for sp in (10, 7.5, 5):
            o = run(['measure', 'drape', '--fabric', fab['id'], '--spacing', str(sp)])
            r['drape'][sp] = o
            f.write(json.dumps(o) + '\n')
        rows.append(r)
        print('done', fab['id'], file=sys.stderr)

print('| fabric | w, N/m² | B warp / weft, µN·m | c expected warp / weft, mm | c at 10 mm (error) | c at 5 mm (error) | worst |')
print('|---|---|---|---|---|---|---|')
for r in rows:
    fab = r['fabric']
    w = fab['areal_density_kg_m2'] * 9.81
    cells, worst = [], 0.0
    for sp in (10, 5):
        parts = []
        for d in ('warp', 'weft'):
            o = r['cantilever'][(d, sp)]
            worst = max(worst, abs(o['error_percent']))
            parts.append('%.2f (%+.1f %%)' % (o['bending_length_m'] * 1e3, o['error_percent']))
        cells.append(' / '.join(parts))
    exp = ' / '.join('%.2f' % (r['cantilever'][(d, 10)]['expected_bending_length_m'] * 1e3)
                     for d in ('warp', 'weft'))
    b = fab['bending_rigidity_Nm']
    print('| %s | %.3g | %.3g / %.3g | %s | %s | %s | %.1f %% |' % (
        fab['id'], w, b['warp'] * 1e6, b['weft'] * 1e6, exp, cells[0], cells[1], worst))

print()
print('| fabric | √(B_warp B_weft) / w, mm³ | DC at 10 / 7.5 / 5 mm | spread, points | nodes at 10 / 7.5 / 5 mm | wall s at 5 mm |')
print('|---|---|---|---|---|---|')
order = []
for r in rows:
    fab = r['fabric']
    b = fab['bending_rigidity_Nm']
    bw = (b['warp'] * b['weft']) ** 0.5 / (fab['areal_density_kg_m2'] * 9.81)
    dcs = [r['drape'][sp]['drape_coefficient'] for sp in (10, 7.5, 5)]
    nodes = [r['drape'][sp]['nodes'] for sp in (10, 7.5, 5)]
    order.append((bw, dcs, fab['id']))
    print('| %s | %.3g | %s | %.1f | %s | %.1f |' % (
        fab['id'], bw * 1e9, ' / '.join('%.3f' % d for d in dcs), 100 * (max(dcs) - min(dcs)),
        ' / '.join(str(n) for n in nodes), r['drape'][5]['wall_s']))
order.sort()
print()
for sp_i, sp in enumerate((10, 7.5, 5)):
    bad = [(a[2], b[2]) for a, b in zip(order, order[1:]) if b[1][sp_i] < a[1][sp_i]]
    print('- at %s mm, ordered by B/w: %s' % (sp, 'DC never falls' if not bad else
          'DC falls from ' + ', '.join('%s to %s' % p for p in bad)))
