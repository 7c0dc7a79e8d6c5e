"""Stage.open: the composed prim tree, attribute values as Python and numpy values."""

import numpy as np
import pytest

import hdstylized


def test_prims_paths_and_types(demo):
    prims = {p.path: p for p in demo.prims()}
    assert prims["/Demo"].type_name == "Xform"
    head = prims["/Demo/Creature/Geom/Head"]
    assert head.type_name == "Mesh" and head.name == "Head"
    assert head.is_a("Gprim") and not head.is_a("Camera")
    assert head.parent.path == "/Demo/Creature/Geom"
    assert [c.name for c in prims["/Demo/Lights"].children] == ["Key", "Rim"]
    assert prims["/Render/Settings"].type_name == "RenderSettings"
    assert demo.prim("/Demo/Nothing") is None
    assert demo.prim("/Demo/Camera").type_name == "Camera"


def test_stage_metadata(demo):
    assert demo.start_time_code == 1 and demo.end_time_code == 48
    assert demo.up_axis == "Y" and demo.meters_per_unit == 1
    assert demo.default_prim == "Demo"
    assert demo.layers[0].endswith("stages/demo.usda")
    assert demo.warnings == [] and demo.errors == []


def test_attribute_values(demo):
    head = demo.prim("/Demo/Creature/Geom/Head")
    points = head.attribute("points")
    assert points.type_name == "point3f[]" and points.is_time_varying
    assert points.time_samples[:3] == [1.0, 5.0, 9.0]
    p1 = points.get(1)
    assert p1.dtype == np.float32 and p1.shape == (1178, 3)
    assert np.allclose(p1[0], (0.5632, -0.6091, 0.5485))
    # Linear between samples, as the renderer resolves them.
    assert np.allclose(points.get(3), (points.get(1).astype(np.float64) + points.get(5)) / 2, atol=1e-6)
    counts = head.get("faceVertexCounts")
    assert counts.dtype == np.int32 and counts.ndim == 1 and set(counts.tolist()) == {4}
    assert head.get("subdivisionScheme") == "catmullClark"
    assert head.get("doubleSided") is False
    assert head.relationships() == {}
    assert demo.prim("/Demo/Creature/Geom").relationships() == {
        "material:binding": ["/Demo/Creature/Looks/Skin"]
    }


def test_scalars_tuples_and_time(demo):
    ear = demo.prim("/Demo/Creature/Geom/EarL")
    assert ear.get("xformOp:rotateZ", 5) == pytest.approx(4.547)
    assert ear.get("xformOp:rotateZ", 3) == pytest.approx(4.547 / 2)
    assert ear.get("xformOp:rotateZ") == 0  # the start time code
    translate = ear.get("xformOp:translate")
    assert translate.dtype == np.float64 and translate.tolist() == pytest.approx([0.86, 0.12, -0.12])
    assert ear.get("xformOpOrder") == ["xformOp:translate", "xformOp:rotateZ"]
    settings = demo.prim("/Render/Settings")
    resolution = settings.get("resolution")
    assert resolution.dtype == np.int32 and resolution.tolist() == [1280, 720]
    camera = demo.prim("/Demo/Camera")
    assert isinstance(camera.get("focalLength"), float) and camera.get("focalLength") == 35
    ramp = demo.prim("/Demo/Creature/Looks/Skin/Toon").get("inputs:diffuseRamp:colors")
    assert ramp.shape == (3, 3) and ramp.dtype == np.float32


def test_fallbacks_and_authored(demo):
    key = demo.prim("/Demo/Lights/Key")
    names = [a.name for a in key.attributes()]
    assert "inputs:intensity" in names and names == sorted(names)
    intensity = key.attribute("inputs:intensity")
    assert not intensity.is_fallback and intensity.file.endswith("demo.usda") and intensity.line > 0
    exposure = key.attribute("inputs:exposure")
    assert exposure is None or exposure.is_fallback
    assert key.attribute("no:such") is None
    assert key.get("no:such") is None


def test_prims_outlive_their_stage(root):
    head = hdstylized.Stage.open(str(root / "stages" / "demo.usda")).prim("/Demo/Creature/Geom/Head")
    import gc

    gc.collect()
    assert head.attribute("points").get(1).shape == (1178, 3)
