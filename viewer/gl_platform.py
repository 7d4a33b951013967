"""The one place that decides how OpenGL is reached on this system (numpy-free, GL-free, tested).

From the operating system and the environment, :func:`decide` chooses

* GLFW's build on Linux: X11 by default, which also runs on Wayland
  desktops through XWayland and keeps CI on the same code path; Wayland when
  ``PYGLFW_LIBRARY_VARIANT=wayland`` asks for it.  macOS and Windows have
  one build each: nothing is set there.
* PyOpenGL's platform (imgui's renderer draws with PyOpenGL): GLX for the
  X11 window, EGL for the Wayland window and for headless rendering on
  Linux; on macOS and Windows PyOpenGL's own choice (CGL, WGL), never forced.
* the headless context: EGL on Linux (no display needed), moderngl's
  native standalone context elsewhere (CGL on macOS, WGL on Windows).
* the shortcut modifier: cmd on macOS, ctrl elsewhere;
* whose GLFW library pyGLFW loads: on macOS and Windows imgui-bundle's own
  (importing imgui_bundle first points pyGLFW at it), so that one GLFW
  runs the window; two GLFWs in one process clash on macOS.  On Linux
  pyGLFW's X11 or Wayland build, as chosen above.
* whether the panels follow the system's display scaling: on Windows and
  Linux the window's content scale multiplies the text size; on macOS
  Retina is already in the framebuffer's scale.

:func:`use_for_window` and :func:`use_for_headless` write the choice into
the environment before glfw or PyOpenGL are imported; no other module reads
or sets those variables.
"""

import os
import sys
from dataclasses import dataclass

GLFW_VARIANTS = ("x11", "wayland")


@dataclass(frozen=True)
class GLPlatform:
    system: str  # "linux", "darwin" or "win32" (other Unixes count as linux)
    glfw_variant: str | None  # PYGLFW_LIBRARY_VARIANT: "x11" / "wayland" on Linux, else None (not set)
    window_pyopengl: str | None  # PYOPENGL_PLATFORM for the window: "glx" / "egl" on Linux, else None
    headless_backend: str | None  # moderngl's standalone backend: "egl" on Linux, else None (native)
    headless_pyopengl: str | None  # PYOPENGL_PLATFORM for headless panels: "egl" on Linux, else None
    shortcut: str  # the modifier of ctrl+S and ctrl+O: "cmd" on macOS, else "ctrl"
    has_display: bool  # a desktop to open a window on (always True on macOS and Windows)
    glfw_from_imgui_bundle: bool  # import imgui_bundle before glfw: one GLFW library (macOS, Windows)
    scale_panels: bool  # multiply the text size by the window's content scale (not macOS)
    display_hint: str = ""  # why no window can open here, when has_display is False

    @property
    def headless_name(self):
        """What the headless context is called, for messages."""
        if self.headless_backend == "egl":
            return "EGL"
        return {"darwin": "CGL", "win32": "WGL"}.get(self.system, "native")


def _system(platform):
    """macOS, Windows, or (every other system: Linux, the BSDs, Cygwin) X11/Wayland with EGL."""
    if platform.startswith("darwin"):
        return "darwin"
    if platform.startswith("win32"):
        return "win32"
    return "linux"


def decide(platform=None, environ=None):
    """The GLPlatform for ``platform`` (default ``sys.platform``) and ``environ`` (default ``os.environ``)."""
    system = _system(sys.platform if platform is None else platform)
    environ = os.environ if environ is None else environ
    if system != "linux":
        return GLPlatform(
            system,
            None,
            None,
            None,
            None,
            "cmd" if system == "darwin" else "ctrl",
            True,
            glfw_from_imgui_bundle=True,
            scale_panels=system != "darwin",
        )
    variant = environ.get("PYGLFW_LIBRARY_VARIANT", "").lower()
    if variant not in GLFW_VARIANTS:
        variant = "x11"
    needed = "WAYLAND_DISPLAY" if variant == "wayland" else "DISPLAY"
    display = bool(environ.get(needed))
    hint = ""
    if not display:
        hint = f"No display was found ({needed} is not set)."
        if variant == "x11" and environ.get("WAYLAND_DISPLAY"):
            hint += " On a Wayland desktop without XWayland, set PYGLFW_LIBRARY_VARIANT=wayland."
    return GLPlatform(
        system,
        variant,
        "egl" if variant == "wayland" else "glx",
        "egl",
        "egl",
        "ctrl",
        display,
        glfw_from_imgui_bundle=False,
        scale_panels=True,
        display_hint=hint,
    )


def current():
    """The GLPlatform of the running system."""
    return decide()


def _set(environ, name, value):
    if value is None:
        return  # the library's own choice is the right one here
    environ[name] = value


def use_for_window(gl_platform, environ=None):
    """Set what glfw and PyOpenGL read at import, for the window (before either is imported)."""
    environ = os.environ if environ is None else environ
    _set(environ, "PYGLFW_LIBRARY_VARIANT", gl_platform.glfw_variant)
    _set(environ, "PYOPENGL_PLATFORM", gl_platform.window_pyopengl)


def pyopengl_conflict(gl_platform, environ=None, loaded=None):
    """Why headless panels cannot draw in this process (PyOpenGL loaded for another platform), or ""."""
    environ = os.environ if environ is None else environ
    loaded = ("OpenGL" in sys.modules) if loaded is None else loaded
    wanted = gl_platform.headless_pyopengl
    if wanted is None or not loaded or environ.get("PYOPENGL_PLATFORM") == wanted:
        return ""
    return (
        f"PyOpenGL was already loaded for another platform; headless panels need "
        f"PYOPENGL_PLATFORM={wanted} set before it is imported"
    )


def use_for_headless(gl_platform, environ=None):
    """Set PyOpenGL's platform for imgui's renderer in a headless context (before PyOpenGL is imported)."""
    environ = os.environ if environ is None else environ
    if "OpenGL" not in sys.modules:
        _set(environ, "PYOPENGL_PLATFORM", gl_platform.headless_pyopengl)
