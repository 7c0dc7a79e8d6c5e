#!/usr/bin/env python3
"""Writes stages/detail_band.usda: detail lighting (thesis ch. 5.6.2, Eq. 5.12).

Two objects under one DistantLight, both with latitude-style `primvars:st` (v runs 0 at the
bottom to 1 at the top, which is the detail parameter D):
- a sphere (lat/long mesh) whose StylizedToon mid and light tones carry detail offsets
  o = strength * sin(frequency * v), so their boundaries become wavy (jagged highlights and
  shaded areas that suggest a bumpy surface);
- a cylinder beside it with the same ramp and no detail (the reference).

    python3 stages/generators/detail_band.py
"""

import math

import shapes
from usdatext import Path, Prim, Token, aim_angles, camera, connect_surface, layer_text, \
    render_settings, toon_material, write_layer

# Per tone (aligned with the ramp positions): no detail on the shadow tone.
DETAIL_STRENGTH = [0.0, 0.18, 0.10]
DETAIL_FREQUENCY = [0.0, 2.0 * math.pi * 9.0, 2.0 * math.pi * 14.0]  # 9 and 14 waves over v
RAMP_COLORS = [(0.22, 0.14, 0.10), (0.62, 0.36, 0.20), (0.96, 0.74, 0.44)]
RAMP_POSITIONS = [-1.0, 0.05, 0.6]


def sphere_prim():
    cage, st = shapes.uv_sphere(32, 20, radius=1.0)
    mesh = Prim("Mesh", "Sphere")
    mesh.comment("32 x 20 lat/long sphere, drawn as polygons with exact sphere normals.")
    mesh.attr("uniform token", "subdivisionScheme", Token("none"))
    mesh.attr("int[]", "faceVertexCounts", cage.counts, per_line=32)
    mesh.attr("int[]", "faceVertexIndices", cage.indices, per_line=32)
    mesh.attr("point3f[]", "points", cage.points, digits=5, per_line=8)
    mesh.attr("normal3f[]", "normals", cage.points, digits=5, per_line=8,
              meta={"interpolation": Token("vertex")})
    mesh.attr("texCoord2f[]", "primvars:st", st, digits=5, per_line=8,
              meta={"interpolation": Token("faceVarying")})
    mesh.attr("float3[]", "extent", cage.extent())
    mesh.attr("double3", "xformOp:translate", (-1.2, 0.0, 0.0))
    mesh.attr("uniform token[]", "xformOpOrder", [Token("xformOp:translate")])
    mesh.rel("material:binding", "/World/Looks/DetailToon")
    return mesh


def cylinder_prim(segments=32, height=2.0, radius=0.8):
    """An open tube (no caps) with vertex st: u around, v up; polygons with radial normals."""
    mesh = Prim("Mesh", "Cylinder")
    points, normals, st, counts, indices = [], [], [], [], []
    for j in (0, 1):
        for s in range(segments + 1):  # the seam column is duplicated so st stays continuous
            a = 2.0 * math.pi * s / segments
            points.append((radius * math.sin(a), height * (j - 0.5), radius * math.cos(a)))
            normals.append((math.sin(a), 0.0, math.cos(a)))
            st.append((s / segments, float(j)))
    for s in range(segments):
        counts.append(4)
        indices.extend([s, s + 1, segments + 1 + s + 1, segments + 1 + s])
    mesh.comment("Reference without detail offsets (same ramp).")
    mesh.attr("uniform token", "subdivisionScheme", Token("none"))
    mesh.attr("uniform bool", "doubleSided", True)
    mesh.attr("int[]", "faceVertexCounts", counts, per_line=32)
    mesh.attr("int[]", "faceVertexIndices", indices, per_line=32)
    mesh.attr("point3f[]", "points", points, per_line=8)
    mesh.attr("normal3f[]", "normals", normals, per_line=8,
              meta={"interpolation": Token("vertex")})
    mesh.attr("texCoord2f[]", "primvars:st", st, per_line=8,
              meta={"interpolation": Token("vertex")})
    mesh.attr("float3[]", "extent", [(-radius, -height / 2, -radius), (radius, height / 2, radius)])
    mesh.attr("double3", "xformOp:translate", (1.3, 0.0, 0.0))
    mesh.attr("uniform token[]", "xformOpOrder", [Token("xformOp:translate")])
    mesh.rel("material:binding", "/World/Looks/PlainToon")
    return mesh


def build():
    world = Prim("Xform", "World")
    world.child(sphere_prim())
    world.child(cylinder_prim())

    looks = world.child(Prim("Scope", "Looks"))
    detail = toon_material(
        "DetailToon", RAMP_COLORS, RAMP_POSITIONS,
        [(0.0, 0.0, 0.0), (0.3, 0.28, 0.22)], [-1.0, 0.94],
        extra=[("float[]", "inputs:detail:strength", DETAIL_STRENGTH),
               ("float[]", "inputs:detail:frequency", DETAIL_FREQUENCY),
               ("token", "inputs:detail:primvar", Token("st"))],
        doc="Detail offsets per tone: o = strength * sin(frequency * v) (Eq. 5.12).")
    looks.child(connect_surface(detail, "/World/Looks/DetailToon"))
    plain = toon_material("PlainToon", RAMP_COLORS, RAMP_POSITIONS,
                          [(0.0, 0.0, 0.0), (0.3, 0.28, 0.22)], [-1.0, 0.94])
    looks.child(connect_surface(plain, "/World/Looks/PlainToon"))

    key = world.child(Prim("DistantLight", "Key"))
    direction = shapes.normalize((0.5, -0.45, -0.74))
    yaw, pitch = aim_angles(direction)
    key.comment("Emits along local -Z, aimed at %s." % (tuple(round(c, 3) for c in direction),))
    key.attr("float", "inputs:intensity", 1.0)
    key.attr("float", "xformOp:rotateY", yaw, digits=4)
    key.attr("float", "xformOp:rotateX", pitch, digits=4)
    key.attr("uniform token[]", "xformOpOrder", [Token("xformOp:rotateY"), Token("xformOp:rotateX")])

    world.child(camera("Camera", (0.0, 0.6, 7.5), (0.0, 0.0, 0.0), focal_length=50.0))
    render = render_settings(Path("/World/Camera"), resolution=(960, 540), subdivision_level=0)
    return layer_text(
        [world, render],
        doc="Detail lighting: wavy tone boundaries from inputs:detail:strength/frequency on the "
            "st v coordinate. Generated by stages/generators/detail_band.py.",
        default_prim="World")


if __name__ == "__main__":
    write_layer("detail_band", build())
