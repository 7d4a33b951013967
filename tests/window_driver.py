"""Drive the real viewer window under Xvfb: start it, send X input, read its status file.

Everything is synchronised on the frame counter of the viewer's ``--status-file``
(written after every frame), never on sleeping: after an input the tests wait
until the frame number has advanced by a few frames *and* the expected change
is visible, polling every 20 ms, with a generous timeout.

X input goes through xdotool's XTEST path (the same path as a real keyboard
and mouse).  There is no window manager under bare Xvfb, so ``windowactivate``
does not work (it needs _NET_ACTIVE_WINDOW); ``windowfocus`` (XSetInputFocus)
does, and keys and text then go to the viewer.  Mouse positions are given
relative to the viewer's window (``mousemove --window``).
"""

import contextlib
import io
import json
import os
import re
import select
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from subprocess_env import viewer_env
from viewer import camera as cam
from viewer.modes.parts import CUBE_CENTERS, CUBE_SCALE
from viewer.state import Camera

WINDOW_TITLE = "Rotation viewer"
SCREEN = "1600x1000x24"
POLL = 0.02
TIMEOUT = 30.0
MIN_FRAMES = 3
# What the viewer may print on stderr in normal use: its INFO log lines.
ALLOWED_STDERR = re.compile(r"^INFO viewer(\.\w+)*: ")


# --------------------------------------------------------------------------
# The X server
# --------------------------------------------------------------------------


class XServerUnavailable(RuntimeError):
    """Xvfb or a tool is missing or would not start; the message says what to install."""


def _require(tool, package):
    path = shutil.which(tool)
    if not path:
        raise XServerUnavailable(
            f"{tool} is not installed, but the window tests need it: apt-get install "
            f"{package} (CI installs it); these tests fail rather than skip without it"
        )
    return path


class MissingXServer:
    """Stands in for an XServer that could not start: every test using it fails with the reason."""

    def __init__(self, reason):
        self.reason = reason

    def stop(self):
        pass


class XServer:
    """An Xvfb of its own: Xvfb picks a free display number itself (-displayfd)."""

    reason = None

    def __init__(self, screen=SCREEN):
        xvfb = _require("Xvfb", "xvfb")
        for tool, package in (("xdotool", "xdotool"), ("import", "imagemagick")):
            _require(tool, package)
        read_end, write_end = os.pipe()
        self.log = tempfile.TemporaryFile()
        self.proc = subprocess.Popen(
            [xvfb, "-displayfd", str(write_end), "-screen", "0", screen, "-nolisten", "tcp"],
            pass_fds=(write_end,),
            stdin=subprocess.DEVNULL,
            stdout=self.log,
            stderr=self.log,
        )
        os.close(write_end)
        number = b""
        deadline = time.monotonic() + TIMEOUT
        try:
            while not number.endswith(b"\n"):
                left = deadline - time.monotonic()
                ready, _, _ = select.select([read_end], [], [], max(left, 0))
                chunk = os.read(read_end, 64) if ready else b""
                if not chunk:
                    self.stop()
                    self.log.seek(0)
                    raise XServerUnavailable(
                        f"Xvfb did not start (no display number within {TIMEOUT:.0f} s):\n"
                        f"{self.log.read().decode(errors='replace')}"
                    )
                number += chunk
        finally:
            os.close(read_end)
        self.display = f":{int(number)}"
        self.env = {"DISPLAY": self.display}

    def xdotool(self, *args, check=True, timeout=TIMEOUT):
        result = subprocess.run(
            ["xdotool", *map(str, args)],
            env={**os.environ, **self.env},
            capture_output=True,
            text=True,
            timeout=timeout,
        )
        if check and result.returncode != 0:
            raise AssertionError(
                f"xdotool {' '.join(map(str, args))} failed ({result.returncode}): {result.stderr.strip()}"
            )
        return result.stdout

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)


def start_xserver():
    """An XServer, or a MissingXServer carrying the reason it could not start."""
    try:
        return XServer()
    except XServerUnavailable as exc:
        return MissingXServer(str(exc))


@pytest.fixture(scope="module")
def xserver():
    """One Xvfb per test module; without Xvfb each test FAILS with the reason (see Viewer)."""
    server = start_xserver()
    try:
        yield server
    finally:
        server.stop()


@contextlib.contextmanager
def running_viewer(x, cwd, *args, env=None):
    """A started, focused viewer; killed in the finally block whatever happens."""
    viewer = Viewer(x, cwd, *args, env=env)
    try:
        viewer.start()
        yield viewer
    finally:
        viewer.kill()


# --------------------------------------------------------------------------
# The viewer
# --------------------------------------------------------------------------


class Viewer:
    """``python -m viewer --status-file ...`` in ``cwd``, on the X server ``x``."""

    def __init__(self, x, cwd, *args, env=None):
        if x.reason:  # no X server: fail here, in the test (not as a fixture error, never a skip)
            pytest.fail(x.reason, pytrace=False)
        self.x = x
        self.cwd = Path(cwd)
        self.status_path = self.cwd / "status.json"
        self.stderr_path = self.cwd / "viewer-stderr.txt"
        self.stdout_path = self.cwd / "viewer-stdout.txt"
        env = viewer_env(**x.env, **(env or {}))
        env.pop("WAYLAND_DISPLAY", None)
        command = [sys.executable, "-m", "viewer", *map(str, args), "--status-file", str(self.status_path)]
        with open(self.stdout_path, "wb") as out, open(self.stderr_path, "wb") as err:
            self.proc = subprocess.Popen(
                command, cwd=self.cwd, env=env, stdin=subprocess.DEVNULL, stdout=out, stderr=err
            )
        self.window = None
        self.returncode = None

    # -- lifetime ------------------------------------------------------------

    def start(self):
        """Wait for the window and the first frames; focus the window. Returns the status."""
        status = self.wait_until(lambda s: True, after=0, what="the first frames")
        # The title ends in the viewer's name (a lesson's window starts with the lesson's title).
        ids = self.x.xdotool("search", "--sync", "--onlyvisible", "--name", f"{WINDOW_TITLE}$").split()
        assert len(ids) == 1, f"expected one window titled {WINDOW_TITLE!r}, found {ids}"
        self.window = ids[0]
        self.x.xdotool("windowfocus", "--sync", self.window)
        return status

    def kill(self):
        """The finally-block end: stop the process if it still runs."""
        if self.proc.poll() is None:
            self.proc.kill()
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            pass

    def quit_with_escape(self, timeout=TIMEOUT):
        """Press Esc twice (the first only asks); the process must end by itself. Returns its exit code."""
        self.wait_frames(2)  # earlier input first: a key in the frame a slider is released goes to imgui
        frame = self.frame()
        self.key("Escape")
        self.wait_until(lambda s: s["quit_pending"], after=frame, min_frames=1, what="the first Esc to ask")
        self.key("Escape")
        try:
            self.returncode = self.proc.wait(timeout)
        except subprocess.TimeoutExpired:
            pytest.fail(
                f"the viewer did not exit within {timeout:.0f} s of Esc; last status: {self.brief(self.status())}",
                pytrace=False,
            )
        return self.returncode

    def stderr(self):
        return self.stderr_path.read_text(errors="replace")

    def unexpected_stderr(self):
        """stderr lines that are not the viewer's INFO log lines (tracebacks, GL errors, warnings)."""
        return [line for line in self.stderr().splitlines() if line.strip() and not ALLOWED_STDERR.match(line)]

    def assert_clean_exit(self):
        code = self.quit_with_escape()
        stderr = self.stderr()
        assert code == 0, f"exit code {code} after Esc; stderr:\n{stderr}"
        bad = self.unexpected_stderr()
        assert not bad, f"unexpected stderr output (only INFO log lines are expected):\n{stderr}"
        assert "Traceback" not in stderr, stderr

    def rss_kb(self):
        with open(f"/proc/{self.proc.pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
        raise AssertionError("no VmRSS line")

    # -- the status file -----------------------------------------------------

    def status(self):
        """The last status, or None before the first frame."""
        try:
            return json.loads(self.status_path.read_text())
        except (FileNotFoundError, json.JSONDecodeError):
            return None

    @staticmethod
    def brief(status):
        if status is None:
            return "no status yet"
        keep = ("frame", "euler_deg", "errors", "message", "frame_error", "want_capture_mouse")
        return {
            **{k: status.get(k) for k in keep},
            "camera": status["state"]["camera"],
            "orientation": status["state"]["orientation"],
        }

    def frame(self):
        status = self.status()
        return status["frame"] if status else 0

    def wait_until(self, predicate, *, after, min_frames=MIN_FRAMES, timeout=TIMEOUT, what="the change"):
        """The first status at least ``min_frames`` frames after frame ``after`` for which
        ``predicate(status)`` holds; fails on timeout or when the viewer exits."""
        deadline = time.monotonic() + timeout
        while True:
            status = self.status()
            if status is not None and status["frame"] >= after + min_frames and predicate(status):
                return status
            if self.proc.poll() is not None:
                pytest.fail(
                    f"the viewer exited (code {self.proc.returncode}) while waiting for {what}; "
                    f"stderr:\n{self.stderr()}",
                    pytrace=False,
                )
            if time.monotonic() > deadline:
                pytest.fail(
                    f"timed out after {timeout:.0f} s waiting for {what}; last status: {self.brief(status)}",
                    pytrace=False,
                )
            time.sleep(POLL)

    def wait_frames(self, n=MIN_FRAMES, after=None):
        """Wait until ``n`` more frames are drawn (input sent before has been handled)."""
        return self.wait_until(
            lambda s: True, after=self.frame() if after is None else after, min_frames=n, what=f"{n} more frames"
        )

    # -- input ---------------------------------------------------------------

    def key(self, *keys):
        """xdotool key names, e.g. "1", "ctrl+s", "Escape", "F12" (XTEST, to the focused window)."""
        self.x.xdotool("key", *keys)

    def type_text(self, text):
        self.x.xdotool("type", "--delay", "20", text)

    def move(self, x, y):
        """Pointer to window coordinates (x, y) (logical pixels, origin top-left)."""
        self.x.xdotool("mousemove", "--window", self.window, int(round(x)), int(round(y)))

    def button(self, action, button=1):
        self.x.xdotool(action, button)  # "mousedown" / "mouseup" / "click"

    def drag(self, start, end, steps=5, button=1):
        """Press at ``start``, move to ``end`` in ``steps`` steps, release; a frame between each."""
        self.move(*start)
        self.wait_frames(2)
        self.button("mousedown", button)
        self.wait_frames(2)
        for i in range(1, steps + 1):
            t = i / steps
            self.move(start[0] + t * (end[0] - start[0]), start[1] + t * (end[1] - start[1]))
            self.wait_frames(1)
        self.button("mouseup", button)
        return self.wait_frames(2)

    def ctrl_click(self, x, y):
        self.move(x, y)
        self.wait_frames(2)
        self.x.xdotool("keydown", "ctrl")
        try:
            self.wait_frames(2)
            self.button("click")
            self.wait_frames(2)
        finally:
            self.x.xdotool("keyup", "ctrl")
        self.wait_frames(2)

    def type_into_field(self, x, y, text, ctrl=False):
        """Click an imgui field (ctrl+click for a slider), select all, type ``text`` and Return.
        Returns the frame number just before Return."""
        if ctrl:
            self.ctrl_click(x, y)  # a slider becomes a text field with its text selected
        else:
            self.move(x, y)
            self.wait_frames(2)
            self.button("click")
            self.wait_frames(2)
        self.key("ctrl+a")
        self.wait_frames(2)
        self.type_text(text)
        self.wait_frames(2)
        before = self.frame()
        self.key("Return")
        return before

    # -- pictures ------------------------------------------------------------

    def capture(self):
        """The window's picture as (H, W, 3) uint8, via ImageMagick's ``import -window``."""
        result = subprocess.run(
            ["import", "-window", self.window, "png:-"],
            env={**os.environ, **self.x.env},
            capture_output=True,
            timeout=TIMEOUT,
        )
        assert result.returncode == 0, f"import -window failed: {result.stderr.decode(errors='replace')}"
        return np.asarray(Image.open(io.BytesIO(result.stdout)).convert("RGB"))

    def geometry(self):
        out = self.x.xdotool("getwindowgeometry", "--shell", self.window)
        values = dict(line.split("=", 1) for line in out.split())
        return {k: int(values[k]) for k in ("X", "Y", "WIDTH", "HEIGHT")}


# --------------------------------------------------------------------------
# Where things are in the window
# --------------------------------------------------------------------------


def scene_view_center(status):
    """The centre of the 3D view in window coordinates (the area right of the panel)."""
    x, y, w, h = status["scene_viewport"]
    ratio = status["framebuffer_size"][0] / status["window_size"][0]
    fb_h = status["framebuffer_size"][1]
    return (x + w / 2) / ratio, (fb_h - (y + h / 2)) / ratio


def pointer_to_view(viewer, status):
    """Move the pointer to the 3D view's centre; the status once imgui no longer wants the mouse."""
    viewer.move(*scene_view_center(status))
    return viewer.wait_until(
        lambda s: not s["want_capture_mouse"],
        after=viewer.frame(),
        what="the pointer over the 3D view (want_capture_mouse false)",
    )


def scene_crop(image, status):
    """The scene viewport's pixels out of a window picture (GL's y-from-bottom converted)."""
    assert list(image.shape[1::-1]) == status["framebuffer_size"], (
        f"the picture is {image.shape[1]}x{image.shape[0]}, the framebuffer {status['framebuffer_size']}"
    )
    x, y, w, h = status["scene_viewport"]
    top = status["framebuffer_size"][1] - (y + h)
    return image[top : top + h, x : x + w]


def status_camera(status):
    c = dict(status["state"]["camera"])
    c["target"] = tuple(c["target"])
    return Camera(**c)


def orientation(status):
    """The state's rotation matrix: the file format's matrix, or its quaternion (a file's kept sign)."""
    section = status["state"]["orientation"]
    if "quaternion_wxyz" in section:
        from viewer import rotations as rot

        return rot.quat_to_matrix(np.array(section["quaternion_wxyz"], dtype=float))
    return np.array(section["matrix"], dtype=float)


def colour_mask(image, name):
    """Pixels whose colour says they belong to the cube ``name`` (as in test_render_semantics)."""
    r, g, b = (image[..., c].astype(int) for c in range(3))
    other = {"red": np.maximum(g, b), "green": np.maximum(r, b), "blue": np.maximum(r, g)}[name]
    main = {"red": r, "green": g, "blue": b}[name]
    return (main - other) > 40


def centroid(mask):
    """The mean of the pixel centres (pixel (i, j) covers [i, i + 1] x [j, j + 1]), or None."""
    ys, xs = np.nonzero(mask)
    return np.array([xs.mean(), ys.mean()]) + 0.5 if len(xs) else None


def _convex_hull(points):
    """The convex hull of 2-D points, counter-clockwise (Andrew's monotone chain)."""
    pts = sorted(map(tuple, np.asarray(points, float)))

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def polygon_centroid(polygon):
    """The area centroid of a simple polygon (N, 2)."""
    x, y = polygon[:, 0], polygon[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    area = cross.sum() / 2.0
    return np.array([((x + xn) * cross).sum(), ((y + yn) * cross).sum()]) / (6.0 * area)


def expected_cubes(status):
    """Where the math puts each cube in the scene viewport (pixels, origin top-left):
    {name: (projected centre, silhouette centroid, bbox lo, bbox hi, distance from the eye)}.

    The silhouette of a cube is the convex hull of its 8 projected corners; under
    perspective its area centroid is not the projected centre (a few pixels apart
    in an 820x800 view), so both are given.
    """
    _, _, w, h = status["scene_viewport"]
    camera = status_camera(status)
    V, P = cam.view_projection(camera, w / max(h, 1))
    eye = cam.orbit_eye(camera.azimuth_deg, camera.elevation_deg, camera.distance, camera.target)
    R = orientation(status)
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    result = {}
    for name, c in CUBE_CENTERS.items():
        centre = R @ (CUBE_SCALE * np.asarray(c, float))
        world = (R @ (CUBE_SCALE * (np.asarray(c, float) + corners)).T).T
        pixels = cam.project_to_pixels(world, V, P, w, h)
        result[name] = (
            cam.project_to_pixels(centre, V, P, w, h),
            polygon_centroid(_convex_hull(pixels)),
            pixels.min(axis=0),
            pixels.max(axis=0),
            float(np.linalg.norm(centre - eye)),
        )
    return result


def unoccluded(cubes, name):
    """No nearer cube's projected bounding box overlaps this one's."""
    *_, lo, hi, depth = cubes[name]
    return not any(
        other != name and odepth < depth and np.all(olo < hi) and np.all(lo < ohi)
        for other, (*_, olo, ohi, odepth) in cubes.items()
    )


def cube_checks(image, status, names=("red", "green", "blue")):
    """For the unoccluded coloured cubes of a window picture:
    [(name, pixel centroid or None, projected centre, silhouette centroid, pixels outside the bbox + 2 px)]."""
    scene = scene_crop(image, status)
    cubes = expected_cubes(status)
    checks = []
    for name in names:
        if not unoccluded(cubes, name):
            continue
        mask = colour_mask(scene, name)
        centre, silhouette, lo, hi, _ = cubes[name]
        ys, xs = np.nonzero(mask)
        outside = int(np.count_nonzero((xs < lo[0] - 2) | (xs > hi[0] + 2) | (ys < lo[1] - 2) | (ys > hi[1] + 2)))
        checks.append((name, centroid(mask), centre, silhouette, outside))
    return checks


# Colours of the light theme (imgui style_colors_light on the 240 gray window background).
FRAME_WHITE = 250  # FrameBg: white input/slider frames
HEADER_RGB = (186, 212, 243)  # Header: a collapsing header's bar


def panel_layout(image, panel_width):
    """Sections of the panel column from a window picture (the pointer must not be over the panel).

    Returns [(header_top, header_bottom, [(frame_top, frame_bottom, frame_left, frame_right), ...])],
    one entry per collapsing header, with the white input/slider frames below it, top to bottom.
    A row is part of a frame when the frames' left padding (x = 9, 10: left of any text) is white;
    part of a header when the header colour fills the header's empty right part.
    """
    panel = image[:, : int(panel_width)].astype(int)
    frame = (panel[:, 9:11].min(axis=2) >= FRAME_WHITE).all(axis=1)
    right = panel[:, int(panel_width * 0.65) : int(panel_width * 0.9)]
    header = (np.abs(right - np.array(HEADER_RGB)).max(axis=2) <= 6).mean(axis=1) > 0.9
    kinds = np.where(header, "header", np.where(frame, "frame", "other"))
    runs, start = [], 0
    for y in range(1, len(kinds) + 1):
        if y == len(kinds) or kinds[y] != kinds[start]:
            if kinds[start] != "other" and y - start >= 10:
                runs.append((str(kinds[start]), start, y))
            start = y
    sections = []
    for kind, top, bottom in runs:
        if kind == "header":
            sections.append((top, bottom, []))
        elif sections:  # a frame above the first header is the window's title bar
            row = panel[(top + bottom) // 2]
            whites = np.nonzero(row.min(axis=1) >= FRAME_WHITE)[0]
            sections[-1][2].append((top, bottom, int(whites.min()), int(whites.max())))
    return sections
