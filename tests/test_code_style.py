"""The linter and the formatter: ``ruff check`` and ``ruff format --check`` over the whole project.

Their rules are in pyproject.toml ([tool.ruff]); the two commands, run from the repository root, fix what
they find:

    python -m ruff check --fix .     (then fix by hand what it reports as not fixable)
    python -m ruff format .

ruff comes with the test extra (``pip install -e ".[test]"``, which ``python3 dev.py test`` does).
"""

import importlib.util
import subprocess
import sys

import pytest

from subprocess_env import REPO_ROOT


def ruff(*args):
    """Run ruff of this interpreter's environment from the repository root; (exit status, what it printed)."""
    if importlib.util.find_spec("ruff") is None:
        pytest.fail('ruff is not installed: pip install -e ".[test]" (python3 dev.py test installs it)')
    proc = subprocess.run(
        [sys.executable, "-m", "ruff", *args], cwd=REPO_ROOT, capture_output=True, text=True, timeout=120
    )
    return proc.returncode, (proc.stdout + proc.stderr).strip()


def test_ruff_check_finds_nothing():
    status, output = ruff("check", "--no-fix", "--output-format", "concise", ".")
    assert status == 0, f"ruff check found problems (python -m ruff check --fix . fixes the safe ones):\n{output}"


def test_ruff_format_leaves_every_file_as_it_is():
    status, output = ruff("format", "--check", "--output-format", "concise", ".")
    assert status == 0, f"files not formatted as ruff formats them (python -m ruff format . formats them):\n{output}"


def test_ruff_reads_the_projects_settings():
    """The checks above run with pyproject.toml's rules, not ruff's defaults (which select fewer)."""
    status, output = ruff("check", "--show-settings", "dev.py")
    assert status == 0, output
    assert f'Settings path: "{REPO_ROOT / "pyproject.toml"}"' in output, output[:500]
    assert "linter.line_length = 120" in output and "(B008)" in output, "not the project's width and rules"
