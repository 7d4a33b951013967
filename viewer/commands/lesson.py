"""``python -m viewer lesson PATH``: a lesson file in the window, or rendered headless (PNGs, a handout, a GIF)."""

import argparse
import os
import sys

from ..lesson_worker import LOAD_TIME_FACTOR, LOAD_TIME_LIMIT, STEP_TIME_LIMIT
from ..state import UI_SCALE_RANGE
from .common import (
    STDERR,
    CommandError,
    cannot_write,
    check_outputs,
    headless_renderer,
    lesson_failed,
    rendered,
    report,
    write,
)
from .options import add_probe_options, add_window_display_options, checked_ui_scale, size, state_from_args
from .window import open_window


def add_parser(commands):
    lesson = commands.add_parser(
        "lesson",
        help="run a lesson file in the window, or render it headless",
        description="Open the viewer on a lesson (space / arrows / page up-down move through its steps), "
        "or render it headless: every step to PNGs, a handout, or one step's animation to a GIF.",
    )
    lesson.add_argument("path", metavar="PATH", help="the lesson file, e.g. lessons/02_euler_angles.py")
    lesson.add_argument("--step", type=int, metavar="N", help="start at step N (with --record: the step to record)")
    lesson.add_argument("--size", type=size, metavar="WxH", help="default 1280x800 (window), 640x480 (headless)")
    out = lesson.add_mutually_exclusive_group()
    out.add_argument("--snapshot", metavar="DIR", help="render every step headless to DIR/01-name.png, ...")
    out.add_argument("--handout", metavar="DIR", help="the PNGs and DIR/handout.md with the captions")
    out.add_argument("--record", metavar="FILE.gif", help="render one step's animation (--step N) to a GIF")
    lesson.add_argument("--seconds", type=float, metavar="S", help="with --record: how long (default: the step's)")
    lesson.add_argument("--fps", type=float, metavar="F", help="with --record: frames a second (default 20)")
    lesson.add_argument("--traceback", action="store_true", help="print the Python traceback of a lesson's error")
    lesson.add_argument(
        "--step-time-limit",
        type=time_limit,
        metavar="SECONDS",
        help=f"stop a step that runs longer than this, as its error (default {STEP_TIME_LIMIT:g}; the file's load "
        f"may take {LOAD_TIME_FACTOR:g} times as long, {LOAD_TIME_LIMIT:g} at least)",
    )
    lesson.add_argument("--fullscreen", action="store_true")
    lesson.add_argument(
        "--ui-scale",
        type=float,
        metavar="S",
        help=f"text size of the labels, captions and panels, {UI_SCALE_RANGE[0]:g} to "
        f"{UI_SCALE_RANGE[1]:g} (2 for a lecture hall); also headless",
    )
    lesson.add_argument("--screenshot-dir", metavar="DIR", help="where F12 saves screenshots (default: .)")
    add_window_display_options(lesson)
    add_probe_options(lesson)
    lesson.set_defaults(run=run)


def time_limit(text):
    """``--step-time-limit``: a positive, finite number of seconds (at most an hour)."""
    try:
        seconds = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a number of seconds, got {text!r}") from None
    if not (0.0 < seconds <= 3600.0):
        raise argparse.ArgumentTypeError(f"must be more than 0 and at most 3600 seconds, got {text!r}")
    return seconds


def run(args):
    exports = [flag for flag in ("snapshot", "handout", "record") if getattr(args, flag)]
    if not exports:
        if args.seconds is not None or args.fps is not None:
            raise CommandError("--seconds and --fps go with --record FILE.gif")
        return _window(args)
    return _export(args)


def _window(args):
    if not os.path.isfile(args.path):
        why = "is not a regular file" if os.path.exists(args.path) else "does not exist"
        raise CommandError(f"the lesson file {args.path} {why}")
    if args.ui_scale is not None:
        checked_ui_scale(args)
    return open_window(
        args,
        state_from_args(args),
        lesson_path=args.path,
        lesson_step=(args.step or 1) - 1,
        lesson_time_limit=args.step_time_limit or STEP_TIME_LIMIT,
    )


def _export(args):
    from ..lesson_export import GIF_FPS_RANGE
    from ..lesson_player import LessonError

    if args.record and args.step is None:
        raise CommandError("--record needs --step N: the step whose animation to record")
    if not args.record and (args.step is not None or args.seconds is not None or args.fps is not None):
        raise CommandError("--snapshot and --handout draw every step: --step, --seconds and --fps go with --record")
    low, high = GIF_FPS_RANGE
    if args.fps is not None and not (low <= args.fps <= high):
        raise CommandError(
            f"--fps must be from {low:g} to {high:g} (a GIF counts in hundredths of a second), got {args.fps}"
        )
    if args.seconds is not None and not (0.0 < args.seconds <= 600.0):
        raise CommandError(f"--seconds must be from 0 to 600, got {args.seconds}")
    if args.ui_scale is not None:
        checked_ui_scale(args)
    ui_scale = state_from_args(args).display.ui_scale  # the lesson's steps set the rest of the state
    if args.record:
        check_outputs([args.record])
    else:
        folder = args.snapshot or args.handout
        if os.path.exists(folder) and not os.path.isdir(folder):
            raise CommandError(f"cannot write into {folder}: it exists and is not a folder")
        parent = os.path.dirname(os.path.abspath(folder))
        if not os.path.isdir(parent):
            raise CommandError(f"cannot make the folder {folder}: the folder {parent} does not exist")
    renderer = headless_renderer()
    try:
        return rendered(lambda: _render(args, renderer, ui_scale), args.size or (640, 480))
    except LessonError as exc:
        return lesson_failed(exc, args)
    except OSError as exc:
        raise cannot_write(exc) from None
    finally:
        renderer.release()


def _render(args, renderer, ui_scale=1.0):
    from .. import lesson_export

    size = args.size or (640, 480)
    if args.record:
        from tqdm import tqdm

        bars: list = []  # the one tqdm bar, once made

        def progress(done, total):  # a bar on the terminal (stderr), made once the frame count is known
            if not bars:
                STDERR["mid_line"] = True  # from here until it is closed a bar may stand on stderr's line
                bars.append(tqdm(total=total, desc=f"recording step {args.step}", unit="frame", file=sys.stderr))
            bars[0].update(1)

        try:
            data, frames = lesson_export.record_gif(
                renderer,
                args.path,
                args.step,
                args.seconds,
                args.fps or 20.0,
                size,
                progress,
                ui_scale,
                args.step_time_limit or STEP_TIME_LIMIT,
            )
        finally:
            for bar in bars:
                bar.close()
        STDERR["mid_line"] = False
        write([(args.record, data)])
        report(f"wrote {args.record} ({frames} frames, {size[0]}x{size[1]})")
        return 0
    lesson, pictures = lesson_export.render_steps(
        renderer,
        args.path,
        size,
        captions=not args.handout,
        ui_scale=ui_scale,
        step_time_limit=args.step_time_limit or STEP_TIME_LIMIT,
    )
    if args.handout:
        paths = lesson_export.write_into_folder(
            args.handout, lesson_export.handout_files(args.handout, lesson, pictures)
        )
        report(f"wrote {len(paths) - 1} pictures and {paths[-1]}")
    else:
        paths = lesson_export.write_into_folder(args.snapshot, lesson_export.snapshot_files(args.snapshot, pictures))
        report(f"wrote {len(paths)} pictures to {args.snapshot}")
    return 0
