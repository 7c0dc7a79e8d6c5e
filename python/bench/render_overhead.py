#!/usr/bin/env python3
"""The overhead of a Python-driven render over `hdstylized render` (docs/performance.md,
"Python module overhead").

Both sides render the same frames of the same stage to the same PNGs in a fresh process each
run: `hdstylized render STAGE --frames 1-N -o DIR/cli.####.png` against a `python3` process that
imports hdstylized, opens the stage, makes a RenderSession and calls render(frame, out=...) per
frame (the numpy color array comes back each frame too). Runs alternate CLI / Python; the medians
of wall and CPU (user + system of the child) are printed with their ratio.

usage: python3 python/bench/render_overhead.py [--runs 3] [--frames 48] [--stage stages/demo.usda]
       (from the repository root, with build/ built; PYTHONPATH is set to build/python)
"""

import argparse
import os
import pathlib
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]

PYTHON_LOOP = """
import sys, hdstylized
stage_path, frames, pattern = sys.argv[1], int(sys.argv[2]), sys.argv[3]
session = hdstylized.RenderSession(hdstylized.Stage.open(stage_path))
for frame in range(1, frames + 1):
    session.render(frame, out=pattern % frame, background=True)  # as the CLI: a writer thread
session.finish()
"""


def timed(command, env):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    subprocess.run(command, cwd=ROOT, env=env, check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--frames", type=int, default=48)
    parser.add_argument("--stage", default="stages/demo.usda")
    parser.add_argument("--build", default=str(ROOT / "build"))
    args = parser.parse_args()
    build = pathlib.Path(args.build).resolve()
    env = dict(os.environ, PYTHONPATH=str(build / "python"))
    results = {"cli": [], "python": []}
    with tempfile.TemporaryDirectory() as out:
        cli = [str(build / "bin" / "hdstylized"), "render", args.stage, "--frames",
               f"1-{args.frames}", "-o", f"{out}/cli.####.png"]
        py = ["/usr/bin/python3", "-c", PYTHON_LOOP, args.stage, str(args.frames),
              f"{out}/py.%04d.png"]
        for run in range(args.runs):
            for side, command in (("cli", cli), ("python", py)):
                wall, cpu = timed(command, env)
                results[side].append((wall, cpu))
                print(f"run {run + 1} {side:6s}: wall {wall:7.2f} s, cpu {cpu:7.2f} s", flush=True)
        same = all((pathlib.Path(out) / f"cli.{f:04d}.png").read_bytes() ==
                   (pathlib.Path(out) / f"py.{f:04d}.png").read_bytes()
                   for f in range(1, args.frames + 1))
    medians = {side: [statistics.median(r[i] for r in runs) for i in (0, 1)]
               for side, runs in results.items()}
    for i, what in enumerate(("wall", "cpu")):
        c, p = medians["cli"][i], medians["python"][i]
        pairs = [py[i] / cl[i] for cl, py in zip(results["cli"], results["python"])]
        print(f"median {what}: cli {c:.2f} s, python {p:.2f} s, python/cli {p / c:.3f} "
              f"(per run: {', '.join(f'{r:.3f}' for r in pairs)})")
    print("PNGs byte-identical:", same)
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
