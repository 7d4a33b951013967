"""viewer.rotations is pure numpy: it must import without OpenGL, windowing, GUI or scipy.

That keeps it testable on headless CI and usable from a notebook.  It is a
package, one module per representation (core, matrices, euler, axis_angle,
quaternions, interpolation); every module is checked, and inside the package
imports run one way (no circle), from the numeric core up to interpolation.
"""

import ast
import json
import subprocess
import sys

from subprocess_env import REPO_ROOT, viewer_env

PACKAGE_PATH = REPO_ROOT / "viewer" / "rotations"
MODULE_PATHS = sorted(PACKAGE_PATH.glob("*.py"))
FORBIDDEN = {"moderngl", "glfw", "OpenGL", "imgui", "imgui_bundle", "scipy", "PIL", "matplotlib"}
#: The representations in the order they build on each other: a module imports only modules before it.
LAYERS = ("core", "matrices", "euler", "axis_angle", "quaternions", "interpolation")


def imports_of(path):
    """(top-level package names, sibling module names) of every import statement anywhere in ``path``."""
    outside, siblings = [], set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            outside += [(alias.name.split(".")[0], node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0:
                outside.append((node.module.split(".")[0], node.lineno))
                continue
            assert node.level == 1 and node.module, (
                f"{path.name} line {node.lineno}: only `from .module import` reaches inside the package"
            )
            siblings.add(node.module)
    return outside, siblings


def test_the_package_is_the_lectures_representations():
    assert [p.stem for p in MODULE_PATHS] == sorted(("__init__",) + LAYERS)


def test_every_module_imports_only_numpy_and_the_standard_library():
    for path in MODULE_PATHS:
        outside, _ = imports_of(path)
        offending = [(name, line) for name, line in outside if name != "numpy" and name not in sys.stdlib_module_names]
        assert offending == [], f"{path.name}: non-stdlib imports other than numpy: {offending}"
    assert any(name == "numpy" for name, _ in imports_of(PACKAGE_PATH / "core.py")[0])


def test_inside_the_package_imports_run_one_way():
    """Each module imports only modules of earlier layers, so the package has no import circle."""
    for path in MODULE_PATHS:
        _, siblings = imports_of(path)
        if path.stem == "__init__":
            assert siblings <= set(LAYERS)
            continue
        earlier = set(LAYERS[: LAYERS.index(path.stem)])
        assert siblings <= earlier, f"{path.name} imports {sorted(siblings - earlier)}, which are not below it"


def test_source_does_not_import_dynamically():
    for path in MODULE_PATHS:
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Call):
                func = node.func
                name = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", None)
                assert name not in {"__import__", "import_module"}, f"{path.name} line {node.lineno}: dynamic import"


def test_every_public_name_of_every_module_is_re_exported():
    """``from viewer import rotations as rot`` reaches all of it: each module's public names are in rot.__all__."""
    import importlib

    from viewer import rotations as rot

    for layer in LAYERS:
        module = importlib.import_module(f"viewer.rotations.{layer}")
        public = {
            name
            for name, value in vars(module).items()
            if not name.startswith("_")
            and getattr(value, "__module__", module.__name__) == module.__name__
            and not isinstance(value, type(module))
        }
        assert public <= set(rot.__all__), f"{layer}: {sorted(public - set(rot.__all__))} not re-exported"
        for name in public:
            assert getattr(rot, name) is getattr(module, name)
    assert len(rot.__all__) == len(set(rot.__all__))


def test_importing_it_loads_no_gl_gui_or_scipy_module():
    code = "import json, sys; import viewer.rotations; print(json.dumps(sorted(sys.modules)))"
    proc = subprocess.run(
        [sys.executable, "-c", code], cwd=REPO_ROOT, env=viewer_env(), capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0, f"import failed:\n{proc.stderr}"
    modules = json.loads(proc.stdout.strip().splitlines()[-1])
    assert {f"viewer.rotations.{layer}" for layer in LAYERS} <= set(modules)
    loaded = sorted(m for m in modules if m.split(".")[0] in FORBIDDEN)
    assert loaded == [], f"importing viewer.rotations also imported {loaded}"
