"""The command line: ``python -m viewer [command] [options]``.

Angles on the command line are in degrees.  Bad input prints one clear line
to stderr and exits with code 2, with no traceback: argparse's errors too
(the line names the option and what it takes; ``--help`` shows the usage).
Numbers may be negative in any notation (``-1e1``, ``-.5``, ``-inf`` is
refused as not finite, not as an unknown option).  Ctrl+C exits with code 130
and one line.  Once a command's files are written, a closed or full stdout
does not make it fail.
"""

import argparse
import os
import re
import sys

import numpy as np

from . import __version__, modes
from . import rotations as rot
from .messages import VALUE_CHARS, fixed, one_line, shown
from .antialiasing import ANTIALIASING_CHOICES
from .state import MSAA_CHOICES, UI_SCALE_RANGE


class CommandError(Exception):
    """A user-facing error: printed as one line, exit code 2."""


# A value that starts with "-" is a number, not an option, if it reads as one
# (argparse alone takes only -1 and -1.5 for numbers, not -1e1, -.5e-3 or -inf).
_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|infinity|nan)$", re.IGNORECASE)


class _Parser(argparse.ArgumentParser):
    """argparse, but an error is a CommandError (one line) that names the option and what it takes."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = _NEGATIVE_NUMBER

    def error(self, message):
        match = re.match(r"argument ([^:]+): ", message)
        action = self._option_string_actions.get(match.group(1).split("/")[-1]) if match else None
        takes = ""
        if action is not None and action.nargs != 0 and "choose from" not in message:
            metavar = self._get_formatter()._format_args(action, action.dest.upper())
            takes = f" ({action.option_strings[-1]} {metavar})"
        message = re.sub(r"'[^']{%d,}'" % (VALUE_CHARS - 1), lambda m: shown(m.group()[1:-1]), message)
        raise CommandError(f"{message}{takes}; see {self.prog} --help")


def _size(text):
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must look like 640x480, got {shown(text)}") from None
    if not (1 <= width <= 8192 and 1 <= height <= 8192):
        raise argparse.ArgumentTypeError(f"width and height must be from 1 to 8192, got {shown(text)}")
    return width, height


def _orientation_from_args(args):
    """The rotation matrix asked for by --euler / --quat / --axis-angle / --rotvec, or None."""
    option = next((name for name in ("euler", "quat", "axis_angle", "rotvec") if getattr(args, name)), None)
    try:
        if args.euler:
            order, *angles = args.euler
            values = _floats(angles, "--euler")
            intrinsic = not args.extrinsic
            return rot.euler_to_matrix(np.radians(values), order, intrinsic=intrinsic), (order, intrinsic)
        if args.quat:
            return rot.quat_to_matrix(_floats(args.quat, "--quat")), None
        if args.axis_angle:
            x, y, z, angle = _floats(args.axis_angle, "--axis-angle")
            return rot.axis_angle_to_matrix([x, y, z], np.radians(angle)), None
        if args.rotvec:
            return rot.rotvec_to_matrix(np.radians(_floats(args.rotvec, "--rotvec"))), None
    except ValueError as exc:
        raise CommandError(f"--{option.replace('_', '-')}: {exc}") from None
    return None


def _floats(values, option):
    try:
        return [float(v) for v in values]
    except ValueError:
        raise CommandError(f"{option} takes numbers, got {shown(' '.join(values))}") from None


def _state_from_args(args):
    from .state import StateError, ViewerState
    from .state_file import load_state, resolve_state_path, state_from_dict, state_to_dict

    state = load_state(resolve_state_path(args.state)) if args.state else ViewerState()
    for mode in modes.REGISTRY.values():  # a mode's own options (they choose that mode)
        if mode.apply_arguments:
            mode.apply_arguments(state, args)
    if args.mode:
        state.mode = args.mode
    chosen = _orientation_from_args(args)
    if chosen is not None:
        state.orientation, euler = chosen
        state.euler.angles_deg = None
        if euler:  # keep the angles as given: at gimbal lock the matrix alone cannot tell them
            state.euler.order, state.euler.intrinsic = euler
            state.euler.angles_deg = tuple(float(a) for a in args.euler[1:])
    camera = state.camera
    for option, attribute in (("azimuth", "azimuth_deg"), ("elevation", "elevation_deg"),
                              ("distance", "distance"), ("fov", "fovy_deg")):
        value = getattr(args, option)
        if value is not None:
            setattr(camera, attribute, value)
    display = state.display
    for flag in ("global_axes", "local_axes", "grid", "cubes"):
        if getattr(args, f"no_{flag}"):
            setattr(display, f"show_{flag}", False)
    if args.background:
        display.background = args.background
    if args.samples is not None:
        display.msaa_samples = args.samples
    if args.ui_scale is not None:
        display.ui_scale = args.ui_scale
    # One set of rules for every field: the state file's (NaN, inf and ranges included).
    try:
        return state_from_dict(state_to_dict(state))
    except StateError as exc:
        flags = {"camera.azimuth_deg": "--azimuth", "camera.elevation_deg": "--elevation",
                 "camera.distance": "--distance", "camera.fovy_deg": "--fov", "display.ui_scale": "--ui-scale"}
        message = str(exc)
        for field, flag in flags.items():
            message = message.replace(f"field '{field}'", flag)
        raise CommandError(message) from None


def _headless_renderer():
    """A HeadlessRenderer, or CommandError saying why none can be made here."""
    from .headless import HeadlessRenderer, HeadlessUnavailable
    from .render.shaders import ShaderError

    try:
        return HeadlessRenderer()
    except (HeadlessUnavailable, ShaderError) as exc:
        raise CommandError(str(exc)) from None


def _snapshot(args):
    from .state import StateError

    try:
        state = _state_from_args(args)
    except StateError as exc:
        raise CommandError(str(exc)) from None
    outputs = [path for path in (args.out, args.save_state) if path]
    _check_outputs(outputs)  # before the slow part: a bad path fails at once

    import json

    from .headless import png_bytes
    from .state_file import state_to_dict

    renderer = _headless_renderer()
    try:
        png = _rendered(lambda: png_bytes(renderer.render(state, args.size, panels=args.panels, time=args.time)),
                        args.size, state.display.msaa_samples)
    finally:
        renderer.release()
    files = [(args.out, png)]
    if args.save_state:
        files.append((args.save_state, (json.dumps(state_to_dict(state), indent=2) + "\n").encode("utf-8")))
    _write(files)
    report(f"wrote {' and '.join(outputs)} ({args.size[0]}x{args.size[1]})")
    return 0


def _cannot_write(exc):
    return CommandError(f"cannot write {exc.filename}: {exc.strerror or exc}")


def _check_outputs(paths):
    """CommandError for the first of ``paths`` that cannot be written (see viewer.files.check_outputs)."""
    from .files import check_outputs

    try:
        check_outputs(paths)
    except OSError as exc:
        raise _cannot_write(exc) from None


def _write(files):
    """Write every (path, bytes) of ``files``, all or nothing; CommandError says which failed and why."""
    from .files import write_files

    try:
        write_files(files)
    except OSError as exc:
        raise _cannot_write(exc) from None


def _rendered(render, size, samples=0):
    """``render()``, with a frame that the GL driver or the memory cannot hold as a CommandError
    that says which size failed and what to try."""
    from .render import FrameTooLarge

    try:
        return render()
    except (FrameTooLarge, MemoryError) as exc:
        why = exc if isinstance(exc, FrameTooLarge) else f"not enough memory for a {size[0]}x{size[1]} frame"
        fewer = ", or --samples 0" if samples else ""
        raise CommandError(f"{why}; try a smaller --size{fewer}") from None


def _window(args, lesson_path=None, lesson_step=0):
    import logging

    from .app import WindowOptions, WindowUnavailable, run_window
    from .state import StateError, ViewerState
    from .state_file import EXAMPLES_DIR, load_state, resolve_state_path

    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    logging.getLogger("viewer").setLevel(logging.INFO)
    try:
        path = resolve_state_path(args.state) if args.state else None
        # A --state file that does not exist yet is where ctrl+S will save.
        state = load_state(path) if path and os.path.exists(path) else ViewerState()
    except StateError as exc:
        raise CommandError(str(exc)) from None
    if path and os.path.exists(path) and os.path.samefile(os.path.dirname(os.path.realpath(path)), EXAMPLES_DIR):
        args.state = os.path.basename(path)  # ctrl+S saves a copy here, never over the shipped example
    if args.mode:
        state.mode = args.mode
    if args.ui_scale is not None:
        state.display.ui_scale = _ui_scale(args)
    if args.samples is not None:
        state.display.msaa_samples = args.samples
    if args.antialiasing is not None:
        state.display.antialiasing = args.antialiasing
    if args.screenshot_dir and not os.path.isdir(args.screenshot_dir):
        raise CommandError(f"--screenshot-dir {args.screenshot_dir} is not a folder")
    if args.exit_after_frames is not None and args.exit_after_frames < 1:
        raise CommandError(f"--exit-after-frames must be at least 1, got {args.exit_after_frames}")
    _check_outputs([path for path in (args.status_file, args.frame_times) if path])
    options = WindowOptions(size=args.size or (1280, 800), fullscreen=args.fullscreen, state_path=args.state,
                            screenshot_dir=args.screenshot_dir or ".", status_file=args.status_file,
                            exit_after_frames=args.exit_after_frames, frame_times_file=args.frame_times,
                            play=args.play, lesson_path=lesson_path, lesson_step=lesson_step,
                            panels_shown=not args.hide_panels)
    from .render.shaders import ShaderError

    try:
        return run_window(state, options)
    except (WindowUnavailable, ShaderError) as exc:
        hint = (f" A lesson renders without a window too: python -m viewer lesson {lesson_path} --snapshot DIR"
                if lesson_path and isinstance(exc, WindowUnavailable) else "")
        raise CommandError(f"{exc}{hint}") from None


def _ui_scale(args):
    """``--ui-scale`` checked against its range (it is not None)."""
    low, high = UI_SCALE_RANGE
    if not low <= args.ui_scale <= high:  # also refuses nan
        raise CommandError(f"--ui-scale must be from {low} to {high}, got {args.ui_scale}")
    return float(args.ui_scale)


def _seconds(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"time must be a number of seconds, got {shown(text)}") from None
    if not (0.0 <= value <= 1e6):  # also refuses nan and inf
        raise argparse.ArgumentTypeError(f"time must be from 0 to 1e6 seconds, got {shown(text)}")
    return value


def _example_names():
    from .state_file import example_names

    return example_names()


def _add_mode_option(parser):
    listing = "; ".join(f"{m.name}: {m.summary}" for m in modes.REGISTRY.values())
    parser.add_argument("--mode", choices=modes.names(), help=f"the teaching mode ({listing})")


def _check(args):
    if args.path:
        from .exercises import check_file
        from .lesson_player import LessonError

        try:
            return check_file(args.path)
        except LessonError as exc:
            return _lesson_failed(exc, args)
    from .selfcheck import run_self_check

    print(f"rotation-viewer {__version__}: self-check of the math core (viewer.rotations)")
    return 0 if run_self_check() else 1


def _lesson_failed(exc, args):
    """A lesson's error on one line (its traceback first with --traceback); exit code 2."""
    if args.traceback and exc.details:
        print(exc.details.rstrip(), file=sys.stderr)
    print(f"error: {exc}", file=sys.stderr)
    return 2


def _lesson(args):
    from .lesson_player import LessonError

    exports = [flag for flag in ("snapshot", "handout", "record") if getattr(args, flag)]
    if not exports:
        if args.seconds is not None or args.fps is not None:
            raise CommandError("--seconds and --fps go with --record FILE.gif")
        return _lesson_window(args)
    from .lesson_export import GIF_FPS_RANGE

    if args.record and args.step is None:
        raise CommandError("--record needs --step N: the step whose animation to record")
    if not args.record and (args.step is not None or args.seconds is not None or args.fps is not None):
        raise CommandError("--snapshot and --handout draw every step: --step, --seconds and --fps go with --record")
    low, high = GIF_FPS_RANGE
    if args.fps is not None and not (low <= args.fps <= high):
        raise CommandError(f"--fps must be from {low:g} to {high:g} (a GIF counts in hundredths of a second), "
                           f"got {args.fps}")
    if args.seconds is not None and not (0.0 < args.seconds <= 600.0):
        raise CommandError(f"--seconds must be from 0 to 600, got {args.seconds}")
    ui_scale = 1.0 if args.ui_scale is None else _ui_scale(args)
    if args.record:
        _check_outputs([args.record])
    else:
        folder = args.snapshot or args.handout
        if os.path.exists(folder) and not os.path.isdir(folder):
            raise CommandError(f"cannot write into {folder}: it exists and is not a folder")
        parent = os.path.dirname(os.path.abspath(folder))
        if not os.path.isdir(parent):
            raise CommandError(f"cannot make the folder {folder}: the folder {parent} does not exist")
    renderer = _headless_renderer()
    try:
        return _rendered(lambda: _lesson_export(args, renderer, ui_scale), args.size or (640, 480))
    except LessonError as exc:
        return _lesson_failed(exc, args)
    except OSError as exc:
        raise _cannot_write(exc) from None
    finally:
        renderer.release()


#: Whether stderr's current line may hold an unfinished progress bar (Ctrl+C in the middle of one).
_STDERR = {"mid_line": False}


def _lesson_export(args, renderer, ui_scale=1.0):
    from . import lesson_export

    size = args.size or (640, 480)
    if args.record:
        from tqdm import tqdm

        bars = []

        def progress(done, total):  # a bar on the terminal (stderr), made once the frame count is known
            if not bars:
                _STDERR["mid_line"] = True  # from here until it is closed a bar may stand on stderr's line
                bars.append(tqdm(total=total, desc=f"recording step {args.step}", unit="frame", file=sys.stderr))
            bars[0].update(1)
        try:
            data, frames = lesson_export.record_gif(renderer, args.path, args.step, args.seconds,
                                                    args.fps or 20.0, size, progress, ui_scale)
        finally:
            for bar in bars:
                bar.close()
        _STDERR["mid_line"] = False
        _write([(args.record, data)])
        report(f"wrote {args.record} ({frames} frames, {size[0]}x{size[1]})")
        return 0
    lesson, pictures = lesson_export.render_steps(renderer, args.path, size, captions=not args.handout,
                                                  ui_scale=ui_scale)
    if args.handout:
        paths = lesson_export.write_into_folder(args.handout,
                                                lesson_export.handout_files(args.handout, lesson, pictures))
        report(f"wrote {len(paths) - 1} pictures and {paths[-1]}")
    else:
        paths = lesson_export.write_into_folder(args.snapshot, lesson_export.snapshot_files(args.snapshot, pictures))
        report(f"wrote {len(paths)} pictures to {args.snapshot}")
    return 0


def _lesson_window(args):
    if not os.path.isfile(args.path):
        why = "is not a regular file" if os.path.exists(args.path) else "does not exist"
        raise CommandError(f"the lesson file {args.path} {why}")
    args.state = None
    args.mode = None
    args.play = False
    return _window(args, lesson_path=args.path, lesson_step=(args.step or 1) - 1)


def _add_orientation_options(parser):
    """--euler / --quat / --axis-angle / --rotvec and --extrinsic: one orientation (snapshot, convert)."""
    which = parser.add_mutually_exclusive_group()
    which.add_argument("--euler", nargs=4, metavar=("ORDER", "A", "B", "C"),
                       help="Euler angles in degrees, ORDER one of " + " ".join(rot.EULER_ORDERS))
    which.add_argument("--quat", nargs=4, metavar=("W", "X", "Y", "Z"),
                       help="quaternion, scalar first (normalised)")
    which.add_argument("--axis-angle", nargs=4, metavar=("X", "Y", "Z", "ANGLE"),
                       help="rotation axis (normalised) and angle in degrees")
    which.add_argument("--rotvec", nargs=3, metavar=("X", "Y", "Z"),
                       help="rotation vector, its length the angle in degrees")
    parser.add_argument("--extrinsic", action="store_true",
                        help="with --euler: rotate about the fixed global axes (default: intrinsic)")


def _convert(args):
    """Every representation of one orientation and code that rebuilds it in other libraries."""
    import json

    from . import conventions
    from .state import lecture_orientation

    if args.to is not None and args.to not in conventions.TARGETS:
        raise CommandError(f"--to must be one of {', '.join(conventions.TARGETS)}, got {shown(args.to)}")
    chosen = _orientation_from_args(args)
    R, euler = chosen if chosen is not None else (lecture_orientation(), None)
    if euler and args.order:
        raise CommandError("--order is the output's order for --quat, --axis-angle and --rotvec; --euler has its own")
    order, intrinsic = euler or (args.order or "ZYX", not args.extrinsic)
    if order not in rot.EULER_ORDERS:
        raise CommandError(f"--order must be one of {' '.join(rot.EULER_ORDERS)}, got {shown(order)}")
    angles = [float(a) for a in args.euler[1:]] if args.euler else None
    code = conventions.snippets(R, order, intrinsic, angles)
    if args.json:
        data = {"representations": conventions.representations(R, order, intrinsic),
                "conventions": conventions.conventions(order, intrinsic),
                "misreadings": conventions.misreadings(R, order, intrinsic, angles)}
        data["snippets"] = {args.to: code[args.to]} if args.to else code
        print(json.dumps(data, indent=2))
    elif args.to:
        print(code[args.to], end="")
    else:
        reps = conventions.representations(R, order, intrinsic)
        fmt = lambda values: "(" + ", ".join(fixed(v, 6) for v in values) + ")"
        print("matrix:")
        for row in reps["matrix"]:
            print("  " + fmt(row))
        kind = "intrinsic" if intrinsic else "extrinsic"
        print(f"Euler {order} {kind} (deg): {fmt(reps['euler']['angles_deg'])}")
        print(f"axis-angle: axis {fmt(reps['axis_angle']['axis'])}, angle {reps['axis_angle']['angle_deg']:.6f} deg")
        print(f"rotation vector (deg): {fmt(reps['rotvec_deg'])}")
        print(f"quaternion (w, x, y, z): {fmt(reps['quaternion_wxyz'])}")
        print("\nconventions:")
        for line in conventions.conventions(order, intrinsic):
            print("  " + line)
        print("\nthe same numbers, misread:")
        for line in conventions.misreadings(R, order, intrinsic, angles):
            print("  " + line)
        for target, snippet in code.items():
            print(f"\n--- {target} ---\n{snippet}", end="")
    return 0


def _add_window_display_options(parser):
    parser.add_argument("--hide-panels", action="store_true", help="start with the panel column hidden (Tab shows it)")
    parser.add_argument("--samples", type=int, choices=MSAA_CHOICES,
                        help="MSAA samples of the scene (default: the state's, 4); 0: no anti-aliasing")
    parser.add_argument("--antialiasing", choices=ANTIALIASING_CHOICES, metavar="WHEN",
                        help="when the scene is anti-aliased: " + ", ".join(f"'{c}'" for c in ANTIALIASING_CHOICES)
                        + " (default: the state's, auto = 'when still' on software OpenGL, else 'every frame')")


def build_parser():
    parser = _Parser(
        prog="python -m viewer",
        description="Interactive OpenGL teaching viewer for 3D orientation and rotation.")
    parser.add_argument("--version", action="version", version=f"rotation-viewer {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")

    window = commands.add_parser("window", help="open the interactive window (the default command)",
                                 description="Open the interactive viewer window.")
    window.add_argument("--state", metavar="FILE.json", help="open a saved state (also the file ctrl+S writes), "
                        "or a shipped example by name: " + ", ".join(_example_names()))
    _add_mode_option(window)
    window.add_argument("--size", type=_size, default=(1280, 800), metavar="WxH", help="default 1280x800")
    window.add_argument("--fullscreen", action="store_true")
    window.add_argument("--ui-scale", type=float, help="panel text size, e.g. 2 for a lecture hall")
    window.add_argument("--play", action="store_true", help="start with the mode's animation playing")
    window.add_argument("--screenshot-dir", metavar="DIR", help="where F12 saves screenshots (default: .)")
    _add_window_display_options(window)
    testing = window.add_argument_group("for tests and benchmarks")
    testing.add_argument("--status-file", metavar="FILE.json", help="write a JSON status after every frame")
    testing.add_argument("--exit-after-frames", type=int, metavar="N", help="close after N frames")
    testing.add_argument("--frame-times", metavar="FILE", help="write each frame's time (ms) at exit")
    window.set_defaults(run=_window)

    check = commands.add_parser(
        "check", help="check an exercise (check PATH), or without PATH a self-check of the math",
        description="With PATH: run the exercise cases of a lesson file (one line per case, a hint for "
                    "each wrong answer; exit code 1 if any fails). Without: print the version and a "
                    "self-check of the math core.")
    check.add_argument("path", nargs="?", metavar="PATH", help="a lesson file with exercises")
    check.add_argument("--traceback", action="store_true", help="print the Python traceback of an error")
    check.set_defaults(run=_check)

    lesson = commands.add_parser(
        "lesson", help="run a lesson file in the window, or render it headless",
        description="Open the viewer on a lesson (space / arrows / page up-down move through its steps), "
                    "or render it headless: every step to PNGs, a handout, or one step's animation to a GIF.")
    lesson.add_argument("path", metavar="PATH", help="the lesson file, e.g. lessons/02_euler_angles.py")
    lesson.add_argument("--step", type=int, metavar="N", help="start at step N (with --record: the step to record)")
    lesson.add_argument("--size", type=_size, metavar="WxH", help="default 1280x800 (window), 640x480 (headless)")
    out = lesson.add_mutually_exclusive_group()
    out.add_argument("--snapshot", metavar="DIR", help="render every step headless to DIR/01-name.png, ...")
    out.add_argument("--handout", metavar="DIR", help="the PNGs and DIR/handout.md with the captions")
    out.add_argument("--record", metavar="FILE.gif", help="render one step's animation (--step N) to a GIF")
    lesson.add_argument("--seconds", type=float, metavar="S", help="with --record: how long (default: the step's)")
    lesson.add_argument("--fps", type=float, metavar="F", help="with --record: frames a second (default 20)")
    lesson.add_argument("--traceback", action="store_true", help="print the Python traceback of a lesson's error")
    lesson.add_argument("--fullscreen", action="store_true")
    lesson.add_argument("--ui-scale", type=float, metavar="S",
                        help=f"text size of the labels, captions and panels, {UI_SCALE_RANGE[0]:g} to "
                             f"{UI_SCALE_RANGE[1]:g} (2 for a lecture hall); also headless")
    lesson.add_argument("--screenshot-dir", metavar="DIR", help="where F12 saves screenshots (default: .)")
    _add_window_display_options(lesson)
    testing = lesson.add_argument_group("for tests and benchmarks")
    testing.add_argument("--status-file", metavar="FILE.json", help="write a JSON status after every frame")
    testing.add_argument("--exit-after-frames", type=int, metavar="N", help="close after N frames")
    testing.add_argument("--frame-times", metavar="FILE", help="write each frame's time (ms) at exit")
    lesson.set_defaults(run=_lesson)

    snap = commands.add_parser(
        "snapshot", help="render the scene headless (no display) to a PNG",
        description="Render the viewer's scene headless (EGL on Linux, CGL on macOS, WGL on Windows) to a "
                    "PNG, as the window shows it. "
                    "Angles are in degrees.")
    snap.add_argument("--out", required=True, metavar="FILE.png", help="the PNG to write")
    snap.add_argument("--size", type=_size, default=(640, 480), metavar="WxH", help="default 640x480")
    snap.add_argument("--state", metavar="FILE.json", help="start from a saved viewer state, or a shipped example "
                      "by name: " + ", ".join(_example_names()))
    _add_mode_option(snap)
    snap.add_argument("--time", type=_seconds, default=0.0, metavar="SECONDS",
                      help="draw the frame this many seconds on: the mode's animation, if playing, moves on")
    _add_orientation_options(snap)
    view = snap.add_argument_group("camera (orbit around the origin)")
    view.add_argument("--azimuth", type=float, help="degrees about the world y axis, from +z to +x")
    view.add_argument("--elevation", type=float, help="degrees above the x-z plane")
    view.add_argument("--distance", type=float, help="distance from the origin")
    view.add_argument("--fov", type=float, help="vertical field of view in degrees (default 45)")
    look = snap.add_argument_group("display")
    look.add_argument("--no-global-axes", action="store_true", help="hide the world x/y/z axes")
    look.add_argument("--no-local-axes", action="store_true", help="hide the object's own axes")
    look.add_argument("--no-grid", action="store_true", help="hide the ground grid")
    look.add_argument("--no-cubes", action="store_true", help="hide the four cubes")
    look.add_argument("--background", choices=("light", "dark"))
    look.add_argument("--samples", type=int, choices=MSAA_CHOICES, help="MSAA samples (default 4)")
    look.add_argument("--ui-scale", type=float, metavar="S",
                      help=f"text size of the labels, captions and panels, {UI_SCALE_RANGE[0]:g} to "
                           f"{UI_SCALE_RANGE[1]:g} (2 for a lecture hall)")
    for mode in modes.REGISTRY.values():
        if mode.add_arguments:
            mode.add_arguments(snap.add_argument_group(f"{mode.name} mode ({mode.summary})"))
    snap.add_argument("--panels", action="store_true",
                      help="draw the side panels too: the full window as the viewer shows it")
    snap.add_argument("--save-state", metavar="FILE.json", help="also save the state that was drawn")
    snap.set_defaults(run=_snapshot)

    from .conventions import TARGETS

    convert = commands.add_parser(
        "convert", help="print every representation of an orientation, and code for other libraries",
        description="Print one orientation (the same options as snapshot; default: the lecture's ZYX 30 30 0) "
                    "in every representation, our conventions, and code that rebuilds it in " + ", ".join(TARGETS)
                    + ". Angles are in degrees.")
    _add_orientation_options(convert)
    convert.add_argument("--order", metavar="ORDER",
                         help="the Euler order of the output when the input is not --euler (default ZYX)")
    convert.add_argument("--to", metavar="NAME", help="only this target's code, ready to run: " + ", ".join(TARGETS))
    convert.add_argument("--json", action="store_true", help="machine-readable output")
    convert.set_defaults(run=_convert)
    return parser


def _silence_stdout():
    """Point stdout at the null device, so that Python's flush at exit cannot fail again."""
    if sys.stdout is None:  # started with stdout closed (>&-): nothing to silence
        return
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def report(text):
    """Print a command's closing message ("wrote x.png"); its files are written, so a stdout
    that is closed (``| head``) or full (``> /dev/full``) is no failure."""
    try:
        print(text, flush=True)
    except OSError:
        _silence_stdout()


def main(argv=None):
    """Run one command; its exit code (0 done, 1 a check failed, 2 an error, 130 Ctrl+C)."""
    try:
        argv = list(sys.argv[1:] if argv is None else argv)
        if not argv or (argv[0].startswith("-") and argv[0] not in ("-h", "--help", "--version")):
            argv.insert(0, "window")  # `python -m viewer [--state F]` opens the window
        try:
            args = build_parser().parse_args(argv)
            code = args.run(args)
            if sys.stdout is not None:  # None when started with stdout closed (>&-)
                sys.stdout.flush()  # what the command printed is its product: it must arrive
            return code
        except CommandError as exc:
            print(f"error: {one_line(exc)}", file=sys.stderr)
            return 2
        except BrokenPipeError:  # e.g. `check FILE | head`: the reader left before the end; stay quiet
            _silence_stdout()
            return 1  # what was not read may have been a failure
        except OSError as exc:
            if exc.filename is not None:
                print(f"error: {one_line(exc.filename)}: {one_line(exc.strerror or exc)}", file=sys.stderr)
                return 2
            _silence_stdout()  # a full disk under `convert > out.txt`
            print(f"error: cannot write to standard output: {exc.strerror or exc}", file=sys.stderr)
            return 2
        except MemoryError:
            print("error: out of memory; try a smaller --size", file=sys.stderr)
            return 2
    except KeyboardInterrupt:
        if _STDERR["mid_line"]:  # a progress bar was cut short: the error line starts a line of its own
            print(file=sys.stderr)
        print("error: interrupted (Ctrl+C)", file=sys.stderr)
        return 130
