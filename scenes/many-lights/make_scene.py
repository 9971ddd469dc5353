#!/usr/bin/env python3
"""Writes scene.pbrt: many small lights over a floor, for the BVH light sampler.

A 10 x 10 grid of 0.12-wide square area lights hangs 0.2 above a grey floor, 0.6 apart; their
colours and radiances vary (by up to 25 times) with the grid position, and every fifth one
faces up, away from the floor. Eight point lights and two spot lights sit between them, a
dim sky lights everything a little. Each floor point is lit mostly by the few lights
overhead: choosing lights by power alone rarely picks them.
"""
import math

rows = []
rows.append("""# Written by make_scene.py: 100 small area lights, 8 point and 2 spot lights over a floor.
LookAt 2.7 -3.2 4.2  2.7 2.4 0  0 0 1
Camera "perspective" "float fov" [ 50 ]
Film "rgb" "integer xresolution" [ 128 ] "integer yresolution" [ 128 ]
    "string filename" [ "many-lights.exr" ]
Sampler "zsobol" "integer pixelsamples" [ 64 ]
Integrator "path" "integer maxdepth" [ 5 ]
WorldBegin
LightSource "infinite" "rgb L" [ 0.02 0.025 0.03 ]
Material "diffuse" "rgb reflectance" [ 0.5 0.5 0.5 ]
Shape "trianglemesh" "point3 P" [ -2 -2 0  8 -2 0  8 8 0  -2 8 0 ]
    "integer indices" [ 0 1 2  0 2 3 ]
Material "diffuse" "rgb reflectance" [ 0.6 0.3 0.2 ]
AttributeBegin
  Translate 1.5 1.5 0.25
  Shape "sphere" "float radius" [ 0.25 ]
AttributeEnd
AttributeBegin
  Translate 4.2 3.9 0.3
  Shape "sphere" "float radius" [ 0.3 ]
AttributeEnd
""")
h = 0.06  # half the lights' width
for i in range(10):
    for j in range(10):
        x, y, z = 0.6 * i, 0.6 * j, 0.2
        k = 10 * i + j
        L = 2 + 48 * ((7 * k) % 11) / 10  # 2 .. 50
        r = 0.6 + 0.4 * math.sin(k)
        g = 0.6 + 0.4 * math.sin(k + 2)
        b = 0.6 + 0.4 * math.sin(k + 4)
        up = k % 5 == 4
        # Wound clockwise seen from below (normal -z, towards the floor) unless it faces up.
        quad = [(x - h, y - h), (x + h, y - h), (x + h, y + h), (x - h, y + h)]
        if not up:
            quad.reverse()
        P = "  ".join(f"{px:.2f} {py:.2f} {z:.2f}" for px, py in quad)
        rows.append(f'AttributeBegin\n  AreaLightSource "diffuse" "rgb L" [ {L * r:.3f} {L * g:.3f} {L * b:.3f} ]\n'
                    f'  Shape "trianglemesh" "point3 P" [ {P} ] "integer indices" [ 0 1 2  0 2 3 ]\nAttributeEnd\n')
for k in range(8):
    x, y = 0.3 + 0.6 * (k % 4) * 2.5 / 2, 0.3 + 0.6 * (k // 4) * 6
    rows.append(f'LightSource "point" "point3 from" [ {x:.2f} {y:.2f} 0.35 ] "rgb I" [ 0.3 0.25 0.2 ]\n')
rows.append('LightSource "spot" "point3 from" [ 2.7 2.7 3 ] "point3 to" [ 1.5 1.5 0 ] "float coneangle" [ 12 ]\n'
            '    "rgb I" [ 6 6 5 ]\n')
rows.append('LightSource "spot" "point3 from" [ 2.7 2.7 3 ] "point3 to" [ 8 8 6 ] "float coneangle" [ 20 ]\n'
            '    "rgb I" [ 40 40 40 ]\n')
open("scene.pbrt", "w").write("".join(rows))
