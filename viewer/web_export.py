"""A lesson (or one state) as one self-contained HTML page: every step a live 3D scene drawn by WebGL2.

Every frame here is already plain data (viewer.scene), so the page carries
the scene descriptions, not pictures of them, and draws them with a small
WebGL2 program of its own (``viewer/web/viewer.js``) that uses the project's
shaders (``shaders/``, GLSL 3.30 turned into GLSL ES 3.00 here:
:func:`glsl_es`), its meshes (``viewer.render.meshes``), its lighting
constants and its text masks (``viewer.render.text``, the same pixels as the
window's labels and captions).  The one shader of the page's own is
``viewer/web/polyline_quads.vert``: WebGL2 has no geometry shaders, so it
widens a line segment into a quad in the vertex shader, as
``shaders/polyline.geom`` does.

What the page holds, in one file (nothing is fetched at view time):

* per step, its frames: a still step one, an animated one sampled at
  :data:`WEB_FPS` over its seconds (a step that runs on: its first
  :data:`RUNS_ON_SECONDS`, looped), at most :data:`MAX_STEP_FRAMES`;
* a frame is a *layout* (the items' kinds, colours, text, the views'
  rectangles and projections: JSON, shared by every frame that has the same
  one) and the frame's numbers (each view's V and orbit pivot, each mesh's
  model matrix, each polyline's points, each label's anchor) in one float32
  buffer; meshes, grids and text masks once, in the same buffer;
* the JSON and the buffer deflated (the browser's DecompressionStream
  inflates them) and base64-coded; beside them, not deflated, each step's
  still picture (the PNG of ``--snapshot``), which a browser without WebGL2
  shows instead, with a line saying why.

Pixel conventions are the renderer's (viewer.render.renderer): view
rectangles and caption lines in pixels with y up from the frame's bottom,
matrices column-major as GLSL reads them.
"""

import base64
import json
import math
import re
import struct
import zlib
from pathlib import Path

import numpy as np

from .headless import png_bytes
from .lesson_export import BudgetError, _raise_if_failed, _session_on, each_picture
from .lesson_player import LessonPlayer
from .lesson_worker import STEP_TIME_LIMIT
from .render import meshes
from .render import renderer as scene_renderer
from .render.shaders import read_shader
from .render.text import text_mask
from .scene import Grid, Label, MeshItem, Polyline, xray_alpha
from .typeset import plain_text

WEB_DIR = Path(__file__).resolve().parent / "web"
PAGE_NAME = "index.html"  # what ``lesson --html DIR`` writes into DIR
DEFAULT_SIZE = (960, 600)  # the page's frame in pixels (the browser scales it to fit its window)
WEB_FPS = 15.0  # frames a second sampled of an animated step
RUNS_ON_SECONDS = 6.0  # of a step that runs on (no seconds=): its first seconds, looped
MAX_STEP_FRAMES = 300  # sampled frames of one step (20 s at 15 fps)
MAX_PAGE_BYTES = 64 * 1024**2  # a page bigger than this is refused: no phone opens it
GOAL_PAGE_BYTES = 5 * 1024**2  # a bigger page is written, with a note: a 10-step lesson at 960x600 is 1-2 MB
#: The programs the page compiles: (vertex shader, fragment shader), files of shaders/ or of viewer/web/.
PROGRAMS = {
    "mesh": ("phong_mesh.vert", "phong_mesh.frag"),
    "grid": ("ground_grid.vert", "ground_grid.frag"),
    "line": ("web:polyline_quads.vert", "polyline.frag"),
    "text": ("text_label.vert", "text_label.frag"),
}
GLSL_ES_HEADER = "#version 300 es\nprecision highp float;\nprecision highp int;\nprecision highp sampler2D;\n"


def glsl_es(source):
    """GLSL 3.30 core source as GLSL ES 3.00 (WebGL2): the version line becomes ``#version 300 es`` and the
    precision lines; the rest is the same language for what these shaders use."""
    first, _, rest = source.partition("\n")
    if first.strip() != "#version 330 core":
        raise ValueError(f"a shader starts with '#version 330 core', got {first!r}")
    return GLSL_ES_HEADER + rest


def _shader_source(name):
    if name.startswith("web:"):
        return (WEB_DIR / name[4:]).read_text(encoding="utf-8")
    return read_shader(name)


def web_shaders():
    """{program: [vertex source, fragment source]} in GLSL ES 3.00, made from the files at export time."""
    return {program: [glsl_es(_shader_source(name)) for name in files] for program, files in PROGRAMS.items()}


def _numbers(values, digits=5):
    return [round(float(v), digits) for v in values]


def _columns(matrix):
    """A 4x4 matrix's 16 numbers column by column (GLSL's order)."""
    return np.asarray(matrix, dtype=np.float64).T.reshape(16)


def orbit_pivot(view_matrix, target):
    """The point the page orbits a view about: on the camera's line of sight, nearest ``target`` (the
    state's camera target), at least 0.5 in front of the eye.  For the state's own orbit camera that is
    its target, so a drag turns the view as the viewer's orbit camera does (viewer.orbit)."""
    inverse = np.linalg.inv(view_matrix)
    eye, forward = inverse[:3, 3], -inverse[:3, 2]
    return eye + forward * max(float(np.dot(np.asarray(target, dtype=np.float64) - eye, forward)), 0.5)


class PageBuilder:
    """Collects steps (their frames as layouts and numbers, their still pictures) and writes the page."""

    def __init__(self, renderer, size):
        self.renderer = renderer  # a viewer.headless.HeadlessRenderer: still pictures and caption layout
        self.size = tuple(size)
        self.blob = bytearray()  # every number and mask of the page
        self.texts: dict = {}  # (text, px) -> index into text_list
        self.text_list: list = []  # [width, height, offset of its mask]
        self.meshes: dict = {}  # (kind, args) -> index
        self.mesh_list: list = []
        self.grids: dict = {}
        self.grid_list: list = []
        self.layouts: dict = {}  # the layout's JSON -> index
        self.layout_list: list = []
        self.steps: list = []
        self.stills: list = []  # data URIs of the steps' PNGs

    # -- the shared parts -----------------------------------------------------------

    def _put(self, array):
        """Append ``array``'s bytes to the buffer at a multiple of 4; its offset."""
        offset = len(self.blob)
        self.blob += np.ascontiguousarray(array).tobytes()
        self.blob += b"\0" * (-len(self.blob) % 4)
        return offset

    def text(self, text, size):
        """The index of the mask of ``text`` at ``size`` pixels (the renderer's text key)."""
        key = (str(text), max(int(round(size)), 6))
        if key not in self.texts:
            mask = text_mask(*key)
            self.texts[key] = len(self.text_list)
            self.text_list.append([int(mask.shape[1]), int(mask.shape[0]), self._put(mask.astype(np.uint8))])
        return self.texts[key]

    def mesh(self, kind, args):
        key = (kind, tuple(args))
        if key not in self.meshes:
            vertices, indices = getattr(meshes, kind)(*args)
            centre = scene_renderer.MESH_CENTRES.get(kind, (0.0, 0.0, 0.0))
            self.meshes[key] = len(self.mesh_list)
            self.mesh_list.append(
                [
                    self._put(vertices.astype("<f4")),
                    int(len(vertices)),
                    self._put(indices.astype("<u4")),
                    int(indices.size),
                    list(centre),
                ]
            )
        return self.meshes[key]

    def grid(self, grid):
        key = (grid.half_size, grid.step)
        if key not in self.grids:
            lines = meshes.grid_lines(*key)
            self.grids[key] = len(self.grid_list)
            # the fade radius as the renderer's _make_grid
            self.grid_list.append([self._put(lines.astype("<f4")), int(len(lines)), float(np.abs(lines).max()) * 1.2])
        return self.grids[key]

    # -- one frame ------------------------------------------------------------------

    def frame(self, scene, target):
        """[layout index, offset of the frame's numbers] for a viewer.scene.Scene; ``target``: the state's
        camera target (the orbit pivot, :func:`orbit_pivot`)."""
        width, height = self.size
        caption = scene.caption if scene.caption is not None and (scene.caption.text or scene.caption.title) else None
        band, lines = 0, []
        if caption:
            self.renderer.use()
            band, lines = self.renderer.renderer.caption_plan(caption, width, height)
        numbers: list = []
        views = []
        for view in scene.views:
            x, top, w, h = view.pixel_rect(width, height - band)
            y = band + (height - band) - top - h  # rows from the bottom, as GL counts them
            numbers += list(_columns(view.camera.view)) + list(orbit_pivot(view.camera.view, target))
            items = [self._item(item, numbers) for item in view.items]
            views.append(
                {
                    "rect": [x, y, w, h],
                    "background": None if view.background is None else _numbers(view.background[:3]),
                    "projection": _numbers(_columns(view.camera.projection(w / max(h, 1))), 7),
                    "items": items,
                    "label": [self.text(view.label, view.label_size), _numbers(view.label_color)]
                    if view.label
                    else None,
                }
            )
        layout = {
            "background": _numbers(scene.background[:3]),
            "views": views,
            "caption": None
            if not caption
            else {
                "band": band,
                "background": _numbers(caption.background),
                "lines": [
                    [self.text(line, px), _numbers(color), x, top, align] for line, px, color, x, top, align in lines
                ],
            },
        }
        key = json.dumps(layout, separators=(",", ":"))
        if key not in self.layouts:
            self.layouts[key] = len(self.layout_list)
            self.layout_list.append(layout)
        return [self.layouts[key], self._put(np.asarray(numbers, dtype="<f4"))]

    def _item(self, item, numbers):
        """The item's layout entry; its numbers go on ``numbers``."""
        if isinstance(item, MeshItem):
            numbers += list(_columns(item.model))
            xray = xray_alpha(item) if item.xray else 0.0
            mesh = self.mesh(item.mesh, item.mesh_args)
            return ["mesh", mesh, _numbers(item.color), round(float(item.unlit), 5), round(xray, 5)]
        if isinstance(item, Polyline):
            points = np.asarray(item.points, dtype=np.float64)
            numbers += list(points.reshape(-1))
            xray = xray_alpha(item) if item.xray else 0.0
            return ["line", _numbers(item.color), float(item.width), round(xray, 5), int(len(points))]
        if isinstance(item, Grid):
            return ["grid", self.grid(item), _numbers(item.color)]
        if isinstance(item, Label):
            numbers += list(np.asarray(item.position, dtype=np.float64))
            if item.away_from is not None:
                numbers += list(np.asarray(item.away_from, dtype=np.float64))
            background = None if item.background is None else _numbers(item.background)
            text = self.text(item.text, item.size)
            offset = _numbers(item.offset)
            return ["label", text, _numbers(item.color), offset, item.align, background, item.away_from is not None]
        raise TypeError(f"the page draws meshes, polylines, grids and labels, not {type(item).__name__}")

    # -- steps and the page -----------------------------------------------------------

    def add_step(self, title, frames, times, loops, snapshot_time, still):
        """A step: its ``frames`` (from :meth:`frame`) at ``times`` seconds from its start (looped if
        ``loops``), the frame nearest ``snapshot_time`` (its still picture's moment) and that picture,
        (H, W, 3) uint8."""
        snapshot = int(np.argmin(np.abs(np.asarray(times) - snapshot_time)))
        times = [round(t, 6) for t in times]
        self.steps.append({"title": title, "frames": frames, "times": times, "loops": loops, "snapshot": snapshot})
        self.stills.append("data:image/png;base64," + base64.b64encode(png_bytes(still)).decode("ascii"))

    def payload(self):
        """The deflated page data: 4 bytes of JSON length, the JSON (padded to 4), the buffer; base64."""
        data = {
            "size": list(self.size),
            "light": {
                "eye_position": list(scene_renderer.LIGHT_IN_EYE_SPACE),
                "ambient": scene_renderer.AMBIENT,
                "diffuse": scene_renderer.DIFFUSE,
                "specular": scene_renderer.SPECULAR,
                "shininess": scene_renderer.SHININESS,
            },
            "texts": self.text_list,
            "meshes": self.mesh_list,
            "grids": self.grid_list,
            "layouts": self.layout_list,
            "steps": self.steps,
        }
        text = json.dumps(data, separators=(",", ":")).encode("utf-8")
        text += b" " * (-(len(text) + 4) % 4)
        raw = struct.pack("<I", len(text)) + text + bytes(self.blob)
        return base64.b64encode(zlib.compress(raw, 9)).decode("ascii")

    def html(self, title, intro=""):
        """The page: the template with the data, the shaders and the script in it; UTF-8 bytes."""
        page = (WEB_DIR / "page.html").read_text(encoding="utf-8")
        parts = {
            "@@TITLE@@": _escape_html(title),
            "@@INTRO@@": _escape_html(intro),
            "@@WIDTH@@": str(self.size[0]),
            "@@HEIGHT@@": str(self.size[1]),
            "@@SHADERS@@": _script_json(web_shaders()),
            "@@STILLS@@": _script_json({"titles": [step["title"] for step in self.steps], "stills": self.stills}),
            "@@DATA@@": self.payload(),
            "@@SCRIPT@@": (WEB_DIR / "viewer.js").read_text(encoding="utf-8"),
        }
        page = re.sub("|".join(parts), lambda found: parts[found.group(0)], page)  # one pass: no marker in a value
        data = page.encode("utf-8", errors="replace")
        if len(data) > MAX_PAGE_BYTES:
            raise BudgetError(
                f"the page would be {len(data) / 1024**2:.0f} MB; the budget is {MAX_PAGE_BYTES / 1024**2:.0f} MB: "
                "use a smaller --size or fewer animated steps"
            )
        return data


def _escape_html(text):
    return str(text).replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;")


def _script_json(value):
    """JSON that can stand inside a <script> element: every ``<`` written ``\\u003c`` (no ``</script>``, no
    ``<!--`` that would put the element in its escaped state)."""
    return json.dumps(value, separators=(",", ":")).replace("<", "\\u003c")


def frame_times(seconds, snapshot, fps=WEB_FPS):
    """When an animated step is sampled: t = k seconds / n for k = 0 .. n (n = ceil(seconds x fps), at
    most MAX_STEP_FRAMES), and the moment of its still picture, ``snapshot``, exactly (a gimbal racing
    near its lock turns 20 degrees in a frame's time: the page's "t=still" frame is that picture's)."""
    count = min(max(int(math.ceil(seconds * fps - 1e-9)), 1), MAX_STEP_FRAMES)
    grid = {round(seconds * k / count, 9) for k in range(count + 1)}
    return sorted(grid | {round(min(max(snapshot, 0.0), seconds), 9)})


def step_frames(page, session, player, step, fps=WEB_FPS):
    """The frames of the step on ``session`` (from its start): [frames], [their times], loops.

    A still step (neither it nor its mode animates) is one frame; an animated one is sampled at
    :func:`frame_times` from t = 0 to its seconds, or, looped, for a step (or a mode) that runs on,
    to RUNS_ON_SECONDS (or to its still picture's moment, if later; at most MAX_STEP_FRAMES / fps)."""
    frames = [page.frame(session.scene(), session.state.camera.target)]
    if not session.animating:
        return frames, [0.0], False
    ends = step is not None and step.animated and step.seconds is not None
    snapshot = step.snapshot if step is not None else 0.0
    seconds = step.seconds if ends else min(max(RUNS_ON_SECONDS, snapshot), MAX_STEP_FRAMES / fps)
    times = frame_times(seconds, snapshot, fps)
    for before, t in zip(times, times[1:]):
        session.advance(t - before)
        _raise_if_failed(player)
        frames.append(page.frame(session.scene(), session.state.camera.target))
    return frames, times, not ends


def lesson_page(renderer, path, size=DEFAULT_SIZE, ui_scale=1.0, samples=None, step_time_limit=STEP_TIME_LIMIT):
    """The page of the lesson file ``path``: every step's frames and its still picture (the one
    ``--snapshot`` draws), UTF-8 bytes.  ``ui_scale``, ``samples`` and ``step_time_limit`` as for
    viewer.lesson_export.write_steps."""
    player = LessonPlayer(path, time_limit=step_time_limit)
    try:
        _raise_if_failed(player)
        page = PageBuilder(renderer, size)
        for index, step, still, _ in each_picture(renderer, player, size, True, ui_scale, samples):
            session = _session_on(player, index, ui_scale, samples)
            frames, times, loops = step_frames(page, session, player, step)
            page.add_step(f"{index + 1}. {plain_text(step.title)}", frames, times, loops, step.snapshot, still)
        return page.html(plain_text(player.title), plain_text(player.lesson.intro) if player.lesson else "")
    finally:
        player.close()


def state_page(renderer, session, size=DEFAULT_SIZE, title="Rotation viewer"):
    """The page of one moment of a viewer.session.Session (``snapshot --html``): one still step."""
    page = PageBuilder(renderer, size)
    frame = page.frame(session.scene(), session.state.camera.target)
    still = renderer.render_session(session, size)
    page.add_step(title, [frame], [0.0], False, 0.0, still)
    return page.html(title)
