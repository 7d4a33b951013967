"""``python -m viewer [window]``: the interactive window (also what ``lesson PATH`` opens)."""

import os

from .common import CommandError, check_outputs
from .options import (
    add_mode_option,
    add_probe_options,
    add_state_option,
    add_window_display_options,
    checked_ui_scale,
    size,
    state_from_args,
)


def add_parser(commands):
    window = commands.add_parser(
        "window",
        help="open the interactive window (the default command)",
        description="Open the interactive viewer window.",
    )
    add_state_option(window, "open a saved state (also the file ctrl+S writes), or a shipped example by name: ")
    add_mode_option(window)
    window.add_argument("--size", type=size, default=(1280, 800), metavar="WxH", help="default 1280x800")
    window.add_argument("--fullscreen", action="store_true")
    window.add_argument("--ui-scale", type=float, help="panel text size, e.g. 2 for a lecture hall")
    window.add_argument("--play", action="store_true", help="start with the mode's animation playing")
    window.add_argument("--screenshot-dir", metavar="DIR", help="where F12 saves screenshots (default: .)")
    add_window_display_options(window)
    add_probe_options(window)
    window.set_defaults(run=run)


def run(args):
    if args.ui_scale is not None:
        checked_ui_scale(args)
    state = state_from_args(args, new_file_ok=True)  # a --state file that does not exist yet: ctrl+S saves there
    return open_window(args, state, save_path=_save_path(args.state), play=args.play)


def _save_path(state_option):
    """Where ctrl+S saves: the --state file, or for a shipped example a copy of its name here (never
    over the example); None without --state."""
    from ..state_file import EXAMPLES_DIR, resolve_state_path

    if not state_option:
        return None
    path = resolve_state_path(state_option)  # state_from_args has refused a name that is no file and no example
    if os.path.exists(path) and os.path.samefile(os.path.dirname(os.path.realpath(path)), EXAMPLES_DIR):
        return os.path.basename(path)
    return state_option


def open_window(args, state, save_path=None, play=False, lesson_path=None, lesson_step=0, lesson_time_limit=None):
    """Run the window on ``state`` with the window options of ``args`` until it is closed; its exit code.

    ``save_path``: where ctrl+S saves; ``play``: start the mode's animation; ``lesson_path``: run that
    lesson file, from step ``lesson_step`` (0-based), a step's call stopped after ``lesson_time_limit`` seconds
    (default viewer.lesson_worker.STEP_TIME_LIMIT).
    """
    import logging

    from ..app import WindowOptions, WindowUnavailable, run_window
    from ..lesson_worker import STEP_TIME_LIMIT
    from ..render.shaders import ShaderError
    from ..window_probe import WindowProbe

    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s")
    logging.getLogger("viewer").setLevel(logging.INFO)
    if args.screenshot_dir and not os.path.isdir(args.screenshot_dir):
        raise CommandError(f"--screenshot-dir {args.screenshot_dir} is not a folder")
    if args.exit_after_frames is not None and args.exit_after_frames < 1:
        raise CommandError(f"--exit-after-frames must be at least 1, got {args.exit_after_frames}")
    check_outputs([path for path in (args.status_file, args.frame_times) if path])
    options = WindowOptions(
        size=args.size or (1280, 800),
        fullscreen=args.fullscreen,
        state_path=save_path,
        screenshot_dir=args.screenshot_dir or ".",
        play=play,
        lesson_path=lesson_path,
        lesson_step=lesson_step,
        lesson_time_limit=lesson_time_limit or STEP_TIME_LIMIT,
        panels_shown=not args.hide_panels,
    )
    probe = None
    if args.status_file or args.exit_after_frames or args.frame_times:
        probe = WindowProbe(
            status_file=args.status_file, exit_after_frames=args.exit_after_frames, frame_times_file=args.frame_times
        )
    try:
        return run_window(state, options, probe)
    except (WindowUnavailable, ShaderError) as exc:
        hint = (
            f" A lesson renders without a window too: python -m viewer lesson {lesson_path} --snapshot DIR"
            if lesson_path and isinstance(exc, WindowUnavailable)
            else ""
        )
        raise CommandError(f"{exc}{hint}") from None
