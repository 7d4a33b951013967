"""The one way tests run Python in a subprocess that imports this checkout's ``viewer``."""

import os
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]


def viewer_env(**extra):
    """``os.environ`` with the repository root first on PYTHONPATH, plus ``extra``.

    ``import viewer`` then finds this checkout from any folder, whether or
    not the project is installed (editable) in the running interpreter.
    """
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO_ROOT), os.environ.get("PYTHONPATH")]))
    env.update(extra)
    return env


def run_viewer(*args, cwd=None, timeout=120):
    """``python -m viewer ARGS`` as a user runs it, in ``cwd``: the CompletedProcess, its output as text."""
    import subprocess
    import sys

    return subprocess.run(
        [sys.executable, "-m", "viewer", *map(str, args)],
        cwd=cwd,
        env=viewer_env(),
        capture_output=True,
        text=True,
        timeout=timeout,
    )
