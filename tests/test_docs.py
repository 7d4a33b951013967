"""The README and docs/*.md run as written: every command and code block, extracted from the Markdown.

The rules a page follows (docs/architecture.md, "Writing a test", says them to authors):

* Fences are ``sh``/``bash`` (commands), ``console`` (``$ command`` lines, then lines its output must
  contain, in order; ``...`` marks a gap), ``python`` (a script), ``json`` and ``text`` (never run).
  Any other fence language fails.
* Each ``sh``/``console``/``python`` block runs in a fresh temporary folder that looks like the
  checkout's root to the commands (``lessons/``, ``benchmarks/`` and ``dev.py`` are links to this
  checkout's), with this environment's Python first on PATH (what ``source .venv/bin/activate``
  does) and the checkout on PYTHONPATH.  Every command must exit with 0, or with the code its own
  comment names (``# exit code 1``), and print no traceback.
* A ``python`` or ``json`` block with ``title="NAME"`` is a file, not a script: it is written into
  the folder of every later block of its page, and some later command of the page must use it.
* A command that opens the window (``python -m viewer`` with window options, ``lesson`` without
  ``--snapshot/--handout/--record``, a lesson file run as a script) runs as written under Xvfb: the
  test waits for its window, grabs it until it shows a drawn picture, then ends it.  One that
  closes itself (``--exit-after-frames``) must exit with 0.
* ``python3 dev.py run ARGS`` runs dev.py's own ``main`` with the installing steps left out (the
  suite runs inside the environment they made): dev.py must hand ``-m viewer ARGS`` to the
  environment's Python, and the viewer then runs for real.  ``python3 dev.py test ARGS`` must not
  recurse: dev.py's ``main`` is run with its commands recorded, the pytest command it would run is
  checked, the options it passes are ones tests/conftest.py declares, and the bare command is the
  one ``.ci/run`` runs.

Besides: every link between the pages resolves (files and #anchors), every inline command is one a
block runs, every ``--state``/``--preset``/``--mode`` named in the text exists, the key tables list
exactly the key bindings of viewer/keys.py and the modes, the README's picture is what its command
draws, and every benchmark script is named and compiles.
"""

import importlib.util
import io
import json
import os
import py_compile
import re
import shlex
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from image_compare import compare
from subprocess_env import REPO_ROOT, viewer_env
from window_driver import WINDOW_TITLE, start_xserver

pytestmark = pytest.mark.slow  # not in the fast lane (tests/conftest.py FAST_LANE does not list it)

PAGES = [REPO_ROOT / "README.md"] + sorted((REPO_ROOT / "docs").glob("*.md"))
RUN_LANGUAGES = {"sh", "bash", "console", "python"}
LANGUAGES = RUN_LANGUAGES | {"json", "text"}
LINKED = ("lessons", "benchmarks", "dev.py")  # what a command may use of the checkout, as from its root
TIMEOUT = 120.0
WINDOW_TIMEOUT = 60.0
FENCE = re.compile(r"^(?P<indent>\s*)```(?P<lang>[^\s`]*)(?P<info>[^`]*)$")


@dataclass
class Block:
    page: Path
    line: int  # 1-based line of the opening fence
    lang: str
    text: str
    title: str = ""  # title="NAME": a file for the page's later blocks

    @property
    def id(self):
        return f"{self.page.relative_to(REPO_ROOT)}:{self.line}"


def blocks(page):
    """Every fenced block of ``page``, indented ones (inside a list item) too."""
    found, lines, n = [], page.read_text(encoding="utf-8").splitlines(), 0
    while n < len(lines):
        match = FENCE.match(lines[n])
        if not match:
            n += 1
            continue
        indent, start = match.group("indent"), n
        title = re.search(r'title="([^"]+)"', match.group("info"))
        n += 1
        body = []
        while n < len(lines) and lines[n].strip() != "```":
            body.append(lines[n][len(indent) :] if lines[n].startswith(indent) else lines[n].lstrip())
            n += 1
        assert n < len(lines), f"{page.name}:{start + 1}: a fence that is never closed"
        found.append(
            Block(page, start + 1, match.group("lang"), "\n".join(body) + "\n", title.group(1) if title else "")
        )
        n += 1
    return found


BLOCKS = [block for page in PAGES for block in blocks(page)]
RUN_BLOCKS = [b for b in BLOCKS if b.lang in RUN_LANGUAGES and not b.title]


def prose(page):
    """The page without its fenced blocks (for links and inline code)."""
    text = page.read_text(encoding="utf-8")
    return re.sub(r"^\s*```.*?^\s*```\s*$", "", text, flags=re.S | re.M)


@dataclass
class Command:
    line: str  # as written, comment included
    expect_code: int = 0
    output: list = field(default_factory=list)  # console: lines the output must contain, in order

    @property
    def argv(self):
        return shlex.split(self.line, comments=True)

    @property
    def text(self):
        return " ".join(self.argv)


def commands(block):
    """The commands of a sh or console block, with the exit code and output each must give."""
    found = []
    for raw in block.text.splitlines():
        if block.lang == "console" and not raw.startswith("$ "):
            if raw.strip() and found:
                found[-1].output.append("..." if raw.strip() == "..." else raw.rstrip())
            continue
        line = raw[2:] if block.lang == "console" else raw
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        code = re.search(r"#.*\bexit code (\d+)", line)
        found.append(Command(line, int(code.group(1)) if code else 0))
    return found


ALL_COMMANDS = [c.text for b in BLOCKS if b.lang in ("sh", "bash", "console") for c in commands(b)]


# --------------------------------------------------------------------------
# Running a block
# --------------------------------------------------------------------------

VENV_BIN = Path(sys.executable).parent  # the environment the suite runs in: dev.py's .venv in CI


def environment(x):
    env = viewer_env(
        PATH=os.pathsep.join([str(VENV_BIN), os.environ.get("PATH", "")]),
        VIRTUAL_ENV=sys.prefix,
        **(x.env if not x.reason else {}),
    )
    env.pop("WAYLAND_DISPLAY", None)
    env.pop("PYTHONHOME", None)
    return env


def viewer_args(argv, folder):
    """The viewer's arguments of a command that runs the viewer, else None."""
    if len(argv) >= 3 and Path(argv[0]).name.startswith("python") and argv[1:3] == ["-m", "viewer"]:
        return argv[3:]
    if len(argv) >= 2 and Path(argv[0]).name.startswith("python") and argv[1].endswith(".py"):
        script = folder / argv[1]
        if script.exists() and "lesson.main()" in script.read_text(encoding="utf-8"):
            return ["lesson", argv[1], *argv[2:]]
    return None


def window_kind(args):
    """None (no window), "closes" (a window that closes by itself) or "stays" (ended by the test)."""
    if args is None or (args and args[0] in ("snapshot", "convert", "check")):
        return None
    if {"-h", "--help", "--version", "--snapshot", "--handout", "--record", "--html"} & set(args):
        return None
    return "closes" if "--exit-after-frames" in args else "stays"


def load_dev():
    spec = importlib.util.spec_from_file_location("dev_in_docs", REPO_ROOT / "dev.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def dev_py(argv, monkeypatch):
    """(the command dev.py's main hands on, its cwd, its exit code), its installing steps left out."""
    dev = load_dev()
    handed = []
    for name in ("ensure_venv", "ensure_system_packages", "ensure_node_and_three"):
        monkeypatch.setattr(dev, name, lambda *a, **k: None)
    monkeypatch.setattr(dev, "ensure_installed", lambda extra: None)

    def run(command, **kwargs):
        handed.append(([str(c) for c in command], kwargs.get("cwd")))
        return subprocess.CompletedProcess(command, 0)

    monkeypatch.setattr(dev, "run", run)
    code = dev.main(argv)
    assert handed, f"dev.py {' '.join(argv)} ran nothing"
    return dev, handed[-1][0], handed[-1][1], code


def check_dev_test(args, monkeypatch):
    dev, command, cwd, code = dev_py(["test", *args], monkeypatch)
    assert code == 0 and command == [str(dev.venv_python()), "-m", "pytest", *args] and Path(cwd) == REPO_ROOT
    conftest = (REPO_ROOT / "tests" / "conftest.py").read_text(encoding="utf-8")
    for arg in args:
        if arg.startswith("--"):
            declared = re.search(rf'addoption\(\s*"{re.escape(arg)}"', conftest)
            assert declared, f"{arg} is not an option tests/conftest.py declares"
        elif arg.startswith("tests/"):
            assert (REPO_ROOT / arg).exists(), f"{arg} does not exist"
    if not args:
        ci = (REPO_ROOT / ".ci" / "run").read_text(encoding="utf-8").strip().splitlines()
        assert ci[-1] == "python3 dev.py test", f".ci/run runs {ci[-1]!r}, not python3 dev.py test"


def grab(x, window):
    """The window's picture, (H, W, 3) uint8, or None."""
    shot = subprocess.run(
        ["import", "-window", window, "png:-"], env={**os.environ, **x.env}, capture_output=True, timeout=30
    )
    if shot.returncode != 0 or not shot.stdout:
        return None
    return np.asarray(Image.open(io.BytesIO(shot.stdout)).convert("RGB"))


def end(proc):
    if proc.poll() is None:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(10)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(10)


def run_window(command, folder, env, x):
    """Run ``command`` as written; wait for its window to show a drawn picture; end it."""
    if x.reason:
        pytest.fail(x.reason, pytrace=False)
    log = folder / ".window-output.txt"
    with open(log, "wb") as out:
        proc = subprocess.Popen(
            ["bash", "-c", command.line],
            cwd=folder,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=out,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
    try:
        deadline, picture = time.monotonic() + WINDOW_TIMEOUT, None
        while time.monotonic() < deadline:
            assert proc.poll() is None, (
                f"{command.line!r} ended (code {proc.returncode}) instead of showing "
                f"its window:\n{log.read_text(errors='replace')}"
            )
            found = x.xdotool("search", "--onlyvisible", "--name", f"{WINDOW_TITLE}$", check=False).split()
            if found:
                picture = grab(x, found[-1])
                if picture is not None and picture.std() > 10:  # drawn: not one flat colour
                    break
            time.sleep(0.1)
        else:
            pytest.fail(
                f"{command.line!r}: no drawn window within {WINDOW_TIMEOUT:.0f} s:\n{log.read_text(errors='replace')}",
                pytrace=False,
            )
    finally:
        end(proc)
    output = log.read_text(errors="replace")
    assert "Traceback" not in output, output
    return output


def run_command(command, folder, env, x, monkeypatch):
    argv = command.argv
    if len(argv) >= 3 and Path(argv[0]).name.startswith("python") and argv[1] == "dev.py":
        if argv[2] == "test":
            return check_dev_test(argv[3:], monkeypatch)
        dev, handed, _, code = dev_py(argv[2:], monkeypatch)
        assert argv[2] == "run" and handed == [str(dev.venv_python()), "-m", "viewer", *argv[3:]], handed
        command = Command(shlex.join(["python", "-m", "viewer", *argv[3:]]), command.expect_code, command.output)
        argv = command.argv
    kind = window_kind(viewer_args(argv, folder))
    if kind == "stays":  # the same command on the same files opens the same window: once is enough
        key = (
            command.text,
            tuple(sorted((p.name, p.read_bytes()) for p in folder.iterdir() if p.is_file() and not p.is_symlink())),
        )
        if key not in _WINDOWS:
            _WINDOWS[key] = run_window(command, folder, env, x)
        output, code = _WINDOWS[key], 0
    else:
        if kind == "closes" and x.reason:
            pytest.fail(x.reason, pytrace=False)
        done = subprocess.run(
            ["bash", "-c", command.line],
            cwd=folder,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            timeout=TIMEOUT,
        )
        output, code = done.stdout.decode(errors="replace"), done.returncode
    assert code == command.expect_code, f"{command.line!r} exited with {code}, not {command.expect_code}:\n{output}"
    assert "Traceback" not in output, output
    if command.output:
        assert prints(output, command.output), (
            f"{command.line!r} printed:\n{output}\nnot the lines the page shows:\n" + "\n".join(command.output)
        )


def prints(output, shown):
    """True if ``output``'s lines are the lines ``shown``, where a "..." line stands for any lines.

    As in a doctest: the lines between two "..." follow each other in the output; without a "..." at
    the start (end) the output's first (last) lines are the ones shown.
    """
    pattern = "".join(r"(?:.*\n)*?" if line == "..." else re.escape(line) + r"\n" for line in shown)
    text = "".join(line.rstrip() + "\n" for line in output.splitlines() if line.strip())
    return re.fullmatch(pattern, text) is not None


def files_before(block):
    """The title="NAME" files of the blocks above ``block`` on its page."""
    return [b for b in BLOCKS if b.page == block.page and b.line < block.line and b.title]


_FOLDERS = {}
_WINDOWS = {}


def run_block(block, tmp_path_factory, xserver, monkeypatch):
    """Run ``block`` once (later calls return the same folder)."""
    if block.id in _FOLDERS:
        return _FOLDERS[block.id]
    folder = tmp_path_factory.mktemp("doc-block")
    for name in LINKED:
        (folder / name).symlink_to(REPO_ROOT / name)
    for made in files_before(block):
        (folder / made.title).write_text(made.text, encoding="utf-8")
    env = environment(xserver)
    if block.lang == "python":
        (folder / "block.py").write_text(block.text, encoding="utf-8")
        done = subprocess.run(
            [sys.executable, "block.py"], cwd=folder, env=env, capture_output=True, text=True, timeout=TIMEOUT
        )
        assert done.returncode == 0, f"{block.id}: the script failed:\n{done.stdout}{done.stderr}"
    else:
        for command in commands(block):
            run_command(command, folder, env, xserver, monkeypatch)
    _FOLDERS[block.id] = folder
    return folder


@pytest.fixture(scope="module")
def xserver():
    server = start_xserver()
    yield server
    server.stop()


@pytest.mark.parametrize("block", RUN_BLOCKS, ids=lambda b: b.id)
def test_every_block_runs_as_written(block, tmp_path_factory, xserver, monkeypatch):
    run_block(block, tmp_path_factory, xserver, monkeypatch)


def test_every_fence_says_its_language_and_the_language_is_one_the_tests_know():
    unknown = [(b.id, b.lang) for b in BLOCKS if b.lang not in LANGUAGES]
    assert not unknown, f"fences the tests do not run nor know as text: {unknown}"
    # the budget: about 60 commands keep this file near 40 s ("dev.py test ARGS" ones are checked, not run)
    run = [
        c for b in RUN_BLOCKS if b.lang != "python" for c in commands(b) if not c.text.startswith("python3 dev.py test")
    ]
    assert len(RUN_BLOCKS) >= 20 and len(run) <= 60, len(run)


@pytest.mark.parametrize("block", [b for b in BLOCKS if b.title], ids=lambda b: b.id)
def test_every_file_a_page_writes_out_is_used_by_a_later_command_of_the_page(block):
    if block.lang == "json":
        json.loads(block.text)
    later = [
        c.line
        for b in BLOCKS
        if b.page == block.page and b.line > block.line and b.lang != "text"
        for c in (commands(b) if b.lang != "python" else [])
    ]
    assert any(block.title in shlex.split(line, comments=True) for line in later), (
        f"{block.id}: no later command of the page uses {block.title}"
    )


# --------------------------------------------------------------------------
# Links, inline commands, names
# --------------------------------------------------------------------------


def slug(heading):
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"[`*_]{1,2}(?=\S)|(?<=\S)[`*_]{1,2}", "", heading.strip().lower())
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(page):
    found, seen = set(), {}
    for line in prose(page).splitlines():
        match = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if match:
            base = slug(match.group(1))
            found.add(base if base not in seen else f"{base}-{seen[base]}")
            seen[base] = seen.get(base, 0) + 1
    return found


def links(page):
    text = re.sub(r"`[^`]*`", "", prose(page))
    return re.findall(r"!?\[[^\]]*\]\(([^)\s]+)\)", text)


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_link_between_the_pages_resolves_to_a_file_and_an_anchor(page):
    for target in links(page):
        if re.match(r"[a-z]+:", target):
            continue
        path, _, anchor = target.partition("#")
        linked = (page.parent / path).resolve() if path else page
        assert linked.exists(), f"{page.name}: the link {target!r} names no file"
        assert REPO_ROOT in linked.parents or linked == REPO_ROOT, f"{page.name}: {target!r} leaves the checkout"
        if anchor:
            assert linked.suffix == ".md" and anchor in anchors(linked), (
                f"{page.name}: no heading {anchor!r} in {linked.name} (it has {sorted(anchors(linked))})"
            )


def test_every_page_in_docs_is_linked_from_the_readme():
    readme = links(REPO_ROOT / "README.md")
    for page in PAGES[1:]:
        assert f"docs/{page.name}" in readme, f"the README does not link docs/{page.name}"


INLINE_COMMAND = re.compile(r"^(python -m viewer|python3 dev\.py|python lessons/|python benchmarks/)")


def runnable_prefix(span):
    """The words of an inline command before its first placeholder (ARGS, FILE.py, NN_*, [options], ...)."""
    words = []
    for word in span.split():
        if re.search(r"\.\.\.|\[|\*|NN|^[A-Z]{2,}[A-Z0-9_]*(\.\w+)?$", word):
            break
        words.append(word)
    return " ".join(words)


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_command_written_inline_is_one_a_block_runs(page):
    for span in re.findall(r"`([^`\n]+)`", prose(page)):
        if INLINE_COMMAND.match(span):
            prefix = runnable_prefix(span)
            assert any(c == prefix or c.startswith(prefix + " ") for c in ALL_COMMANDS), (
                f"{page.name}: the inline command {span!r} is not run by any block of the pages"
            )


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_state_preset_and_mode_the_text_names_exists(page):
    from viewer import modes
    from viewer.modes.interpolate import PRESETS
    from viewer.state_file import example_names

    text = "\n".join(re.findall(r"`([^`\n]+)`", prose(page)))  # one span a line: names end with their span
    for name in re.findall(r"--state ([a-z][a-z0-9-]*)(?![\w.-])", text):
        assert name in example_names(), f"{page.name}: --state {name} is no shipped example"
    for name in re.findall(r"--preset ([a-z][a-z0-9-]*)", text):
        assert name in PRESETS, f"{page.name}: --preset {name} is no preset"
    for name in re.findall(r"--mode ([a-z]+)", text):
        assert name in modes.REGISTRY, f"{page.name}: --mode {name} is no mode"


PATH_SPAN = re.compile(r"(?:viewer|tests|lessons|benchmarks|docs|shaders)/[\w./-]*")


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_file_and_folder_the_text_names_exists(page):
    """`viewer/modes/NAME.py` is a pattern (a capital word), not a name; the rest must be there."""
    spans = re.findall(r"`([^`\n]+)`", prose(page))
    missing = [
        span
        for span in spans
        if PATH_SPAN.fullmatch(span) and not re.search(r"[A-Z]{2,}", span) and not (REPO_ROOT / span).exists()
    ]
    assert not missing, f"{page.name} names what is not in the checkout: {missing}"


@pytest.mark.parametrize("name", ["teaching.md", "command-line.md"])
def test_the_pages_list_every_shipped_example_state(name):
    from viewer.state_file import example_names

    spans = set(re.findall(r"`([^`\n]+)`", prose(REPO_ROOT / "docs" / name)))
    assert set(example_names()) <= spans, f"{name} does not list {set(example_names()) - spans}"


def key_cells(page, heading):
    """The key cells (first, and third of four columns) of the first table after ``heading``."""
    lines = prose(page).splitlines()
    start = next(n for n, line in enumerate(lines) if line.strip().lstrip("#* ").rstrip("* ") == heading)
    rows = []
    for line in lines[start + 1 :]:
        if line.startswith("|"):
            rows.append([c.strip() for c in line.strip().strip("|").split("|")])
        elif rows:
            break
    cells = []
    for row in rows[2:]:  # past the header and the rule
        cells += [row[0]] + ([row[2]] if len(row) == 4 else [])
    return cells


def key_labels():
    from viewer import keys, modes

    labels = {b.label for mode in modes.REGISTRY.values() for b in keys.bindings(mode, lesson=True)}
    return labels, {keys_ for keys_, _ in keys.MOUSE_HELP}


def test_the_teaching_pages_key_table_lists_exactly_the_key_bindings():
    labels, mouse = key_labels()
    cells = key_cells(REPO_ROOT / "docs" / "teaching.md", "The keys")
    assert set(cells) - mouse == labels, (
        f"listed but not bound: {set(cells) - mouse - labels}; bound but not listed: {labels - set(cells)}"
    )
    assert set(cells) >= mouse


def test_the_cheat_sheet_is_one_page_and_its_keys_are_bound():
    page = REPO_ROOT / "docs" / "cheat-sheet.md"
    assert len(page.read_text(encoding="utf-8").splitlines()) <= 50, "the cheat sheet no longer fits one page"
    labels, mouse = key_labels()
    cells = key_cells(page, "Keys")
    assert cells and not set(cells) - labels - mouse, f"keys that are not bound: {set(cells) - labels - mouse}"


def test_the_readme_stays_short():
    assert len((REPO_ROOT / "README.md").read_text(encoding="utf-8").splitlines()) <= 160


# --------------------------------------------------------------------------
# Claims the pages make about the program
# --------------------------------------------------------------------------


def test_the_readmes_picture_is_what_its_command_draws(tmp_path_factory, xserver, monkeypatch):
    readme = REPO_ROOT / "README.md"
    picture = re.search(r"!\[[^\]]*\]\(([^)]+\.png)\)", prose(readme)).group(1)
    block = next(b for b in BLOCKS if b.page == readme and "--out window.png" in b.text)
    folder = run_block(block, tmp_path_factory, xserver, monkeypatch)
    drawn = np.asarray(Image.open(folder / "window.png").convert("RGB"))
    ok, report, _ = compare(drawn, np.asarray(Image.open(REPO_ROOT / picture).convert("RGB")))
    assert ok, f"the README's picture {picture} is not what its command draws: {report}"


def test_every_benchmark_script_is_named_on_the_benchmarks_page_and_compiles(tmp_path):
    page = (REPO_ROOT / "docs" / "benchmarks.md").read_text(encoding="utf-8")
    named = set(re.findall(r"benchmarks/(\w+\.py)", page))
    scripts = {p.name for p in (REPO_ROOT / "benchmarks").glob("*.py")}
    assert named == scripts, f"named but missing: {named - scripts}; not named: {scripts - named}"
    for name in scripts:
        py_compile.compile(str(REPO_ROOT / "benchmarks" / name), cfile=str(tmp_path / f"{name}c"), doraise=True)
