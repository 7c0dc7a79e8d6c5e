#!/usr/bin/env python3
"""Writes stages/litsphere_lookdev.usda: the light-space Lit-Sphere (thesis chapter 6).

The demo creature (referenced from demo.usda, so it breathes as it does there) three times
side by side, each with a `StylizedLitSphere` material in one of the thesis' styles
(Fig. 6.19-6.22), under one DistantLight that sweeps across them over frames 1-48:

- Minimal (Fig. 6.20): black and white tones with hatching shading strokes. The whole
  creature takes it: the binding on the copy's root is `strongerThanDescendants`, so it
  wins over the horn and eye bindings inside the referenced asset.
- Illustrative (Fig. 6.21): layered diffuse and specular maps, the highlight moved, turned
  and stretched by the highlight transforms, a bright rim light. Only the skin (the `Geom`
  group's binding) changes; horns and eyes keep the asset's toon materials.
- Metallic (Fig. 6.22): a gold diffuse map and a specular map of long thin highlights,
  stretched further along the light frame, Phong specular, a darkening rim.

The maps live in stages/maps/ (painted by shading/litsphere_maps.cpp); asset paths are
relative to this layer.

    python3 stages/generators/litsphere_lookdev.py
"""

from usdatext import Asset, Path, Prim, TimeSamples, Token, camera, layer_text, \
    render_settings, write_layer

START, END = 1, 48
SPACING = 3.6
TURN = 25.0  # degrees each copy turns toward camera left
LOOKS = "/Lookdev/Looks"

STYLES = [
    {
        "name": "Minimal",
        "x": -SPACING,
        "bind": "all",
        "doc": "Fig. 6.20: black/white tones, hatching strokes along st.",
        "inputs": [
            ("asset", "inputs:diffuseMap", Asset("maps/litsphere_minimal.png")),
            ("token", "inputs:specularModel", Token("none")),
            ("token", "inputs:orientation", Token("light")),
            ("asset", "inputs:stroke:file", Asset("maps/stroke_hatch.png")),
            ("float", "inputs:stroke:strength", 0.8),
            ("float2", "inputs:stroke:tiling", (6.0, 6.0)),
            ("token", "inputs:stroke:primvar", Token("st")),
            # Ink (docs/lines.md): black outlines and lines where parts meet, pen-like.
            ("bool", "inputs:lines:outline", True),
            ("bool", "inputs:lines:object", True),
            ("bool", "inputs:lines:intersection", True),
            ("float", "inputs:lines:width", 3.0),
            ("float2[]", "inputs:lines:widthByDepth", [(8.0, 1.0), (16.0, 0.6)]),
        ],
    },
    {
        "name": "Illustrative",
        "x": 0.0,
        "bind": "skin",
        "doc": "Fig. 6.21: diffuse + specular layers, a moved/turned/stretched highlight, "
               "a rim light.",
        "inputs": [
            ("asset", "inputs:diffuseMap", Asset("maps/litsphere_illustrative.png")),
            ("asset", "inputs:specularMap", Asset("maps/litsphere_illustrative_specular.png")),
            ("token", "inputs:specularModel", Token("blinn")),
            ("token", "inputs:orientation", Token("light")),
            ("float2", "inputs:highlight:translate", (0.12, 0.08)),
            ("float", "inputs:highlight:rotate", 25.0),
            ("float2", "inputs:highlight:scale", (1.4, 0.7)),
            ("float", "inputs:rim:strength", 0.6),
            ("float", "inputs:rim:size", 35.0),
            ("bool", "inputs:lines:outline", True),
            ("float", "inputs:lines:width", 4.0),
            ("token", "inputs:lines:colorMode", Token("tone")),
            ("color3f", "inputs:lines:color", (0.3, 0.25, 0.3)),
        ],
    },
    {
        "name": "Metallic",
        "x": SPACING,
        "bind": "skin",
        "doc": "Fig. 6.22: gold, long thin highlights from the specular map, Phong.",
        "inputs": [
            ("asset", "inputs:diffuseMap", Asset("maps/litsphere_metallic.png")),
            ("asset", "inputs:specularMap", Asset("maps/litsphere_metallic_specular.png")),
            ("token", "inputs:specularModel", Token("phong")),
            ("token", "inputs:orientation", Token("light")),
            ("float2", "inputs:highlight:scale", (1.0, 0.45)),
            ("float", "inputs:rim:strength", -0.35),
            ("float", "inputs:rim:size", 40.0),
        ],
    },
]


def lit_sphere_material(style):
    name = style["name"]
    mat = Prim("Material", name)
    mat.comment(style["doc"])
    mat.attr("token", "outputs:surface", connect="%s/%s/LitSphere.outputs:surface" % (LOOKS, name))
    shader = mat.child(Prim("Shader", "LitSphere"))
    shader.attr("uniform token", "info:id", Token("StylizedLitSphere"))
    for type_name, attr_name, value in style["inputs"]:
        shader.attr(type_name, attr_name, value, digits=4)
    shader.attr("token", "outputs:surface")
    return mat


def creature_copy(style):
    """One referenced creature with the style's binding authored over the asset's."""
    name = style["name"]
    copy = Prim("Xform", name, meta=["prepend references = @demo.usda@</Demo/Creature>"])
    material = "%s/%s" % (LOOKS, name)
    if style["bind"] == "all":
        copy.rel("material:binding", material, meta={"bindMaterialAs":
                                                     Token("strongerThanDescendants")})
    else:
        geom = copy.child(Prim("", "Geom", spec="over"))
        geom.rel("material:binding", material)
    copy.attr("double3", "xformOp:translate", (style["x"], 0.0, 0.0))
    copy.attr("float", "xformOp:rotateY", TURN)  # three-quarter view, so the muzzle shows
    copy.attr("uniform token[]", "xformOpOrder", [Token("xformOp:translate"),
                                                  Token("xformOp:rotateY")])
    return copy


def build():
    root = Prim("Xform", "Lookdev")
    for style in STYLES:
        root.child(creature_copy(style))

    looks = root.child(Prim("Scope", "Looks"))
    for style in STYLES:
        looks.child(lit_sphere_material(style))

    key = root.child(Prim("DistantLight", "Key"))
    key.comment("The single light the lit spheres follow: it emits along local -Z, sweeping "
                "from\nthe upper left (rotateY -50) to the upper right (rotateY 50).")
    key.attr("float", "inputs:intensity", 1.0)
    key.attr("float", "xformOp:rotateY", samples=TimeSamples({START: -50.0, END: 50.0}))
    key.attr("float", "xformOp:rotateX", -30.0)
    key.attr("uniform token[]", "xformOpOrder", [Token("xformOp:rotateY"), Token("xformOp:rotateX")])

    root.child(camera("Camera", (0.0, 0.7, 12.5), (0.0, 0.25, 0.0), focal_length=40.0))
    render = render_settings(Path("/Lookdev/Camera"), resolution=(1600, 900), subdivision_level=2)
    return layer_text(
        [root, render],
        doc="Lit-Sphere lookdev: the demo creature in three StylizedLitSphere styles (minimal, "
            "illustrative, stylized metallic; thesis Fig. 6.19-6.22) under one moving light. "
            "Generated by stages/generators/litsphere_lookdev.py.",
        default_prim="Lookdev", start=START, end=END)


if __name__ == "__main__":
    write_layer("litsphere_lookdev", build())
