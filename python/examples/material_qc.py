"""QC: every material of a stage rendered on a sphere, one EXR each; fails on anything a pipeline
cannot accept (strict) and on a sphere that does not show. usage: material_qc.py [STAGE]"""

import pathlib
import sys

import numpy as np

import hdstylized

source = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "stages/demo.usda").resolve()
out = pathlib.Path("out/qc")
out.mkdir(parents=True, exist_ok=True)
materials = [p.path for p in hdstylized.Stage.open(str(source), strict=True).prims()
             if p.type_name == "Material"]

# One sphere per material, each referencing the material from the source stage; all hidden.
balls = "".join(f"""
def Sphere "Ball{i}" (
    prepend apiSchemas = ["MaterialBindingAPI"]
)
{{
    token visibility = "invisible"
    rel material:binding = </Looks/M{i}>
}}
""" for i in range(len(materials)))
looks = "".join(f"""
    def Material "M{i}" (
        references = @{source}@<{path}>
    )
    {{
    }}
""" for i, path in enumerate(materials))
qc = out / "qc.usda"
qc.write_text(f"""#usda 1.0
{balls}
def Scope "Looks"
{{{looks}}}

def DistantLight "Key"
{{
    float xformOp:rotateY = -35
    float xformOp:rotateX = -30
    uniform token[] xformOpOrder = ["xformOp:rotateY", "xformOp:rotateX"]
}}

def Camera "Camera"
{{
    double3 xformOp:translate = (0, 0, 7)
    uniform token[] xformOpOrder = ["xformOp:translate"]
}}
""")

session = hdstylized.RenderSession(hdstylized.Stage.open(str(qc), strict=True),
                                   resolution=(256, 256), camera="/Camera", strict=True)
failed = []
for i, material in enumerate(materials):
    if i > 0:
        session.set_value(f"/Ball{i - 1}", "visibility", "invisible")
    session.set_value(f"/Ball{i}", "visibility", "inherited")
    name = material.strip("/").replace("/", "_")
    frame = session.render(aovs=["color", "id"], out=str(out / f"{name}.exr"))
    coverage = np.count_nonzero(frame["id"]) / frame["id"].size
    ok = coverage > 0.2 and np.isfinite(frame["color"]).all()
    print(f"{material}: {'ok' if ok else 'FAILED'} (sphere covers {coverage:.0%})")
    if not ok:
        failed.append(material)
sys.exit(1 if failed else 0)
