"""The type checker: ``mypy`` over viewer/, with pyproject.toml's settings ([tool.mypy]).

    python -m mypy          (from the repository root; the files and the settings come from pyproject.toml)

Not in the fast lane: a first run takes some seconds (later ones reuse .mypy_cache/).  mypy comes with the
test extra (``pip install -e ".[test]"``, which ``python3 dev.py test`` does).
"""

import importlib.util
import subprocess
import sys

import pytest

from subprocess_env import REPO_ROOT


def test_mypy_finds_no_type_error():
    if importlib.util.find_spec("mypy") is None:
        pytest.fail('mypy is not installed: pip install -e ".[test]" (python3 dev.py test installs it)')
    proc = subprocess.run([sys.executable, "-m", "mypy"], cwd=REPO_ROOT, capture_output=True, text=True, timeout=300)
    output = (proc.stdout + proc.stderr).strip()
    assert proc.returncode == 0, f"mypy found type errors:\n{output}"
    assert "Success: no issues found" in output and "source files" in output, output
