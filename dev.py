#!/usr/bin/env python3
"""The project's two commands, for a fresh machine that has only Python.

    python3 dev.py run  [viewer arguments...]   run the viewer (python -m viewer ...)
    python3 dev.py test [pytest arguments...]   run the whole test suite
    python3 dev.py test --fast                  the fast lane: math, state, scene, lesson API (under a minute)

(On Windows: ``py dev.py run`` / ``py dev.py test``.)  Both create (or reuse)
the virtual environment ``.venv`` beside this file and install the project
into it (editable, so edits take effect at once); the install is redone only
when pyproject.toml changes.  On Debian/Ubuntu as root both also install the
system packages they need: ``run`` the OpenGL/EGL and X11 libraries the
viewer loads (so ``dev.py run snapshot --out x.png`` works right after a
clone), ``test`` those and Xvfb and the tools the window tests drive it with;
elsewhere they say what, if anything, to install.  ``test`` also installs the
test extra.  Uses the standard library only.
"""

import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent
VENV = ROOT / ".venv"

# Debian packages the viewer itself loads: headless EGL rendering (Mesa llvmpipe where there is
# no GPU) and the X11 libraries GLFW opens the window with.
RUN_PACKAGES = [
    "libegl1",
    "libegl-mesa0",
    "libgl1-mesa-dri",
    "libgles2",
    "libgl1",
    "libglx-mesa0",
    "libx11-6",
    "libxrandr2",
    "libxcursor1",
    "libxi6",
    "libxinerama1",
    "libxext6",
]
# ... and for the tests: the virtual X server for the real window, and the tools the tests drive it with.
SYSTEM_PACKAGES = RUN_PACKAGES + [
    "xvfb",
    "xdotool",
    "imagemagick",
    "x11-utils",
    "xclip",  # reads the clipboard in the copy-as-code window test
    "gcc",
    "libc6-dev",
    "python3-dev",
    "chromium",  # opens the lessons' HTML pages (lesson --html) in tests/test_web_export.py
]  # Blender's mathutils (a test target) builds from C source
# Node.js runs the three.js snippets of the conventions tests; three.js comes from the npm registry.
NODE_PACKAGES = ["nodejs", "npm"]
THREE_JS = "three@0.187.0"
NPM_DIR = ROOT / ".npm"


def say(message):
    print(f"[dev.py] {message}", file=sys.stderr, flush=True)  # stdout stays the command's own (pipes)


def run(command, **kwargs):
    say("$ " + " ".join(map(str, command)))
    return subprocess.run([str(c) for c in command], **kwargs)


def is_root():
    return hasattr(os, "geteuid") and os.geteuid() == 0


def apt_install(packages):
    """Install Debian packages if we may; return True when they are there now."""
    if not (is_root() and shutil.which("apt-get")):
        return False
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    if run(["apt-get", "update", "-qq"], env=env).returncode != 0:
        return False
    return run(["apt-get", "install", "-y", "-qq", "--no-install-recommends", *packages], env=env).returncode == 0


def missing_debian_packages(packages):
    if not shutil.which("dpkg-query"):
        return []
    missing = []
    for name in packages:
        probe = subprocess.run(["dpkg-query", "-W", "-f=${Status}", name], capture_output=True, text=True)
        if "install ok installed" not in probe.stdout:
            missing.append(name)
    return missing


def venv_python():
    return VENV / ("Scripts/python.exe" if os.name == "nt" else "bin/python")


def system_name():
    """The system: "linux", "darwin" or "win32" (as viewer.gl_platform counts them)."""
    if sys.platform.startswith("darwin"):
        return "darwin"
    if sys.platform.startswith(("win32", "cygwin")):
        return "win32"
    return "linux"


#: What the tests need from the system where dev.py cannot install it, per system.
SYSTEM_NOTES = {
    "darwin": "macOS has what the tests need (OpenGL through CGL); the window tests drive an X server "
    "(Xvfb, xdotool) and are left out on macOS",
    "win32": "Windows needs a graphics driver with OpenGL 3.3 (or Mesa's opengl32.dll from mesa-dist-win); "
    "the window tests drive an X server (Xvfb, xdotool) and are left out on Windows",
    "linux": "install Mesa's EGL and OpenGL drivers, the X11 libraries GLFW loads, Xvfb, xdotool, Chromium and "
    "ImageMagick with your system's package manager (on Debian/Ubuntu: "
    "apt-get install " + " ".join(SYSTEM_PACKAGES) + ")",
}


def ensure_venv():
    if venv_python().exists():
        return
    say(f"creating the virtual environment {VENV}")
    if run([sys.executable, "-m", "venv", VENV]).returncode == 0:
        return
    # Debian ships venv's pip bootstrap separately (python3-venv).
    shutil.rmtree(VENV, ignore_errors=True)
    version = f"python{sys.version_info.major}.{sys.version_info.minor}-venv"
    if apt_install(["python3-venv", version]) or apt_install(["python3-venv"]):
        shutil.rmtree(VENV, ignore_errors=True)
        if run([sys.executable, "-m", "venv", VENV]).returncode == 0:
            return
    hint = (
        "On Debian/Ubuntu install it with 'sudo apt-get install python3-venv' and try again."
        if system_name() == "linux"
        else "Install Python from python.org (it includes venv) and try again."
    )
    sys.exit(f"dev.py: could not create a virtual environment. {hint}")


def ensure_installed(extra):
    """pip install -e .[extra] unless the same pyproject.toml was installed before."""
    spec = "." + (f"[{extra}]" if extra else "")
    digest = hashlib.sha256((ROOT / "pyproject.toml").read_bytes() + spec.encode()).hexdigest()
    stamp = VENV / f".installed-{extra or 'run'}"
    if stamp.exists() and stamp.read_text() == digest:
        return
    python = venv_python()
    if run([python, "-m", "pip", "install", "-q", "--upgrade", "pip"], cwd=ROOT).returncode != 0:
        say("could not upgrade pip; going on with the one there")
    if run([python, "-m", "pip", "install", "-q", "-e", spec], cwd=ROOT).returncode != 0:
        sys.exit(f"dev.py: 'pip install -e {spec}' failed (see above).")
    stamp.write_text(digest)


def ensure_system_packages(packages=SYSTEM_PACKAGES, quiet_elsewhere=False):
    system = system_name()
    if system != "linux" or not shutil.which("dpkg-query"):
        if not quiet_elsewhere:
            say(SYSTEM_NOTES[system])  # not Debian/Ubuntu: say what is needed, install nothing
        return
    missing = missing_debian_packages(packages)
    if not missing:
        return
    say("installing system packages: " + " ".join(missing))
    if not apt_install(missing):
        say(
            "could not install them (need root and apt-get). Install them with:\n"
            "    sudo apt-get install " + " ".join(missing)
        )


def ensure_node_and_three():
    """Node.js (from apt on Debian/Ubuntu, when missing) and three.js in .npm/ (once)."""
    if not (shutil.which("node") and shutil.which("npm")):
        say("installing Node.js for the three.js tests: " + " ".join(NODE_PACKAGES))
        if not apt_install(NODE_PACKAGES):
            say("could not install Node.js; install it (https://nodejs.org) for the three.js tests")
            return
    stamp = NPM_DIR / f".installed-{THREE_JS}"
    if stamp.exists():
        return
    NPM_DIR.mkdir(exist_ok=True)
    npm = shutil.which("npm")
    if (
        run([npm, "install", "--no-audit", "--no-fund", "--loglevel=error", "--prefix", NPM_DIR, THREE_JS]).returncode
        == 0
    ):
        stamp.write_text(THREE_JS)
    else:
        say(f"could not install {THREE_JS} from the npm registry; the three.js tests will say so")


def main(argv):
    if not argv or argv[0] not in ("run", "test"):
        print(__doc__.strip())
        return 2
    command, rest = argv[0], argv[1:]
    ensure_venv()
    if command == "run":
        ensure_system_packages(RUN_PACKAGES, quiet_elsewhere=True)  # macOS and Windows have their own GL
        ensure_installed(None)
        return run([venv_python(), "-m", "viewer", *rest]).returncode  # relative paths: the user's folder
    ensure_system_packages()
    ensure_node_and_three()
    ensure_installed("test")
    return run([venv_python(), "-m", "pytest", *rest], cwd=ROOT).returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
