"""A `hdstylized serve` process and a headless Chromium (Debian's, through chromedriver and
Selenium) looking at its page: what the browser tests and the latency measurement share."""

import json
import os
import re
import shutil
import socket
import subprocess
import tempfile
import time

from selenium import webdriver
from selenium.webdriver.chrome.service import Service

HDS = os.environ.get("HDS_BIN", "build/bin/hdstylized")
ROOT = os.environ.get("HDS_SOURCE_DIR", os.getcwd())


class Server:
    """`hdstylized serve STAGE --port 0` in a temporary folder; the edits are saved there."""

    def __init__(self, stage, *extra):
        self.dir = tempfile.mkdtemp(prefix="hds-serve-")
        self.edits = os.path.join(self.dir, "edits.usda")
        self.proc = subprocess.Popen(
            [HDS, "serve", os.path.join(ROOT, stage), "--port", "0", "--edits", self.edits, *extra],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        match = re.search(r"http://[\d.]+:(\d+)/", line)
        if not match:
            self.proc.kill()
            raise RuntimeError("serve did not start: " + line + self.proc.stderr.read())
        self.port = int(match.group(1))
        self.url = f"http://127.0.0.1:{self.port}/"

    def raw_get(self, target):
        """The status code of a GET sent byte for byte (no browser or library normalizing it)."""
        with socket.create_connection(("127.0.0.1", self.port), timeout=10) as s:
            s.sendall(f"GET {target} HTTP/1.1\r\nHost: localhost\r\n\r\n".encode("latin-1"))
            reply = s.recv(4096).decode("latin-1")
        return int(reply.split(" ")[1]), reply

    def alive(self):
        return self.proc.poll() is None

    def stop(self):
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
        shutil.rmtree(self.dir, ignore_errors=True)


def browser():
    """Headless Chromium with a profile of its own; close_browser() removes it."""
    try:
        socket.getaddrinfo("localhost", None)
    except socket.gaierror as e:
        raise RuntimeError("'localhost' does not resolve (is /etc/hosts missing?): Selenium "
                           "and chromedriver connect to it by name") from e
    profile = tempfile.mkdtemp(prefix="hds-chromium-")
    options = webdriver.ChromeOptions()
    options.binary_location = "/usr/bin/chromium"
    for flag in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--window-size=1600,900",
                 "--user-data-dir=" + profile]:
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=options)
    driver.hds_profile = profile
    return driver


def close_browser(driver):
    driver.quit()
    shutil.rmtree(driver.hds_profile, ignore_errors=True)


def wait_for(driver, script, timeout=60.0, message=""):
    """Polls a JavaScript expression until it is truthy; returns its value."""
    end = time.time() + timeout
    while time.time() < end:
        value = driver.execute_script("return " + script)
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {script} {message}")


def frames(driver):
    return driver.execute_script("return window.hds.frames")


def wait_for_new_frame(driver, after, supersample=None, timeout=60.0):
    cond = f"window.hds.frames > {after}"
    if supersample:
        cond += f" && window.hds.lastFrame.supersample === {supersample}"
    return wait_for(driver, f"({cond}) && window.hds.lastFrame", timeout)


def wait_until_idle(driver, timeout=60.0):
    """The supersampled frame the server sends once nothing moves (the final image)."""
    return wait_for(driver, "window.hds.lastFrame && window.hds.lastFrame.supersample > 1 && "
                    "window.hds.sent.size === 0 && window.hds.lastFrame", timeout)


def pixels(driver):
    """The viewport's pixels as the page drew them: (width, height, bytes RGBA)."""
    data = driver.execute_script("""
        const c = document.getElementById('frame');
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let s = ''; for (let i = 0; i < d.length; i += 8192)
          s += String.fromCharCode.apply(null, d.subarray(i, i + 8192));
        return [c.width, c.height, btoa(s)];""")
    import base64
    return data[0], data[1], base64.b64decode(data[2])


def luminance(image, x0, y0, x1, y1):
    """Mean of R, G, B over the box [x0, x1) x [y0, y1) of `pixels()`."""
    w, _, data = image
    total, n = 0, 0
    for y in range(int(y0), int(y1)):
        row = data[(y * w + int(x0)) * 4:(y * w + int(x1)) * 4]
        total += sum(row) - sum(row[3::4])
        n += (int(x1) - int(x0)) * 3
    return total / n




def read_png(path):
    """An 8-bit RGB or RGBA PNG as (width, height, RGBA bytes): zlib and the five row filters
    of the PNG specification, enough for the files `hdstylized render` writes."""
    import struct
    import zlib
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and color in (2, 6), (depth, color)
            channels = 3 if color == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride = zlib.decompress(idat), width * channels
    out, prev = bytearray(), bytearray(stride)
    for y in range(height):
        kind, row = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = row[i - channels] if i >= channels else 0
            b = prev[i]
            c = prev[i - channels] if i >= channels else 0
            if kind == 1:
                row[i] = (row[i] + a) & 255
            elif kind == 2:
                row[i] = (row[i] + b) & 255
            elif kind == 3:
                row[i] = (row[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        for x in range(width):
            px = row[x * channels:(x + 1) * channels]
            out += px if channels == 4 else px + b"\xff"
        prev = row
    return width, height, bytes(out)
