#!/usr/bin/env python3
"""Draws the strip icons of the "strips" scene (seed §5.5): 12 narrow 64×320 PNGs, one
shape repeated three times down a coloured strip with a band at each end. Drawn at 4×
and scaled down for smooth edges. Run from this folder: python3 make_icons.py
(needs Pillow: apt-get install python3-pil). The PNGs are committed; the build does not
run this script."""
import math
from PIL import Image, ImageDraw

W, H, S = 64, 320, 4  # final size and supersampling

# (name, background, shape colour, band colour)
ICONS = [
    ("star", "#1d3557", "#ffd166", "#ffd166"),
    ("circle", "#e63946", "#f1faee", "#f1faee"),
    ("wave", "#0077b6", "#caf0f8", "#90e0ef"),
    ("sun", "#f77f00", "#fcbf49", "#d62828"),
    ("heart", "#ffafcc", "#c9184a", "#c9184a"),
    ("moon", "#240046", "#e0aaff", "#c77dff"),
    ("triangle", "#2a9d8f", "#e9c46a", "#264653"),
    ("diamond", "#ffffff", "#3a86ff", "#8338ec"),
    ("spiral", "#ffbe0b", "#3d0066", "#3d0066"),
    ("flower", "#80b918", "#ffffff", "#ff5d8f"),
    ("cross", "#9d0208", "#ffffff", "#ffba08"),
    ("zigzag", "#14213d", "#fca311", "#e5e5e5"),
]


def star(d, cx, cy, r, col):
    pts = []
    for k in range(10):
        a = -math.pi / 2 + k * math.pi / 5
        rr = r if k % 2 == 0 else r * 0.42
        pts.append((cx + rr * math.cos(a), cy + rr * math.sin(a)))
    d.polygon(pts, fill=col)


def circle(d, cx, cy, r, col):
    d.ellipse([cx - r, cy - r, cx + r, cy + r], fill=col)
    d.ellipse([cx - r * 0.55, cy - r * 0.55, cx + r * 0.55, cy + r * 0.55], fill=None,
              outline=col, width=int(r * 0.12))


def wave(d, cx, cy, r, col):
    for row in (-0.5, 0.0, 0.5):
        pts = [(cx - r + t * 2 * r / 40, cy + row * r + 0.22 * r * math.sin(t / 40 * 4 * math.pi))
               for t in range(41)]
        d.line(pts, fill=col, width=int(r * 0.16), joint="curve")


def sun(d, cx, cy, r, col):
    for k in range(12):
        a = k * math.pi / 6
        d.line([(cx + 0.6 * r * math.cos(a), cy + 0.6 * r * math.sin(a)),
                (cx + r * math.cos(a), cy + r * math.sin(a))], fill=col, width=int(r * 0.14))
    d.ellipse([cx - 0.48 * r, cy - 0.48 * r, cx + 0.48 * r, cy + 0.48 * r], fill=col)


def heart(d, cx, cy, r, col):
    pts = []
    for k in range(100):
        t = 2 * math.pi * k / 100
        x = 16 * math.sin(t) ** 3
        y = 13 * math.cos(t) - 5 * math.cos(2 * t) - 2 * math.cos(3 * t) - math.cos(4 * t)
        pts.append((cx + x * r / 17, cy - y * r / 17))
    d.polygon(pts, fill=col)


def moon(d, cx, cy, r, col, bg):
    d.ellipse([cx - r, cy - r, cx + r, cy + r], fill=col)
    o = 0.45 * r
    d.ellipse([cx - r + o, cy - r - 0.1 * r, cx + r + o, cy + r - 0.1 * r], fill=bg)


def triangle(d, cx, cy, r, col):
    d.polygon([(cx, cy - r), (cx + 0.95 * r, cy + 0.8 * r), (cx - 0.95 * r, cy + 0.8 * r)], fill=col)


def diamond(d, cx, cy, r, col):
    d.polygon([(cx, cy - r), (cx + 0.7 * r, cy), (cx, cy + r), (cx - 0.7 * r, cy)], fill=col)


def spiral(d, cx, cy, r, col):
    pts = []
    for k in range(200):
        t = k / 199 * 3 * 2 * math.pi
        rr = r * k / 199
        pts.append((cx + rr * math.cos(t), cy + rr * math.sin(t)))
    d.line(pts, fill=col, width=int(r * 0.13), joint="curve")


def flower(d, cx, cy, r, col, centre):
    for k in range(6):
        a = k * math.pi / 3
        px, py = cx + 0.5 * r * math.cos(a), cy + 0.5 * r * math.sin(a)
        d.ellipse([px - 0.42 * r, py - 0.42 * r, px + 0.42 * r, py + 0.42 * r], fill=col)
    d.ellipse([cx - 0.3 * r, cy - 0.3 * r, cx + 0.3 * r, cy + 0.3 * r], fill=centre)


def cross(d, cx, cy, r, col):
    t = 0.3 * r
    d.rectangle([cx - t, cy - r, cx + t, cy + r], fill=col)
    d.rectangle([cx - r, cy - t, cx + r, cy + t], fill=col)


def zigzag(d, cx, cy, r, col):
    for row in (-0.45, 0.15):
        pts = [(cx - r + k * r / 2, cy + row * r + (0.3 * r if k % 2 else 0)) for k in range(5)]
        d.line(pts, fill=col, width=int(r * 0.18), joint="curve")


def draw(name, bg, fg, band):
    img = Image.new("RGB", (W * S, H * S), bg)
    d = ImageDraw.Draw(img)
    bw = 14 * S  # end bands
    d.rectangle([0, 0, W * S, bw], fill=band)
    d.rectangle([0, H * S - bw, W * S, H * S], fill=band)
    d.rectangle([0, bw, W * S, bw + 3 * S], fill=bg)
    r = 24 * S
    for k in range(3):
        cx, cy = W * S / 2, (bw + 4 * S) + (k + 0.5) * (H * S - 2 * bw - 8 * S) / 3
        if name == "moon":
            moon(d, cx, cy, r, fg, bg)
        elif name == "flower":
            flower(d, cx, cy, r, fg, band)
        else:
            globals()[name](d, cx, cy, r, fg)
    img = img.resize((W, H), Image.LANCZOS)
    return img


if __name__ == "__main__":
    for k, (name, bg, fg, band) in enumerate(ICONS):
        draw(name, bg, fg, band).save("icon%02d.png" % k, optimize=True)
        print("icon%02d.png" % k, name)
