"""The command line: ``python -m viewer [command] [options]``, a module a command.

Each command's module (window, check, lesson, snapshot, convert) adds its
parser (``add_parser``) and runs it (``run(args)``); the options several
commands share, and the one path from options to a state, are in
:mod:`viewer.commands.options`.

Angles on the command line are in degrees.  Bad input prints one clear line
to stderr and exits with code 2, with no traceback: argparse's errors too
(the line names the option and what it takes; ``--help`` shows the usage).
Numbers may be negative in any notation (``-1e1``, ``-.5``, ``-inf`` is
refused as not finite, not as an unknown option).  Ctrl+C exits with code 130
and one line.  Once a command's files are written, a closed or full stdout
does not make it fail.
"""

import sys

from .. import __version__
from ..messages import one_line
from . import check, convert, lesson, snapshot, window
from .common import STDERR, CommandError, Parser, silence_stdout

COMMANDS = (window, check, lesson, snapshot, convert)  # in the order --help lists them


def build_parser():
    parser = Parser(
        prog="python -m viewer", description="Interactive OpenGL teaching viewer for 3D orientation and rotation."
    )
    parser.add_argument("--version", action="version", version=f"rotation-viewer {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")
    for command in COMMANDS:
        command.add_parser(commands)
    return parser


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
            silence_stdout()
            return 1  # what was not read may have been a failure
        except OSError as exc:
            if exc.filename is not None:
                print(f"error: {one_line(exc.filename)}: {one_line(exc.strerror or exc)}", file=sys.stderr)
                return 2
            silence_stdout()  # a full disk under `convert > out.txt`
            print(f"error: cannot write to standard output: {exc.strerror or exc}", file=sys.stderr)
            return 2
        except MemoryError:
            print("error: out of memory; try a smaller --size", file=sys.stderr)
            return 2
    except KeyboardInterrupt:
        if STDERR["mid_line"]:  # a progress bar was cut short: the error line starts a line of its own
            print(file=sys.stderr)
        print("error: interrupted (Ctrl+C)", file=sys.stderr)
        return 130
