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
from serve_fixture import Server, browser, wait_for, wait_until_idle  # noqa: E402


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
        driver.quit()
        server.stop()
    report = {}
    for kind, label in [("light", "light drag"), ("set", "material control"),
                        ("stroke", "brush stroke"), ("view", "orbit")]:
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
