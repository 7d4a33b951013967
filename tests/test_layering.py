"""The layers, checked by reading every module's imports (design: data flows one way).

* the import graph of viewer/ has no circle, and no import runs up a floor (:data:`FLOORS`);
* every module of the package viewer.rotations imports numpy, the standard library and modules of
  viewer.rotations only, and those without a circle (tests/test_rotations_imports.py checks it at run time
  too, and that inside the package imports run from the numeric core up);
* the scene description and viewer/modes/ import neither moderngl, imgui nor glfw (nor OpenGL);
* viewer/render/ imports neither the state, the session, the modes, the UI nor glfw;
* only viewer.app imports glfw; only viewer.headless creates an EGL context;
* no module outside the registry asks which mode is on (no ``mode == "..."``).
"""

import ast
import functools
import json
import re
import subprocess
import sys

import pytest

from subprocess_env import REPO_ROOT, viewer_env

PACKAGE = REPO_ROOT / "viewer"
MODULES = sorted(p for p in PACKAGE.rglob("*.py"))
GL_GUI = {"moderngl", "glfw", "imgui_bundle", "OpenGL", "glcontext"}


def module_name(path):
    parts = path.relative_to(REPO_ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _package_of(path):
    return module_name(path) if path.name == "__init__.py" else module_name(path).rsplit(".", 1)[0]


def _import_nodes(path):
    """(node, the absolute module it names) for every import statement in ``path`` (also inside functions)."""
    package = _package_of(path)
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node, alias.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                yield node, ".".join(base + ([node.module] if node.module else []))
            else:
                yield node, node.module


def imports(path):
    """Absolute names of every module ``path`` imports, anywhere in it, and of the names it imports from them."""
    found = set()
    for node, prefix in _import_nodes(path):
        found.add(prefix)
        if isinstance(node, ast.ImportFrom):
            found |= {f"{prefix}.{alias.name}" for alias in node.names}  # "from . import modes"
    return found


def edges(path, known):
    """The viewer modules ``path`` imports (anywhere in it), as an import graph counts them.

    ``from pkg import sub`` imports the module ``pkg.sub`` when there is one (else ``pkg``, for a
    name defined there); that Python runs ``pkg/__init__`` first is not an edge of its own, as in
    import-linter's graphs.
    """
    found = set()
    for node, prefix in _import_nodes(path):
        if isinstance(node, ast.ImportFrom):
            found |= {f"{prefix}.{a.name}" if f"{prefix}.{a.name}" in known else prefix for a in node.names}
        else:
            found.add(prefix)
    return {name for name in found if name in known} - {module_name(path)}


@functools.cache
def import_graph():
    known = {module_name(p) for p in MODULES}
    return {module_name(p): edges(p, known) for p in MODULES}


def top_levels(names):
    return {name.split(".")[0] for name in names}


@functools.cache
def by_module():
    return {module_name(p): imports(p) for p in MODULES}


def test_the_import_reader_sees_relative_and_nested_imports():
    table = by_module()
    assert "viewer.rotations" in table["viewer.state"]
    assert "viewer.render.meshes" in table["viewer.render.renderer"]
    assert "glfw" in table["viewer.app"]  # imported inside a function
    assert "viewer.modes.explore" in table["viewer.modes"]


def circles(graph):
    """The strongly connected components of more than one module (Tarjan), each sorted."""
    index, low, stack, on_stack, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


#: The floors, bottom first: a module imports only from its own floor or the floors below.
#: (Prefixes: "viewer.render." is every module of that package.)
FLOORS = (
    (
        "base",
        (
            "viewer",
            "viewer.rotations",
            "viewer.rotations.",
            "viewer.messages",
            "viewer.files",
            "viewer.gl_platform",
            "viewer.settings",
            "viewer.worker_limits",
        ),
    ),
    (
        "model",
        (
            "viewer.camera",
            "viewer.scene",
            "viewer.representations",
            "viewer.interpolation",
            "viewer.conventions",
            "viewer.antialiasing",
            "viewer.state",
            "viewer.sync",
            "viewer.orbit",
            "viewer.keys",
            "viewer.typeset",
            "viewer.selfcheck",
        ),
    ),
    ("drawing: the renderer, the modes' scenes", ("viewer.render", "viewer.render.", "viewer.modes.")),
    ("panel sections", ("viewer.ui", "viewer.ui.")),
    ("registry and state file", ("viewer.modes", "viewer.state_file")),
    ("session", ("viewer.session",)),
    ("the panel column and the window frame", ("viewer.ui.panels", "viewer.ui.host", "viewer.window_frame")),
    ("lessons", ("viewer.lesson", "viewer.lesson_worker", "viewer.lesson_player", "viewer.exercises")),
    ("headless", ("viewer.headless",)),
    ("grading: check's worker processes", ("viewer.grading",)),
    (
        "hosts",
        (
            "viewer.app",
            "viewer.cli",
            "viewer.commands",
            "viewer.commands.",
            "viewer.__main__",
            "viewer.lesson_export",
            "viewer.web_export",
            "viewer.window_probe",
        ),
    ),
)


def floor_of(module):
    """The floor of ``module``: its most specific entry in :data:`FLOORS` (exact name, else longest prefix)."""
    best = None
    for number, (_, names) in enumerate(FLOORS):
        for name in names:
            if module == name or (name.endswith(".") and module.startswith(name)):
                length = len(name) + (1000 if module == name else 0)
                if best is None or length > best[0]:
                    best = (length, number)
    assert best is not None, f"{module} has no floor in FLOORS: add it"
    return best[1]


def test_the_import_graph_has_no_circle():
    assert circles(import_graph()) == []
    assert circles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]  # the search sees one


def test_no_import_runs_up_a_floor():
    upward = [
        f"{module} ({FLOORS[floor_of(module)][0]}) imports {name} ({FLOORS[floor_of(name)][0]})"
        for module, names in sorted(import_graph().items())
        for name in sorted(names)
        if floor_of(name) > floor_of(module)
    ]
    assert upward == []


def test_the_graph_reader_counts_submodules_not_their_package():
    graph = import_graph()
    assert "viewer.modes.parts" in graph["viewer.modes.explore"]  # from . import parts
    assert "viewer.modes" not in graph["viewer.modes.explore"]
    assert "viewer.render.renderer" in graph["viewer.render"]  # from .renderer import SceneRenderer
    assert "viewer.render" not in graph["viewer.render.renderer"]  # from . import meshes
    assert (
        floor_of("viewer.ui.panels")
        > floor_of("viewer.session")
        > floor_of("viewer.modes")
        > floor_of("viewer.ui.gimbal_panel")
    )


def test_the_state_knows_no_mode():
    """The data (viewer.state) is below the registry; the state file (viewer.state_file) reads the modes' sections."""
    assert not {n for n in by_module()["viewer.state"] if n.startswith("viewer.modes")}
    assert "viewer.modes" in import_graph()["viewer.state_file"]


ROTATIONS = [module_name(p) for p in sorted((PACKAGE / "rotations").glob("*.py"))]


def test_the_rotations_package_is_read_module_by_module():
    assert "viewer.rotations" in ROTATIONS and "viewer.rotations.core" in ROTATIONS  # the package and its modules
    assert "viewer.rotations.core" in by_module()["viewer.rotations.quaternions"]  # "from .core import ..."


@pytest.mark.parametrize("module", ROTATIONS)
def test_rotations_imports_numpy_and_the_standard_library_only(module):
    names = by_module()[module]
    inside = {n for n in names if n == "viewer.rotations" or n.startswith("viewer.rotations.")}
    assert top_levels(names - inside) - set(sys.stdlib_module_names) <= {"numpy"}, module
    assert "numpy" in top_levels(by_module()["viewer.rotations.core"])


def test_the_rotations_package_has_no_import_circle():
    """Between modules of viewer.rotations imports run one way; none goes back through the package."""
    graph = import_graph()
    assert circles({m: graph[m] & set(ROTATIONS) for m in ROTATIONS}) == []
    assert not any("viewer.rotations" in graph[m] for m in ROTATIONS if m != "viewer.rotations")  # nor via __init__


@pytest.mark.parametrize(
    "module",
    [
        "viewer.scene",
        "viewer.settings",
        "viewer.keys",
        "viewer.session",
        "viewer.interpolation",
        "viewer.state",
        "viewer.sync",
        "viewer.representations",
        "viewer.camera",
        "viewer.orbit",
    ]
    + [module_name(p) for p in (PACKAGE / "modes").glob("*.py") if p.name != "__init__.py"],
)
def test_the_description_modes_and_model_import_no_gl_and_no_gui(module):
    names = by_module()[module]
    assert not top_levels(names) & GL_GUI, f"{module} imports {sorted(top_levels(names) & GL_GUI)}"
    assert not {n for n in names if n.startswith(("viewer.render", "viewer.ui", "viewer.app", "viewer.headless"))}


@pytest.mark.parametrize("module", [module_name(p) for p in (PACKAGE / "render").glob("*.py")])
def test_the_renderer_knows_no_state_mode_window_or_panel(module):
    names = by_module()[module]
    banned = (
        "viewer.state",
        "viewer.session",
        "viewer.sync",
        "viewer.modes",
        "viewer.ui",
        "viewer.app",
        "viewer.headless",
        "viewer.keys",
    )
    assert not [n for n in names if n.startswith(banned)], module
    assert not top_levels(names) & {"glfw", "imgui_bundle", "OpenGL"}, module


def test_only_viewer_typeset_imports_the_typesetter_and_nothing_else_of_imgui_bundle():
    """MicroTeX ships inside imgui-bundle but is a typesetter (LaTeX -> pixels, no GL, no window): the
    renderer's text may use it through viewer.typeset, which imports no other part of imgui-bundle."""
    table = by_module()
    users = [
        m
        for m, names in table.items()
        if any(
            n.startswith("imgui_bundle.imgui_microtex") or n == "imgui_bundle" and m == "viewer.typeset" for n in names
        )
    ]
    assert users == ["viewer.typeset"], users
    others = {n for n in table["viewer.typeset"] if n.startswith("imgui_bundle")} - {
        "imgui_bundle",
        "imgui_bundle.imgui_microtex",
    }
    assert not others, others
    assert not top_levels(table["viewer.typeset"]) & {"moderngl", "glfw", "OpenGL"}


def test_only_the_app_imports_glfw_and_only_headless_makes_an_egl_context():
    table = by_module()
    assert [m for m, names in table.items() if "glfw" in top_levels(names)] == ["viewer.app"]
    egl = [
        module_name(p)
        for p in MODULES
        if re.search(r"backend\s*=\s*[\"']egl[\"']|standalone\s*=\s*True", p.read_text(encoding="utf-8"))
    ]
    assert egl == ["viewer.headless"]


def test_importing_the_model_loads_no_gl_and_no_gui_module():
    """The transitive check: what these modules import, and what those import, at run time."""
    code = (
        "import json, sys; import viewer.session, viewer.modes, viewer.scene, viewer.keys, viewer.state_file; "
        "[viewer.session.Session(viewer.state_file.state_from_dict({'version': 1, 'mode': m})).scene() "
        " for m in viewer.modes.names()]; "  # every mode's scene: the registry's panels stay unloaded
        "print(json.dumps(sorted(sys.modules)))"
    )
    proc = subprocess.run(
        [sys.executable, "-c", code], cwd=REPO_ROOT, env=viewer_env(), capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0, proc.stderr
    loaded = json.loads(proc.stdout.strip().splitlines()[-1])
    assert sorted(m for m in loaded if m.split(".")[0] in GL_GUI) == []
    assert not [m for m in loaded if m.startswith(("viewer.render", "viewer.ui", "viewer.app", "viewer.headless"))]


def test_no_mode_branches_outside_the_registry():
    name = r"(?:\w+\.)*(?:mode|mode\.name)"
    # mode == "x", state.mode in ("x", ...), mode.name != 'x', "x" == mode, match state.mode:
    pattern = re.compile(
        rf"\b{name}\s*(?:[!=]=|\bnot in\b|\bin\b)\s*[(\[{{]?\s*[\"']"
        rf"|[\"']\w+[\"']\s*[!=]=\s*{name}\b|\bmatch\s+{name}\s*:"
    )
    offenders = [
        f"{p.relative_to(REPO_ROOT)}:{n}"
        for p in MODULES
        if p.parent.name != "modes"
        for n, line in enumerate(p.read_text(encoding="utf-8").splitlines(), 1)
        if pattern.search(line)
    ]
    assert offenders == []
    for branch in (
        'if mode == "gimbal":',
        "elif state.mode in ('gimbal', 'x'):",
        'if "gimbal" != session.mode.name:',
        "match state.mode:",
    ):
        assert pattern.search(branch), branch  # the pattern sees each kind of branch
    assert not pattern.search("for mode in modes.REGISTRY.values():")


def test_no_mode_is_named_by_a_string_outside_the_registry():
    """Code outside viewer/modes/ reaches a mode's settings through its dataclass, never by its name.

    (Docstrings may name modes: they are the documentation.)"""
    from viewer import modes

    # "space" is also the space bar's name (viewer.keys): there it names a key, not the rotation-spaces mode
    names = set(modes.names()) - {"space"}
    assert "space" in modes.names()  # ... the mode it would be: still checked inside viewer/modes (see below)
    offenders = []
    for path in MODULES:
        if path.parent.name == "modes":
            continue
        tree = ast.parse(path.read_text(encoding="utf-8"))
        docstrings = {
            id(node.body[0].value)
            for node in ast.walk(tree)
            if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef))
            and node.body
            and isinstance(node.body[0], ast.Expr)
            and isinstance(node.body[0].value, ast.Constant)
        }
        offenders += [
            f"{path.relative_to(REPO_ROOT)}:{node.lineno}: {node.value!r}"
            for node in ast.walk(tree)
            if isinstance(node, ast.Constant) and node.value in names and id(node) not in docstrings
        ]
    assert offenders == []
