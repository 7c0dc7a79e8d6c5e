"""Errors raise hdstylized.Error carrying the diagnostics (file, line, prim), never a crash."""

import pytest

import hdstylized


def test_malformed_stage_names_file_and_line(tmp_path):
    bad = tmp_path / "bad.usda"
    bad.write_text('#usda 1.0\n\ndef Xform "A"\n{\n    float x = (1, \n}\n')
    with pytest.raises(hdstylized.Error) as raised:
        hdstylized.Stage.open(str(bad))
    e = raised.value
    assert isinstance(e, Exception)
    assert e.file == str(bad) and e.line == 6 and e.prim == "/A"
    assert e.diagnostics and e.diagnostics[0].file == str(bad)
    assert e.diagnostics[0].severity == "error"
    assert str(bad) in str(e)


def test_missing_file(tmp_path):
    with pytest.raises(hdstylized.Error) as raised:
        hdstylized.Stage.open(str(tmp_path / "missing.usda"))
    assert "missing.usda" in str(raised.value)


def test_missing_reference_is_a_diagnostic_with_its_arc(tmp_path):
    stage = tmp_path / "refs.usda"
    stage.write_text('#usda 1.0\n\ndef Xform "A" (\n    references = @gone.usda@\n)\n{\n}\n')
    opened = hdstylized.Stage.open(str(stage))
    assert opened.prim("/A") is not None
    problems = opened.diagnostics
    assert problems and any("gone.usda" in d.message for d in problems)
    d = next(d for d in problems if "gone.usda" in d.message)
    assert d.file == str(stage) and d.line > 0
    assert d.strict_class == "unreadable-layer"
    with pytest.raises(hdstylized.Error) as raised:
        hdstylized.Stage.open(str(stage), strict=True)
    assert raised.value.file == str(stage)


def test_bad_arguments_are_python_errors(demo):
    with pytest.raises(ValueError):
        hdstylized.RenderSession(demo, resolution=(0, 10))
    with pytest.raises(ValueError):
        hdstylized.RenderSession(demo, default_lights="sometimes")
    with pytest.raises(hdstylized.Error) as raised:
        hdstylized.RenderSession(demo, quality="ultra")
    assert "ultra" in str(raised.value)
    session = hdstylized.RenderSession(demo, resolution=(32, 18))
    with pytest.raises(ValueError):
        session.render(1, aovs=["beauty"])
    with pytest.raises(hdstylized.Error):
        session.set_value("/Demo/Lights/Key", "inputs:nothing", 1.0)
    with pytest.raises(ValueError):
        session.set_value("/Demo/Lights/Key", "inputs:color", [1.0, 2.0])


def test_missing_camera_raises(demo):
    session = hdstylized.RenderSession(demo, resolution=(32, 18), camera="/Demo/Lights/Key")
    with pytest.raises(hdstylized.Error) as raised:
        session.render(1)
    assert "/Demo/Lights/Key" in str(raised.value)
