"""Headless Chromium for the tests, driven over the DevTools protocol on a pipe (standard library only).

``--remote-debugging-pipe`` makes Chromium read commands from its file descriptor 3 and write replies to
4, each a JSON message ended by a NUL byte.  :class:`Browser` starts it with those two pipes, attaches to
its page and offers what the tests need: go to a URL, evaluate JavaScript, press keys, drag the mouse and
take a screenshot of a rectangle of the page.
"""

import base64
import io
import json
import os
import select
import shutil
import subprocess
import tempfile
import time

import numpy as np

CHROMIUM = "chromium"
#: Software WebGL2 (SwiftShader through ANGLE) as root in a container, and no network of its own.
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--enable-unsafe-swiftshader",
    "--use-angle=swiftshader",
    "--disable-gpu-sandbox",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--remote-debugging-pipe",
]
KEYS = {  # key: (code, Windows virtual key code) for Input.dispatchKeyEvent
    "ArrowRight": ("ArrowRight", 39),
    "ArrowLeft": ("ArrowLeft", 37),
    "PageDown": ("PageDown", 34),
    "PageUp": ("PageUp", 33),
    " ": ("Space", 32),
}


class BrowserError(RuntimeError):
    pass


def chromium_path():
    return shutil.which(CHROMIUM)


class Browser:
    """One headless Chromium with one page, ``size`` (W, H) CSS pixels; ``flags`` added to :data:`FLAGS`."""

    def __init__(self, size=(1000, 760), flags=(), timeout=20.0):
        self.timeout = timeout
        self.profile = tempfile.mkdtemp(prefix="rotation-viewer-chromium-")
        to_browser, self._to_browser = os.pipe()
        self._from_browser, from_browser = os.pipe()

        def pipes_at_3_and_4():  # in the child, before exec: its fds 3 (commands) and 4 (replies)
            os.dup2(to_browser, 3)
            os.dup2(from_browser, 4)

        command = [chromium_path() or CHROMIUM, *FLAGS, *flags, f"--user-data-dir={self.profile}"]
        command += [f"--window-size={size[0]},{size[1]}", "about:blank"]
        self.process = subprocess.Popen(
            command,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            preexec_fn=pipes_at_3_and_4,
            pass_fds=(3, 4),
        )
        os.close(to_browser)
        os.close(from_browser)
        self._buffer = b""
        self._next_id = 0
        self.session = None
        try:
            pages = [t for t in self.send("Target.getTargets")["targetInfos"] if t["type"] == "page"]
            target = pages[0]["targetId"] if pages else self.send("Target.createTarget", url="about:blank")["targetId"]
            self.session = self.send("Target.attachToTarget", targetId=target, flatten=True)["sessionId"]
            self.send("Page.enable")
            # the page's viewport is exactly ``size`` CSS pixels, one device pixel each (screenshots 1:1)
            width, height = size
            self.send(
                "Emulation.setDeviceMetricsOverride", width=width, height=height, deviceScaleFactor=1, mobile=False
            )
            self.send("Emulation.setTouchEmulationEnabled", enabled=True, maxTouchPoints=2)  # a tablet's fingers too
            self.send("Runtime.enable")
        except BaseException:
            self.close()
            raise

    # -- the protocol ------------------------------------------------------------------

    def send(self, method, **params):
        """Call ``method`` (on the page once attached) and return its result; BrowserError on its error."""
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params}
        if self.session and not method.startswith("Target."):
            message["sessionId"] = self.session
        os.write(self._to_browser, json.dumps(message).encode("utf-8") + b"\0")
        while True:
            reply = self._read()
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise BrowserError(f"{method}: {reply['error']}")
                return reply.get("result", {})

    def _read(self):
        deadline = time.monotonic() + self.timeout
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self._from_browser], [], [], left)[0]:
                raise BrowserError(f"Chromium did not answer within {self.timeout:g} s")
            chunk = os.read(self._from_browser, 1 << 20)
            if not chunk:
                raise BrowserError(f"Chromium closed its pipe (exit code {self.process.poll()})")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    # -- what the tests do ---------------------------------------------------------------

    def evaluate(self, expression):
        """The value of a JavaScript expression in the page (a promise is awaited)."""
        result = self.send("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in result:
            raise BrowserError(f"{expression}: {result['exceptionDetails'].get('text')}")
        return result["result"].get("value")

    def wait_for(self, expression, timeout=10.0):
        """Evaluate ``expression`` until it is truthy; its value (BrowserError after ``timeout`` s)."""
        deadline = time.monotonic() + timeout
        while True:
            value = self.evaluate(expression)
            if value:
                return value
            if time.monotonic() > deadline:
                raise BrowserError(f"still false after {timeout:g} s: {expression}")
            time.sleep(0.02)

    def goto(self, url):
        self.send("Page.navigate", url=url)

    def key(self, key):
        code, virtual = KEYS[key]
        for kind in ("keyDown", "keyUp"):
            extra = {"text": key} if kind == "keyDown" and len(key) == 1 else {}
            self.send("Input.dispatchKeyEvent", type=kind, key=key, code=code, windowsVirtualKeyCode=virtual, **extra)

    def drag(self, start, end, steps=10):
        """A left-button drag from ``start`` to ``end`` (CSS pixels), in ``steps`` moves."""
        (x0, y0), (x1, y1) = start, end
        self.send("Input.dispatchMouseEvent", type="mousePressed", x=x0, y=y0, button="left", buttons=1, clickCount=1)
        for k in range(1, steps + 1):
            x, y = x0 + (x1 - x0) * k / steps, y0 + (y1 - y0) * k / steps
            self.send("Input.dispatchMouseEvent", type="mouseMoved", x=x, y=y, button="left", buttons=1)
        self.send("Input.dispatchMouseEvent", type="mouseReleased", x=x1, y=y1, button="left", buttons=0, clickCount=1)

    def touch_drag(self, starts, move, steps=5):
        """Fingers put down at ``starts`` [(x, y), ...], moved together by ``move`` (dx, dy), lifted."""

        def points(k):
            return [
                {"x": x + move[0] * k / steps, "y": y + move[1] * k / steps, "id": n} for n, (x, y) in enumerate(starts)
            ]

        self.send("Input.dispatchTouchEvent", type="touchStart", touchPoints=points(0))
        for k in range(1, steps + 1):
            self.send("Input.dispatchTouchEvent", type="touchMove", touchPoints=points(k))
        self.send("Input.dispatchTouchEvent", type="touchEnd", touchPoints=[])

    def screenshot(self, rect=None):
        """The page (or the CSS-pixel rectangle ``rect`` = (x, y, w, h)) as an (H, W, 3) uint8 array."""
        from PIL import Image

        params: dict = {"format": "png", "optimizeForSpeed": True}
        if rect is not None:
            x, y, w, h = rect
            params["clip"] = {"x": x, "y": y, "width": w, "height": h, "scale": 1}
        data = base64.b64decode(self.send("Page.captureScreenshot", **params)["data"])
        return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"))

    def close(self):
        if self.process.poll() is None:
            try:
                self.send("Browser.close")
            except (BrowserError, OSError):
                pass
            try:
                self.process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        for fd in (self._to_browser, self._from_browser):
            try:
                os.close(fd)
            except OSError:
                pass
        shutil.rmtree(self.profile, ignore_errors=True)
