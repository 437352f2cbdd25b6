#!/usr/bin/env python3
"""Writes system/blockMeshDict of the slip channel: x in [-3, 3], a square
body [-0.25, 0.25]^2, bottom wall y = -1, top wall y = 1 (planar) or a
circular arc through (+-3, 1) and (0, 1.3) (curved), one cell thick in z
(2D, front and back empty) or 8 cells over [0, 1] (3D: front and back
symmetry planes, the top wall a cylinder's part).
Usage: makeBlockMesh.py planar|curved [2D|3D] [cyclic]"""
import math
import sys

shape = sys.argv[1]
dims = sys.argv[2] if len(sys.argv) > 2 else '2D'
cyclic = len(sys.argv) > 3 and sys.argv[3] == 'cyclic'
xs = [-3.0, -0.25, 0.25, 3.0]
ys = [-1.0, -0.25, 0.25, 1.0]
zs = [0.0, 0.1] if dims == '2D' else [0.0, 1.0]
nz = 1 if dims == '2D' else 8
nx = [24, 6, 24]
ny = [8, 6, 8]
# The arc: centre (0, c), radius R, through (+-3, 1) and (0, 1.3)
c = (1.69 - 10.0)/0.6
R = 1.3 - c


def top(x):
    return c + math.sqrt(R*R - x*x) if shape == 'curved' else 1.0


verts = []
index = {}
for k, z in enumerate(zs):
    for j, y in enumerate(ys):
        for i, x in enumerate(xs):
            index[(i, j, k)] = len(verts)
            verts.append((x, top(x) if j == 3 else y, z))

blocks = []
for j in range(3):
    for i in range(3):
        if i == 1 and j == 1:
            continue
        v = [index[(i, j, 0)], index[(i + 1, j, 0)], index[(i + 1, j + 1, 0)],
             index[(i, j + 1, 0)], index[(i, j, 1)], index[(i + 1, j, 1)],
             index[(i + 1, j + 1, 1)], index[(i, j + 1, 1)]]
        blocks.append('    hex (%s) (%d %d %d) simpleGrading (1 1 1)'
                      % (' '.join(map(str, v)), nx[i], ny[j], nz))

edges = []
if shape == 'curved':
    for k, z in enumerate(zs):
        for i in range(3):
            xm = 0.5*(xs[i] + xs[i + 1])
            edges.append('    arc %d %d (%.17g %.17g %.17g)'
                         % (index[(i, 3, k)], index[(i + 1, 3, k)], xm, top(xm), z))


def quad(a, b, cc, d):
    return '(%d %d %d %d)' % (index[a], index[b], index[cc], index[d])


body = [quad((1, 1, 0), (1, 1, 1), (1, 2, 1), (1, 2, 0)),
        quad((2, 1, 0), (2, 2, 0), (2, 2, 1), (2, 1, 1)),
        quad((1, 1, 0), (2, 1, 0), (2, 1, 1), (1, 1, 1)),
        quad((1, 2, 0), (1, 2, 1), (2, 2, 1), (2, 2, 0))]
inlet = [quad((0, j, 0), (0, j, 1), (0, j + 1, 1), (0, j + 1, 0)) for j in range(3)]
outlet = [quad((3, j, 0), (3, j + 1, 0), (3, j + 1, 1), (3, j, 1)) for j in range(3)]
bottom = [quad((i, 0, 0), (i + 1, 0, 0), (i + 1, 0, 1), (i, 0, 1)) for i in range(3)]
topF = [quad((i, 3, 0), (i, 3, 1), (i + 1, 3, 1), (i + 1, 3, 0)) for i in range(3)]
back = []
front = []
for j in range(3):
    for i in range(3):
        if i == 1 and j == 1:
            continue
        back.append(quad((i, j, 0), (i, j + 1, 0), (i + 1, j + 1, 0), (i + 1, j, 0)))
        front.append(quad((i, j, 1), (i + 1, j, 1), (i + 1, j + 1, 1), (i, j + 1, 1)))

if cyclic:
    inletType = 'type cyclic; neighbourPatch outlet; transform translational;' \
        ' separationVector (6 0 0);'
    outletType = 'type cyclic; neighbourPatch inlet; transform translational;' \
        ' separationVector (-6 0 0);'
else:
    inletType = outletType = 'type patch;'
patches = [('body', 'type wall;', body), ('inlet', inletType, inlet),
           ('outlet', outletType, outlet), ('bottom', 'type wall;', bottom),
           ('top', 'type wall;', topF)]
if dims == '2D':
    patches.append(('frontAndBack', 'type empty;', back + front))
else:
    patches.append(('back', 'type symmetryPlane;', back))
    patches.append(('front', 'type symmetryPlane;', front))

with open('system/blockMeshDict', 'w') as f:
    f.write('FoamFile { version 2.0; format ascii; class dictionary;'
            ' object blockMeshDict; }\n\n')
    f.write('vertices\n(\n%s\n);\n\n' % '\n'.join(
        '    (%.17g %.17g %.17g)' % v for v in verts))
    f.write('blocks\n(\n%s\n);\n\n' % '\n'.join(blocks))
    f.write('edges\n(\n%s\n);\n\n' % '\n'.join(edges))
    f.write('boundary\n(\n')
    for name, t, faces in patches:
        f.write('    %s { %s faces (%s); }\n' % (name, t, ' '.join(faces)))
    f.write(');\n')
