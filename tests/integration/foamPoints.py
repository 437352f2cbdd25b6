"""Reading OpenFOAM ascii point files for the integration tests."""

import math
import re


def read_points(path):
    """The points of an ascii pointField file (e.g. polyMesh/points)."""
    txt = open(path).read()
    m = re.search(r'\n(\d+)\s*\n\(', txt)
    vals = re.findall(r'\(([-+0-9.eE]+) ([-+0-9.eE]+) ([-+0-9.eE]+)\)',
                      txt[m.end() - 1:])
    assert len(vals) == int(m.group(1)), (len(vals), m.group(1))
    return [tuple(map(float, v)) for v in vals]


def max_difference(a, b):
    """Largest componentwise difference between two point lists."""
    assert len(a) == len(b), 'point counts differ'
    return max(max(abs(x - y) for x, y in zip(u, v)) for u, v in zip(a, b))


def max_norm(a):
    """Largest distance of a point from the origin."""
    return max(math.sqrt(sum(c*c for c in x)) for x in a)


def patch_points(case, name):
    """Sorted indices of the points of patch name (case/constant/polyMesh)."""
    mesh = case + '/constant/polyMesh/'
    b = open(mesh + 'boundary').read()
    m = re.search(r'\b' + re.escape(name) + r'\s*\{([^}]*)\}', b)
    assert m, 'no patch ' + name
    n = int(re.search(r'nFaces\s+(\d+)', m.group(1)).group(1))
    s = int(re.search(r'startFace\s+(\d+)', m.group(1)).group(1))
    f = open(mesh + 'faces').read()
    f = f[re.search(r'\n(\d+)\s*\n\(', f).end():]
    faces = re.findall(r'\d+\(([\d ]+)\)', f)
    return sorted({int(i) for face in faces[s:s + n] for i in face.split()})


def rotated(x, axis, degrees, origin):
    """x turned by degrees about the line through origin along axis
    (Rodrigues' formula)."""
    norm = math.sqrt(sum(c*c for c in axis))
    n = [c/norm for c in axis]
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    v = [x[i] - origin[i] for i in range(3)]
    d = sum(n[i]*v[i] for i in range(3))
    cr = (n[1]*v[2] - n[2]*v[1], n[2]*v[0] - n[0]*v[2], n[0]*v[1] - n[1]*v[0])
    return tuple(origin[i] + v[i]*c + cr[i]*s + n[i]*d*(1 - c)
                 for i in range(3))
