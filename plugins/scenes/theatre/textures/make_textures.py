#!/usr/bin/env python3
"""Draws the theatre scene's textures (seed §5.4): a dark red velvet (velvet.png, 256×256,
tiles in both directions: soft vertical pile shading plus fine seeded noise and a gold
fringe band at the bottom edge of the texture's v range) and stage floor planks
(planks.png). Run from this folder: python3 make_textures.py (needs Pillow:
apt-get install python3-pil). The PNGs are committed; the build does not run this."""
import math
import random
from PIL import Image, ImageFilter

random.seed(1994)


def velvet(size=256):
    img = Image.new("RGB", (size, size))
    px = img.load()
    noise = [[random.random() for _ in range(size)] for _ in range(size)]
    for y in range(size):
        for x in range(size):
            # Two periods of soft vertical shading across the width: the pile catching
            # light differently on each fold, periodic so that the texture tiles.
            s = 0.5 + 0.5 * math.cos(2 * math.pi * 2 * x / size)
            s2 = 0.5 + 0.5 * math.cos(2 * math.pi * 7 * x / size + 1.3)
            k = 0.55 + 0.30 * s + 0.08 * s2 + 0.10 * (noise[y][x] - 0.5)
            r, g, b = 150 * k, 12 * k, 22 * k
            # gold fringe near the bottom of the texture
            if y > size - 14:
                t = 0.75 + 0.25 * math.sin(x * 0.9) * (noise[y][x] * 0.5 + 0.5)
                r, g, b = 214 * t, 160 * t, 60 * t
            elif y > size - 18:
                r, g, b = r * 0.5, g * 0.5, b * 0.5
            px[x, y] = (int(r), int(g), int(b))
    return img.filter(ImageFilter.GaussianBlur(0.6))


def planks(size=256):
    img = Image.new("RGB", (size, size))
    px = img.load()
    rows = 8
    shades = [random.uniform(0.8, 1.05) for _ in range(rows)]
    for y in range(size):
        row = y * rows // size
        for x in range(size):
            grain = 0.06 * math.sin(x * 0.15 + 3 * math.sin(y * 0.05 + row)) + 0.04 * random.random()
            k = shades[row] + grain
            if y % (size // rows) == 0:
                k *= 0.45  # the groove between planks
            px[x, y] = (int(92 * k), int(58 * k), int(34 * k))
    return img


if __name__ == "__main__":
    velvet().save("velvet.png", optimize=True)
    planks().save("planks.png", optimize=True)
    print("velvet.png planks.png")
