#!/usr/bin/env python3
"""Top view of a simulated drape test, as the Cusick meter sees it: the shadow (the profile of
`telar-cli measure drape --json --profile`) over the specimen's and the disc's circles.

    python3 scripts/drape-picture.py build/bin/telar-cli denim 5 out.png
"""
import json, math, subprocess, sys
from PIL import Image, ImageDraw

cli, fabric, spacing, out = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
o = json.loads(subprocess.run([cli, 'measure', 'drape', '--fabric', fabric, '--spacing', spacing,
                               '--json', '--profile'], capture_output=True, text=True,
                              check=True).stdout)
size, scale = 420, 1200.0  # px, px per m
c = size / 2
img = Image.new('RGB', (size, size + 40), 'white')
d = ImageDraw.Draw(img)
R = o['specimen_diameter_m'] / 2 * scale
d.ellipse([c - R, c - R, c + R, c + R], outline=(170, 170, 170), width=2)
pts = [(c + r * scale * math.cos(math.radians(k)), c - r * scale * math.sin(math.radians(k)))
       for k, r in enumerate(o['profile_m'])]
d.polygon(pts, fill=(70, 110, 170), outline=(30, 60, 120))
Rd = o['disc_diameter_m'] / 2 * scale
d.ellipse([c - Rd, c - Rd, c + Rd, c + Rd], outline=(240, 240, 240), width=2)
d.text((10, size + 4), '%s, %s mm: DC %.3f, %d nodes' % (fabric, spacing, o['drape_coefficient'],
                                                          o['nodes']), fill='black')
d.text((10, size + 20), 'grey: the 300 mm specimen flat; white: the 180 mm disc', fill=(90, 90, 90))
img.save(out)
print(out, o['drape_coefficient'], o['nodes'])
