"""RenderSession: frames as numpy arrays, the same pixels and files as `hdstylized render`, the
same change tracking (a light-only frame relights), the GIL released while rendering."""

import threading
import time

import numpy as np
import pytest

import hdstylized

RES = (160, 90)


def read_exr(path):
    import OpenImageIO as oiio

    image = oiio.ImageInput.open(str(path))
    assert image, oiio.geterror()
    spec = image.spec()
    pixels = image.read_image(format=oiio.FLOAT)
    image.close()
    return list(spec.channelnames), np.asarray(pixels, dtype=np.float32)


def test_shapes_and_dtypes(demo):
    session = hdstylized.RenderSession(demo, resolution=RES)
    frame = session.render(1, aovs=["color", "depth", "normal", "position", "id"])
    w, h = RES
    assert frame["color"].shape == (h, w, 4) and frame["color"].dtype == np.float32
    assert frame["depth"].shape == (h, w, 1) and frame["depth"].dtype == np.float32
    assert frame["normal"].shape == (h, w, 3) and frame["position"].shape == (h, w, 3)
    assert frame["id"].shape == (h, w, 1) and frame["id"].dtype == np.uint32
    ids = set(np.unique(frame["id"]).tolist()) - {0}
    assert ids and all(1 <= i <= len(session.prim_paths) for i in ids)
    assert "/Demo/Creature/Geom/Head" in [session.prim_paths[i - 1] for i in ids]
    assert np.isfinite(frame["color"]).all() and frame["color"][..., 3].max() == 1.0
    assert session.render(1).keys() == {"color"}


def test_the_lines_aov_holds_the_demo_ink(demo):
    # The demo draws outlines (1), and object (4) and intersection (5) lines (docs/lines.md).
    # 480x270: the 5 px lines (at 1080 lines) are over a pixel wide.
    session = hdstylized.RenderSession(demo, resolution=(480, 270))
    lines = session.render(1, aovs=["lines"])["lines"]
    assert lines.shape == (270, 480, 2) and lines.dtype == np.float32
    coverage, types = lines[..., 0], lines[..., 1]
    assert coverage.min() == 0.0 and coverage.max() == 1.0
    assert {1.0, 4.0, 5.0} <= set(np.unique(types[coverage > 0]).tolist())
    assert (types[coverage == 0] == 0).all()


def test_pixels_match_the_cli_exr(demo, cli, tmp_path):
    exr = tmp_path / "cli.0001.exr"
    cli("render", "stages/demo.usda", "--frames", "1", "--res", "x".join(map(str, RES)),
        "-o", tmp_path / "cli.####.exr", "--aov", "color,depth")
    channels, pixels = read_exr(exr)
    frame = hdstylized.RenderSession(demo, resolution=RES).render(1, aovs=["color", "depth"])
    for name, aov, index in [("R", "color", 0), ("G", "color", 1), ("B", "color", 2),
                             ("A", "color", 3), ("Z", "depth", 0)]:
        assert np.array_equal(pixels[..., channels.index(name)], frame[aov][..., index]), name


def test_written_files_match_the_cli(demo, cli, tmp_path):
    cli("render", "stages/demo.usda", "--frames", "5", "--res", "x".join(map(str, RES)),
        "-o", tmp_path / "cli.####.png")
    session = hdstylized.RenderSession(demo, resolution=RES)
    session.render(5, out=str(tmp_path / "py.png"))
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.0005.png").read_bytes()
    with pytest.raises(ValueError):
        session.render(5, aovs=["depth"], out=str(tmp_path / "py.png"))
    with pytest.raises(hdstylized.Error) as raised:  # checked before rendering, as `render -o`
        session.render(5, out=str(tmp_path / "missing" / "x.png"))
    assert "missing" in str(raised.value)


def test_background_writes_are_the_cli_files(demo, cli, tmp_path):
    cli("render", "stages/demo.usda", "--frames", "5-6", "--res", "x".join(map(str, RES)),
        "-o", tmp_path / "cli.####.png")
    session = hdstylized.RenderSession(demo, resolution=RES)
    for frame in (5, 6):
        session.render(frame, out=str(tmp_path / f"bg.{frame}.png"), background=True)
    session.finish()
    for frame in (5, 6):
        assert (tmp_path / f"bg.{frame}.png").read_bytes() == \
            (tmp_path / f"cli.000{frame}.png").read_bytes()
    # The output is checked before rendering, as for render(out=) (the writer thread's own
    # failures, named by frame, are the CLI's: tests/cli/async_output_test.cpp).
    (tmp_path / "taken.png").mkdir()
    with pytest.raises(hdstylized.Error) as raised:
        session.render(7, out=str(tmp_path / "taken.png"), background=True)
    assert "taken.png" in str(raised.value)
    session.finish()


def test_quality_preset_matches_the_cli(demo, cli, tmp_path):
    cli("render", "stages/demo.usda", "--frames", "1", "--res", "64x36", "--quality", "preview",
        "-o", tmp_path / "q.####.exr")
    channels, pixels = read_exr(tmp_path / "q.0001.exr")
    frame = hdstylized.RenderSession(demo, resolution=(64, 36), quality="preview").render(1)
    assert np.array_equal(pixels[..., channels.index("R")], frame["color"][..., 0])


def test_light_only_sequence_relights(root):
    stage = hdstylized.Stage.open(str(root / "stages" / "demo_lighting.usda"))
    session = hdstylized.RenderSession(stage, resolution=RES)
    assert session.stats() is None
    first = session.render(1)
    s1 = session.stats()
    assert not s1["relit"] and "relight" not in s1["passes"] and s1["refinedMeshes"]
    relit = session.render(2)
    s2 = session.stats()
    assert s2["relit"] and "relight" in s2["passes"]
    assert s2["refinedMeshes"] == [] and s2["evaluatedMeshes"] == [] and s2["frame"] == 2
    assert s2["syncedPrims"] == ["/Demo/Lights/Key"]
    assert not np.array_equal(first["color"], relit["color"])
    # The relit pixels are the drawn frame's.
    drawn = hdstylized.RenderSession(stage, resolution=RES, relight=False)
    drawn.render(1)
    assert np.array_equal(drawn.render(2)["color"], relit["color"])
    assert not drawn.stats()["relit"]


def test_live_edit_syncs_only_the_edited_prim(demo):
    session = hdstylized.RenderSession(demo, resolution=RES)
    before = session.render(1)["color"]
    session.set_value("/Demo/Lights/Key", "inputs:intensity", 0.25)
    after = session.render(1)["color"]
    assert session.stats()["syncedPrims"] == ["/Demo/Lights/Key"]
    assert after[..., :3].sum() < before[..., :3].sum()


def test_the_gil_is_released_while_rendering(demo):
    session = hdstylized.RenderSession(demo, resolution=(1280, 720), supersample=2)
    session.render(1)  # compiles the programs: the timed frames only draw
    ticks, stop = [], threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.0005)

    thread = threading.Thread(target=count)
    thread.start()
    calls = []
    try:
        for frame in (5, 9, 13):
            start = time.monotonic()
            session.render(frame)
            calls.append((start, time.monotonic()))
    finally:
        stop.set()
        thread.join()
    assert sum(end - start for start, end in calls) > 0.05, "the frames are too quick to tell"
    # Ticks in the middle of a frame: the other thread ran while render() was in C++ (holding
    # the GIL, it would get none there).
    middle = [t for t in ticks for start, end in calls
              if start + 0.25 * (end - start) < t < start + 0.75 * (end - start)]
    assert len(middle) >= 5


def test_sessions_render_from_any_thread(demo):
    first = hdstylized.RenderSession(demo, resolution=(64, 36))
    expected = first.render(3)["color"]
    results = {}

    def work():
        results["other"] = hdstylized.RenderSession(demo, resolution=(64, 36)).render(3)["color"]
        results["first"] = first.render(3)["color"]

    thread = threading.Thread(target=work)
    thread.start()
    thread.join()
    assert np.array_equal(results["other"], expected) and np.array_equal(results["first"], expected)
    assert np.array_equal(first.render(3)["color"], expected)
