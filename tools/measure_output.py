#!/usr/bin/env python3
"""What image output costs (docs/performance.md, "Image output"), through `hdstylized render
--stats` on stages/demo.usda, run from the repository root:

  measure_output.py HDSTYLIZED png ROUNDS         zlib levels 0-9: write ms, size (frames 2-4)
  measure_output.py HDSTYLIZED exr ROUNDS [AOVS]  --exr-compression choices, likewise
  measure_output.py HDSTYLIZED seq ROUNDS         12 frames, --write-queue 0 and 2 alternating

Choices and modes are interleaved within each round (the machine is shared); medians.
"""
import json, os, statistics, subprocess, sys, tempfile
hds, what, rounds = sys.argv[1], sys.argv[2], int(sys.argv[3])
stage = "stages/demo.usda"
work = tempfile.mkdtemp(prefix="hds-write.")
env = dict(os.environ, MESA_SHADER_CACHE_DIR=os.path.join(work, "cache"))
def run(args, stats):
    subprocess.run([hds, "render", stage, "--stats", stats] + args, env=env, check=True,
                   stderr=subprocess.DEVNULL)
    return json.load(open(stats))
def med(x): return statistics.median(x)
print(f"load {os.getloadavg()}")
if what == "png" or what == "exr":
    variants = [str(l) for l in range(10)] if what == "png" else \
        ["none", "rle", "zips", "zip", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"]
    res = {v: ([], []) for v in variants}
    for r in range(rounds):
        for v in variants:
            out = os.path.join(work, f"f.#.{what}")
            flag = ["--png-compression", v] if what == "png" else ["--exr-compression", v]
            aov = [] if what == "png" else ["--aov", sys.argv[4] if len(sys.argv) > 4 else "color"]
            s = run(["--frames", "1-4", "-o", out, "--write-queue", "0"] + flag + aov,
                    os.path.join(work, "s.json"))
            res[v][0].extend(f["write"]["ms"] for f in s["frames"][1:])
            res[v][1].extend(os.path.getsize(os.path.join(work, f"f.{i}.{what}")) for i in (2, 3, 4))
    for v in variants:
        print(f"{v:6s} write {med(res[v][0]):7.1f} ms  size {med(res[v][1])/1024:8.1f} KiB")
elif what == "seq":
    rows = {"sync": [], "async": []}
    for r in range(rounds):
        for mode, q in (("sync", "0"), ("async", "2")) if r % 2 == 0 else (("async", "2"), ("sync", "0")):
            s = run(["--frames", "1-12", "-o", os.path.join(work, "f.#.png"), "--write-queue", q],
                    os.path.join(work, "s.json"))
            fr = s["frames"]
            render = sum(sum(f["ms"].values()) for f in fr)
            write = sum(f["write"]["ms"] for f in fr)
            over = sum(f["write"]["overlappedMs"] for f in fr)
            rows[mode].append((s["sequenceMs"], render, write, over))
            print(mode, f"seq {s['sequenceMs']:.0f} render {render:.0f} write {write:.0f} overlapped {over:.0f}", flush=True)
    for mode in rows:
        seq = med(r[0] for r in rows[mode]); ren = med(r[1] for r in rows[mode])
        wr = med(r[2] for r in rows[mode]); ov = med(r[3] for r in rows[mode])
        print(f"{mode:5s} per frame: sequence {seq/12:.1f} ms, render only {ren/12:.1f} ms, write {wr/12:.1f} ms, overlapped {ov/12:.1f} ms")
    nooutput = med(r[1] for r in rows["sync"]) / 12
    print(f"no-output time per frame (sync runs' render phases): {nooutput:.1f} ms")
    print(f"async sequence per frame / no output: {med(r[0] for r in rows['async'])/12/nooutput:.3f}")
    print(f"sync sequence per frame / no output: {med(r[0] for r in rows['sync'])/12/nooutput:.3f}")
    print(f"paired async/sync sequence: {med(a[0]/b[0] for a, b in zip(rows['async'], rows['sync'])):.3f}")
print(f"load {os.getloadavg()}")
