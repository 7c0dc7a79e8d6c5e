"""Painting a patch from a script: a light patch on a mesh's shadow side at frame 21, written as
`hdstylized paint` writes it (a layer over the stage), then rendered from that layer."""

import pathlib

import hdstylized

out = pathlib.Path("out/patch")
out.mkdir(parents=True, exist_ok=True)
stage = hdstylized.Stage.open("stages/offsets_demo.usda")
patch = {
    "mesh": "/World/Keyed", "frame": 21, "brush": "boundary", "mode": "light",
    "target": "diffuse", "radius": 0.3, "bandWidth": 0.25,
    "centerline": {"object": [[0.55, -0.55, 0.65], [0.7, -0.35, 0.65]]},
}
offsets = hdstylized.paint(stage, [patch], out=str(out / "patch.usda"))
painted = offsets["/World/Keyed"]["primvars:stylized:diffuseOffset"][21.0]
print(f"{(painted != 0).sum()} of {painted.size} vertices offset, up to {painted.max():.3f}")

session = hdstylized.RenderSession(hdstylized.Stage.open(str(out / "patch.usda")),
                                   resolution=(480, 270))
session.render(21, out=str(out / "patch.0021.png"))
