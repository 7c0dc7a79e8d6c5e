"""Shared fixtures: the repository root, the hdstylized binary beside the module, and a way to
run it (the tests compare the module with what the command writes)."""

import os
import pathlib
import subprocess

import pytest

import hdstylized

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cli():
    """Runs `hdstylized ARGS...` from the repository root; fails the test on a non-zero exit."""
    binary = pathlib.Path(os.environ.get("HDS_BINARY_DIR", ROOT / "build")) / "bin" / "hdstylized"
    assert binary.exists(), f"{binary} is not built"

    def run(*args):
        done = subprocess.run([str(binary), *map(str, args)], cwd=ROOT, capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        return done

    return run


@pytest.fixture(scope="session")
def demo():
    return hdstylized.Stage.open(str(ROOT / "stages" / "demo.usda"))
