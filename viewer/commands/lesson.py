"""``python -m viewer lesson PATH``: a lesson file in the window, or rendered headless (PNGs, a handout, a GIF)."""

import argparse
import os
import sys

from ..messages import shown
from ..state import UI_SCALE_RANGE
from ..worker_limits import LOAD_TIME_FACTOR, LOAD_TIME_LIMIT, STEP_TIME_LIMIT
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
    lesson.add_argument(
        "--size", type=size, metavar="WxH", help="default 1280x800 (window), 640x480 (headless), 960x600 (--html)"
    )
    out = lesson.add_mutually_exclusive_group()
    out.add_argument("--snapshot", metavar="DIR", help="render every step headless to DIR/01-name.png, ...")
    out.add_argument("--handout", metavar="DIR", help="the PNGs and DIR/handout.md with the captions")
    out.add_argument("--record", metavar="FILE.gif", help="render one step's animation (--step N) to a GIF")
    out.add_argument(
        "--html",
        metavar="DIR",
        help="one web page, DIR/index.html: every step live 3D (drag to turn it), offline in any browser",
    )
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
    exports = [flag for flag in ("snapshot", "handout", "record", "html") if getattr(args, flag)]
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


#: The window's options, refused with an export (each would change nothing in the files written).
WINDOW_ONLY = (
    ("fullscreen", "--fullscreen"),
    ("hide_panels", "--hide-panels"),
    ("antialiasing", "--antialiasing"),
    ("screenshot_dir", "--screenshot-dir"),
    ("status_file", "--status-file"),
    ("exit_after_frames", "--exit-after-frames"),
    ("frame_times", "--frame-times"),
)


def _export(args):
    from ..lesson_export import GIF_FPS_RANGE, BudgetError, check_record_budget
    from ..lesson_player import LessonError, lesson_error

    export = "--record" if args.record else "--snapshot" if args.snapshot else "--html" if args.html else "--handout"
    ignored = [flag for attribute, flag in WINDOW_ONLY if getattr(args, attribute, None) not in (None, False)]
    if ignored:
        raise CommandError(
            f"{', '.join(ignored)} {'is' if len(ignored) == 1 else 'are'} for the window; {export} takes "
            "--size, --ui-scale, --samples and --step-time-limit (and --record --step, --seconds, --fps)"
        )
    if args.record and args.step is None:
        raise CommandError("--record needs --step N: the step whose animation to record")
    if not args.record and (args.step is not None or args.seconds is not None or args.fps is not None):
        raise CommandError(f"{export} draws every step: --step, --seconds and --fps go with --record")
    low, high = GIF_FPS_RANGE
    if args.fps is not None and not (low <= args.fps <= high):
        raise CommandError(
            f"--fps must be from {low:g} to {high:g} (a GIF counts in hundredths of a second), got {args.fps}"
        )
    if args.seconds is not None and not (0.0 < args.seconds <= 600.0):
        raise CommandError(f"--seconds must be from 0 to 600, got {args.seconds}")
    if args.ui_scale is not None:
        checked_ui_scale(args)
    size = args.size or ((960, 600) if args.html else (640, 480))
    if args.record and args.seconds is not None:
        try:  # known before the lesson runs: refused before anything is loaded or drawn
            check_record_budget(max(int(round(args.seconds * (args.fps or 20.0))), 1), size)
        except BudgetError as exc:
            raise CommandError(str(exc)) from None
    ui_scale = state_from_args(args).display.ui_scale  # the lesson's steps set the rest of the state
    # Where the command was started: a lesson that changes the current folder moves no output.
    lesson_path = os.path.abspath(args.path)
    if args.record:
        check_outputs([args.record], inputs=[lesson_path])
        if not args.record.lower().endswith(".gif"):
            raise CommandError(f"--record writes a GIF: give it a name that ends in .gif, got {shown(args.record)}")
        out = os.path.abspath(args.record)
    else:
        folder = args.snapshot or args.handout or args.html
        if os.path.exists(folder) and not os.path.isdir(folder):
            raise CommandError(f"cannot write into {folder}: it exists and is not a folder")
        parent = os.path.dirname(os.path.abspath(folder))
        if not os.path.isdir(parent):
            raise CommandError(f"cannot make the folder {folder}: the folder {parent} does not exist")
        out = os.path.abspath(folder)
        if args.html:  # the page's folder (or its parent, for a new one) must be writable: known now, not at the end
            page = os.path.join(folder, "index.html")
            check_outputs([page] if os.path.isdir(folder) else [folder], inputs=[lesson_path])
    renderer = headless_renderer()
    try:
        return rendered(lambda: _render(args, renderer, out, size, ui_scale), size, args.samples or 0)
    except LessonError as exc:
        return lesson_failed(exc, args)
    except BudgetError as exc:
        raise CommandError(str(exc)) from None
    except OSError as exc:
        raise cannot_write(exc) from None
    except (CommandError, MemoryError):
        raise
    except Exception as exc:  # anything else the lesson's data led to: still one line (--traceback: all)
        error = lesson_error(exc, args.path)
        error.message = f"the export failed on what the lesson made ({error.message})"
        return lesson_failed(error, args)
    finally:
        renderer.release()


def _render(args, renderer, out, size, ui_scale=1.0):
    """The export asked for, written to ``out`` (the absolute path of --record's file or the folder)."""
    from .. import lesson_export

    lesson_path = os.path.abspath(args.path)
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
                args.samples,
                args.step_time_limit or STEP_TIME_LIMIT,
            )
        finally:
            for bar in bars:
                bar.close()
        STDERR["mid_line"] = False
        write([(out, data)], inputs=[lesson_path])
        report(f"wrote {args.record} ({frames} frames, {size[0]}x{size[1]})")
        return 0
    if args.html:
        return _write_page(args, renderer, out, size, ui_scale)
    paths = lesson_export.write_steps(
        renderer,
        args.path,
        out,
        size,
        handout=bool(args.handout),
        ui_scale=ui_scale,
        samples=args.samples,
        step_time_limit=args.step_time_limit or STEP_TIME_LIMIT,
    )
    if args.handout:
        report(f"wrote {len(paths) - 1} pictures and {os.path.join(args.handout, 'handout.md')}")
    else:
        report(f"wrote {len(paths)} pictures to {args.snapshot}")
    return 0


def _write_page(args, renderer, out, size, ui_scale):
    """``--html DIR``: the lesson's page, DIR/index.html, written all or nothing (viewer.files.FolderWriter)."""
    from .. import web_export
    from ..files import FolderWriter

    lesson_path = os.path.abspath(args.path)
    with FolderWriter(out, inputs=[lesson_path]) as folder:  # entered first: a folder that cannot be made fails now
        page = web_export.lesson_page(
            renderer, args.path, size, ui_scale, args.samples, args.step_time_limit or STEP_TIME_LIMIT
        )
        folder.add(web_export.PAGE_NAME, page)
        folder.commit()
    where = os.path.join(args.html, web_export.PAGE_NAME)
    report(f"wrote {where} ({len(page) / 1024**2:.1f} MB, {size[0]}x{size[1]}): open it in a browser")
    if len(page) > web_export.GOAL_PAGE_BYTES:
        report(
            f"note: the page is more than {web_export.GOAL_PAGE_BYTES / 1024**2:.0f} MB, slow to open on a phone: "
            "a smaller --size or --ui-scale makes it smaller"
        )
    return 0
