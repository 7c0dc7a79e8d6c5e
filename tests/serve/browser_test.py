"""Browser tests of `hdstylized serve`: Debian's Chromium, headless, driven through chromedriver
with real mouse input (WebDriver actions) on the page the server serves."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By

sys.path.insert(0, os.path.dirname(__file__))
from serve_fixture import (HDS, ROOT, Server, browser, close_browser, frames,  # noqa: E402
                           luminance, pixels, read_png, wait_for, wait_for_new_frame,
                           wait_until_idle)


def drag(driver, element, start, end, steps=12):
    """A real drag with the left button from `start` to `end`, in the element's pixels
    (WebDriver offsets are from its centre)."""
    w, h = element.size["width"], element.size["height"]
    chain = ActionChains(driver, duration=20)
    chain.move_to_element_with_offset(element, start[0] - w / 2, start[1] - h / 2).click_and_hold()
    for i in range(1, steps + 1):
        t = i / steps
        x = start[0] + (end[0] - start[0]) * t
        y = start[1] + (end[1] - start[1]) * t
        chain.move_to_element_with_offset(element, x - w / 2, y - h / 2)
    chain.release().perform()


class ServeTestCase(unittest.TestCase):
    stage = ""

    def setUp(self):
        self.server = Server(self.stage)
        self.driver = browser()
        self.driver.get(self.server.url)
        wait_until_idle(self.driver)
        self.overlay = self.driver.find_element(By.ID, "overlay")

    def tearDown(self):
        close_browser(self.driver)
        self.server.stop()

    def click(self, element_id):
        self.driver.find_element(By.ID, element_id).click()

    def mode(self, name):
        self.driver.find_element(By.CSS_SELECTOR, f"button[data-mode={name}]").click()


class DemoTest(ServeTestCase):
    stage = "stages/demo.usda"

    def test_page_shows_a_render_of_the_demo(self):
        w, h, data = pixels(self.driver)
        self.assertEqual((w, h), (960, 540))
        background = data[0:3]
        differing = sum(1 for i in range(0, len(data), 4 * 7) if data[i:i + 3] != background)
        self.assertGreater(differing / (len(data) / (4 * 7)), 0.05, "the frame is empty")
        self.assertIn("/Demo/Creature/Geom/Head", [p["path"] for p in self.driver.execute_script(
            "return window.hds.scene.prims")])
        self.driver.save_screenshot(os.path.join(tempfile.gettempdir(), "hds-serve-page.png"))
        shot = os.environ.get("HDS_SCREENSHOT")
        if shot:
            self.driver.save_screenshot(shot)

    def test_dragging_the_key_light_changes_the_image_and_relights(self):
        before = pixels(self.driver)
        self.mode("light")
        drag(self.driver, self.overlay, (480, 270), (150, 120))
        last = wait_until_idle(self.driver)
        self.assertTrue(pixels(self.driver)[2] != before[2], "the light drag changed nothing")
        relit = self.driver.execute_script("return window.hds.relitFrames")
        self.assertGreater(relit, 0, f"no light-drag frame took the relight path (last: {last})")

    def test_ramp_colour_shows_and_undo_restores_the_image_exactly(self):
        before = pixels(self.driver)
        self.driver.find_element(By.CSS_SELECTOR, "#prims li[data-path='/Demo/Creature/Geom/Head']").click()
        picker = wait_for(self.driver, "document.querySelector("
                          "\"input[type=color][data-input='inputs:diffuseRamp:colors']\")")
        n = frames(self.driver)
        # A colour picker's dialog is the browser's own; its value is set as the dialog would.
        self.driver.execute_script("arguments[0].value = '#ff0000';"
                                   "arguments[0].dispatchEvent(new Event('input'));"
                                   "arguments[0].dispatchEvent(new Event('change'));", picker)
        wait_for_new_frame(self.driver, n)
        wait_until_idle(self.driver)
        changed = pixels(self.driver)
        self.assertTrue(changed[2] != before[2], "the ramp colour did not show")
        n = frames(self.driver)
        self.click("undo")
        wait_for_new_frame(self.driver, n)
        wait_until_idle(self.driver)
        self.assertTrue(pixels(self.driver)[2] == before[2], "undo did not restore the image")

    def test_the_outline_checkbox_turns_the_ink_off_and_undo_brings_it_back(self):
        before = pixels(self.driver)
        self.driver.find_element(By.CSS_SELECTOR, "#prims li[data-path='/Demo/Creature/Geom/Head']").click()
        box = wait_for(self.driver, "document.querySelector("
                       "\"input[type=checkbox][data-input='inputs:lines:outline']\")")
        self.assertTrue(box.is_selected(), "the demo's skin is outlined")
        n = frames(self.driver)
        box.click()  # a real click on the checkbox
        wait_for_new_frame(self.driver, n)
        wait_until_idle(self.driver)
        plain = pixels(self.driver)
        # The outline lies over the white background: without it, more background pixels.
        background = before[2][0:3]
        count = lambda data: sum(1 for i in range(0, len(data), 4) if data[i:i + 3] == background)
        self.assertGreater(count(plain[2]), count(before[2]) + 500, "the outline is still drawn")
        n = frames(self.driver)
        self.click("undo")
        wait_for_new_frame(self.driver, n)
        wait_until_idle(self.driver)
        self.assertTrue(pixels(self.driver)[2] == before[2], "undo did not restore the ink")

    def test_a_width_curve_loses_its_points_and_undo_restores_them(self):
        before = pixels(self.driver)
        self.driver.find_element(By.CSS_SELECTOR, "#prims li[data-path='/Demo/Creature/Geom/Head']").click()
        fields = "document.querySelectorAll(\"input[type=number][data-input='inputs:lines:widthByLight']\")"
        wait_for(self.driver, fields + ".length === 4 || null")
        for remaining in (2, 0):  # two points of two numbers, one click each
            n = frames(self.driver)
            self.driver.find_element(
                By.CSS_SELECTOR, "button.shrink[data-input='inputs:lines:widthByLight']").click()
            wait_for_new_frame(self.driver, n)
            wait_for(self.driver, fields + f".length === {remaining} || null")
        wait_until_idle(self.driver)
        self.assertTrue(pixels(self.driver)[2] != before[2],
                        "without the light curve the outline keeps its width")
        for _ in range(2):
            n = frames(self.driver)
            self.click("undo")
            wait_for_new_frame(self.driver, n)
        wait_until_idle(self.driver)
        self.assertTrue(pixels(self.driver)[2] == before[2], "undo did not restore the curve")

    def test_malformed_messages_and_path_traversal_are_refused(self):
        replies = self.driver.execute_async_script("""
            const done = arguments[arguments.length - 1];
            const ws = new WebSocket(`ws://${location.host}/ws`);
            const replies = [];
            ws.onmessage = (e) => { if (typeof e.data === 'string') {
                const m = JSON.parse(e.data); if (m.type === 'error') replies.push(m.message); } };
            ws.onopen = () => {
              ws.send('not json');
              ws.send('{"type": "bogus"}');
              ws.send('['.repeat(5000) + ']'.repeat(5000));
              ws.send('{"type": "set", "prim": "/Nowhere", "attribute": "x", "value": {"numbers": [1]}}');
              ws.send('{"type": "view", "distance": -1}');
              ws.send('{"type": "time", "time": 1e9}');
              ws.send('{"type": "stroke", "stroke": {}, "radiusPixels": 0, "points": [[1, 1]]}');
              ws.send(new Uint8Array([1, 2, 3]));
              setTimeout(() => { ws.close(); done(replies); }, 3000);
            };""")
        self.assertEqual(len(replies), 8, replies)
        self.assertTrue(any("unknown message type 'bogus'" in r for r in replies), replies)
        self.assertTrue(any("nests deeper" in r for r in replies), replies)
        self.assertTrue(any("no prim </Nowhere>" in r for r in replies), replies)
        # Too large a message closes only that socket.
        closed = self.driver.execute_async_script("""
            const done = arguments[arguments.length - 1];
            const ws = new WebSocket(`ws://${location.host}/ws`);
            ws.onopen = () => ws.send('{"type":"hello","pad":"' + 'x'.repeat(1 << 20) + '"}');
            ws.onclose = (e) => done(e.code);""")
        self.assertIn(closed, (1006, 1009))
        for target in ["/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd", "/..%2fetc%2fpasswd",
                       "/page/..\\..\\x"]:
            status, _ = self.server.raw_get(target)
            self.assertEqual(status, 400, target)
        self.assertEqual(self.server.raw_get("/nothing.js")[0], 404)
        self.assertEqual(self.server.raw_get("/app.js")[0], 200)
        # The server still serves: the page's own socket gets frames.
        n = frames(self.driver)
        self.mode("orbit")
        drag(self.driver, self.overlay, (480, 270), (530, 270), steps=3)
        wait_for_new_frame(self.driver, n)
        self.assertTrue(self.server.alive())


class PaintTest(ServeTestCase):
    stage = "stages/offsets_demo.usda"

    def test_a_boundary_stroke_lights_a_patch_saved_and_rendered_the_same(self):
        # Through the stage's camera at its resolution, so `hdstylized render` sees the same.
        self.driver.find_element(By.CSS_SELECTOR, "#camera option[value='/World/Camera']").click()
        wait_for_new_frame(self.driver, 0)
        before = wait_until_idle(self.driver) and pixels(self.driver)
        # The dark side of /World/Posed, above its posed patch.
        box = (795, 165, 835, 235)
        self.mode("paint")
        self.driver.find_element(By.ID, "brushMode").send_keys("light")
        n = frames(self.driver)
        drag(self.driver, self.overlay, (805, 175), (825, 225))
        wait_for(self.driver, "window.hds.lastFrame.strokes === 1")
        wait_until_idle(self.driver)
        after = pixels(self.driver)
        self.assertGreater(luminance(after, *box), luminance(before, *box) + 5,
                           "no lit patch appeared where the stroke was drawn")
        errors = self.driver.execute_script("return window.hds.errors")
        self.assertEqual(errors, [])
        n = frames(self.driver)
        self.click("save")
        saved = wait_for(self.driver, "window.hds.saved")
        self.assertEqual(saved["look"], "")
        # The layer re-rendered by the CLI shows the patch too.
        out = os.path.join(self.server.dir, "render.png")
        subprocess.run([HDS, "render", saved["layer"], "-o", out, "--supersample", "2"], check=True,
                       capture_output=True)
        base = os.path.join(self.server.dir, "base.png")
        subprocess.run([HDS, "render", os.path.join(ROOT, self.stage), "-o", base,
                        "--supersample", "2"], check=True, capture_output=True)
        patch = _png_luminance(out, box) - _png_luminance(base, box)
        page_patch = luminance(after, *box) - luminance(before, *box)
        self.assertGreater(patch, 5)
        self.assertAlmostEqual(patch, page_patch, delta=max(3.0, 0.25 * page_patch))
        # `hdstylized paint` of the saved strokes writes the same bytes.
        again = os.path.join(self.server.dir, "again.usda")
        subprocess.run([HDS, "paint", saved["paintBase"], "--strokes", saved["strokes"], "--out",
                        again], check=True, capture_output=True)
        with open(saved["layer"], "rb") as a, open(again, "rb") as b:
            self.assertEqual(a.read(), b.read())


class ReloadTest(unittest.TestCase):
    """A stage edited on disk while the page is open (a pipeline round trip)."""

    def test_a_stage_changed_on_disk_is_reloaded(self):
        folder = tempfile.mkdtemp(prefix="hds-reload-")
        stage = os.path.join(folder, "offsets_demo.usda")
        with open(os.path.join(ROOT, "stages/offsets_demo.usda")) as f:
            text = f.read()
        with open(stage, "w") as f:
            f.write(text)
        server = Server(stage)
        driver = browser()
        try:
            driver.get(server.url)
            wait_until_idle(driver)
            before = pixels(driver)
            # The lit tone of the diffuse ramp changes on disk, written whole (as a DCC saves).
            lit = "(0.6038, 0.3424, 0.2633)"
            self.assertIn(lit, text)
            with open(stage + ".tmp", "w") as f:
                f.write(text.replace(lit, "(0.1, 0.5, 0.1)"))
            os.replace(stage + ".tmp", stage)
            wait_for(driver, "window.hds.reloads === 1", timeout=30)
            # The server sends the frames of the new stage after saying so.
            wait_for_new_frame(driver, frames(driver), supersample=2)
            after = pixels(driver)
            self.assertTrue(after[2] != before[2], "the reloaded stage did not show")
            self.assertEqual(driver.execute_script("return window.hds.errors"), [])
            # A stage that no longer parses keeps the last one and says so.
            with open(stage, "w") as f:
                f.write("#usda 1.0\ndef Xform \"Broken\" {\n")
            wait_for(driver, "window.hds.errors.length > 0", timeout=30)
            self.assertIn("does not open", driver.execute_script(
                "return window.hds.errors[0].message"))
            self.assertTrue(server.alive())
        finally:
            close_browser(driver)
            server.stop()
            shutil.rmtree(folder, ignore_errors=True)


def _png_luminance(path, box):
    """Mean RGB (0-255) of a box of an 8-bit PNG the CLI wrote."""
    return luminance(read_png(path), *box)


if __name__ == "__main__":
    unittest.main()
