"""The interpolation lab: slerp against every naive lerp, side by side, with trails.

Between a start R0 and an end R1 (the mode's settings, as quaternions
(w, x, y, z)), each method of ``viewer.interpolation`` gets a labelled
view of its own, all seen by the one orbit camera (the ``focus`` method big
on the left and the others in a column beside it, or two views a row): the lecture's cubes
carried by the method's matrix at t (a shear or a shrink is drawn as it
is), the trail of the red cube for t in [0, 1], and, faint, slerp's cubes
and trail to compare with.  The trail follows the red cube, or the cube
farthest from slerp's axis when the red one sits on it.  The dark arrow is
the rotation axis of R0^T R1 in the world (R0 times it), the axis slerp
turns about.

Separate views rather than ghosts in one scene: six half-transparent cube
sets on top of each other cannot be told apart from the back of a lecture
hall, while a labelled view per method can, and each view keeps its
cube's true shape.  The presets' texts and the euler_lerp and rotvec_lerp
captions give the path's length over the direct turn, measured
(``viewer.interpolation.measure`` and ``path_length``).
"""

from dataclasses import dataclass
from functools import lru_cache
from typing import NamedTuple

import numpy as np

from .. import interpolation as interp
from .. import rotations as rot
from .. import scene as sd
from ..keys import KeyBinding
from ..messages import fixed, shown
from ..settings import Boolean, Choice, Number, SettingsError, Vector, setting
from . import parts

SAMPLES = 101  # t samples of the trails and charts
COLORS = {
    "slerp": (0.10, 0.55, 0.20),
    "nlerp": (0.15, 0.45, 0.85),
    "quat_lerp": (0.55, 0.25, 0.80),
    "matrix_lerp": (0.85, 0.35, 0.05),
    "euler_lerp": (0.75, 0.15, 0.45),
    "rotvec_lerp": (0.45, 0.45, 0.10),
}
AXIS_COLOR = (0.35, 0.35, 0.38)


def _quat(R):
    return tuple(float(v) for v in rot.matrix_to_quat(R))


def measured_path(method, R0, R1):
    """'path 1.73x the 100 deg turn': ``method``'s detour, measured (viewer.interpolation.measure, ZYX intrinsic)."""
    m = interp.measure(method, R0, R1, samples=SAMPLES)
    return f"path {m.ratio:.2f}x the {np.degrees(m.turn):.0f} deg turn"


def measured_speed(method, R0, R1):
    """'speed varies 3.1x': ``method``'s fastest over its slowest angular speed, measured."""
    return f"speed varies {interp.measure(method, R0, R1, samples=SAMPLES).speed_ratio:.1f}x"


def zyx(R):
    """'(180, 80, 180)': R's ZYX angles in degrees as the panels print them (their canonical ranges)."""
    return "(" + ", ".join(f"{a:.0f}" for a in np.degrees(rot.matrix_to_euler(R, "ZYX"))) + ")"


class Preset(NamedTuple):
    """One of the lecture's cases: the two ends, what it shows (its numbers measured), the view drawn big."""

    R0: np.ndarray
    R1: np.ndarray
    note: str
    focus: str


def _lecture_cases():
    """name -> Preset; each number in a note is measured from the two ends."""
    cases = {}
    R0, R1 = np.eye(3), rot.rot_x(np.pi / 2)
    cases["identity-to-x90"] = Preset(
        R0,
        R1,
        "the lecture's matrix example: at t = 0.5 element-wise lerp gives [[1,0,0],[0,.5,-.5],[0,.5,.5]], no rotation",
        "matrix_lerp",
    )
    # Two 170-degree rotation vectors whose axes are 135 degrees apart: their lerp shrinks towards zero
    # (the identity) on the way, while the direct turn between the two ends goes the other way round.
    axis = np.array([-1.0, 1.0, 0.0]) / np.sqrt(2.0)
    R0, R1 = (
        rot.rotvec_to_matrix(np.radians(170.0) * np.array([1.0, 0.0, 0.0])),
        rot.rotvec_to_matrix(np.radians(170.0) * axis),
    )
    cases["equal-rotvecs"] = Preset(
        R0,
        R1,
        "two 170-degree rotation vectors, 135 deg apart: evenly spaced "
        "vectors, but not a direct turn: rotvec_lerp's "
        f"{measured_path('rotvec_lerp', R0, R1)}",
        "rotvec_lerp",
    )
    # Pitch from 0 to 100 degrees about y: the turn passes the ZYX lock at pitch 90, and the end's
    # canonical angles are (180, 80, 180).  Euler lerp swings yaw and roll half a turn each, and
    # slows down as its pitch nears the lock (the lecture: jerky near gimbal lock).
    R0, R1 = np.eye(3), rot.rot_y(np.radians(100.0))
    cases["near-gimbal-lock"] = Preset(
        R0,
        R1,
        f"pitch 0 to 100 deg, past the lock at 90: the end's ZYX angles are "
        f"{zyx(R1)}, so Euler lerp swings yaw and roll half a turn: its "
        f"{measured_path('euler_lerp', R0, R1)}, its "
        f"{measured_speed('euler_lerp', R0, R1)} (slowest near the lock)",
        "euler_lerp",
    )
    q0, q1 = np.array([0.8, 0.0, 0.0, 0.6]), np.array([0.3, 0.0, 0.3, -0.9])
    cases["dot-below-zero"] = Preset(
        rot.quat_to_matrix(q0),
        rot.quat_to_matrix(q1),
        f"q0 . q1 = {q0 @ q1:.2f} < 0: without the shortest-path switch the quaternion methods go the long way",
        "nlerp",
    )
    R0, R1 = np.eye(3), rot.axis_angle_to_matrix([1.0, 1.0, 0.0], np.radians(179.0))
    det = np.linalg.det(interp.interpolate("matrix_lerp", R0, R1, 0.5))
    cases["near-half-turn"] = Preset(
        R0,
        R1,
        f"a near half-turn: element-wise lerp nearly collapses the cube (det M = {det:.4f} at t = 0.5)",
        "matrix_lerp",
    )
    return cases


#: The lecture's cases: name -> Preset(R0, R1, what it shows, the view drawn big).
PRESETS = _lecture_cases()


@dataclass
class InterpolateSettings:
    """The interpolation lab's section of the state: the two ends, t, the methods shown."""

    start_wxyz: tuple = setting((1.0, 0.0, 0.0, 0.0), Vector(4))
    end_wxyz: tuple = setting(_quat(rot.rot_x(np.pi / 2)), Vector(4))
    t: float = setting(0.5, Number(0.0, 1.0))
    playing: bool = setting(False, Boolean())
    speed_per_s: float = setting(0.25, Number(0.01, 10.0))  # t per second: 4 s from start to end
    loop: bool = setting(True, Boolean())  # start again at t = 0 after t = 1
    shortest: bool = setting(True, Boolean())  # the quaternion methods flip q1 when q0 . q1 < 0
    slerp: bool = setting(True, Boolean())  # one switch per method: shown or not
    nlerp: bool = setting(True, Boolean())
    quat_lerp: bool = setting(True, Boolean())
    matrix_lerp: bool = setting(True, Boolean())
    euler_lerp: bool = setting(True, Boolean())
    rotvec_lerp: bool = setting(True, Boolean())
    focus: str = setting("", Choice("", *interp.METHODS))  # the method drawn big ("": all the same size)

    def check_together(self, name):
        for field in ("start_wxyz", "end_wxyz"):
            if not any(getattr(self, field)):
                raise SettingsError(f"field '{name}.{field}' is the zero quaternion, which is no rotation")

    def methods(self):
        return tuple(m for m in interp.METHODS if getattr(self, m))

    def ends(self):
        """(R0, R1): the start and end rotation matrices."""
        return rot.quat_to_matrix(self.start_wxyz), rot.quat_to_matrix(self.end_wxyz)


def current_preset(settings):
    """The name of the preset whose two ends the settings hold (to 1e-9), or None."""
    R0, R1 = settings.ends()
    for name, preset in PRESETS.items():
        if np.allclose(R0, preset.R0, atol=1e-9) and np.allclose(R1, preset.R1, atol=1e-9):
            return name
    return None


def apply_preset(settings, name):
    if name not in PRESETS:
        raise ValueError(f"unknown preset {name!r}; the presets are {', '.join(PRESETS)}")
    preset = PRESETS[name]
    settings.start_wxyz, settings.end_wxyz = _quat(preset.R0), _quat(preset.R1)
    settings.focus = preset.focus


@lru_cache(maxsize=32)
def curves(start_wxyz, end_wxyz, order, intrinsic, shortest):
    """Everything the trails and charts need, for SAMPLES values of t; computed once per input.

    {method: {"t", "matrices", "trail" (the centre of the cube trailed_cube names), "speed" (t_mid, rad per unit t),
    "to_end" (geodesic angle to R1 of the nearest rotation), "path_ratio" (the path's length over the direct
    turn, viewer.interpolation.path_length), "speed_ratio" (fastest over slowest), "q_norm" (quat_lerp's |q|),
    "orthogonality" and "det" (matrix_lerp's)}}.
    """
    R0, R1 = rot.quat_to_matrix(start_wxyz), rot.quat_to_matrix(end_wxyz)
    t = np.linspace(0.0, 1.0, SAMPLES)
    tracked = parts.CUBE_SCALE * np.array(parts.CUBE_CENTERS[trailed_cube(R0, R1)])
    out = {}
    for method in interp.METHODS:
        M = prepared(start_wxyz, end_wxyz, order, intrinsic, shortest).at(method, t)
        nearest = rot.orthonormalize(M)
        orthogonality, det = rot.rotation_defects(M)
        turn = rot.geodesic_angle(R0, R1)
        entry = {
            "t": t,
            "matrices": M,
            "trail": M @ tracked,
            "speed": interp.angular_speed(M, t),
            "to_end": rot.geodesic_angle(nearest, np.broadcast_to(R1, nearest.shape)),
            "path_ratio": interp.path_length(M) / turn if turn > 0 else np.inf,
            "speed_ratio": interp.speed_ratio(M, t),
            "orthogonality": orthogonality,
            "det": det,
        }
        if method == "quat_lerp":
            q0, q1 = rot.matrix_to_quat(R0), rot.matrix_to_quat(R1)
            entry["q_norm"] = np.linalg.norm(rot.lerp_quat(q0, q1, t, shortest=shortest), axis=-1)
        out[method] = entry
    return out


def trailed_cube(R0, R1):
    """The cube whose trail shows most: the red one, unless it sits on slerp's axis (then the one farthest from it)."""
    axis, angle = rot.matrix_to_axis_angle(R0.T @ R1)

    def distance_from_axis(name):
        c = np.array(parts.CUBE_CENTERS[name])
        return np.linalg.norm(c - np.dot(c, axis) * axis)

    if angle < 1e-9 or distance_from_axis("red") > 0.5 * parts.CUBE_OFFSET:
        return "red"
    return max(("green", "blue"), key=distance_from_axis)


@lru_cache(maxsize=8)
def prepared(start_wxyz, end_wxyz, order, intrinsic, shortest):
    """The two ends made ready for every method (viewer.interpolation.Interpolation): once per input."""
    R0, R1 = rot.quat_to_matrix(start_wxyz), rot.quat_to_matrix(end_wxyz)
    return interp.Interpolation(R0, R1, order=order, intrinsic=intrinsic, shortest=shortest)


@lru_cache(maxsize=8)
def at_t(start_wxyz, end_wxyz, order, intrinsic, shortest, t):
    """{method: its matrix at t} and quat_lerp's |q| at t: made once per t (a paused lab costs nothing)."""
    ends = prepared(start_wxyz, end_wxyz, order, intrinsic, shortest)
    matrices = {m: ends.at(m, t) for m in interp.METHODS}
    return matrices, float(np.linalg.norm(rot.lerp_quat(ends.q0, ends.q1, t, shortest=False)))


def session_curves(state):
    s = state.settings(InterpolateSettings)
    return curves(tuple(s.start_wxyz), tuple(s.end_wxyz), state.euler.order, state.euler.intrinsic, s.shortest)


COLUMNS = 2  # views a row without a big view: at 1600x1000 beside the panels each is 570 px wide
FOCUS_WIDTH = 0.6  # of the frame, the big view's; the others share the column right of it (456 px wide there)


def layout(methods, focus=""):
    """Viewports (x, y, w, h as fractions of the frame, from the top-left) for the views of ``methods``.

    With ``focus`` one of them: that view is big on the left (the whole height,
    FOCUS_WIDTH of the width) and the others are stacked in the column right of
    it.  Otherwise a grid of up to COLUMNS a row, filled row by row from the top.
    """
    n = len(methods)
    if focus in methods and n > 1:
        others = [m for m in methods if m != focus]
        rows = len(others)
        return [
            (0.0, 0.0, FOCUS_WIDTH, 1.0)
            if m == focus
            else (FOCUS_WIDTH, others.index(m) / rows, 1.0 - FOCUS_WIDTH, 1.0 / rows)
            for m in methods
        ]
    columns = min(n, COLUMNS)
    rows = -(-n // columns)
    return [((k % columns) / columns, (k // columns) / rows, 1.0 / columns, 1.0 / rows) for k in range(n)]


def caption(method, M, q_norm, path_ratio):
    """A view's caption: the method and the number that shows what goes wrong.

    matrix_lerp: det M at t; quat_lerp: |q| at t; euler_lerp and rotvec_lerp: the whole path's
    length over the direct turn (1.00 when the method takes the direct turn, as slerp does).
    """
    if method == "matrix_lerp":
        return f"matrix_lerp   det {fixed(np.linalg.det(M), 2)}"
    if method == "quat_lerp":
        return f"quat_lerp   |q| {q_norm:.2f}"
    if method in ("euler_lerp", "rotvec_lerp") and np.isfinite(path_ratio):
        return f"{method}   path {path_ratio:.2f}x"
    return method


def caption_size(viewport, ui_scale):
    """A view's caption height in pixels: 15 at UI scale 1, less in a view narrower than half the frame.

    The column beside a big view is 0.4 of the frame: its captions are 12 px, so that
    'rotvec_lerp   path 3.25x' still fits in it at UI scale 2 beside the panels.
    """
    return 15.0 * ui_scale * min(1.0, viewport[2] / 0.5)


def build_scene(state, settings, t):
    """One labelled view per method shown, each with its cubes at the settings' t and its trail."""
    display = state.display
    key = (
        tuple(settings.start_wxyz),
        tuple(settings.end_wxyz),
        state.euler.order,
        state.euler.intrinsic,
        settings.shortest,
    )
    data = session_curves(state)
    ends = prepared(*key)
    camera = sd.ViewCamera.orbit(state.camera)
    matrices, q_norm = at_t(*key, settings.t)
    slerp_now = matrices["slerp"]
    methods = settings.methods() or ("slerp",)
    # slerp's axis in the world, the same in every view
    axis_arrow = (
        parts.arrow(parts.frame_along(ends.R0 @ ends.slerp_axis), 1.6, 0.016, AXIS_COLOR, unlit=0.3)
        if ends.relative_angle > 1e-9
        else []
    )
    views = []
    for method, viewport in zip(methods, layout(methods, settings.focus)):
        M = matrices[method]
        model = np.eye(4)
        model[:3, :3] = M
        items = parts.lecture_cubes(model)
        if method != "slerp":
            slerp_model = np.eye(4)
            slerp_model[:3, :3] = slerp_now
            items += parts.lecture_cubes(slerp_model, alpha=0.22)
            items.append(sd.Polyline(data["slerp"]["trail"], (0.55, 0.55, 0.58, 0.8), width=2.0))
        items.append(sd.Polyline(data[method]["trail"], COLORS[method], width=3.0 * display.ui_scale))
        items += axis_arrow
        if display.show_global_axes:
            items += parts.global_axes()
        if display.show_grid:
            items.append(parts.ground_grid(display.background))
        text = "dark" if display.background == "light" else "light"
        views.append(
            sd.View(
                camera,
                items,
                viewport=viewport,
                label=caption(method, M, q_norm, data[method]["path_ratio"]),
                label_size=caption_size(viewport, display.ui_scale),
                label_color=parts.BACKGROUNDS[text] + (1.0,),
            )
        )
    return sd.Scene(views, background=parts.BACKGROUNDS[display.background])


def advance(session, settings, dt):
    """Move t on at the set speed; at the end start again (loop) or stop."""
    if not settings.playing or dt <= 0:
        return
    t = settings.t + settings.speed_per_s * dt
    if t > 1.0:
        if settings.loop:
            t %= 1.0
        else:
            t, settings.playing = 1.0, False
    settings.t = float(t)


def is_animating(settings):
    return settings.playing


def play(settings):
    """Play t; from the end again when it stopped there (loop off)."""
    if settings.t >= 1.0 and not settings.loop:
        settings.t = 0.0
    settings.playing = True


def status(state, settings):
    return {"t": settings.t, "methods": list(settings.methods()), "playing": settings.playing}


def _toggle_play(ui, key, shift):
    settings = ui.state.settings(InterpolateSettings)
    if settings.playing:
        settings.playing = False
    else:
        play(settings)


KEYS = (KeyBinding(("space",), "space", "play / pause t", _toggle_play),)


# --------------------------------------------------------------------------
# The command line: --preset, --t, --methods (added to `snapshot` by the CLI through the registry)
# --------------------------------------------------------------------------


def _t_value(text):
    import argparse

    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"t must be a number from 0 to 1, got {shown(text)}") from None
    if not 0.0 <= value <= 1.0:  # also refuses nan
        raise argparse.ArgumentTypeError(f"t must be from 0 to 1, got {shown(text)}")
    return value


def _method_list(text):
    import argparse

    names = [n.strip() for n in text.split(",") if n.strip()]
    unknown = [n for n in names if n not in interp.METHODS]
    if unknown or not names:
        raise argparse.ArgumentTypeError(
            f"unknown method {shown((unknown or [text])[0])}; the methods are {', '.join(interp.METHODS)}"
        )
    return names


def add_arguments(group):
    group.add_argument("--preset", choices=tuple(PRESETS), help="start and end from one of the lecture's cases")
    group.add_argument("--t", type=_t_value, metavar="T", help="the interpolation parameter, 0 to 1")
    group.add_argument(
        "--methods",
        type=_method_list,
        metavar="M1,M2",
        help="the methods shown, comma-separated: " + ",".join(interp.METHODS),
    )


def apply_arguments(state, args):
    """Take --preset, --t and --methods into the state (any of them chooses this mode)."""
    given = [a for a in (args.preset, args.t, args.methods) if a is not None]
    if not given:
        return
    state.mode = "interpolate"
    settings = state.settings(InterpolateSettings)
    if args.preset:
        apply_preset(settings, args.preset)
    if args.t is not None:
        settings.t = args.t
    if args.methods:
        for method in interp.METHODS:
            setattr(settings, method, method in args.methods)
