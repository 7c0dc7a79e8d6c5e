#!/usr/bin/env python3
"""Writes stages/demo.usda: the stylized creature the README renders first.

A little horned imp head, sculpted procedurally from a quad cube-sphere cage with "move
brush" strokes (the way an artist blocks a head out in a sculpting tool), subdivided by the
renderer with Catmull-Clark. Brow lines and the mouth line are semi-sharp creases, the mouth
corners and horn tips are corners. Over frames 1-48 the head breathes, the jaw drops a little,
the ears flick, and the key light sweeps across the face while a cool rim light holds still.

    python3 stages/generators/demo.py
"""

import math

import shapes
from usdatext import (Path, Prim, TimeSamples, Token, aim_angles, camera,
                      connect_surface, layer_text, render_settings, srgb,
                      toon_material, write_layer)

CAGE_N = 14            # quads per cube side: 6 * 14 * 14 = 1176 faces, 1178 vertices
START, END = 1, 48
POINT_FRAMES = list(range(START, END + 2, 4))  # 1, 5, ..., 49 (49 == 1: the loop closes)
LIGHT_FRAMES = list(range(START, END, 4)) + [END]  # 1, 5, ..., 45, 48

# Grid rows and columns on the cube's +Z (front) face that carry features. Row j has cube
# coordinate b = -1 + 2j/N, i.e. roughly height y/z = b on the face.
BROW_ROW = 10
BROW_COLUMNS = {+1: (8, 12), -1: (2, 6)}  # inclusive column ranges, per side (+1 = +X)
MOUTH_ROW = 4
MOUTH_COLUMNS = (3, 11)


# ---------------------------------------------------------------------------------------------
# Sculpting


def falloff(d, radius):
    """Smooth compact brush falloff: 1 at the center, 0 (with zero slope) at `radius`."""
    s = d / radius
    return (1.0 - s * s) ** 2 if s < 1.0 else 0.0


def dist(a, b):
    return math.sqrt(sum((a[k] - b[k]) ** 2 for k in range(3)))


def add(a, b, s=1.0):
    return tuple(a[k] + s * b[k] for k in range(3))


def mirrored(stroke):
    """A stroke and its copy mirrored across the YZ plane (the head is symmetric)."""
    (cx, cy, cz), radius, (dx, dy, dz) = stroke
    return [stroke, ((-cx, cy, cz), radius, (-dx, dy, dz))]


# (center on the unit sphere, radius, displacement), all measured on the base sphere so the
# strokes do not depend on their order.
STROKES = (
    [((0.0, 0.55, -0.80), 0.70, (0.0, 0.05, -0.05)),   # round back of the skull
     ((0.0, -0.30, 0.95), 0.70, (0.0, -0.04, 0.60)),   # the muzzle
     ((0.0, -0.20, 0.98), 0.36, (0.0, 0.07, 0.12)),    # nose pad
     ((0.0, -0.70, 0.60), 0.40, (0.0, -0.04, 0.12)),   # chin
     ((0.0, -1.0, -0.20), 0.60, (0.0, -0.22, -0.02)),  # neck
     ((0.0, 0.35, 0.94), 0.18, (0.0, -0.02, -0.04))]   # a dip between the brows
    + mirrored(((0.30, -0.35, 0.88), 0.40, (0.06, 0.0, 0.22)))    # a broad snout
    + mirrored(((0.74, -0.45, 0.50), 0.35, (-0.08, 0.0, 0.0)))    # hollows under the cheeks
    + mirrored(((0.37, 0.40, 0.84), 0.34, (0.03, 0.05, 0.17)))    # brow ridges
    + mirrored(((0.38, 0.15, 0.92), 0.24, (0.0, -0.01, -0.10)))   # eye sockets
    + mirrored(((0.11, -0.20, 0.97), 0.09, (0.0, 0.0, -0.06)))    # nostrils
    + mirrored(((0.66, -0.16, 0.72), 0.40, (0.10, 0.0, 0.06)))    # cheekbones
    + mirrored(((0.62, -0.62, 0.35), 0.45, (0.05, -0.06, 0.0)))   # jaw corners
    + mirrored(((0.98, 0.05, -0.1), 0.45, (-0.08, 0.0, 0.0)))     # flatter temples
)

HEAD_SCALE = (0.98, 1.0, 0.95)


def head_cage():
    return shapes.cube_sphere(CAGE_N)


def front(cage, i, j):
    return cage.grid["face", "+Z", i, j]


def sculpt(p0):
    """The rest pose: an ellipsoid plus every stroke."""
    p = tuple(p0[k] * HEAD_SCALE[k] for k in range(3))
    for center, radius, move in STROKES:
        w = falloff(dist(p0, shapes.normalize(center)), radius)
        if w:
            p = add(p, move, w)
    return p


def mouth_groove(cage):
    """Per-vertex inward push along the mouth row (a lip line the crease keeps crisp)."""
    line = [cage.points[front(cage, i, MOUTH_ROW)] for i in range(MOUTH_COLUMNS[0],
                                                               MOUTH_COLUMNS[1] + 1)]
    groove = []
    for p0 in cage.points:
        d = min(dist(p0, q) for q in line)
        groove.append(0.05 * falloff(d, 0.16))
    return groove


def breathing_phase(frame):
    return 2.0 * math.pi * (frame - START) / (END - START + 1)


def animate(p_rest, p0, frame, groove):
    """Breathing (a slow swell and cheek puff) and a small jaw drop, on top of the rest pose."""
    phase = breathing_phase(frame)
    breath = math.sin(phase)
    jaw = math.radians(5.0) * (0.5 - 0.5 * math.cos(phase))  # open at frame 25
    x, y, z = p_rest
    # The lip line sinks inward.
    inward = shapes.normalize(p0)
    x, y, z = add((x, y, z), inward, -groove)
    # Breathing: swell about the neck, strongest on the cheeks.
    cheek = max(falloff(dist(p0, shapes.normalize((0.7, -0.3, 0.6))), 0.5),
                falloff(dist(p0, shapes.normalize((-0.7, -0.3, 0.6))), 0.5))
    swell = 1.0 + 0.012 * breath + 0.03 * breath * cheek
    x, y, z = x * swell, -1.2 + (y + 1.2) * swell, z * swell
    # Jaw: points below the mouth line in front rotate down about a hinge behind the cheeks.
    mouth_y = -0.50
    below = min(1.0, max(0.0, (mouth_y - p0[1]) / 0.25 + 1.0))
    front_weight = min(1.0, max(0.0, (p0[2] + 0.1) / 0.5))
    w = below * front_weight
    if w > 0.0:
        hinge_y, hinge_z = -0.30, -0.05
        a = -jaw * w
        dy, dz = y - hinge_y, z - hinge_z
        y = hinge_y + dy * math.cos(a) - dz * math.sin(a)
        z = hinge_z + dy * math.sin(a) + dz * math.cos(a)
    return (x, y, z)


def head_points(cage, frame, groove=None):
    groove = groove or mouth_groove(cage)
    return [animate(sculpt(p0), p0, frame, groove[i]) for i, p0 in enumerate(cage.points)]


def head_st(cage):
    """Face-varying st: u around the head, v from chin to crown (detail lighting and
    strokes use it), from the base sphere so the texture does not swim as the head breathes."""
    return shapes.spherical_st(cage)


def head_creases(cage):
    """Brow lines (sharpness 2.5) and the mouth line (1.5); mouth corners as corners."""
    chains, sharp = [], []
    for side in (+1, -1):
        a, b = BROW_COLUMNS[side]
        chains.append([front(cage, i, BROW_ROW) for i in range(a, b + 1)])
        sharp.append(2.5)
    chains.append([front(cage, i, MOUTH_ROW) for i in range(MOUTH_COLUMNS[0],
                                                           MOUTH_COLUMNS[1] + 1)])
    sharp.append(1.5)
    corners = [front(cage, MOUTH_COLUMNS[0], MOUTH_ROW), front(cage, MOUTH_COLUMNS[1], MOUTH_ROW)]
    return chains, sharp, corners


def surface_point(cage, direction, frame=START):
    """Where the rest-pose head surface lies along `direction` (nearest cage vertex)."""
    d = shapes.normalize(direction)
    best = max(range(len(cage.points)),
               key=lambda i: sum(cage.points[i][k] * d[k] for k in range(3)))
    return sculpt(cage.points[best])


# ---------------------------------------------------------------------------------------------
# Horns, ears, eyes


HORN_BASE = (0.40, 0.80, 0.18)  # inside the skull; mirrored in x for the right horn


def horn_cage(side):
    """A curled, faceted horn growing from the top of the head: 6 sides, 9 rings, a tip."""
    base = (HORN_BASE[0] * side, HORN_BASE[1], HORN_BASE[2])
    path = []
    rings = 10
    for r in range(rings):
        t = r / (rings - 1)
        # Up and outward, then curling back.
        path.append((base[0] + side * (0.30 * t + 0.10 * t * t),
                     base[1] + 0.95 * t - 0.30 * t * t,
                     base[2] - 0.10 * t - 0.80 * t * t))
    radii = [0.20 * (1.0 - r / (rings - 1)) ** 0.8 + 0.004 for r in range(rings)]
    cage = shapes.tube(path, radii, sides=6, twist=40.0 * side)
    return cage


def horn_creases(cage):
    """Two ridges running the horn's length (sharpness 3); the tip is a corner."""
    rings = 9  # rings before the tip
    chains = [[cage.grid["ring", r, s] for r in range(rings)] for s in (0, 3)]
    return chains, [3.0, 3.0], [cage.grid["tip"]]


def ear_cage(side):
    """A pointed goblin ear: a flattened cube-sphere tapered to a tip, its base at the
    origin, pointing outward (+X for side +1) and up, the flat side facing forward."""
    cage = shapes.cube_sphere(3)
    points = []
    for (x, y, z) in cage.points:
        t = (x + 1.0) / 2.0  # 0 at the base, 1 at the tip
        width = 0.30 * (1.0 - 0.85 * t ** 1.4)
        cup = -0.06 * (1.0 - (2.0 * t - 1.0) ** 2) * max(0.0, z)  # the bowl of the ear
        px = 0.75 * t
        py = width * y + 0.30 * t * t     # the tip swings up
        pz = 0.06 * z + cup - 0.35 * t * t  # and back
        points.append((side * px, py, pz))
    cage.points = points
    if side < 0:  # mirrored: keep faces counter-clockwise from outside
        flipped = []
        for face in cage.faces():
            flipped.extend(reversed(face))
        cage.indices = flipped
    return cage


def ear_base(side):
    return (0.86 * side, 0.12, -0.12)


def ear_angle(frame, side):
    """Two little flicks per breath (degrees about the ear's base)."""
    return side * 7.0 * math.sin(2.0 * breathing_phase(frame)) ** 3


EYE_RADIUS = 0.2
EYE_SOCKET = (0.38, 0.15, 0.92)


def eye_center(side):
    """A quarter sunk into the sculpted socket, along the socket's direction."""
    n = shapes.normalize((EYE_SOCKET[0] * side, EYE_SOCKET[1], EYE_SOCKET[2]))
    return add(sculpt(n), n, -0.25 * EYE_RADIUS)


EYE_SEGMENTS, EYE_RINGS = 24, 16  # a latitude/longitude eyeball, its pole on the gaze
PUPIL_RINGS = 3                   # rings around the pole the pupil covers: 3 * 11.25 degrees


def eye_cage(side):
    """An eyeball looking forward and a little outward; returns (cage, pupil face ids).

    The pupil is the cap of faces around the pole the eye looks along, so its border is a
    ring of latitude and stays round after subdivision (a patch of cube-sphere cage faces
    would subdivide into a rounded square)."""
    cage, _ = shapes.uv_sphere(EYE_SEGMENTS, EYE_RINGS)
    cage.points = [(x, -z, y) for (x, y, z) in cage.points]  # the north pole onto +Z
    pupil_z = math.cos(math.pi * PUPIL_RINGS / EYE_RINGS) - 1e-9
    pupil = [f for f, face in enumerate(cage.faces())
             if all(cage.points[v][2] >= pupil_z for v in face)]
    yaw = math.radians(10.0 * side)
    c = eye_center(side)
    points = []
    for (x, y, z) in cage.points:
        x, y, z = x * EYE_RADIUS, y * EYE_RADIUS * 1.1, z * EYE_RADIUS
        x, z = x * math.cos(yaw) + z * math.sin(yaw), -x * math.sin(yaw) + z * math.cos(yaw)
        points.append((c[0] + x, c[1] + y, c[2] + z))
    cage.points = points
    return cage, pupil


# ---------------------------------------------------------------------------------------------
# Stage


def key_light_position(frame):
    """The key light sweeps from the creature's left to its right, high and in front."""
    t = (frame - START) / (END - START)
    azimuth = math.radians(-35.0 + 110.0 * t)
    elevation = math.radians(35.0 - 10.0 * math.sin(math.pi * t))
    radius = 6.0
    return (radius * math.cos(elevation) * math.sin(azimuth), radius * math.sin(elevation),
            radius * math.cos(elevation) * math.cos(azimuth))


RIM_DIRECTION = shapes.normalize((-0.55, -0.35, 0.75))  # from behind upper right, toward camera
CAMERA_POSITION = (3.1, 0.8, 4.6)
CAMERA_TARGET = (0.0, 0.22, 0.0)

MESH_ROOT = "/Demo/Creature/Geom"
LOOKS = "/Demo/Creature/Looks"


def mesh_prim(name, cage, points=None, point_samples=None, scheme="catmullClark",
              creases=None, corners=None, double_sided=False, st=None):
    mesh = Prim("Mesh", name)
    mesh.attr("uniform token", "subdivisionScheme", Token(scheme))
    mesh.attr("uniform token", "interpolateBoundary", Token("edgeAndCorner"))
    mesh.attr("uniform bool", "doubleSided", double_sided)
    mesh.attr("int[]", "faceVertexCounts", cage.counts, per_line=32)
    mesh.attr("int[]", "faceVertexIndices", cage.indices, per_line=32)
    rest = points or cage.points
    mesh.attr("point3f[]", "points", [tuple(p) for p in rest], digits=4, per_line=8,
              samples=TimeSamples({f: [tuple(p) for p in pts] for f, pts in point_samples.items()})
              if point_samples else None)
    extent_points = [p for pts in (point_samples or {0: rest}).values() for p in pts]
    mesh.attr("float3[]", "extent", cage.extent(extent_points), digits=4)
    if creases:
        chains, sharpness = creases
        mesh.attr("int[]", "creaseIndices", [v for chain in chains for v in chain])
        mesh.attr("int[]", "creaseLengths", [len(chain) for chain in chains])
        mesh.attr("float[]", "creaseSharpnesses", sharpness)
    if corners:
        ids, sharpness = corners
        mesh.attr("int[]", "cornerIndices", ids)
        mesh.attr("float[]", "cornerSharpnesses", sharpness)
    if st:
        mesh.attr("texCoord2f[]", "primvars:st", st, digits=4, per_line=8,
                  meta={"interpolation": Token("faceVarying")})
    return mesh


def build_geometry():
    geom = Prim("Xform", "Geom")
    geom.rel("material:binding", LOOKS + "/Skin")
    geom.comment("Skin is bound here and inherited by the head and ears; horns and eyes bind "
                 "their own.")

    cage = head_cage()
    groove = mouth_groove(cage)
    samples = {f: head_points(cage, f, groove) for f in POINT_FRAMES}
    chains, sharpness, corners = head_creases(cage)
    head = mesh_prim("Head", cage, points=samples[START], point_samples=samples,
                     creases=(chains, sharpness), corners=(corners, [2.0, 2.0]),
                     st=head_st(cage))
    head.comment("%d-vertex Catmull-Clark cage breathing over %d point samples (frames %s;\n"
                 "frame %d repeats frame %d so a looped playback has no seam). Brow and mouth "
                 "lines are creases,\nthe mouth corners corners." % (
                     len(cage.points), len(samples), ", ".join(map(str, POINT_FRAMES)),
                     POINT_FRAMES[-1], START))
    geom.child(head)

    for side, name in ((+1, "L"), (-1, "R")):
        horn = horn_cage(side)
        h_chains, h_sharp, h_corners = horn_creases(horn)
        prim = mesh_prim("Horn" + name, horn, creases=(h_chains, h_sharp),
                         corners=(h_corners, [10.0]), st=shapes.spherical_st(horn, (HORN_BASE[0] * side,) + HORN_BASE[1:]))
        prim.rel("material:binding", LOOKS + "/Horn")
        geom.child(prim)

    for side, name in ((+1, "L"), (-1, "R")):
        ear_mesh = ear_cage(side)
        ear = mesh_prim("Ear" + name, ear_mesh, st=shapes.spherical_st(ear_mesh))
        ear.attr("double3", "xformOp:translate", ear_base(side))
        ear.attr("float", "xformOp:rotateZ",
                 samples=TimeSamples({f: ear_angle(f, side) for f in POINT_FRAMES}), digits=3)
        ear.attr("uniform token[]", "xformOpOrder",
                 [Token("xformOp:translate"), Token("xformOp:rotateZ")])
        geom.child(ear)

    for side, name in ((+1, "L"), (-1, "R")):
        eye, pupil = eye_cage(side)
        prim = mesh_prim("Eye" + name, eye, st=shapes.spherical_st(eye, eye_center(side)))
        prim.attr("uniform token", "subsetFamily:materialBind:familyType", Token("partition"))
        prim.rel("material:binding", LOOKS + "/EyeWhite")
        iris = Prim("GeomSubset", "Pupil")
        iris.attr("uniform token", "elementType", Token("face"))
        iris.attr("uniform token", "familyName", Token("materialBind"))
        iris.attr("int[]", "indices", pupil)
        iris.rel("material:binding", LOOKS + "/Pupil")
        white = Prim("GeomSubset", "White")
        white.attr("uniform token", "elementType", Token("face"))
        white.attr("uniform token", "familyName", Token("materialBind"))
        white.attr("int[]", "indices", [f for f in range(len(eye.counts)) if f not in pupil],
                   per_line=32)
        white.rel("material:binding", LOOKS + "/EyeWhite")
        prim.child(iris)
        prim.child(white)
        geom.child(prim)
    return geom


def ink(outline=True, object_lines=False, intersection=False, material=False, width=5.0):
    """Ink lines (docs/lines.md): a darker shade of the tone they lie on, heavier in shadow."""
    lines = [("bool", "inputs:lines:outline", outline),
             ("bool", "inputs:lines:object", object_lines),
             ("bool", "inputs:lines:intersection", intersection),
             ("bool", "inputs:lines:material", material),
             ("float", "inputs:lines:width", width),
             ("token", "inputs:lines:colorMode", Token("tone")),
             ("color3f", "inputs:lines:color", (0.18, 0.18, 0.22)),
             ("float2[]", "inputs:lines:widthByLight", [(-1.0, 1.4), (1.0, 0.7)])]
    return [(t, n, v) for t, n, v in lines if v is not False]


def build_looks():
    looks = Prim("Scope", "Looks")
    materials = [
        toon_material(
            "Skin",
            [(0.16, 0.27, 0.34), (0.33, 0.56, 0.52), (0.62, 0.84, 0.64)], [-1.0, 0.12, 0.62],
            [(0.0, 0.0, 0.0), (0.30, 0.32, 0.26)], [-1.0, 0.93],
            extra=ink(object_lines=True, intersection=True),
            doc="Teal skin: shadow, mid and light tones, a small soft-gold blinn highlight; "
                "outlined, with lines where ears, horns and eyes meet the head."),
        toon_material(
            "Horn",
            [(0.32, 0.22, 0.17), (0.70, 0.57, 0.40), (0.96, 0.89, 0.72)], [-1.0, 0.0, 0.5],
            [(0.0, 0.0, 0.0), (0.35, 0.33, 0.30)], [-1.0, 0.9],
            extra=ink(intersection=True),
            doc="Ivory horn."),
        toon_material(
            "EyeWhite",
            [(0.60, 0.60, 0.70), (0.97, 0.96, 0.90)], [-1.0, -0.2],
            [(0.0, 0.0, 0.0), (0.5, 0.5, 0.5)], [-1.0, 0.97],
            extra=ink(width=3.0)),
        toon_material(
            "Pupil",
            [(0.03, 0.03, 0.06), (0.12, 0.08, 0.16)], [-1.0, 0.2],
            [(0.0, 0.0, 0.0), (0.95, 0.95, 0.95)], [-1.0, 0.96],
            doc="Near-black pupil with a hard white catch-light."),
    ]
    for m in materials:
        connect_surface(m, LOOKS + "/" + m.name)
        looks.child(m)
    return looks


def build_lights():
    lights = Prim("Scope", "Lights")
    key = lights.child(Prim("SphereLight", "Key"))
    key.comment("Warm key light sweeping left to right over frames 1-48 (a point light).")
    key.attr("float", "inputs:intensity", 1.0)
    key.attr("color3f", "inputs:color", srgb(1.0, 0.96, 0.88), digits=4)
    key.attr("float", "inputs:radius", 0.3)
    key.attr("double3", "xformOp:translate",
             samples=TimeSamples({f: key_light_position(f) for f in LIGHT_FRAMES}), digits=4)
    key.attr("uniform token[]", "xformOpOrder", [Token("xformOp:translate")])

    rim = lights.child(Prim("DistantLight", "Rim"))
    rim.comment("Cool rim light from behind upper right; a DistantLight emits along its "
                "local -Z,\nrotated here onto direction %s." % (
                    tuple(round(c, 3) for c in RIM_DIRECTION),))
    yaw, pitch = aim_angles(RIM_DIRECTION)
    rim.attr("float", "inputs:intensity", 0.85)
    rim.attr("color3f", "inputs:color", srgb(0.70, 0.82, 1.0), digits=4)
    rim.attr("float", "inputs:angle", 1.0)
    rim.attr("float", "xformOp:rotateY", yaw, digits=4)
    rim.attr("float", "xformOp:rotateX", pitch, digits=4)
    rim.attr("uniform token[]", "xformOpOrder", [Token("xformOp:rotateY"), Token("xformOp:rotateX")])
    return lights


def build():
    demo = Prim("Xform", "Demo")
    creature = demo.child(Prim("Xform", "Creature", meta=['kind = "component"']))
    creature.child(build_geometry())
    creature.child(build_looks())
    demo.child(build_lights())
    demo.child(camera("Camera", CAMERA_POSITION, CAMERA_TARGET, focal_length=35.0))
    # 2 x 2 samples per pixel: the README's first image has no stair-stepping on its
    # silhouettes and tone bands (`--supersample 1` renders it aliased, faster).
    render = render_settings(Path("/Demo/Camera"), resolution=(1280, 720), subdivision_level=2,
                             extra=[("int", "stylized:supersample", 2)])
    return layer_text(
        [demo, render],
        doc="hdStylized demo: an animated, subdivided horned creature head with StylizedToon "
            "materials, a moving key light and a rim light. Generated by "
            "stages/generators/demo.py; edit the generator, not this file.",
        default_prim="Demo", start=START, end=END)


if __name__ == "__main__":
    write_layer("demo", build())
