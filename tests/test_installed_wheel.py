"""The installed wheel, not the source tree: what a user gets from ``pip install``.

The wheel is built from a clean copy of the repository, installed with
``--no-deps`` into a fresh venv in tmp_path, and run from tmp_path with no
PYTHONPATH, so nothing can come from the checkout: a module or a shader file
left out of the wheel shows up here.

Why the ``.pth`` file: installing the runtime dependencies (numpy, moderngl,
imgui-bundle, ...) into the fresh venv would download and unpack tens of
megabytes on every run and need the network.  Instead the fresh venv gets a
``.pth`` file naming the site-packages of the interpreter running the tests,
where those dependencies are already installed.  A ``.pth`` line only
*appends* that folder to sys.path, after the fresh venv's own site-packages,
and the ``.pth`` files inside it are not processed, so an editable install
of viewer there is neither activated nor found first: the wheel's copy wins
(asserted below).

Build dependencies: pyproject.toml needs setuptools>=77 (the SPDX ``license``
string).  When the running interpreter has it, the wheel is built with
``--no-build-isolation`` (no network, faster); otherwise pip builds in its
usual isolated environment and fetches setuptools from the package index.
"""

import json
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from importlib import metadata
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]

# Not part of a build: version control, local venvs, build leftovers, caches.
# (A stale build/lib/ would otherwise be copied into the wheel by setuptools.)
SKIP_TOP = {
    ".git",
    ".venv",
    "venv",
    "build",
    "dist",
    ".hypothesis",
    ".pytest_cache",
    "test-output",
    ".ruff_cache",
    ".mypy_cache",
}
SKIP_ANYWHERE = ("__pycache__", "*.egg-info", "*.pyc")

SHADERS = sorted(p.name for p in (REPO_ROOT / "shaders").iterdir() if p.suffix in (".vert", ".frag"))
WEB_FILES = sorted(p.name for p in (REPO_ROOT / "viewer" / "web").iterdir() if p.is_file())


def version_of(distribution):
    """(major, minor) of an installed distribution of the running interpreter, (0, 0) if none."""
    try:
        numbers = re.findall(r"\d+", metadata.version(distribution))
    except metadata.PackageNotFoundError:
        return (0, 0)
    return tuple(int(n) for n in (numbers + ["0", "0"])[:2])


def clean_env():
    env = {
        k: v
        for k, v in os.environ.items()
        if k
        not in (
            "PYTHONPATH",
            "PYTHONHOME",
            "PYTHONSTARTUP",
            "PYTHONSAFEPATH",
            "VIRTUAL_ENV",
            "PYTHONUSERBASE",
            "PIP_TARGET",
            "PIP_PREFIX",
            "PIP_USER",
        )
    }
    env.update(PIP_DISABLE_PIP_VERSION_CHECK="1", PIP_NO_INPUT="1", PYTHONNOUSERSITE="1")
    return env


def run(command, cwd, timeout=600):
    result = subprocess.run(
        [str(c) for c in command], cwd=cwd, env=clean_env(), capture_output=True, text=True, timeout=timeout
    )
    return result


def check(result, what):
    assert result.returncode == 0, (
        f"{what} failed (exit code {result.returncode}):\n{result.stdout[-4000:]}\n{result.stderr[-4000:]}"
    )
    return result


def copy_source(destination):
    def ignore(folder, names):
        skipped = set(shutil.ignore_patterns(*SKIP_ANYWHERE)(folder, names))
        if Path(folder).resolve() == REPO_ROOT:
            skipped |= SKIP_TOP & set(names)
        return skipped

    shutil.copytree(REPO_ROOT, destination, ignore=ignore, symlinks=True)


class Installed:
    def __init__(self, root, wheel, venv, python, site_packages, deps):
        self.root, self.wheel, self.venv, self.python = root, wheel, venv, python
        self.site_packages, self.deps = site_packages, deps
        self.bin = python.parent
        self.work = root / "work"
        self.work.mkdir()

    def run(self, *args, timeout=120):
        return run([self.python, *args], cwd=self.work, timeout=timeout)


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    root = tmp_path_factory.mktemp("wheel")
    source = root / "source"
    copy_source(source)

    # 1. The wheel.
    wheels = root / "wheels"
    build = [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", wheels]
    if version_of("setuptools") >= (77, 0):
        build.append("--no-build-isolation")
    check(run([*build, source], cwd=root), "pip wheel " + " ".join(map(str, build[3:])))
    [wheel] = wheels.glob("rotation_viewer-*.whl")

    # 2. A fresh venv with the wheel in it.  Without pip of its own when the
    # running pip can install into another interpreter (--python, pip >= 22.3):
    # that saves seconds of ensurepip.
    venv = root / "venv"
    own_pip = version_of("pip") < (22, 3)
    check(
        run([sys.executable, "-m", "venv", *([] if own_pip else ["--without-pip"]), venv], cwd=root), "python -m venv"
    )
    python = venv / ("Scripts/python.exe" if os.name == "nt" else "bin/python")
    pip = [python, "-m", "pip"] if own_pip else [sys.executable, "-m", "pip", "--python", python]
    check(run([*pip, "install", "--no-deps", "-q", wheel], cwd=root), "pip install --no-deps the wheel")

    # 3. The runtime dependencies: the running interpreter's site-packages, by a .pth file.
    site_packages = Path(
        check(
            run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], cwd=root),
            "sysconfig in the fresh venv",
        ).stdout.strip()
    )
    paths = sysconfig.get_paths()
    deps = list(dict.fromkeys([paths["purelib"], paths["platlib"]]))
    (site_packages / "zz_test_dependencies.pth").write_text("\n".join(deps) + "\n", encoding="utf-8")
    return Installed(root, wheel, venv, python, site_packages, deps)


def test_wheel_contains_the_package_and_the_shaders(installed):
    names = set(zipfile.ZipFile(installed.wheel).namelist())
    for module in (
        "__init__.py",
        "__main__.py",
        "cli.py",
        "state.py",
        "headless.py",
        "rotations/__init__.py",
        "render/__init__.py",
        "render/shaders.py",
    ):
        assert f"viewer/{module}" in names
    assert SHADERS, "no shaders in the source tree?"
    for shader in SHADERS:
        assert f"viewer/shaders/{shader}" in names, f"{shader} is not in the wheel"
    for page_file in WEB_FILES:  # lesson --html's page: without them the export fails installed
        assert f"viewer/web/{page_file}" in names, f"{page_file} is not in the wheel"
    assert not any(n.startswith(("tests/", "shaders/", "build/")) for n in names), sorted(names)


def test_every_module_of_the_source_package_is_in_the_wheel(installed):
    """A subpackage missing from [tool.setuptools] packages works from the checkout, not installed."""
    source = installed.root / "source"
    modules = {p.relative_to(source).as_posix() for p in (source / "viewer").rglob("*.py")}
    missing = sorted(modules - set(zipfile.ZipFile(installed.wheel).namelist()))
    assert not missing, f"in viewer/ but not in the wheel (see pyproject.toml): {missing}"


def test_viewer_imports_from_the_fresh_venv(installed):
    code = (
        "import json, sys, viewer, viewer.render.shaders as s; from importlib import metadata; "
        "print(viewer.__file__); print(s.shader_dir()); "
        "print(metadata.distribution('rotation-viewer').locate_file('')); "
        "print(json.dumps(sys.path))"
    )
    result = check(installed.run("-c", code), "import viewer in the fresh venv")
    module, shaders, distribution, sys_path = result.stdout.splitlines()
    venv = installed.venv.resolve()
    assert Path(module).resolve().is_relative_to(venv), f"viewer came from {module}, not the wheel"
    assert Path(shaders).resolve().is_relative_to(venv), f"shaders came from {shaders}, not the wheel"
    assert Path(distribution).resolve().is_relative_to(venv), distribution
    assert not Path(module).resolve().is_relative_to(REPO_ROOT)
    # The fresh venv's site-packages comes before the borrowed one.
    sys_path = [str(Path(p).resolve()) for p in json.loads(sys_path) if p]
    own = sys_path.index(str(installed.site_packages.resolve()))
    borrowed = sys_path.index(str(Path(installed.deps[0]).resolve()))
    assert own < borrowed, sys_path


def test_snapshot_from_the_installed_wheel(installed):
    import numpy as np
    from PIL import Image

    out = installed.work / "x.png"
    result = installed.run("-m", "viewer", "snapshot", "--out", "x.png", "--size", "160x120")
    check(result, "python -m viewer snapshot in the fresh venv")
    assert "Traceback" not in result.stderr, result.stderr
    with Image.open(out) as image:
        assert image.format == "PNG" and image.size == (160, 120) and image.mode == "RGB"
        colours = np.unique(np.asarray(image).reshape(-1, 3), axis=0)
    assert len(colours) > 50, f"only {len(colours)} colours: a flat picture"


def test_console_script_check(installed):
    script = installed.bin / ("rotation-viewer.exe" if os.name == "nt" else "rotation-viewer")
    assert script.is_file(), f"no console script in {installed.bin}"
    result = check(run([script, "check"], cwd=installed.work), "rotation-viewer check")
    assert result.stdout.startswith("rotation-viewer "), result.stdout
    assert "[ok]" in result.stdout and "FAIL" not in result.stdout, result.stdout
