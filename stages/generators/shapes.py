"""Quad cages for the generated stages (standard library only).

Every builder returns a `Cage`: points (list of (x, y, z)), faceVertexCounts and
faceVertexIndices, counter-clockwise seen from outside (USD's default rightHanded
orientation), plus a lookup from builder-specific grid coordinates to vertex indices where the
caller needs to address vertices (creases, eyes, offsets).
"""

import math


class Cage:
    def __init__(self):
        self.points = []
        self.counts = []
        self.indices = []
        self.grid = {}  # builder-specific key -> vertex index

    def add_point(self, p, key=None):
        if key is not None and key in self.grid:
            return self.grid[key]
        self.points.append(tuple(p))
        index = len(self.points) - 1
        if key is not None:
            self.grid[key] = index
        return index

    def add_face(self, verts):
        self.counts.append(len(verts))
        self.indices.extend(verts)

    def faces(self):
        """Yields each face's vertex index list."""
        at = 0
        for n in self.counts:
            yield self.indices[at:at + n]
            at += n

    def extent(self, points=None):
        pts = points or self.points
        lo = tuple(min(p[i] for p in pts) for i in range(3))
        hi = tuple(max(p[i] for p in pts) for i in range(3))
        return [lo, hi]


def normalize(v):
    length = math.sqrt(sum(x * x for x in v)) or 1.0
    return tuple(x / length for x in v)


# The six cube faces as (normal axis, sign, u axis, v axis), each seen from outside with u to
# the right and v up so that (u, v, normal) is right-handed.
CUBE_FACES = {
    "+X": ((1, 0, 0), (0, 0, -1), (0, 1, 0)),
    "-X": ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
    "+Y": ((0, 1, 0), (1, 0, 0), (0, 0, -1)),
    "-Y": ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
    "+Z": ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
    "-Z": ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
}


def cube_point(face, i, j, n):
    """Point on the [-1, 1] cube for grid corner (i, j) of `face` with n quads a side."""
    normal, u_axis, v_axis = CUBE_FACES[face]
    a = -1.0 + 2.0 * i / n
    b = -1.0 + 2.0 * j / n
    return tuple(normal[k] + a * u_axis[k] + b * v_axis[k] for k in range(3))


def cube_sphere(n, spherify=True):
    """A quad-only sphere: a cube with n x n quads per face, pushed onto the unit sphere.
    No poles, so Catmull-Clark gives an even surface. Grid keys are the rounded cube
    positions (shared along cube edges) and `("face", face, i, j)` for each face corner."""
    cage = Cage()
    for face in CUBE_FACES:
        ids = {}
        for j in range(n + 1):
            for i in range(n + 1):
                c = cube_point(face, i, j, n)
                key = tuple(round(x * n) for x in c)
                p = _spherify(c) if spherify else c
                ids[i, j] = cage.add_point(p, key)
                cage.grid["face", face, i, j] = ids[i, j]
        for j in range(n):
            for i in range(n):
                cage.add_face([ids[i, j], ids[i + 1, j], ids[i + 1, j + 1], ids[i, j + 1]])
    return cage


def _spherify(c):
    # The equal-area-ish cube-to-sphere map: spreads grid lines more evenly than normalizing.
    x, y, z = c
    return (x * math.sqrt(max(0.0, 1 - y * y / 2 - z * z / 2 + y * y * z * z / 3)),
            y * math.sqrt(max(0.0, 1 - z * z / 2 - x * x / 2 + z * z * x * x / 3)),
            z * math.sqrt(max(0.0, 1 - x * x / 2 - y * y / 2 + x * x * y * y / 3)))


def uv_sphere(segments, rings, radius=1.0):
    """Latitude/longitude sphere: quads between rings, triangles at the poles. Also returns a
    face-varying `st` list (u = longitude / 360 degrees, v = 0 at the south pole, 1 north)."""
    cage = Cage()
    south = cage.add_point((0.0, -radius, 0.0))
    for r in range(1, rings):
        lat = -math.pi / 2 + math.pi * r / rings
        for s in range(segments):
            lon = 2 * math.pi * s / segments
            cage.add_point((radius * math.cos(lat) * math.sin(lon), radius * math.sin(lat),
                            radius * math.cos(lat) * math.cos(lon)), ("ring", r, s))
    north = cage.add_point((0.0, radius, 0.0))
    st = []

    def ring(r, s):
        return cage.grid["ring", r, s % segments]

    for s in range(segments):
        cage.add_face([south, ring(1, s + 1), ring(1, s)])
        st += [((s + 0.5) / segments, 0.0), ((s + 1) / segments, 1 / rings),
               (s / segments, 1 / rings)]
    for r in range(1, rings - 1):
        for s in range(segments):
            cage.add_face([ring(r, s), ring(r, s + 1), ring(r + 1, s + 1), ring(r + 1, s)])
            v0, v1 = r / rings, (r + 1) / rings
            u0, u1 = s / segments, (s + 1) / segments
            st += [(u0, v0), (u1, v0), (u1, v1), (u0, v1)]
    for s in range(segments):
        cage.add_face([ring(rings - 1, s), ring(rings - 1, s + 1), north])
        st += [(s / segments, 1 - 1 / rings), ((s + 1) / segments, 1 - 1 / rings),
               ((s + 0.5) / segments, 1.0)]
    return cage, st


def grid_plane(nu, nv, width, height):
    """A flat nu x nv quad panel in the XY plane facing +Z, centered at the origin, with
    vertex `st` in [0, 1]^2. Grid keys are (i, j)."""
    cage = Cage()
    st = []
    for j in range(nv + 1):
        for i in range(nu + 1):
            cage.add_point((width * (i / nu - 0.5), height * (j / nv - 0.5), 0.0), (i, j))
            st.append((i / nu, j / nv))
    for j in range(nv):
        for i in range(nu):
            g = cage.grid
            cage.add_face([g[i, j], g[i + 1, j], g[i + 1, j + 1], g[i, j + 1]])
    return cage, st


def box():
    """The 8-vertex cube [-1, 1]^3 with 6 outward quads. Grid keys are the corner signs."""
    cage = Cage()
    for z in (-1, 1):
        for y in (-1, 1):
            for x in (-1, 1):
                cage.add_point((float(x), float(y), float(z)), (x, y, z))
    g = cage.grid
    cage.add_face([g[-1, -1, 1], g[1, -1, 1], g[1, 1, 1], g[-1, 1, 1]])      # +Z
    cage.add_face([g[1, -1, -1], g[-1, -1, -1], g[-1, 1, -1], g[1, 1, -1]])  # -Z
    cage.add_face([g[1, -1, 1], g[1, -1, -1], g[1, 1, -1], g[1, 1, 1]])      # +X
    cage.add_face([g[-1, -1, -1], g[-1, -1, 1], g[-1, 1, 1], g[-1, 1, -1]])  # -X
    cage.add_face([g[-1, 1, 1], g[1, 1, 1], g[1, 1, -1], g[-1, 1, -1]])      # +Y
    cage.add_face([g[-1, -1, -1], g[1, -1, -1], g[1, -1, 1], g[-1, -1, 1]])  # -Y
    return cage


def tube(path, radii, sides, twist=0.0, close_tip=True):
    """A tapered tube swept along `path` (list of points) with one radius per path point and
    `sides` vertices per ring; the last ring collapses to a tip vertex when `close_tip`.
    The first ring stays open (it sits inside whatever the tube grows from). Grid keys are
    ("ring", r, s) and "tip"."""
    cage = Cage()
    frames = _path_frames(path)
    last = len(path) - 1 if close_tip else len(path)
    for r in range(last):
        center, (t, nrm, bin_) = path[r], frames[r]
        for s in range(sides):
            a = 2 * math.pi * s / sides + math.radians(twist) * r / max(1, last - 1)
            offset = [radii[r] * (math.cos(a) * nrm[k] + math.sin(a) * bin_[k]) for k in range(3)]
            cage.add_point(tuple(center[k] + offset[k] for k in range(3)), ("ring", r, s))
    g = cage.grid
    for r in range(last - 1):
        for s in range(sides):
            s1 = (s + 1) % sides
            cage.add_face([g["ring", r, s], g["ring", r, s1], g["ring", r + 1, s1],
                           g["ring", r + 1, s]])
    if close_tip:
        tip = cage.add_point(path[-1], "tip")
        for s in range(sides):
            cage.add_face([g["ring", last - 1, s], g["ring", last - 1, (s + 1) % sides], tip])
    return cage


def _path_frames(path):
    """Rotation-minimizing frames (tangent, normal, binormal) along a polyline."""
    def sub(a, b):
        return tuple(a[k] - b[k] for k in range(3))

    def cross(a, b):
        return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])

    def dot(a, b):
        return sum(a[k] * b[k] for k in range(3))

    tangents = []
    for i in range(len(path)):
        a = path[max(0, i - 1)]
        b = path[min(len(path) - 1, i + 1)]
        tangents.append(normalize(sub(b, a)))
    t0 = tangents[0]
    helper = (0.0, 0.0, 1.0) if abs(t0[2]) < 0.9 else (1.0, 0.0, 0.0)
    n = normalize(cross(helper, t0))
    frames = []
    for t in tangents:
        n = normalize(sub(n, tuple(dot(n, t) * t[k] for k in range(3))))
        frames.append((t, n, cross(t, n)))
    return frames


def spherical_st(cage, center=(0.0, 0.0, 0.0)):
    """Face-varying st from each vertex's direction seen from `center`: u = longitude around
    +Y (0.5 facing +Z), v = latitude from 0 (down) to 1 (up). Faces straddling the seam
    behind the center get u + 1 on their small side so no face spans the whole texture."""
    st = []
    for face in cage.faces():
        us, vs = [], []
        for vi in face:
            d = normalize(tuple(cage.points[vi][k] - center[k] for k in range(3)))
            us.append(0.5 + math.atan2(d[0], d[2]) / (2.0 * math.pi))
            vs.append(0.5 + math.asin(max(-1.0, min(1.0, d[1]))) / math.pi)
        if max(us) - min(us) > 0.5:
            us = [u + 1.0 if u < 0.5 else u for u in us]
        st.extend(zip(us, vs))
    return st
