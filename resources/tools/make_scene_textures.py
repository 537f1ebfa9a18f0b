#!/usr/bin/python3
"""Draws the scene textures of the flag, flags and drop plugins (no downloaded art).

Run from the repository root:  python3 resources/tools/make_scene_textures.py
Writes plugins/scenes/flag/flag.png, plugins/scenes/flags/flag1..5.png and
plugins/scenes/drop/cloth.png. Images are drawn at 4x and downsampled (antialiasing).
Texture convention: u (x) runs from the pole (hoist, left) to the free edge, v (y) from
the top edge down.
"""
import math
import os

from PIL import Image, ImageDraw

W, H = 256, 170
S = 4  # supersampling
ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))


def canvas(color, w=W, h=H):
    img = Image.new("RGB", (w * S, h * S), color)
    return img, ImageDraw.Draw(img)


def save(img, rel, w=W, h=H):
    path = os.path.join(ROOT, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    img.resize((w, h), Image.LANCZOS).save(path, optimize=True)
    print("wrote", rel)


def star(draw, cx, cy, r_out, r_in, color, points=5, rot=-math.pi / 2):
    pts = []
    for k in range(points * 2):
        r = r_out if k % 2 == 0 else r_in
        a = rot + k * math.pi / points
        pts.append((cx + r * math.cos(a), cy + r * math.sin(a)))
    draw.polygon(pts, fill=color)


def telar_flag():
    """The flag scene's own: a teal field crossed by a woven gold band, a white star."""
    img, d = canvas("#1d5c7a")
    w, h = W * S, H * S
    band_top, band_bot = int(h * 0.40), int(h * 0.68)
    cell = w // 32
    for i in range(0, w, cell):
        for j in range(band_top, band_bot, cell):
            over = ((i // cell) + (j // cell)) % 2 == 0
            d.rectangle([i, j, i + cell - 1, min(j + cell, band_bot) - 1],
                        fill="#e7b53b" if over else "#f4e2b0")
    d.rectangle([0, band_top - S * 3, w, band_top], fill="#f4e2b0")
    d.rectangle([0, band_bot, w, band_bot + S * 3], fill="#f4e2b0")
    star(d, w * 0.17, h * 0.2, h * 0.13, h * 0.055, "#ffffff")
    save(img, "plugins/scenes/flag/flag.png")


def flags():
    w, h = W * S, H * S
    # 1: horizontal tricolour (made-up colours, like all five)
    img, d = canvas("#f5d547")
    d.rectangle([0, 0, w, h / 3], fill="#0b6e4f")
    d.rectangle([0, 2 * h / 3, w, h], fill="#14213d")
    save(img, "plugins/scenes/flags/flag1.png")
    # 2: vertical tricolour
    img, d = canvas("#ffffff")
    d.rectangle([0, 0, w / 3, h], fill="#2a9d8f")
    d.rectangle([2 * w / 3, 0, w, h], fill="#e76f51")
    save(img, "plugins/scenes/flags/flag2.png")
    # 3: Nordic cross, offset towards the hoist
    img, d = canvas("#2e7d32")
    cx = w * 0.36
    for t, color in ((h * 0.26, "#ffffff"), (h * 0.12, "#c62828")):
        d.rectangle([cx - t / 2, 0, cx + t / 2, h], fill=color)
        d.rectangle([0, h / 2 - t / 2, w, h / 2 + t / 2], fill=color)
    save(img, "plugins/scenes/flags/flag3.png")
    # 4: disc with a ring, on purple
    img, d = canvas("#5b2a86")
    r = h * 0.3
    cx, cy = w * 0.45, h / 2
    d.ellipse([cx - r * 1.25, cy - r * 1.25, cx + r * 1.25, cy + r * 1.25], fill="#ffffff")
    d.ellipse([cx - r * 1.1, cy - r * 1.1, cx + r * 1.1, cy + r * 1.1], fill="#5b2a86")
    d.ellipse([cx - r, cy - r, cx + r, cy + r], fill="#f2c14e")
    save(img, "plugins/scenes/flags/flag4.png")
    # 5: white saltire on red with a green hoist triangle
    img, d = canvas("#b22234")
    t = h * 0.16
    for (x0, y0, x1, y1) in ((0, 0, w, h), (0, h, w, 0)):
        dx, dy = x1 - x0, y1 - y0
        n = math.hypot(dx, dy)
        ox, oy = -dy / n * t / 2, dx / n * t / 2
        d.polygon([(x0 + ox, y0 + oy), (x1 + ox, y1 + oy), (x1 - ox, y1 - oy), (x0 - ox, y0 - oy)],
                  fill="#ffffff")
    d.polygon([(0, 0), (w * 0.33, h / 2), (0, h)], fill="#1b7a3a")
    star(d, w * 0.1, h / 2, h * 0.1, h * 0.04, "#ffffff")
    save(img, "plugins/scenes/flags/flag5.png")


def gingham():
    """The dropped cloth: a red and white gingham, so that the draping folds read well."""
    n = 256
    img, d = canvas("#ffffff", n, n)
    w = n * S
    step = w // 16
    for k in range(0, w, step):
        d.rectangle([k, 0, k + step / 2 - 1, w], fill="#f2a0a0")
        d.rectangle([0, k, w, k + step / 2 - 1], fill="#f2a0a0")
    for i in range(0, w, step):
        for j in range(0, w, step):
            d.rectangle([i, j, i + step / 2 - 1, j + step / 2 - 1], fill="#c0282d")
    # a hem, so that the edges show where the cloth ends
    d.rectangle([0, 0, w, S * 5], fill="#8a1c20")
    d.rectangle([0, w - S * 5, w, w], fill="#8a1c20")
    d.rectangle([0, 0, S * 5, w], fill="#8a1c20")
    d.rectangle([w - S * 5, 0, w, w], fill="#8a1c20")
    save(img, "plugins/scenes/drop/cloth.png", n, n)


if __name__ == "__main__":
    telar_flag()
    flags()
    gingham()
