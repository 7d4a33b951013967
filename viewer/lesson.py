"""Lessons: short Python scripts that walk a class through the lecture, step by step.

A lesson is a plain Python file (see ``lessons/``)::

    from viewer.lesson import Lesson

    lesson = Lesson("Euler angles, one factor at a time")

    @lesson.step
    def yaw(s):
        \"\"\"Yaw: turn about z by 30 degrees.

        ZYX Euler angles start with a turn about the z axis.\"\"\"
        s.euler("ZYX", 30, 0, 0)

    @lesson.step(seconds=3)
    def pitch(s, t):
        \"\"\"Pitch: then about the new y axis.\"\"\"
        s.euler("ZYX", 30, 10 * min(t, 3), 0)

    if __name__ == "__main__":
        lesson.main()

A step is a function of the stage ``s`` (a :class:`Stage`: the viewer's
state, with setters in the panels' units, degrees, and drawings to add).
Its docstring is its caption: the first line is the title, the rest the
text shown on screen (plain text; a blank line starts a paragraph).

* ``step(s)`` runs once, when the step begins;
* ``step(s, t)`` runs when the step begins (t = 0) and then every frame,
  with t the seconds since the step began; ``seconds=`` stops the clock
  there (the end of the animation).  Set the state only ``if t == 0`` to
  leave it to the class after the first frame.

Every step begins from the viewer's default state (the lecture's scene), so
a step says everything it needs and can be shown on its own.  In the
window the panels stay live; the camera the class moved stays, unless the
step sets one.  What one step may ask for is bounded (``MAX_STEPS``, ``MAX_SAY_LINES``
and the rest below, listed in docs/lessons.md): text past a limit is cut
with a visible "…", a count or a size past one (NaN included) is a
one-line ValueError that names the argument.  ``python lessons/NN_name.py --help`` lists what the same
file does headless (PNGs, a handout, a GIF).
"""

import inspect
import os
import re
import runpy
import sys
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from . import rotations as rot
from . import scene as sd
from .messages import shown
from .modes import get as get_mode
from .modes import parts
from .modes.explore import ExploreSettings
from .modes.space import MAX_MARK_POINTS, MAX_MARKS, SpaceSettings, continuous_signs
from .settings import SettingsError, section_from_dict, section_to_dict
from .state import Camera

# -- limits: what one step may ask for, so that drawing a step stays under a second at 1280x720 -------
# Text past a limit is cut with a visible ELLIPSIS; a count or a size past one is refused (ValueError).
ELLIPSIS = "\u2026"
MAX_STEPS = 100  # steps in a lesson: a lecture's worth (the longest shipped lesson has 10)
MAX_TITLE_CHARS = 120  # a step's or a lesson's title: one line on the band
MAX_TEXT_CHARS = 2000  # a step's caption text, and a lesson's intro: more than the band shows at 1280x720
MAX_WORD_CHARS = 200  # one word (or a formula without spaces): never wider than a text texture may be
MAX_SAY_LINES = 12  # s.say lines a frame: the last one says how many more were cut
MAX_SAY_CHARS = 400  # one s.say line (an exercise's hint fits)
MAX_LABEL_CHARS = 80  # one s.label's text
MAX_LABELS = 40  # labels a frame (each is a texture drawn from the font)
MAX_DRAWINGS = 2000  # items a frame (a body is 7 of them, an arrow 2)
MAX_LINE_POINTS = 10_000  # points of all lines and arcs of a frame (each segment is rasterised)
MAX_ARC_DEG = 3600.0  # an arc turns at most ten times (1200 points, one every 3 degrees)
LABEL_PX_RANGE = (4.0, 48.0)  # a label's height in pixels at text size 1x (the room's ui_scale multiplies it)
WIDTH_PX_RANGE = (0.5, 50.0)  # a line's width in pixels
SIZE_RANGE = (1e-6, 100.0)  # sizes, radii and lengths in world units (the scene is about 4 units across)

# Colours for drawings (RGB, 0..1); the axes keep the lecture's x/y/z = red/green/blue.
RED, GREEN, BLUE = parts.AXIS_COLORS
GRAY = (0.45, 0.45, 0.5)
ORANGE = (0.95, 0.55, 0.1)
PURPLE = (0.55, 0.25, 0.75)
TEAL = (0.0, 0.55, 0.55)
BLACK = (0.1, 0.1, 0.12)


def ease(t, start=0.0, length=1.0):
    """0 before ``start``, 1 after ``start + length``, a smooth S-curve in between (for animations)."""
    x = min(max((float(t) - start) / length, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


STARTED_IN: str | None
try:
    STARTED_IN = os.getcwd()  # where the command was started (a lesson file imports this module first)
except OSError:  # the folder was removed under us
    STARTED_IN = None


def cut(text, limit):
    """``text``, or its first ``limit - 1`` characters and ELLIPSIS (linear in ``limit``, not in the text)."""
    return text if len(text) <= limit else text[: limit - 1] + ELLIPSIS


_SURROGATE = re.compile("[\ud800-\udfff]")
_LONG_WORD = re.compile(r"\S{%d,}" % (MAX_WORD_CHARS + 1))


def clean_text(value, limit):
    """``value`` as text a caption, a label or a handout can show: cut to ``limit`` characters (and each
    word to MAX_WORD_CHARS) with ELLIPSIS, a lone surrogate (not UTF-8, not drawable) as U+FFFD."""
    text = value if isinstance(value, str) else str(value)
    text = cut(text, limit)
    text = _LONG_WORD.sub(lambda m: cut(m.group(), MAX_WORD_CHARS), text)
    return _SURROGATE.sub("\ufffd", text)


@dataclass
class Step:
    """One step of a lesson: its function, its words and how long it animates."""

    function: Callable
    title: str
    text: str
    animated: bool  # the function takes (s, t) and runs every frame
    seconds: float | None  # the animation stops at t = seconds (None: it runs on)
    snapshot: float  # the t of the step's picture in --snapshot, --handout

    @property
    def name(self):
        return self.function.__name__


def _step_from(function, seconds, snapshot):
    if not callable(function):
        raise TypeError(f"@lesson.step decorates a function, got {function!r}")
    arguments = len(inspect.signature(function).parameters)
    if arguments not in (1, 2):
        raise TypeError(f"a step takes (s) or (s, t), but {function.__name__}() takes {arguments} arguments")
    if seconds is not None and not (0.0 < float(seconds) <= 3600.0):
        raise ValueError(f"seconds= must be from 0 to 3600, got {seconds!r}")
    if arguments == 1 and seconds is not None:
        raise ValueError(f"{function.__name__}(s) does not animate: give it a t argument to use seconds=")
    raw = function.__doc__ if isinstance(function.__doc__, str) else ""
    read = 8 * MAX_TEXT_CHARS  # enough for the caption, with its indentation
    doc = inspect.cleandoc(raw[:read])
    title, _, text = doc.partition("\n")
    name = str(getattr(function, "__name__", "step"))
    title = clean_text(title.strip() or name.replace("_", " ").capitalize(), MAX_TITLE_CHARS)
    # Lines of a paragraph flow together (the caption wraps them to the frame); a blank line starts the next.
    text = "\n\n".join(" ".join(paragraph.split()) for paragraph in text.strip().split("\n\n"))
    text = clean_text(text.strip(), MAX_TEXT_CHARS)
    if len(raw) > read and not text.endswith(ELLIPSIS):
        text = text[: MAX_TEXT_CHARS - 2] + " " + ELLIPSIS
    if snapshot is None:
        snapshot = float(seconds) if seconds is not None else 0.0
    if not (0.0 <= float(snapshot) <= 3600.0):
        raise ValueError(f"snapshot= must be from 0 to 3600, got {snapshot!r}")
    return Step(
        function, title, text.strip(), arguments == 2, None if seconds is None else float(seconds), float(snapshot)
    )


class Lesson:
    """A titled, ordered list of steps (and, in an exercise, the functions a student writes)."""

    def __init__(self, title, intro=""):
        self.title = clean_text(title, MAX_TITLE_CHARS)
        self.intro = clean_text(inspect.cleandoc(str(intro)[: 8 * MAX_TEXT_CHARS]), MAX_TEXT_CHARS)  # under the title
        self.steps = []
        self.exercises = []  # viewer.exercises.Attempt, in the order they were declared

    def step(self, function=None, *, seconds=None, snapshot=None):
        """Decorator: add a step (``@lesson.step`` or ``@lesson.step(seconds=4)``).

        ``snapshot`` is the t of the step's still picture (default: the end of
        the animation, or 0).
        """

        def add(f):
            if len(self.steps) >= MAX_STEPS:
                raise ValueError(f"a lesson has at most {MAX_STEPS} steps (MAX_STEPS); split it into two files")
            self.steps.append(_step_from(f, seconds, snapshot))
            return f

        return add(function) if function is not None else add

    def exercise(self, name, function):
        """Declare that ``function`` is the student's answer to the exercise ``name`` (viewer.exercises).

        Returns the attempt; ``attempt.show(s, *args)`` in a step draws the
        student's answer next to the reference.
        """
        from .exercises import Attempt

        attempt = Attempt(name, function)
        self.exercises.append(attempt)
        return attempt

    def main(self, argv=None):
        """``python lessons/NN_name.py [options]``: run this file as ``python -m viewer lesson FILE [options]``.

        Does nothing when the file is not the script being run (the viewer
        itself loading it, or an import): write it under ``if __name__ == "__main__":``.
        The file goes to the command line as the shell would hand it over:
        runpy runs ``python -m viewer`` (viewer/__main__.py) in this process, which
        exits with the command's exit code, in the folder the command was started
        from (``STARTED_IN``), even if the file's own code changed it.  So the lessons' API imports no part
        of the command line or the window: those sit above it and load lessons.
        """
        if sys._getframe(1).f_globals.get("__name__") != "__main__":
            return
        path = inspect.getfile(sys.modules["__main__"])
        if STARTED_IN is not None and os.path.isdir(STARTED_IN):
            os.chdir(STARTED_IN)  # the command line's paths count from where it was typed, whatever the file did
        sys.argv = ["python -m viewer", "lesson", path, *(sys.argv[1:] if argv is None else argv)]
        runpy.run_module("viewer", run_name="__main__", alter_sys=True)


class Stage:
    """What a step works on: the viewer's state (``s.state``), plus drawings and notes for this frame.

    Angles are in degrees, as on the panels; matrices are 3x3 rotations
    (``viewer.rotations`` makes them from radians).
    """

    def __init__(self, state, t=0.0):
        self.state = state
        self.t = float(t)
        self.drawings = []  # viewer.scene items drawn over the mode's first view (over every pane)
        self.notes = []  # lines under the caption
        self.panes = []  # side_by_side(n): each pane's own drawings
        self._said = 0  # s.say calls this frame (the notes keep MAX_SAY_LINES of them)
        self._drawn = self._labels = self._line_points = 0  # items, labels, line points this frame, every view
        self._marked = False  # the rotation spaces' marks were set this frame
        if SpaceSettings in state.mode_settings:  # marks are a frame's drawings: each call of a step makes its own
            state.mode_settings[SpaceSettings].marks = ()

    # -- the orientation ---------------------------------------------------------

    @property
    def orientation(self):
        """The orientation shown (a copy of the 3x3 matrix R)."""
        return np.array(self.state.orientation, dtype=np.float64)

    @orientation.setter
    def orientation(self, R):
        self.state.orientation = np.array(rot.check_rotation_matrix(R, "the orientation"), dtype=np.float64)
        self.state.euler.angles_deg = None  # the panels re-derive their Euler angles

    def euler(self, order, a, b, c, intrinsic=True):
        """Set the orientation from Euler angles in degrees; the Euler panel shows them as given."""
        angles = (float(a), float(b), float(c))
        self.orientation = rot.euler_to_matrix(np.radians(angles), order, intrinsic=intrinsic)
        euler = self.state.euler
        euler.order, euler.intrinsic, euler.angles_deg = order, bool(intrinsic), angles

    def quaternion(self, w, x, y, z):
        """Set the orientation from a quaternion, scalar first (normalised); its sign is the one shown
        (the quaternion panel, the rotation spaces' q: ``s.quaternion(-1, 0, 0, 0)`` shows -q of the identity)."""
        q = rot.quat_normalize(np.array([w, x, y, z], dtype=float))
        self.orientation = rot.quat_to_matrix(q)
        self.state.quaternion_wxyz = tuple(float(v) for v in q)

    def axis_angle(self, axis, angle_deg):
        """Set the orientation to a turn of ``angle_deg`` degrees about ``axis`` (normalised)."""
        self.orientation = rot.axis_angle_to_matrix(axis, np.radians(angle_deg))

    # -- the mode, the camera, what is shown --------------------------------------

    def mode(self, name, **settings):
        """Switch to the teaching mode ``name`` and set fields of its settings (as in a state file).

        E.g. ``s.mode("gimbal", motion="sweep")`` or ``s.mode("interpolate", t=0.25, euler_lerp=False)``.
        """
        mode = get_mode(name)
        self.state.mode = mode.name
        if not settings:
            return
        if mode.settings is None:
            raise ValueError(f"the {name} mode has no settings, got {', '.join(settings)}")
        data = section_to_dict(mode.settings_of(self.state))
        data.update(
            {key: list(value) if isinstance(value, (tuple, np.ndarray)) else value for key, value in settings.items()}
        )
        try:
            self.state.mode_settings[mode.settings] = section_from_dict(mode.settings, data, mode.name)
        except SettingsError as exc:
            raise ValueError(str(exc)) from None

    def camera(self, azimuth=None, elevation=None, distance=None, fov=None, target=None):
        """Move the orbit camera: degrees about y from +z, degrees up, distance, field of view, target.

        The values are checked as a state file's are (elevation within +-89.9, ...).
        """
        data = section_to_dict(self.state.camera)
        for value, name in (
            (azimuth, "azimuth_deg"),
            (elevation, "elevation_deg"),
            (distance, "distance"),
            (fov, "fovy_deg"),
            (target, "target"),
        ):
            if value is not None:
                data[name] = np.asarray(value, dtype=float).tolist()
        try:
            self.state.camera = section_from_dict(Camera, data, "camera")
        except SettingsError as exc:
            raise ValueError(str(exc)) from None

    def show(self, global_axes=None, local_axes=None, grid=None, cubes=None, background=None, rotation_axis=None):
        """Show or hide parts of the scene (True/False), or set the background ("light" or "dark").

        ``rotation_axis``: the explore mode's drawing of the orientation's axis, angle and rotation
        vector (off in a lesson unless a step asks for it).
        """
        if rotation_axis is not None:
            self.state.settings(ExploreSettings).show_rotation_axis = bool(rotation_axis)
        display = self.state.display
        for value, attribute in (
            (global_axes, "show_global_axes"),
            (local_axes, "show_local_axes"),
            (grid, "show_grid"),
            (cubes, "show_cubes"),
        ):
            if value is not None:
                setattr(display, attribute, bool(value))
        if background is not None:
            if background not in parts.BACKGROUNDS:
                raise ValueError(f"background must be light or dark, got {background!r}")
            display.background = background

    # -- side by side ---------------------------------------------------------------

    def side_by_side(self, n=2):
        """Split the picture into ``n`` views side by side, left to right: each the same camera
        on the same scene, in a viewport of the same size, so equal orientations give equal
        pictures (bodies placed apart in one view are seen from different angles, and one may
        stand behind the other).  Draw into a view inside ``with s.view(i):``; what is drawn
        outside any ``with`` shows in every view."""
        if not 2 <= int(n) <= 4:
            raise ValueError(f"side_by_side takes 2 to 4 views, got {n!r}")
        self.panes = [[] for _ in range(int(n))]

    @contextmanager
    def view(self, index):
        """``with s.view(i):`` the drawings made inside go to view i of :meth:`side_by_side` only."""
        if not 0 <= index < len(self.panes):
            raise ValueError(
                f"view {index!r}: side_by_side({len(self.panes) or 'n'}) makes views 0 to {len(self.panes) - 1}"
                if self.panes
                else "call s.side_by_side(n) first"
            )
        shared, self.drawings = self.drawings, self.panes[index]
        try:
            yield
        finally:
            self.drawings = shared

    # -- marks in the rotation spaces ------------------------------------------------

    def space_point(self, R, label="", color=BLACK):
        """Mark the rotation R in the rotation spaces (``s.mode("space")``): a point in every space, named ``label``
        (in the ball at v = theta u, among the quaternions at q's (x, y, z), in the Euler box at its angles)."""
        R = rot.check_rotation_matrix(_matrix(R, "the point's rotation"), "the point's rotation")
        self._mark(label, color, [rot.matrix_to_quat(R)])

    def space_path(self, rotations, label="", color=BLACK):
        """Mark a path of rotations (a list of 3x3 matrices, in order) in the rotation spaces: a curve in every
        space, named ``label`` at its end; where it passes a half-turn or an angle wraps, it is cut there."""
        matrices = [rot.check_rotation_matrix(_matrix(R, "a path's rotation"), "a path's rotation") for R in rotations]
        if not 2 <= len(matrices) <= MAX_MARK_POINTS:
            raise ValueError(f"a path takes 2 to {MAX_MARK_POINTS} rotations, got {len(matrices)}")
        self._mark(label, color, continuous_signs(rot.matrix_to_quat(np.array(matrices))))  # a path on the sphere

    def _mark(self, label, color, quaternions):
        if not isinstance(label, str):
            raise ValueError(f"a mark's label is text, got {shown(label)}")
        color = _color(color, "a mark's color")[:3]
        settings = self.state.settings(SpaceSettings)
        marks = settings.marks if self._marked else ()
        if len(marks) >= MAX_MARKS:
            raise ValueError(f"a step marks at most {MAX_MARKS} points and paths in the rotation spaces (MAX_MARKS)")
        self._marked = True
        settings.marks = (
            *marks,
            (clean_text(label, 80), color, tuple(tuple(float(v) for v in q) for q in quaternions)),
        )

    # -- drawings over the scene ---------------------------------------------------

    def _point(self, p, what):
        """``p`` as a finite 3-vector, or ValueError naming ``what`` (a NaN would reach the renderer)."""
        p = np.asarray(p, dtype=float).reshape(3)
        if not np.all(np.isfinite(p)):
            raise ValueError(f"{what} must be finite, got {p}")
        return p

    def _draw(self, items):
        """Add ``items`` to this frame's drawings, or ValueError past MAX_DRAWINGS or MAX_LABELS."""
        self._drawn += len(items)
        self._labels += sum(isinstance(item, sd.Label) for item in items)
        if self._drawn > MAX_DRAWINGS:
            raise ValueError(f"a step draws at most {MAX_DRAWINGS} items a frame (MAX_DRAWINGS)")
        if self._labels > MAX_LABELS:
            raise ValueError(f"a step draws at most {MAX_LABELS} labels a frame (MAX_LABELS)")
        self.drawings.extend(items)

    def ghost(self, R=np.eye(3), alpha=0.3):  # noqa: B008 (R is read, never written)
        """The lecture's four cubes at orientation R, see-through: a reference to compare with."""
        R = _matrix(R, "the ghost's matrix")
        self._draw(parts.lecture_cubes(parts.model_matrix(R), alpha=_number(alpha, "alpha", 0.0, 1.0)))

    def body(self, R, at=(0.0, 0.0, 0.0), size=0.35, color=GRAY, label=None, alpha=1.0):
        """One cube of side ``size`` at ``at``, turned by R, with its own x/y/z axes and a label.

        R may be any 3x3 matrix: a mirror (det -1) or a student's wrong answer is drawn as the shape it makes.
        """
        at = self._point(at, "at")
        R = _matrix(R, "the body's matrix")  # any matrix: a mirror or a shear is drawn as it is
        size = _number(size, "size", *SIZE_RANGE)
        color, alpha = _color(color, "color"), _number(alpha, "alpha", 0.0, 1.0)
        items = [sd.MeshItem("cube", parts.model_matrix(R, at, size / 2.0), (*color[:3], alpha))]
        for axis in range(3):  # its own axes are what a comparison is about: seen through the cube too
            items += parts.arrow(
                R @ parts.AXIS_FRAMES[axis],
                size * 1.3,
                size * 0.035,
                parts.AXIS_COLORS[axis],
                unlit=0.3,
                origin=at,
                xray=True,
            )
        self._draw(items)
        if label:
            self.label(label, at + np.array([0.0, size * 1.1, 0.0]), align="center")

    def arrow(self, vector, origin=(0.0, 0.0, 0.0), color=BLACK, label=None, radius=0.02, xray=False):
        """An arrow from ``origin`` along ``vector`` (its length in world units).

        ``xray``: a key vector, also seen (see-through) where the cubes or a body hide it."""
        vector, origin = self._point(vector, "the arrow's vector"), self._point(origin, "the arrow's origin")
        color, radius = _color(color, "color"), _number(radius, "radius", *SIZE_RANGE)
        length = float(np.linalg.norm(vector))
        if length < 1e-9:
            return  # a zero vector: nothing to point
        if length > 1e6:
            raise ValueError(f"the arrow's vector is at most 1e6 long, got {length:g}")
        if not isinstance(xray, bool):
            xray = _number(xray, "xray", 0.0, 1.0)
        # A key vector hidden by a cube shows at 75 % there, as the explore mode's v: it must read as its colour.
        self._draw(
            parts.arrow(
                parts.frame_along(vector),
                length,
                radius,
                color,
                unlit=0.3,
                origin=origin,
                xray=0.75 if xray is True else xray,
            )
        )
        if label:
            self.label(label, origin + vector * 1.08)

    def axis(self, direction, color=BLACK, length=2.2, width=3.0, label=None):
        """The line through the origin along ``direction``, ``length`` long each way."""
        d = self._point(direction, "the axis direction")
        length = _number(length, "length", *SIZE_RANGE)
        if np.linalg.norm(d) < 1e-12:
            raise ValueError("the axis direction must not be the zero vector")
        d = d / np.linalg.norm(d)
        self.line([-length * d, length * d], color, width)
        if label:
            self.label(label, length * d)

    def arc(self, axis, angle_deg, start, radius=1.0, color=BLACK, width=3.0, label=None, center=(0.0, 0.0, 0.0)):
        """The path of the point ``radius`` along ``start`` turned about ``axis`` through ``angle_deg``
        (at most MAX_ARC_DEG either way; a point every 3 degrees)."""
        axis, start = self._point(axis, "the arc's axis"), self._point(start, "the arc's start")
        center = self._point(center, "the arc's center")
        angle_deg = _number(angle_deg, "the arc's angle_deg", -MAX_ARC_DEG, MAX_ARC_DEG)
        radius = _number(radius, "radius", *SIZE_RANGE)
        if np.linalg.norm(axis) < 1e-12:
            raise ValueError("the arc's axis must not be the zero vector")
        start = start - axis * (start @ axis) / (axis @ axis)  # perpendicular to the axis
        if np.linalg.norm(start) < 1e-9 or abs(angle_deg) < 1e-9:
            return
        start = radius * start / np.linalg.norm(start)
        angles = np.radians(np.linspace(0.0, angle_deg, max(8, int(abs(angle_deg) / 3))))
        points = rot.axis_angle_to_matrix(np.broadcast_to(axis, (len(angles), 3)), angles) @ start
        self.line(points + center, color, width)
        if label:
            self.label(label, points[len(points) // 2] * 1.12 + center)

    def line(self, points, color=BLACK, width=3.0):
        """A polyline through world points (n, 3), ``width`` pixels wide (MAX_LINE_POINTS a frame in all)."""
        points = np.asarray(points, dtype=float)
        if points.ndim != 2 or points.shape[1:] != (3,):
            raise ValueError(f"a line's points are (n, 3), got shape {points.shape}")
        self._line_points += len(points)
        if self._line_points > MAX_LINE_POINTS:
            raise ValueError(f"a step's lines and arcs have at most {MAX_LINE_POINTS} points a frame (MAX_LINE_POINTS)")
        if not np.all(np.isfinite(points)):
            raise ValueError("a line's points must be finite")
        color, width = _color(color, "color"), _number(width, "width", *WIDTH_PX_RANGE)
        self._draw([sd.Polyline(points, (*color[:3], 1.0), width)])

    def point(self, position, color=BLACK, radius=0.04):
        """A small ball at ``position``."""
        position = self._point(position, "the point")
        color, radius = _color(color, "color"), _number(radius, "radius", *SIZE_RANGE)
        self._draw([sd.MeshItem("sphere", parts.model_matrix(translation=position, scale=radius), color, unlit=0.2)])

    def label(self, text, at, color=BLACK, size=18.0, align="left"):
        """Text anchored at the world point ``at``, on a light box so it reads on anything
        (cut to MAX_LABEL_CHARS with "…"; ``size`` in pixels, LABEL_PX_RANGE)."""
        at = self._point(at, "the label's position")
        color, size = _color(color, "color"), _number(size, "size", *LABEL_PX_RANGE)
        if align not in ("left", "center", "right"):
            raise ValueError(f"align must be left, center or right, got {shown(align)}")
        text = " ".join(clean_text(text, MAX_LABEL_CHARS).split())  # one line
        self._draw([sd.Label(text, at, color, size, align=align, background=(1.0, 1.0, 1.0, 0.75))])

    def say(self, text):
        """A line under the caption for this frame (numbers that follow the state, a result).

        At most MAX_SAY_LINES a frame, each cut to MAX_SAY_CHARS: past them the last line says how many
        more were cut."""
        self._said += 1
        if self._said <= MAX_SAY_LINES:
            self.notes.append(clean_text(text, MAX_SAY_CHARS))
            return
        more = self._said - MAX_SAY_LINES + 1
        self.notes[-1] = f"{ELLIPSIS} and {more} more lines (at most {MAX_SAY_LINES} a frame, MAX_SAY_LINES)"


def _number(value, what, low, high):
    """``value`` as a float from ``low`` to ``high``, or a one-line ValueError naming ``what`` (NaN, inf too)."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be a number, got {shown(value)}") from None
    if not low <= x <= high:  # NaN fails every comparison
        raise ValueError(f"{what} must be from {low:g} to {high:g}, got {x!r}")
    return x


def _color(color, what):
    """``color`` as an RGB or RGBA tuple of numbers from 0 to 1, or a one-line ValueError naming ``what``."""
    try:
        values = np.asarray(color, dtype=float).ravel()
    except (TypeError, ValueError):
        raise ValueError(f"{what} takes 3 or 4 numbers from 0 to 1 (RGB or RGBA), got {shown(color)}") from None
    if len(values) not in (3, 4) or not all(0.0 <= v <= 1.0 for v in values):  # NaN is not in [0, 1]
        raise ValueError(f"{what} takes 3 or 4 numbers from 0 to 1 (RGB or RGBA), got {shown(color)}")
    return tuple(float(v) for v in values)


def _matrix(R, what):
    """``R`` as a finite 3x3 float array (any matrix), or a one-line ValueError naming ``what``."""
    try:
        R = np.asarray(R, dtype=float).reshape(3, 3)
    except (TypeError, ValueError):
        raise ValueError(f"{what} must be a 3x3 matrix, got {shown(R)}") from None
    if not np.all(np.isfinite(R)) or np.abs(R).max() > 1e6:
        raise ValueError(f"{what} must be finite (entries at most 1e6)")
    return R
