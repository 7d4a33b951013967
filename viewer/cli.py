"""The command line's entry point (``rotation-viewer``, ``python -m viewer``); the commands live in
viewer/commands/, a module a command."""

from .commands import build_parser, main
from .commands.common import CommandError, report

__all__ = ["CommandError", "build_parser", "main", "report"]
