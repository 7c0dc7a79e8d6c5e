"""A turntable of an asset under a lookdev light rig: one session, the asset turned by a live edit
per frame, so each frame re-syncs only the meshes' transforms and refines nothing."""

import pathlib

import hdstylized

asset = pathlib.Path("stages/demo.usda").resolve()
out = pathlib.Path("out/turntable")
out.mkdir(parents=True, exist_ok=True)
rig = out / "turntable.usda"
rig.write_text(f"""#usda 1.0
(
    upAxis = "Y"
    metersPerUnit = 1
)

def Xform "Turntable"
{{
    float xformOp:rotateY = 0
    uniform token[] xformOpOrder = ["xformOp:rotateY"]

    def Xform "Asset" (
        references = @{asset}@</Demo/Creature>
    )
    {{
    }}
}}

def Scope "Rig"
{{
    def DistantLight "Key"
    {{
        float inputs:intensity = 1
        float xformOp:rotateY = -40
        float xformOp:rotateX = -35
        uniform token[] xformOpOrder = ["xformOp:rotateY", "xformOp:rotateX"]
    }}

    def DistantLight "Fill"
    {{
        float inputs:intensity = 0.3
        color3f inputs:color = (0.75, 0.85, 1)
        float xformOp:rotateY = 50
        float xformOp:rotateX = -10
        uniform token[] xformOpOrder = ["xformOp:rotateY", "xformOp:rotateX"]
    }}

    def DistantLight "Rim"
    {{
        float inputs:intensity = 0.8
        float xformOp:rotateY = 165
        float xformOp:rotateX = -25
        uniform token[] xformOpOrder = ["xformOp:rotateY", "xformOp:rotateX"]
    }}
}}

def Camera "Camera"
{{
    float focalLength = 35
    double3 xformOp:translate = (0, 0.3, 7.5)
    uniform token[] xformOpOrder = ["xformOp:translate"]
}}
""")

stage = hdstylized.Stage.open(str(rig), strict=True)
session = hdstylized.RenderSession(stage, resolution=(480, 480), camera="/Camera", quality="lookdev")
frames = 24
for frame in range(frames):
    session.set_value("/Turntable", "xformOp:rotateY", 360.0 * frame / frames)
    session.render(out=str(out / f"turntable.{frame + 1:04d}.png"))
    assert session.stats()["refinedMeshes"] == [] or frame == 0
print(f"wrote {frames} frames to {out}/")
