"""The options several commands share, and the one path from options to a state (:func:`state_from_args`).

Angles on the command line are in degrees.  A command has only some of the
options; :func:`state_from_args` takes those it has and leaves ``args`` as
it was.
"""

import argparse
import os

import numpy as np

from .. import modes
from .. import rotations as rot
from ..antialiasing import ANTIALIASING_CHOICES
from ..messages import shown
from ..representations import wrap180
from ..state import MSAA_CHOICES, UI_SCALE_RANGE
from .common import CommandError


def size(text):
    """``--size WxH``: (width, height), each from 1 to 8192."""
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must look like 640x480, got {shown(text)}") from None
    if not (1 <= width <= 8192 and 1 <= height <= 8192):
        raise argparse.ArgumentTypeError(f"width and height must be from 1 to 8192, got {shown(text)}")
    return width, height


def seconds(text):
    """``--time SECONDS``: from 0 to 1e6."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"time must be a number of seconds, got {shown(text)}") from None
    if not (0.0 <= value <= 1e6):  # also refuses nan and inf
        raise argparse.ArgumentTypeError(f"time must be from 0 to 1e6 seconds, got {shown(text)}")
    return value


def checked_ui_scale(args):
    """``--ui-scale`` checked against its range (it is not None)."""
    low, high = UI_SCALE_RANGE
    if not low <= args.ui_scale <= high:  # also refuses nan
        raise CommandError(f"--ui-scale must be from {low} to {high}, got {args.ui_scale}")
    return float(args.ui_scale)


def example_names():
    from ..state_file import example_names as names

    return names()


def add_state_option(parser, help):
    parser.add_argument("--state", metavar="FILE.json", help=help + ", ".join(example_names()))


def add_mode_option(parser):
    listing = "; ".join(f"{m.name}: {m.summary}" for m in modes.REGISTRY.values())
    parser.add_argument("--mode", choices=modes.names(), help=f"the teaching mode ({listing})")


def add_mode_options(parser):
    """Each mode's own options (the registry's ``add_arguments``), a group each; they choose that mode."""
    for mode in modes.REGISTRY.values():
        if mode.add_arguments:
            mode.add_arguments(parser.add_argument_group(f"{mode.name} mode ({mode.summary})"))
    parser.set_defaults(mode_options=True)  # state_from_args hands them to the modes' apply_arguments


def add_orientation_options(parser):
    """--euler / --quat / --axis-angle / --rotvec and --extrinsic: one orientation (snapshot, convert)."""
    which = parser.add_mutually_exclusive_group()
    which.add_argument(
        "--euler",
        nargs=4,
        metavar=("ORDER", "A", "B", "C"),
        help="Euler angles in degrees, ORDER one of " + " ".join(rot.EULER_ORDERS),
    )
    which.add_argument("--quat", nargs=4, metavar=("W", "X", "Y", "Z"), help="quaternion, scalar first (normalised)")
    which.add_argument(
        "--axis-angle",
        nargs=4,
        metavar=("X", "Y", "Z", "ANGLE"),
        help="rotation axis (normalised) and angle in degrees",
    )
    which.add_argument(
        "--rotvec", nargs=3, metavar=("X", "Y", "Z"), help="rotation vector, its length the angle in degrees"
    )
    parser.add_argument(
        "--extrinsic", action="store_true", help="with --euler: rotate about the fixed global axes (default: intrinsic)"
    )


def add_window_display_options(parser):
    parser.add_argument("--hide-panels", action="store_true", help="start with the panel column hidden (Tab shows it)")
    parser.add_argument(
        "--samples",
        type=int,
        choices=MSAA_CHOICES,
        help="MSAA samples of the scene (default: the state's, 4); 0: no anti-aliasing",
    )
    parser.add_argument(
        "--antialiasing",
        choices=ANTIALIASING_CHOICES,
        metavar="WHEN",
        help="when the scene is anti-aliased: "
        + ", ".join(f"'{c}'" for c in ANTIALIASING_CHOICES)
        + " (default: the state's, auto = 'when still' on software OpenGL, else 'every frame')",
    )


def add_probe_options(parser):
    """The window's options for tests and benchmarks (viewer.window_probe)."""
    testing = parser.add_argument_group("for tests and benchmarks")
    testing.add_argument("--status-file", metavar="FILE.json", help="write a JSON status after every frame")
    testing.add_argument("--exit-after-frames", type=int, metavar="N", help="close after N frames")
    testing.add_argument("--frame-times", metavar="FILE", help="write each frame's time (ms) at exit")


def _floats(values, option):
    try:
        return [float(v) for v in values]
    except ValueError:
        raise CommandError(f"{option} takes numbers, got {shown(' '.join(values))}") from None


def reduced_deg(angles):
    """Angles in degrees reduced exactly into (-180, 180] (:func:`viewer.representations.wrap180`);
    NaN and inf are left as they are, for the rotations' own error message."""
    values = np.asarray(angles, dtype=float)
    return wrap180(values) if np.all(np.isfinite(values)) else values


def reduced_rotvec_deg(rotvec):
    """A rotation vector in degrees with its length reduced exactly into [0, 180] (its direction kept,
    flipped when the reduced angle is negative): 1e10 degrees about x is -80 about x, i.e. 80 about -x."""
    v = np.asarray(rotvec, dtype=float)
    scale = np.abs(v).max()
    if scale == 0.0 or not np.isfinite(scale):
        return v
    angle = scale * np.linalg.norm(v / scale)  # no overflow for lengths near 1.8e308
    return v if angle <= 180.0 else v * (float(wrap180(angle)) / angle)


def orientation_from_args(args):
    """(the rotation matrix asked for by --euler / --quat / --axis-angle / --rotvec, (order, intrinsic)
    for --euler else None), or None when none of them is given (or the command has none).

    Angles are reduced exactly into (-180, 180] (:func:`reduced_deg`) before they
    become radians: 1e10 degrees is the rotation by exactly -80 degrees."""
    option = next((name for name in ("euler", "quat", "axis_angle", "rotvec") if getattr(args, name, None)), "")
    try:
        if option == "euler":
            order, *angles = args.euler
            values = _floats(angles, "--euler")
            intrinsic = not args.extrinsic
            return rot.euler_to_matrix(np.radians(reduced_deg(values)), order, intrinsic=intrinsic), (order, intrinsic)
        if option == "quat":
            return rot.quat_to_matrix(_floats(args.quat, "--quat")), None
        if option == "axis_angle":
            x, y, z, angle = _floats(args.axis_angle, "--axis-angle")
            if not any((x, y, z)):  # no axis: the rotations' own message for any angle but 0 (360 too)
                return rot.axis_angle_to_matrix([x, y, z], np.radians(angle)), None
            return rot.axis_angle_to_matrix([x, y, z], np.radians(reduced_deg(angle))), None
        if option == "rotvec":
            return rot.rotvec_to_matrix(np.radians(reduced_rotvec_deg(_floats(args.rotvec, "--rotvec")))), None
    except ValueError as exc:
        raise CommandError(f"--{option.replace('_', '-')}: {exc}") from None
    return None


#: The options that set a field of the state, and the field (camera.*) they set.
_CAMERA_OPTIONS = (
    ("azimuth", "azimuth_deg"),
    ("elevation", "elevation_deg"),
    ("distance", "distance"),
    ("fov", "fovy_deg"),
)
_DISPLAY_VALUES = (
    ("background", "background"),
    ("samples", "msaa_samples"),
    ("antialiasing", "antialiasing"),
    ("ui_scale", "ui_scale"),
)
_HIDE_FLAGS = ("global_axes", "local_axes", "grid", "cubes")  # --no-grid: display.show_grid = False
_FIELD_FLAGS = {
    "camera.azimuth_deg": "--azimuth",
    "camera.elevation_deg": "--elevation",
    "camera.distance": "--distance",
    "camera.fovy_deg": "--fov",
    "display.ui_scale": "--ui-scale",
}


def state_from_args(args, new_file_ok=False):
    """The ViewerState the command's options ask for; CommandError (one line) when one is wrong.

    First the ``--state`` file's state, or a new one (``new_file_ok``: also when
    that file does not exist yet, the window's ctrl+S saves there); then, on
    top, each option the command has and was given: the modes' own options,
    ``--mode``, the orientation, the camera and the display.  The result is
    checked by the state file's rules (NaN, inf and ranges included), the
    message naming the option.  ``args`` is not changed.
    """
    from ..state import StateError, ViewerState
    from ..state_file import load_state, resolve_state_path, state_from_dict, state_to_dict

    def given(name):  # the option's value; None when not given, or when the command has no such option
        return getattr(args, name, None)

    try:
        path = resolve_state_path(args.state) if given("state") else None
        state = load_state(path) if path and (not new_file_ok or os.path.exists(path)) else ViewerState()
    except StateError as exc:
        raise CommandError(str(exc)) from None
    if given("mode_options"):
        for mode in modes.REGISTRY.values():  # a mode's own options (they choose that mode)
            if mode.apply_arguments:
                mode.apply_arguments(state, args)
    if given("mode"):
        state.mode = args.mode
    chosen = orientation_from_args(args)
    if chosen is not None:
        state.orientation, euler = chosen
        state.euler.angles_deg = None
        state.quaternion_wxyz = None
        if given("quat"):  # its sign too: -q is the same orientation, and the panels show the one given
            q = np.asarray(args.quat, dtype=float)
            state.quaternion_wxyz = tuple(float(v) for v in q / np.linalg.norm(q))
        if euler:  # keep the angles as given: at gimbal lock the matrix alone cannot tell them
            state.euler.order, state.euler.intrinsic = euler
            state.euler.angles_deg = tuple(float(a) for a in args.euler[1:])
    for option, attribute in _CAMERA_OPTIONS:
        if given(option) is not None:
            setattr(state.camera, attribute, given(option))
    for flag in _HIDE_FLAGS:
        if given(f"no_{flag}"):
            setattr(state.display, f"show_{flag}", False)
    for option, attribute in _DISPLAY_VALUES:
        if given(option) is not None:
            setattr(state.display, attribute, given(option))
    # One set of rules for every field: the state file's (NaN, inf and ranges included).
    try:
        return state_from_dict(state_to_dict(state))
    except StateError as exc:
        message = str(exc)
        for field, flag in _FIELD_FLAGS.items():
            message = message.replace(f"field '{field}'", flag)
        raise CommandError(message) from None
