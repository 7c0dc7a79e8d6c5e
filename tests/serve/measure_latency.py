"""Latency of `hdstylized serve` from an input event in the browser to the frame that shows it,
drawn (decoded into the canvas): the page times each message it sends and the first
interactive frame whose `seq` covers it (window.hds.latencies). Real drags in headless Chromium.

usage: measure_latency.py [--rounds N] [--json OUT]   (from the repository root, after a build)
"""

import argparse
import json
import os
import statistics
import sys
import time

from selenium.webdriver.common.by import By

sys.path.insert(0, os.path.dirname(__file__))
from browser_test import drag  # noqa: E402
from serve_fixture import (ROOT, Server, browser, close_browser, wait_for,  # noqa: E402
                           wait_until_idle)


def dense_sphere_stage(folder, n=71):
    """A stage with one sphere of 6·n² ≈ 30k vertices (n = 71), no subdivision, a toon ramp,
    a distant light and a camera: the brush-stroke case of issue 19."""
    sys.path.insert(0, os.path.join(ROOT, "stages", "generators"))
    import shapes
    from usdatext import Path, Prim, Token, camera, connect_surface, layer_text, render_settings
    from usdatext import toon_material
    cage = shapes.cube_sphere(n)
    world = Prim("Xform", "World")
    mesh = world.child(Prim("Mesh", "Dense"))
    mesh.attr("uniform token", "subdivisionScheme", Token("none"))
    mesh.attr("int[]", "faceVertexCounts", cage.counts, per_line=32)
    mesh.attr("int[]", "faceVertexIndices", cage.indices, per_line=32)
    mesh.attr("point3f[]", "points", cage.points, digits=5, per_line=8)
    mesh.rel("material:binding", "/World/Looks/Toon")
    looks = world.child(Prim("Scope", "Looks"))
    mat = toon_material("Toon", [(0.2, 0.16, 0.3), (0.8, 0.62, 0.55)], [-1.0, 0.0])
    looks.child(connect_surface(mat, "/World/Looks/Toon"))
    key = world.child(Prim("DistantLight", "Key"))
    key.attr("float", "xformOp:rotateY", 60.0)
    key.attr("uniform token[]", "xformOpOrder", [Token("xformOp:rotateY")])
    world.child(camera("Camera", (0.0, 0.0, 4.0), (0.0, 0.0, 0.0), focal_length=50.0))
    text = layer_text([world, render_settings(Path("/World/Camera"), resolution=(960, 540),
                                              subdivision_level=0)],
                      doc="30k-vertex sphere for serve's stroke latency", default_prim="World")
    path = os.path.join(folder, "dense_sphere.usda")
    with open(path, "w") as f:
        f.write(text)
    return path, len(cage.points)


def percentile(values, p):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(p / 100 * (len(ordered) - 1))))]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--rounds", type=int, default=10)
    parser.add_argument("--json")
    args = parser.parse_args()
    server = Server("stages/demo.usda")
    driver = browser()
    try:
        driver.get(server.url)
        wait_until_idle(driver)
        overlay = driver.find_element(By.ID, "overlay")
        mode = lambda name: driver.find_element(By.CSS_SELECTOR, f"button[data-mode={name}]").click()
        driver.find_element(By.CSS_SELECTOR, "#prims li[data-path='/Demo/Creature/Geom/Head']").click()
        picker = wait_for(driver, "document.querySelector("
                          "\"input[type=color][data-input='inputs:diffuseRamp:colors']\")")
        for r in range(args.rounds):
            mode("orbit")
            drag(driver, overlay, (480, 270), (480 + 40 * (1 if r % 2 else -1), 270), steps=4)
            wait_until_idle(driver)
            mode("light")
            drag(driver, overlay, (300 + 20 * r, 200), (320 + 20 * r, 180), steps=4)
            wait_until_idle(driver)
            driver.execute_script("arguments[0].value = arguments[1];"
                                  "arguments[0].dispatchEvent(new Event('input'));"
                                  "arguments[0].dispatchEvent(new Event('change'));",
                                  picker, "#%02x8040" % (80 + 10 * r))
            wait_until_idle(driver)
            mode("paint")
            drag(driver, overlay, (450, 300 + 3 * r), (500, 310 + 3 * r), steps=4)
            wait_for(driver, f"window.hds.lastFrame.strokes === {r + 1}")
            wait_until_idle(driver)
        latencies = driver.execute_script("return window.hds.latencies")
        render_ms = driver.execute_script("return window.hds.renderMs")
    finally:
        close_browser(driver)
        server.stop()
    # Strokes on the 30k-vertex sphere (the demo's head has 1,178 cage vertices).
    import tempfile
    stage, vertices = dense_sphere_stage(tempfile.mkdtemp(prefix="hds-dense-"))
    server = Server(stage)
    driver = browser()
    try:
        driver.get(server.url)
        wait_until_idle(driver, timeout=120)
        overlay = driver.find_element(By.ID, "overlay")
        driver.find_element(By.CSS_SELECTOR, "button[data-mode=paint]").click()
        for r in range(args.rounds):
            drag(driver, overlay, (420, 200 + 10 * r), (520, 230 + 10 * r), steps=4)
            wait_for(driver, f"window.hds.lastFrame.strokes === {r + 1}", timeout=60)
            wait_until_idle(driver)
        dense = driver.execute_script("return window.hds")
        latencies["stroke30k"] = dense["latencies"].get("stroke", [])
        render_ms["stroke30k"] = dense["renderMs"].get("stroke", [0])
        print(f"(the dense sphere has {vertices} vertices; errors: {dense['errors']})")
    finally:
        close_browser(driver)
        server.stop()
    report = {}
    for kind, label in [("light", "light drag"), ("set", "material control"),
                        ("stroke", "brush stroke"), ("stroke30k", "stroke, 30k verts"),
                        ("view", "orbit")]:
        values = latencies.get(kind, [])
        if values:
            render = render_ms.get(kind, [0])
            report[label] = {"n": len(values), "median_ms": statistics.median(values),
                             "p95_ms": percentile(values, 95),
                             "render_median_ms": statistics.median(render)}
            print(f"{label:18s} n={len(values):3d} median {statistics.median(values):7.1f} ms"
                  f"  p95 {percentile(values, 95):7.1f} ms  (server render median"
                  f" {statistics.median(render):6.1f} ms)")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)


if __name__ == "__main__":
    main()
