"""paint(): the stroke example painted from dicts writes `hdstylized paint`'s layer byte for byte
and returns the offsets per mesh as numpy arrays."""

import json

import numpy as np
import pytest

import hdstylized

STAGE = "stages/offsets_demo.usda"
STROKES = "stages/strokes/offsets_demo_strokes.json"


@pytest.fixture(scope="module")
def offsets_demo(root):
    return hdstylized.Stage.open(str(root / STAGE))


@pytest.fixture(scope="module")
def stroke_dicts(root):
    return json.loads((root / STROKES).read_text())["strokes"]


@pytest.mark.parametrize("extension", ["usda", "usdc"])
def test_layer_matches_the_cli_byte_for_byte(offsets_demo, stroke_dicts, cli, tmp_path, extension):
    cli("paint", STAGE, "--strokes", STROKES, "--out", tmp_path / f"cli.{extension}")
    hdstylized.paint(offsets_demo, stroke_dicts, out=str(tmp_path / f"py.{extension}"))
    assert (tmp_path / f"py.{extension}").read_bytes() == (tmp_path / f"cli.{extension}").read_bytes()


def test_offsets_per_mesh_as_numpy(offsets_demo, stroke_dicts, tmp_path):
    offsets = hdstylized.paint(offsets_demo, stroke_dicts, out=str(tmp_path / "painted.usda"))
    assert set(offsets) == {"/World/Keyed", "/World/Posed"}
    keyed = offsets["/World/Keyed"]["primvars:stylized:diffuseOffset"]
    vertices = offsets_demo.prim("/World/Keyed").get("points").shape[0]
    assert 21.0 in keyed
    assert keyed[21.0].dtype == np.float32 and keyed[21.0].shape == (vertices,)
    assert np.count_nonzero(keyed[21.0]) > 0
    posed = offsets["/World/Posed"]
    assert {"primvars:stylized:diffuseOffset", "primvars:stylized:specularOffset"} <= set(posed)
    # What was returned is what the layer holds.
    painted = hdstylized.Stage.open(str(tmp_path / "painted.usda"))
    attribute = painted.prim("/World/Keyed").attribute("primvars:stylized:diffuseOffset")
    assert np.array_equal(attribute.get(21), keyed[21.0])
    assert attribute.interpolation == "vertex"


def test_a_stroke_file_path_paints_the_same(offsets_demo, stroke_dicts, root):
    from_file = hdstylized.paint(offsets_demo, str(root / STROKES))
    from_dicts = hdstylized.paint(offsets_demo, stroke_dicts)
    for mesh, primvars in from_dicts.items():
        for primvar, samples in primvars.items():
            for time, values in samples.items():
                assert np.array_equal(from_file[mesh][primvar][time], values)


def test_bad_strokes_raise_and_write_nothing(offsets_demo, stroke_dicts, tmp_path):
    out = tmp_path / "never.usda"
    with pytest.raises(hdstylized.Error) as raised:
        hdstylized.paint(offsets_demo, [dict(stroke_dicts[0], mesh="/World")], out=str(out))
    assert "stroke 0" in str(raised.value) and "/World" in str(raised.value)
    with pytest.raises(hdstylized.Error) as raised:
        hdstylized.paint(offsets_demo, [dict(stroke_dicts[0], radius="wide")], out=str(out))
    assert "radius" in str(raised.value) and raised.value.diagnostics
    with pytest.raises(hdstylized.Error):  # the input is never rewritten
        hdstylized.paint(offsets_demo, stroke_dicts, out=offsets_demo.layers[0])
    with pytest.raises(ValueError):
        hdstylized.paint(offsets_demo, stroke_dicts, out=str(tmp_path / "offsets.txt"))
    assert not out.exists()
