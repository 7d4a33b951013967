"""Headless rendering: no display, no window, no GPU needed.

The context is EGL on Linux and moderngl's native standalone context on
macOS (CGL) and Windows (WGL); viewer.gl_platform decides.  On machines
without a GPU, Mesa's llvmpipe renders in software; its output is
the same picture the window shows, because both drive a viewer.session.Session
and hand its scene description to the same ``SceneRenderer.render``.  A
state is drawn at any time t: the session is advanced by t seconds first
(the animation of the state's mode moves on), as the window would be.
"""

import io
import os

import numpy as np

from . import gl_platform
from .files import write_atomically
from .render import OffscreenTarget, SceneRenderer
from .session import session_at

# Debian/Ubuntu packages that provide headless EGL rendering with Mesa.
EGL_PACKAGES = "libegl1 libegl-mesa0 libgl1-mesa-dri libgles2"


#: What to do when no headless context can be made, per system.
HEADLESS_HELP = {
    "linux": f"Install Mesa's EGL and OpenGL drivers, on Debian/Ubuntu: sudo apt-get install {EGL_PACKAGES}",
    "darwin": "OpenGL comes with macOS (up to 4.1); run from a logged-in desktop session, not over plain ssh",
    "win32": "Install your graphics card's driver (Windows' basic display driver has no OpenGL 3.3), or "
    "point GLCONTEXT_WIN_LIBGL at Mesa's opengl32.dll for Windows (the mesa-dist-win project)",
}


class HeadlessUnavailable(RuntimeError):
    """No OpenGL 3.3 context could be made without a window; the message says what to install."""


def create_headless_context(platform=None):
    """A standalone moderngl context (OpenGL >= 3.3 core) of the system's headless kind.

    On Linux it is EGL; ``ROTATION_VIEWER_LIBEGL`` may name the EGL library
    to load (default: the system's libEGL.so.1).
    """
    import moderngl

    platform = platform or gl_platform.current()
    options = {"backend": platform.headless_backend} if platform.headless_backend else {}
    if platform.headless_backend == "egl" and os.environ.get("ROTATION_VIEWER_LIBEGL"):
        options["libegl"] = os.environ["ROTATION_VIEWER_LIBEGL"]
    try:
        return moderngl.create_context(standalone=True, require=330, **options)
    except Exception as exc:  # glcontext raises plain Exceptions for missing libraries
        raise HeadlessUnavailable(
            f"could not create a headless OpenGL 3.3 context through {platform.headless_name} ({exc}). "
            f"{HEADLESS_HELP[platform.system]}"
        ) from None


class HeadlessRenderer:
    """Renders ViewerStates to (H, W, 3) uint8 arrays in a headless context of its own (EGL, CGL, WGL).

    Several renderers may live in one process, made and released in any
    order.  OpenGL sends every call to the thread's *current* context, and
    making a context makes it the current one: renderer A's calls after B
    was made would go to B's context (with A's object names: wrong pictures,
    or a crash once B is released, since a released context that is still
    current is only destroyed when it stops being current).  So each
    renderer makes its own context current (:meth:`use`) before any GL
    work, and releases only what it owns: its objects, then its context,
    after unbinding it.  The EGL display is shared and never terminated
    (glcontext calls ``eglInitialize`` for every context and never
    ``eglTerminate``), so releasing one context leaves the others working.
    """

    def __init__(self):
        self.ctx = create_headless_context()
        try:
            self.renderer = SceneRenderer(self.ctx)
        except Exception:
            self.ctx.release()
            raise
        self._targets = {}

    def use(self):
        """Make this renderer's context the thread's current one (before any GL call on it)."""
        if self.ctx is None:
            raise RuntimeError("this HeadlessRenderer was released")
        self.ctx.__enter__()  # moderngl's "with ctx:" without its exit: eglMakeCurrent(..., our context)

    def _target(self, size, samples):
        self.use()
        key = (tuple(size), samples)
        if key not in self._targets:
            self._targets[key] = OffscreenTarget(self.ctx, size, samples)
        return self._targets[key]

    def render(self, state, size=(640, 480), panels=False, time=0.0):
        """The picture of ``state`` at ``size = (width, height)`` and ``time`` seconds: (H, W, 3) uint8.

        With ``panels``, the side panels are drawn too, as the window shows them.
        The state itself is not changed.
        """
        return self.render_session(session_at(state, time), size, panels)

    def render_session(self, session, size=(640, 480), panels=False):
        """The frame a viewer.session.Session shows now (its clock, its plots' history): (H, W, 3) uint8."""
        if panels:
            return self._render_with_panels(session, size)
        return self.render_scene(session.scene(), size, session.state.display.msaa_samples)

    def render_scene(self, scene, size=(640, 480), samples=4, lighting="per pixel"):
        """The picture of a scene description (viewer.scene.Scene): (H, W, 3) uint8.

        ``lighting``: as viewer.render.SceneRenderer.render's ("per vertex": the window's moving
        frames on a software renderer)."""
        target = self._target(size, samples)  # makes our context current
        self.renderer.render(scene, target.framebuffer, lighting=lighting)
        return target.read_rgb()

    def _render_with_panels(self, session, size):
        with PanelFrames(self, session, size) as frames:
            # Windows that size themselves appear on their second frame: draw two.
            frames.draw()
            return frames.draw()

    def release(self):
        """Release our GL objects and our context; other renderers keep working.  Twice is harmless."""
        if self.ctx is None:
            return
        self.use()  # our objects are deleted in our context, not in whichever was current
        for target in self._targets.values():
            target.release()
        self._targets.clear()
        self.renderer.release()
        self.ctx.__exit__(None, None, None)  # unbind it, so that releasing destroys it now, not later
        self.ctx.release()
        self.ctx = None


class PanelFrames:
    """The window's frames (the scene beside the panels) drawn headless one by one, in one imgui context.

    Between frames a test may feed imgui input (``imgui.get_io().add_mouse_wheel_event``
    ...), as the window's glfw backend does; ``actions`` (viewer.ui.panels.HostActions)
    stands in for a window's host actions, so that the panels show the window's buttons too.
    """

    def __init__(self, renderer, session, size, actions=None):
        self.renderer, self.session, self.size = renderer, session, tuple(size)
        self.actions = actions
        self._made = []

    def __enter__(self):
        try:
            return self._open()
        except BaseException:
            self.__exit__()  # what was made so far goes again
            raise

    def _open(self):
        # PyOpenGL (used by imgui's renderer) must talk to the context we made.
        platform = gl_platform.current()
        conflict = gl_platform.pyopengl_conflict(platform)
        if conflict:
            raise HeadlessUnavailable(conflict)
        gl_platform.use_for_headless(platform)
        from imgui_bundle.python_backends.opengl_backend_programmable import ProgrammablePipelineRenderer

        from .ui.host import create_imgui, destroy_imgui
        from .ui.panels import HostActions, UIContext
        from .window_frame import ModernglDrawing, NearestSampling, WindowFrame

        self.ui = UIContext(session=self.session, actions=self.actions or HostActions())
        self.renderer.use()  # PyOpenGL and moderngl both draw into the current context: ours
        ctx = self.renderer.ctx
        self.window = OffscreenTarget(ctx, self.size, samples=0)  # like the window's own framebuffer
        self._made.append(self.window.release)
        self.frame = WindowFrame(ctx, self.renderer.renderer, interactive=False)  # a picture: full anti-aliasing
        self._made.append(self.frame.release)
        create_imgui(self.session.state.display)
        self._made.append(destroy_imgui)

        class ImguiRenderer(ModernglDrawing, NearestSampling, ProgrammablePipelineRenderer):
            """imgui-bundle's PyOpenGL renderer, drawing through moderngl, its textures sampled NEAREST."""

        self.imgui_renderer = ImguiRenderer()
        self.imgui_renderer.moderngl_context = ctx
        self._made.append(self.imgui_renderer.shutdown)
        return self

    def draw(self, dt=1.0 / 60.0, read=True):
        """One frame, ``dt`` seconds after the last: the picture (H, W, 3) uint8, or None unless ``read``."""
        from .ui.host import draw_frame_ui

        draw_data = draw_frame_ui(self.ui, self.size, dt)
        self.renderer.use()
        self.frame.draw(
            self.ui, self.session.scene(), self.window.framebuffer, self.size, self.size, draw_data, self.imgui_renderer
        )
        return self.window.read_rgb() if read else None

    def __exit__(self, *exc):
        if self._made:
            self.renderer.use()
        while self._made:
            self._made.pop()()


def png_bytes(image):
    """Encode an (H, W, 3) uint8 array as PNG."""
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(np.asarray(image, dtype=np.uint8), "RGB").save(buffer, format="PNG")
    return buffer.getvalue()


def save_png(image, path):
    """Write an (H, W, 3) uint8 array to ``path`` as PNG, atomically."""
    write_atomically(path, png_bytes(image))


def render_state(state, size=(640, 480), time=0.0):
    """One-shot convenience: render ``state`` (at ``time`` seconds) in a fresh headless context."""
    renderer = HeadlessRenderer()
    try:
        return renderer.render(state, size, time=time)
    finally:
        renderer.release()
