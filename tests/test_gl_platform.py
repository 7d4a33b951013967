"""The platform decision (viewer.gl_platform) for every system, and dev.py on each, simulated.

Nothing here runs macOS or Windows: the decision is a pure function of the
system's name and the environment, and dev.py's commands are recorded, not run.
"""

import importlib.util
import re
import subprocess
import sys
import types

import pytest

from subprocess_env import REPO_ROOT, viewer_env
from viewer import gl_platform, keys, modes
from viewer.app import shortcut_mods

LINUX_X11 = {"DISPLAY": ":0"}
LINUX_WAYLAND = {"WAYLAND_DISPLAY": "wayland-0", "DISPLAY": ":0", "PYGLFW_LIBRARY_VARIANT": "wayland"}


@pytest.mark.parametrize(
    "platform, environ, expected",
    [
        ("linux", LINUX_X11, ("linux", "x11", "glx", "egl", "egl", "ctrl", True)),
        (
            "linux",
            {"WAYLAND_DISPLAY": "wayland-0", "DISPLAY": ":0"},
            ("linux", "x11", "glx", "egl", "egl", "ctrl", True),
        ),
        ("linux", LINUX_WAYLAND, ("linux", "wayland", "egl", "egl", "egl", "ctrl", True)),
        ("linux", {}, ("linux", "x11", "glx", "egl", "egl", "ctrl", False)),
        (
            "linux",
            {"PYGLFW_LIBRARY_VARIANT": "nonsense", "DISPLAY": ":1"},
            ("linux", "x11", "glx", "egl", "egl", "ctrl", True),
        ),
        ("freebsd13", LINUX_X11, ("linux", "x11", "glx", "egl", "egl", "ctrl", True)),
        ("darwin", {}, ("darwin", None, None, None, None, "cmd", True)),
        ("darwin", {"PYGLFW_LIBRARY_VARIANT": "x11"}, ("darwin", None, None, None, None, "cmd", True)),
        ("win32", {}, ("win32", None, None, None, None, "ctrl", True)),
        ("cygwin", LINUX_X11, ("linux", "x11", "glx", "egl", "egl", "ctrl", True)),  # an X11 Unix, like the BSDs
    ],
)
def test_the_decision_for_each_system(platform, environ, expected):
    decided = gl_platform.decide(platform, environ)
    assert (
        decided.system,
        decided.glfw_variant,
        decided.window_pyopengl,
        decided.headless_backend,
        decided.headless_pyopengl,
        decided.shortcut,
        decided.has_display,
    ) == expected


def test_one_glfw_library_and_display_scaling_where_each_system_needs_them():
    mac, windows, linux = (gl_platform.decide(p, LINUX_X11) for p in ("darwin", "win32", "linux"))
    assert mac.glfw_from_imgui_bundle and windows.glfw_from_imgui_bundle and not linux.glfw_from_imgui_bundle
    assert not mac.scale_panels and windows.scale_panels and linux.scale_panels  # Retina is in the framebuffer


@pytest.mark.parametrize(
    "environ, hint",
    [
        ({}, "No display was found (DISPLAY is not set)."),
        ({"WAYLAND_DISPLAY": "wayland-0"}, "set PYGLFW_LIBRARY_VARIANT=wayland"),
        ({"PYGLFW_LIBRARY_VARIANT": "wayland", "DISPLAY": ":0"}, "(WAYLAND_DISPLAY is not set)"),
        (LINUX_X11, ""),
    ],
)
def test_without_a_display_linux_says_which_variable_it_looked_at(environ, hint):
    decided = gl_platform.decide("linux", environ)
    assert (hint in decided.display_hint) if hint else decided.display_hint == ""
    assert decided.has_display == (hint == "")


def test_the_panels_grow_with_the_display_scaling():
    from viewer.session import Session
    from viewer.ui.panels import PANEL_WIDTH, UIContext

    ui = UIContext(session=Session())
    ui.state.display.ui_scale = 1.5
    ui.host.content_scale = 2.0  # Windows at 200 %
    assert ui.text_scale == 3.0 and ui.panel_width(4000) == PANEL_WIDTH * 3.0
    assert ui.panel_width(1280) == 0.45 * 1280  # ... but never wider than 45 % of the window
    assert ui.state.display.ui_scale == 1.5  # the state file keeps the instructor's own choice


@pytest.mark.parametrize("platform", ["darwin", "win32"])
def test_nothing_is_forced_on_macos_and_windows(platform):
    decided = gl_platform.decide(platform, {})
    for environ in ({}, {"PYOPENGL_PLATFORM": "osmesa"}):  # a user's own choice stays theirs
        before = dict(environ)
        gl_platform.use_for_window(decided, environ)
        gl_platform.use_for_headless(decided, environ)
        assert environ == before
    assert gl_platform.pyopengl_conflict(decided, {}, loaded=True) == ""
    assert decided.headless_name == {"darwin": "CGL", "win32": "WGL"}[platform]


def test_linux_sets_the_window_and_the_headless_platforms():
    environ = {}
    gl_platform.use_for_window(gl_platform.decide("linux", LINUX_X11), environ)
    assert environ == {"PYGLFW_LIBRARY_VARIANT": "x11", "PYOPENGL_PLATFORM": "glx"}
    environ = {}
    gl_platform.use_for_window(gl_platform.decide("linux", LINUX_WAYLAND), environ)
    assert environ == {"PYGLFW_LIBRARY_VARIANT": "wayland", "PYOPENGL_PLATFORM": "egl"}
    linux = gl_platform.decide("linux", {})
    assert "PYOPENGL_PLATFORM=egl" in gl_platform.pyopengl_conflict(linux, {"PYOPENGL_PLATFORM": "glx"}, loaded=True)
    assert gl_platform.pyopengl_conflict(linux, {"PYOPENGL_PLATFORM": "egl"}, loaded=True) == ""
    assert gl_platform.pyopengl_conflict(linux, {}, loaded=False) == ""


def test_no_other_module_reads_or_sets_the_platform_variables():
    offenders = []
    for path in sorted((REPO_ROOT / "viewer").rglob("*.py")):
        if path.name == "gl_platform.py":
            continue
        text = path.read_text(encoding="utf-8")
        if re.search(r"PYOPENGL_PLATFORM|PYGLFW_LIBRARY_VARIANT|backend=\"egl\"", text):
            offenders.append(str(path.relative_to(REPO_ROOT)))
    assert not offenders, f"only viewer/gl_platform.py decides the GL platform: {offenders}"


@pytest.mark.parametrize(
    "platform, kwargs, words",
    [
        ("darwin", {}, ["CGL", "comes with macOS"]),
        ("win32", {}, ["WGL", "graphics card's driver", "GLCONTEXT_WIN_LIBGL", "mesa-dist-win"]),
        ("linux", {"backend": "egl"}, ["EGL", "apt-get install libegl1"]),
    ],
)
def test_the_headless_context_is_the_systems_own_and_its_failure_says_what_to_do(monkeypatch, platform, kwargs, words):
    import moderngl

    from viewer import headless

    calls = []

    def refuse(**options):
        calls.append(options)
        raise Exception("no context here")

    monkeypatch.setattr(moderngl, "create_context", refuse)
    monkeypatch.delenv("ROTATION_VIEWER_LIBEGL", raising=False)
    with pytest.raises(headless.HeadlessUnavailable) as info:
        headless.create_headless_context(gl_platform.decide(platform, {}))
    assert calls == [{"standalone": True, "require": 330, **kwargs}]
    message = str(info.value)
    assert message.count("\n") == 0 and all(word in message for word in words), message


def test_cmd_is_the_shortcut_on_macos_in_the_keys_and_the_help():
    glfw = types.SimpleNamespace(MOD_CONTROL=2, MOD_SUPER=8)
    assert shortcut_mods(glfw, gl_platform.decide("darwin", {})) == 2 | 8
    assert shortcut_mods(glfw, gl_platform.decide("win32", {})) == 2
    rows = dict(keys.help_rows(modes.get("explore"), shortcut="cmd"))
    assert rows["cmd+S"] == "save the state file" and "ctrl+S" not in rows


@pytest.mark.parametrize("platform", ["darwin", "win32"])
def test_the_package_imports_on_macos_and_windows_without_touching_x11_or_egl(platform):
    # Everything but the panels (imgui-bundle loads its own native libraries when imported,
    # which is the library's business), with sys.platform reported as macOS or Windows.
    script = f"""
import os, sys
sys.platform = {platform!r}
import viewer, viewer.cli, viewer.app, viewer.headless, viewer.lesson, viewer.lesson_player
import viewer.lesson_export, viewer.exercises, viewer.session, viewer.render
from viewer import gl_platform
decided = gl_platform.current()
assert decided.system == {platform!r} and decided.headless_backend is None, decided
for module in ("glfw", "OpenGL", "imgui_bundle"):
    assert module not in sys.modules, module + " was imported before a window was asked for"
for name in ("PYOPENGL_PLATFORM", "PYGLFW_LIBRARY_VARIANT"):
    assert name not in os.environ, name
maps = open("/proc/self/maps").read() if os.path.exists("/proc/self/maps") else ""  # Linux shows what is loaded
loaded = [name for name in ("libEGL", "libX11", "libGLX", "libGL.", "libGL-", "libglfw") if name in maps]
assert not loaded, f"{{loaded}} loaded before a context was asked for"
viewer.cli.build_parser().parse_args(["lesson", "x.py", "--snapshot", "out"])
print("ok")
"""
    env = viewer_env()
    for name in ("PYOPENGL_PLATFORM", "PYGLFW_LIBRARY_VARIANT"):
        env.pop(name, None)
    result = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0 and result.stdout.strip() == "ok", result.stderr


# --------------------------------------------------------------------------
# dev.py on each system, simulated: the commands are recorded, not run
# --------------------------------------------------------------------------


def load_dev():
    spec = importlib.util.spec_from_file_location("dev_under_test", REPO_ROOT / "dev.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize(
    "platform, os_name, tools, root, python_path, installs",
    [
        ("win32", "nt", set(), False, "Scripts/python.exe", False),
        ("darwin", "posix", set(), False, "bin/python", False),
        ("linux", "posix", {"dpkg-query", "apt-get"}, True, "bin/python", True),  # Debian/Ubuntu as root
        ("linux", "posix", {"dpkg-query", "apt-get"}, False, "bin/python", False),  # ... as a user: says the line
        ("linux", "posix", set(), True, "bin/python", False),  # another Linux: says what
    ],
)
def test_dev_py_on_each_system(monkeypatch, platform, os_name, tools, root, python_path, installs):
    dev = load_dev()
    monkeypatch.setattr(dev.sys, "platform", platform)
    monkeypatch.setattr(dev.os, "name", os_name)
    monkeypatch.setattr(dev.shutil, "which", lambda tool: f"/usr/bin/{tool}" if tool in tools else None)
    monkeypatch.setattr(dev, "is_root", lambda: root)
    commands, said = [], []
    monkeypatch.setattr(dev, "say", said.append)

    def run(command, **kwargs):
        commands.append([str(c) for c in command])
        return subprocess.CompletedProcess(command, 0, "", "")

    monkeypatch.setattr(dev, "run", run)
    monkeypatch.setattr(dev.subprocess, "run", lambda command, **kw: subprocess.CompletedProcess(command, 0, "", ""))
    monkeypatch.setattr(dev, "ensure_venv", lambda: None)
    monkeypatch.setattr(dev, "ensure_installed", lambda extra: None)
    monkeypatch.setattr(dev, "ensure_node_and_three", lambda: None)  # its own test: test_conventions.py

    assert dev.venv_python() == dev.VENV / python_path
    assert dev.main(["test", "-k", "x"]) == 0
    assert commands[-1] == [str(dev.VENV / python_path), "-m", "pytest", "-k", "x"]
    apt = [c for c in commands if c[0] == "apt-get"]
    assert bool(apt) == installs, commands
    if platform != "linux":
        assert any("left out" in line for line in said), said
    elif not tools:
        assert any("package manager" in line for line in said), said
    commands.clear()
    assert dev.main(["run", "--version"]) == 0
    assert commands[-1] == [str(dev.VENV / python_path), "-m", "viewer", "--version"]
    # `run` brings the libraries the viewer loads (not the test tools), so a snapshot works after a clone
    installed = [c for c in commands if c[:2] == ["apt-get", "install"]]
    assert bool(installed) == installs, commands
    if installed:
        assert set(installed[0]) >= set(dev.RUN_PACKAGES) and "xvfb" not in installed[0], installed
