#!/usr/bin/env python3
"""Draws the curtain scene's texture (seed §5.3): linen.png, 256×256, a cream linen weave
with soft vertical stripes and a terracotta band near the hem (the bottom of the texture's
v range). Run from this folder: python3 make_textures.py (needs Pillow:
apt-get install python3-pil). The PNG is committed; the build does not run this."""
import math
import random
from PIL import Image, ImageFilter

random.seed(53)


def linen(size=256):
    img = Image.new("RGB", (size, size))
    px = img.load()
    rows = [random.uniform(-1, 1) for _ in range(size)]
    cols = [random.uniform(-1, 1) for _ in range(size)]
    for y in range(size):
        for x in range(size):
            # the weave: threads along both directions with slight irregularity
            k = 1.0 + 0.035 * rows[y] + 0.035 * cols[x] + 0.02 * ((x + y) % 2)
            # broad, faint vertical stripes, four across the curtain
            k *= 0.96 + 0.04 * math.cos(2 * math.pi * 4 * x / size)
            r, g, b = 239 * k, 228 * k, 208 * k
            # a woven band near the hem
            if size - 30 <= y < size - 18:
                r, g, b = 192 * k, 104 * k, 72 * k
            elif size - 34 <= y < size - 32 or size - 16 <= y < size - 14:
                r, g, b = 192 * k, 104 * k, 72 * k
            px[x, y] = (min(255, int(r)), min(255, int(g)), min(255, int(b)))
    return img.filter(ImageFilter.GaussianBlur(0.4))


if __name__ == "__main__":
    linen().save("linen.png", optimize=True)
    print("linen.png")
