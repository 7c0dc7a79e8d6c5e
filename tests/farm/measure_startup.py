#!/usr/bin/env python3
"""Where a farm task's start-up goes (docs/performance.md, "Farm overhead"): runs
`hdstylized render` on a chunk of the demo REPEAT times with one shader cache (warm after the
first run, as for every task but a job's first) and prints the medians of `--stats`' startup
phases and of the first frame's CPU time beyond a later frame's, in CPU ms (the machine is
shared: CPU time is what the work costs, wall time what the load lets it have).

Usage: measure_startup.py HDSTYLIZED SOURCE_DIR [FRAMES [REPEAT]]   defaults: 1-8, 5
"""
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile


def main():
    hds, src = sys.argv[1], sys.argv[2]
    frames = sys.argv[3] if len(sys.argv) > 3 else "1-8"
    repeat = int(sys.argv[4]) if len(sys.argv) > 4 else 5
    stage = os.path.join(src, "stages", "demo.usda")
    with tempfile.TemporaryDirectory(prefix="hds-startup.") as work:
        env = dict(os.environ, MESA_SHADER_CACHE_DIR=os.path.join(work, "cache"))
        command = [hds, "render", stage, "--frames", frames, "-o",
                   os.path.join(work, "f.####.png"), "--stats", os.path.join(work, "s.json")]
        subprocess.run(command, env=env, check=True, stderr=subprocess.DEVNULL)  # fills the cache
        rows = []
        for _ in range(repeat):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            subprocess.run(command, env=env, check=True, stderr=subprocess.DEVNULL)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            with open(os.path.join(work, "s.json")) as f:
                stats = json.load(f)
            startup = stats["startup"]
            frame_cpu = [sum(fr["cpuMs"].values()) for fr in stats["frames"]]
            if len(frame_cpu) < 2:
                sys.exit("measure_startup.py: FRAMES must hold two frames or more")
            in_process = startup["loadCpuMs"] + sum(startup["cpuMs"].values()) + sum(frame_cpu)
            total = 1e3 * (after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
            row = {"load (before main)": startup["loadCpuMs"]}
            for phase in ("checks", "open", "outputChecks", "context", "populate"):  # run order
                row[phase] = startup["cpuMs"][phase]
            row["first frame beyond the second"] = frame_cpu[0] - frame_cpu[1]
            row["exit (after the last frame)"] = total - in_process
            row["whole process"] = total
            row["one later frame"] = frame_cpu[1]
            rows.append(row)
        help_cpu = []
        for _ in range(repeat):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            subprocess.run([hds, "--help"], check=True, stdout=subprocess.DEVNULL)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            help_cpu.append(1e3 * (after.ru_utime - before.ru_utime + after.ru_stime -
                                   before.ru_stime))
    print(f"render --frames {frames}, warm shader cache, medians of {repeat} (CPU ms); "
          f"load average {os.getloadavg()[0]:.1f}, {os.cpu_count()} CPUs")
    for key in rows[0]:
        print(f"  {key:32s} {statistics.median(r[key] for r in rows):7.0f}")
    print(f"  {'hdstylized --help (loading only)':32s} {statistics.median(help_cpu):7.0f}")


if __name__ == "__main__":
    main()
