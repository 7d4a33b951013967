"""What every command shares: the one-line error, the parser that raises it, files written all or
nothing, the closing message, and a headless renderer or the reason there is none."""

import argparse
import os
import re
import sys

from ..messages import VALUE_CHARS, message_line, one_line, shown


class CommandError(Exception):
    """A user-facing error: printed as one line, exit code 2."""


# A value that starts with "-" is a number, not an option, if it reads as one
# (argparse alone takes only -1 and -1.5 for numbers, not -1e1, -.5e-3 or -inf).
_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|infinity|nan)$", re.IGNORECASE)


class Parser(argparse.ArgumentParser):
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


def headless_renderer():
    """A HeadlessRenderer, or CommandError saying why none can be made here."""
    from ..headless import HeadlessRenderer, HeadlessUnavailable
    from ..render.shaders import ShaderError

    try:
        return HeadlessRenderer()
    except (HeadlessUnavailable, ShaderError) as exc:
        raise CommandError(str(exc)) from None


def cannot_write(exc):
    return CommandError(f"cannot write {exc.filename}: {exc.strerror or exc}")


def check_outputs(paths, inputs=()):
    """CommandError for the first of ``paths`` that cannot be written, or is one of ``inputs``
    (see viewer.files.check_outputs)."""
    from ..files import check_outputs as check

    try:
        check(paths, inputs)
    except OSError as exc:
        raise cannot_write(exc) from None


def write(files, inputs=()):
    """Write every (path, bytes) of ``files``, all or nothing, none of them one of ``inputs``;
    CommandError says which failed and why."""
    from ..files import write_files

    try:
        write_files(files, inputs)
    except OSError as exc:
        raise cannot_write(exc) from None


def rendered(render, size, samples=0):
    """``render()``, with a frame that the GL driver or the memory cannot hold as a CommandError
    that says which size failed and what to try."""
    from ..render import FrameTooLarge

    try:
        return render()
    except (FrameTooLarge, MemoryError) as exc:
        why = exc if isinstance(exc, FrameTooLarge) else f"not enough memory for a {size[0]}x{size[1]} frame"
        fewer = ", or --samples 0" if samples else ""
        raise CommandError(f"{why}; try a smaller --size{fewer}") from None


def lesson_failed(exc, args):
    """A lesson's error (a viewer.lesson_player.LessonError) on one line: the file, the line and the
    message, cut to MESSAGE_CHARS; with --traceback, the whole traceback (or message) first; exit code 2."""
    if getattr(args, "traceback", False):
        whole = exc.details or f"{exc}\n"
        sys.stderr.write(whole.encode("utf-8", "backslashreplace").decode("utf-8").rstrip() + "\n")
    where = f"{exc.path}, line {exc.line}" if exc.line else f"{exc.path}"
    print(f"error: {one_line(where)}: {message_line(exc.message)}", file=sys.stderr)
    return 2


#: Whether stderr's current line may hold an unfinished progress bar (Ctrl+C in the middle of one).
STDERR = {"mid_line": False}


def silence_stdout():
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
        silence_stdout()
