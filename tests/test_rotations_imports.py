"""viewer.rotations is pure numpy: it must import without OpenGL, windowing, GUI or scipy.

That keeps it testable on headless CI and usable from a notebook.
"""

import ast
import json
import subprocess
import sys

from subprocess_env import REPO_ROOT, viewer_env

MODULE_PATH = REPO_ROOT / "viewer" / "rotations.py"
FORBIDDEN = {"moderngl", "glfw", "OpenGL", "imgui", "imgui_bundle", "scipy", "PIL", "matplotlib"}


def imported_top_level_names(source):
    """Top-level package names of every import statement anywhere in the source (also inside functions)."""
    names = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            names += [(alias.name.split(".")[0], node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            assert node.level == 0, f"line {node.lineno}: relative import; rotations.py may only import numpy"
            names.append((node.module.split(".")[0], node.lineno))
    return names


def test_source_imports_only_numpy_and_the_standard_library():
    names = imported_top_level_names(MODULE_PATH.read_text(encoding="utf-8"))
    assert any(name == "numpy" for name, _ in names), "expected rotations.py to import numpy"
    offending = [(name, line) for name, line in names if name != "numpy" and name not in sys.stdlib_module_names]
    assert offending == [], f"non-stdlib imports other than numpy: {offending}"


def test_source_does_not_import_dynamically():
    tree = ast.parse(MODULE_PATH.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            func = node.func
            name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", None)
            assert name not in {"__import__", "import_module"}, f"line {node.lineno}: dynamic import"


def test_importing_it_loads_no_gl_gui_or_scipy_module():
    code = "import json, sys; import viewer.rotations; print(json.dumps(sorted(sys.modules)))"
    proc = subprocess.run([sys.executable, "-c", code], cwd=REPO_ROOT, env=viewer_env(),
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, f"import failed:\n{proc.stderr}"
    modules = json.loads(proc.stdout.strip().splitlines()[-1])
    assert "viewer.rotations" in modules
    loaded = sorted(m for m in modules if m.split(".")[0] in FORBIDDEN)
    assert loaded == [], f"importing viewer.rotations also imported {loaded}"
