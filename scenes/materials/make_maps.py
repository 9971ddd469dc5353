#!/usr/bin/env python3
"""Writes the height and normal maps of scenes/materials/scene.pbrt (our own, generated):
a 64x64 field of rounded bumps h(s, t) = 0.5 + 0.5 sin(2 pi 4 s) sin(2 pi 4 t), as a height
map (heights.pfm, grey) and as the tangent-space normal map of the same field (normals.pfm,
rgb = (n + 1) / 2 with n = normalize(-k dh/ds, -k dh/dt, 1), k = 0.05). PFM keeps the values
exact (float) and is read by OpenImageIO; rows are stored bottom-up, so the file's first row
is t = 0 at the bottom, as pbrt-v4 images are looked up."""
import math
import struct

N = 64
K = 0.05


def height(s, t):
    return 0.5 + 0.5 * math.sin(2 * math.pi * 4 * s) * math.sin(2 * math.pi * 4 * t)


def gradient(s, t):
    a = 2 * math.pi * 4
    return (0.5 * a * math.cos(a * s) * math.sin(a * t), 0.5 * a * math.sin(a * s) * math.cos(a * t))


def write_pfm(path, channels, texel):
    with open(path, "wb") as f:
        f.write(b"PF\n" if channels == 3 else b"Pf\n")
        f.write(f"{N} {N}\n-1.0\n".encode())  # negative scale: little-endian
        for row in range(N):  # bottom row first
            for x in range(N):
                s, t = (x + 0.5) / N, (row + 0.5) / N
                f.write(struct.pack("<" + "f" * channels, *texel(s, t)))


def normal_texel(s, t):
    gs, gt = gradient(s, t)
    n = (-K * gs, -K * gt, 1.0)
    length = math.sqrt(sum(c * c for c in n))
    return tuple((c / length + 1) / 2 for c in n)


write_pfm("heights.pfm", 1, lambda s, t: (height(s, t),))
write_pfm("normals.pfm", 3, normal_texel)
