"""The examples of docs/python.md run, and the page shows them as they are."""

import os
import pathlib
import subprocess
import sys

import pytest

import hdstylized

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"


@pytest.mark.parametrize("name", ["turntable.py", "material_qc.py", "paint_patch.py"])
def test_example_runs_and_is_documented(root, tmp_path, name):
    source = (EXAMPLES / name).read_text()
    assert f"```python\n{source.rstrip()}\n```" in (root / "docs" / "python.md").read_text()
    # From a scratch folder that sees the repository's stages, so out/ lands in tmp_path.
    (tmp_path / "stages").symlink_to(root / "stages")
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(hdstylized.__file__).parent))
    done = subprocess.run([sys.executable, str(EXAMPLES / name)], cwd=tmp_path, env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    assert any((tmp_path / "out").rglob("*.png")) or any((tmp_path / "out").rglob("*.exr"))
