"""The classroom window: GLFW, the moderngl scene and the imgui panels.

This is the only module that imports glfw.  Data flows one way: input events
and panels change the session's state (through viewer.sync for the
orientation, through the key table viewer.keys for keys); each frame the
session advances its clock and its mode describes the scene, which the
renderer draws.  An exception in a frame is logged and shown in the window,
and the window keeps running.
"""

import logging
import os
import signal
import threading
import time
from dataclasses import dataclass

from . import gl_platform, keys, orbit
from .antialiasing import effective_policy
from .files import write_atomically
from .lesson_worker import STEP_TIME_LIMIT
from .session import Session
from .state import StateError, ViewerState
from .state_file import load_state, save_state

log = logging.getLogger("viewer.app")


class WindowUnavailable(RuntimeError):
    """No window can be opened here (no display, no OpenGL 3.3); the message says what to do."""


@dataclass
class WindowOptions:
    size: tuple = (1280, 800)
    fullscreen: bool = False
    state_path: str | None = None  # load at start, default target of ctrl+S / ctrl+O
    screenshot_dir: str = "."
    panels_shown: bool = True  # False: start with the panel column hidden (Tab shows it)
    play: bool = False  # start with the mode's animation playing
    lesson_path: str | None = None  # run this lesson file (reloaded when it is saved)
    lesson_step: int = 0  # ... starting at this step (0-based)
    lesson_time_limit: float = (
        STEP_TIME_LIMIT  # ... stopping a step's call that runs longer (seconds; viewer.lesson_worker)
    )


def _import_glfw():
    # GLFW's build and PyOpenGL's platform (imgui's renderer) must match the
    # window's context: viewer.gl_platform decides, before either is imported.
    platform = gl_platform.current()
    gl_platform.use_for_window(platform)
    if platform.glfw_from_imgui_bundle:
        import imgui_bundle  # noqa: F401  (points pyGLFW at imgui-bundle's own GLFW: one GLFW in the process)
    import glfw

    return glfw


class WindowSizes:
    """The window's size (logical pixels), its framebuffer's (pixels) and whether it has the focus, as
    GLFW's callbacks last told them: read every frame without asking the window system (on X11 a
    question is a round trip to the server)."""

    def __init__(self, glfw, window):
        self.window = tuple(glfw.get_window_size(window))
        self.framebuffer = tuple(glfw.get_framebuffer_size(window))
        self.focused = bool(glfw.get_window_attrib(window, glfw.FOCUSED))

    @property
    def framebuffer_scale(self):
        """Framebuffer pixels per logical pixel, (x, y), as imgui's GLFW backend computes it."""
        (w, h), (fw, fh) = self.window, self.framebuffer
        return (fw / w, fh / h) if w and h else (1.0, 1.0)

    def on_window_size(self, _window, width, height):
        self.window = (width, height)

    def on_framebuffer_size(self, _window, width, height):
        self.framebuffer = (width, height)

    def on_focus(self, _window, focused):
        self.focused = bool(focused)


def create_window(glfw, options):
    """A GLFW window with an OpenGL 3.3 core context, current, vsync on.

    No multisampling here: the scene is anti-aliased offscreen (viewer.window_frame.WindowFrame).
    """
    glfw.ERROR_REPORTING = "ignore"
    if not glfw.init():
        code, description = glfw.get_error()
        description = description.decode() if isinstance(description, bytes) else description
        platform = gl_platform.current()
        if platform.system == "linux":
            hint = f" {platform.display_hint}" if platform.display_hint else ""
            hint += " Run the viewer on a desktop, or under a virtual display (xvfb-run -a python -m viewer),"
        else:
            hint = " Run the viewer from a desktop session (not over plain ssh), with a current graphics driver,"
        raise WindowUnavailable(
            f"cannot open a window: GLFW could not start ({description}).{hint} or render without "
            f"a window: python -m viewer snapshot --out view.png"
        )
    glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
    glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
    glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
    glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)
    glfw.window_hint(glfw.SAMPLES, 0)
    glfw.window_hint(glfw.SCALE_TO_MONITOR, True)
    monitor = glfw.get_primary_monitor() if options.fullscreen else None
    width, height = options.size
    if monitor:
        mode = glfw.get_video_mode(monitor)
        width, height = mode.size.width, mode.size.height
    window = glfw.create_window(width, height, "Rotation viewer", monitor, None)
    if not window:
        code, description = glfw.get_error()
        glfw.terminate()
        raise WindowUnavailable(
            f"cannot open an OpenGL 3.3 core window ({description!r}); "
            f"update the graphics driver or use python -m viewer snapshot"
        )
    glfw.make_context_current(window)
    glfw.swap_interval(1)
    glfw.ERROR_REPORTING = "log"
    return window


def key_name(glfw, key):
    """The name viewer.keys uses for a GLFW key code, or None for keys it does not name."""
    if glfw.KEY_A <= key <= glfw.KEY_Z:
        return chr(ord("A") + key - glfw.KEY_A)
    if glfw.KEY_0 <= key <= glfw.KEY_9:
        return str(key - glfw.KEY_0)
    if glfw.KEY_F1 <= key <= glfw.KEY_F25:
        return f"F{key - glfw.KEY_F1 + 1}"
    return {
        glfw.KEY_LEFT: "left",
        glfw.KEY_RIGHT: "right",
        glfw.KEY_UP: "up",
        glfw.KEY_DOWN: "down",
        glfw.KEY_SPACE: "space",
        glfw.KEY_ESCAPE: "escape",
        glfw.KEY_TAB: "tab",
        glfw.KEY_EQUAL: "+",
        glfw.KEY_KP_ADD: "+",
        glfw.KEY_MINUS: "-",
        glfw.KEY_KP_SUBTRACT: "-",
        glfw.KEY_PAGE_UP: "page_up",
        glfw.KEY_PAGE_DOWN: "page_down",
        glfw.KEY_HOME: "home",
    }.get(key)


def shortcut_mods(glfw, platform):
    """The GLFW modifier bits that count as "ctrl" in the key table: ctrl, and cmd (super) on macOS."""
    return glfw.MOD_CONTROL | (glfw.MOD_SUPER if platform.shortcut == "cmd" else 0)


class ViewerWindow:
    """One window: owns the GL context, the scene renderer, imgui and the input state.

    ``probe``: what tests and benchmarks read (a viewer.window_probe.WindowProbe), or None.
    """

    def __init__(self, state, options, probe=None):
        self.glfw = glfw = _import_glfw()  # first: it decides PyOpenGL's platform for imgui
        self.gl_platform = gl_platform.current()
        self.options = options
        self.probe = probe
        self._python_done: float | None = None  # when this frame's Python work ended, for the probe's frame times
        self.session = Session(state)
        self.window = create_window(glfw, options)
        try:
            self._set_up(options)
        except Exception:
            glfw.destroy_window(self.window)  # no half-open window left behind
            glfw.terminate()
            raise

    @property
    def state(self):
        return self.session.state

    def _set_up(self, options):
        """The GL context, the renderers, imgui and the panels, on the new window."""
        import moderngl
        from imgui_bundle import imgui
        from imgui_bundle.python_backends.glfw_backend import GlfwRenderer

        from .render import SceneRenderer
        from .ui.host import create_imgui
        from .ui.panels import HostActions, UIContext
        from .window_frame import ModernglDrawing, NearestSampling, WindowFrame

        self.imgui = imgui
        self.ctx = moderngl.create_context(require=330)
        self.renderer = SceneRenderer(self.ctx)
        self.window_frame = WindowFrame(self.ctx, self.renderer)
        create_imgui(self.state.display)
        io = imgui.get_io()
        io.config_error_recovery_enable_assert = False  # a broken panel must not stop the class

        app = self

        class ImguiRenderer(ModernglDrawing, NearestSampling, GlfwRenderer):
            """imgui-bundle's GLFW renderer, its textures sampled NEAREST, and no questions to the window
            system a frame: the sizes and the focus come from GLFW's callbacks (WindowSizes).  On X11
            each question is a round trip, which waits for the server to finish the last frame's image."""

            def process_inputs(self):
                io = imgui.get_io()
                io.display_size = imgui.ImVec2(*app.sizes.window)
                io.display_framebuffer_scale = imgui.ImVec2(*app.sizes.framebuffer_scale)
                now = app.glfw.get_time()
                io.delta_time = max(now - self._gui_time, 1e-3) if self._gui_time else 1.0 / 60.0
                self._gui_time = now

            def mouse_callback(self, window, x, y):
                self.io.add_mouse_pos_event(*((x, y) if app.sizes.focused else (-1, -1)))

        self.imgui_renderer = ImguiRenderer(self.window, attach_callbacks=True)
        self.imgui_renderer.moderngl_context = self.ctx
        actions = HostActions(
            toggle_fullscreen=self.toggle_fullscreen,
            screenshot=self.request_screenshot,
            is_fullscreen=lambda: bool(self.glfw.get_window_monitor(self.window)),
            copy_text=lambda text: self.glfw.set_clipboard_string(self.window, text),
            save_state=self.save_state,
            load_state=self.load_state,
            quit=self.quit,
        )
        self.ui = UIContext(session=self.session, actions=actions)
        if options.state_path:
            self.ui.state_path = options.state_path
        self.ui.layout.panels_shown = options.panels_shown
        self.ui.host.antialiasing_auto = effective_policy("auto", self.window_frame.software)
        if options.play:
            self.session.play()
        if options.lesson_path:
            from .lesson_player import LessonPlayer

            player = self.session.lesson = LessonPlayer(
                options.lesson_path, start=options.lesson_step, time_limit=options.lesson_time_limit
            )
            player.begin(self.session, options.lesson_step, camera="step")
            self.glfw.set_window_title(self.window, f"{player.title} - Rotation viewer")
        self.frame = 0
        self._drag = None  # (button, last x, last y, "orbit" or "pan") while dragging the view
        self._cursor = None  # the pointer's last position, from the cursor callback
        self._screenshot_pending = False
        self._windowed_geometry = None
        self._input_seen = True  # any input keeps frames coming; idle windows wait for events
        self._idle_frames = 0
        self.sizes = WindowSizes(self.glfw, self.window)
        self._chain_callbacks()

    # -- input -------------------------------------------------------------------

    def _chain_callbacks(self):
        """Our callbacks run after imgui's (pyGLFW returns the callback it replaces)."""
        glfw, w = self.glfw, self.window
        previous = {
            "mouse": glfw.set_mouse_button_callback(w, None),
            "cursor": glfw.set_cursor_pos_callback(w, None),
            "scroll": glfw.set_scroll_callback(w, None),
            "key": glfw.set_key_callback(w, None),
            "size": glfw.set_window_size_callback(w, None),
            "framebuffer": glfw.set_framebuffer_size_callback(w, None),
            "focus": glfw.set_window_focus_callback(w, None),
        }

        def chained(name, ours):
            def callback(*args):
                self._input_seen = True
                if previous[name]:
                    previous[name](*args)
                try:
                    ours(*args)
                except Exception as exc:  # an input handler must not kill the window either
                    self._report_error(exc)

            return callback

        glfw.set_mouse_button_callback(w, chained("mouse", self._on_mouse_button))
        glfw.set_cursor_pos_callback(w, chained("cursor", self._on_cursor))
        glfw.set_scroll_callback(w, chained("scroll", self._on_scroll))
        glfw.set_key_callback(w, chained("key", self._on_key))
        glfw.set_window_size_callback(w, chained("size", self.sizes.on_window_size))
        glfw.set_framebuffer_size_callback(w, chained("framebuffer", self.sizes.on_framebuffer_size))
        glfw.set_window_focus_callback(w, chained("focus", self.sizes.on_focus))

    def _over_panels(self, x, y):
        """True when the pointer at window (x, y) (logical pixels) is over the panels or an overlay, now."""
        return self.ui.takes_pointer(x, y, self.sizes.window[0])

    def _on_mouse_button(self, window, button, action, mods):
        glfw = self.glfw
        if action == glfw.RELEASE:
            if self._drag and self._drag[0] == button:
                self._drag = None
            return
        # Where the pointer was at the press: a fast drag's motion may already be queued.
        x, y = self._cursor or glfw.get_cursor_pos(window)
        if self._over_panels(x, y):
            return  # the click is for a panel (decided by the position now: imgui's flag is a frame old)
        if button == glfw.MOUSE_BUTTON_LEFT and not (mods & glfw.MOD_SHIFT):
            self._drag = (button, x, y, "orbit")
        elif button in (glfw.MOUSE_BUTTON_RIGHT, glfw.MOUSE_BUTTON_MIDDLE, glfw.MOUSE_BUTTON_LEFT):
            self._drag = (button, x, y, "pan")

    def _on_cursor(self, window, x, y):
        self._cursor = (x, y)
        if not self._drag:
            return
        button, last_x, last_y, gesture = self._drag
        self._drag = (button, x, y, gesture)
        dx, dy = x - last_x, y - last_y
        if gesture == "orbit":
            orbit.orbit(self.state.camera, dx, dy)
        else:
            width, height = self.sizes.window
            orbit.pan(self.state.camera, dx, dy, height, width - self.ui.panel_width(width))  # the scene's size

    def _on_scroll(self, window, dx, dy):
        # The wheel goes to what the pointer is over when it turns: imgui's want_capture_mouse is from the
        # last frame, so a turn just as the pointer enters the panels would zoom without the position test.
        if not self._over_panels(*self.glfw.get_cursor_pos(window)):
            orbit.zoom(self.state.camera, dy)

    def _on_key(self, window, key, scancode, action, mods):
        glfw = self.glfw
        if action not in (glfw.PRESS, glfw.REPEAT) or self.imgui.get_io().want_capture_keyboard:
            return
        name = key_name(glfw, key)
        if name is None and key not in (
            glfw.KEY_LEFT_SHIFT,
            glfw.KEY_RIGHT_SHIFT,
            glfw.KEY_LEFT_CONTROL,
            glfw.KEY_RIGHT_CONTROL,
            glfw.KEY_LEFT_SUPER,
            glfw.KEY_RIGHT_SUPER,
        ):
            self.ui.quit_asked_at = None  # keys.press cancels "press Esc again" for the keys it names; this, the rest
        if name:
            keys.press(self.ui, name, ctrl=mods & shortcut_mods(glfw, self.gl_platform), shift=mods & glfw.MOD_SHIFT)

    # -- host actions ----------------------------------------------------------------

    def quit(self):
        self.glfw.set_window_should_close(self.window, True)

    def toggle_fullscreen(self):
        glfw, w = self.glfw, self.window
        if glfw.get_window_monitor(w):
            x, y, width, height = self._windowed_geometry or (50, 50, *self.options.size)
            glfw.set_window_monitor(w, None, x, y, width, height, 0)
        else:
            monitor = glfw.get_primary_monitor()
            mode = glfw.get_video_mode(monitor)
            self._windowed_geometry = (*glfw.get_window_pos(w), *glfw.get_window_size(w))
            glfw.set_window_monitor(w, monitor, 0, 0, mode.size.width, mode.size.height, mode.refresh_rate)

    def request_screenshot(self):
        self._screenshot_pending = True
        return "screenshot: saving after this frame"

    def _save_screenshot(self):
        from .headless import png_bytes
        from .render.target import read_screen_rgb

        image = read_screen_rgb(self.ctx, self.glfw.get_framebuffer_size(self.window))
        name = time.strftime("screenshot-%Y%m%d-%H%M%S") + f"-{self.frame:06d}.png"
        path = os.path.join(self.options.screenshot_dir, name)
        try:
            write_atomically(path, png_bytes(image))
            self.ui.message = f"saved screenshot {path}"
        except OSError as exc:
            self.ui.message = f"could not save the screenshot {path}: {exc.strerror or exc}"
        log.info(self.ui.message)

    def save_state(self, path):
        try:
            save_state(self.state, path)
            self.ui.message = f"saved the state to {path}"
        except OSError as exc:
            self.ui.message = f"could not save {path}: {exc.strerror or exc}"
        log.info(self.ui.message)

    def load_state(self, path):
        try:
            loaded = load_state(path)
        except StateError as exc:
            self.ui.message = str(exc)  # the current state stays as it was
            log.warning(self.ui.message)
            return
        self.session.load(loaded)
        self.ui.message = f"loaded {path}"

    # -- the frame loop ----------------------------------------------------------------

    def _report_error(self, exc):
        log.exception("a frame failed; the viewer keeps running")
        self.ui.frame_error = f"{type(exc).__name__}: {exc}"

    def _frame(self, dt):
        from .ui.host import draw_frame_ui

        glfw = self.glfw
        if self.gl_platform.scale_panels:  # Windows display scaling, a HiDPI X11 desktop: the text grows
            self.ui.host.content_scale = float(glfw.get_window_content_scale(self.window)[0]) or 1.0
        self.session.advance(dt)
        display_size, framebuffer_size = self.sizes.window, self.sizes.framebuffer
        if min(framebuffer_size) <= 0:
            return  # minimised
        draw_data = draw_frame_ui(self.ui, display_size, dt)
        scene = self.session.scene()  # kept while the state does not change: Python, no GL
        self._python_done = time.perf_counter()
        self.viewport = self.window_frame.draw(
            self.ui,
            scene,
            self.ctx.screen,
            framebuffer_size,
            display_size,
            draw_data,
            self.imgui_renderer,
            picture_taken=self._screenshot_pending,
        )

    def run(self):
        """The frame loop, until the window closes; Ctrl+C in the terminal ends it (KeyboardInterrupt).

        Ctrl+C only raises a flag: Python would raise KeyboardInterrupt wherever the main thread is,
        also inside a GLFW callback, where ctypes swallows it and the window would run on.  The loop
        raises it itself, between frames (within a quarter second: idle, it waits at most that long).
        """
        interrupted = []
        on_main_thread = threading.current_thread() is threading.main_thread()
        previous = signal.signal(signal.SIGINT, lambda *_: interrupted.append(True)) if on_main_thread else None
        try:
            return self._run(interrupted)
        finally:
            if previous is not None:
                signal.signal(signal.SIGINT, previous)

    def _run(self, interrupted):
        glfw = self.glfw
        last = time.perf_counter()
        while not glfw.window_should_close(self.window):
            if interrupted:
                raise KeyboardInterrupt
            settle = self.window_frame.settle_in(self.state.display)  # the still picture's smooth frame
            if self._idle_frames > 3 and not (self.session.animating or self.ui.drafts or keys.quit_pending(self.ui)):
                glfw.wait_events_timeout(0.25 if settle is None else max(settle, 0.001))  # else 4 frames a second
            else:
                glfw.poll_events()
            self._idle_frames = 0 if self._input_seen else self._idle_frames + 1
            self._input_seen = False
            self.imgui_renderer.process_inputs()
            if self.session.lesson is not None:
                try:
                    self.session.lesson.reload_if_changed(self.session)
                except Exception as exc:  # the lesson's own errors are kept by the player
                    self._report_error(exc)
            now = time.perf_counter()
            dt, last = now - last, now
            self._python_done = None
            try:
                self._frame(dt)
                if self._screenshot_pending:
                    self._screenshot_pending = False
                    self._save_screenshot()
            except Exception as exc:
                self._report_error(exc)
                self._recover_imgui_frame()
            glfw.swap_buffers(self.window)
            self.frame += 1
            if self.probe is not None:
                self.probe.after_frame(self, started=now, python_done=self._python_done)
        return 0

    def _recover_imgui_frame(self):
        """After an exception between new_frame and render, close imgui's frame cleanly."""
        try:
            self.imgui.end_frame()  # a no-op if the frame was already rendered
        except Exception:
            log.exception("imgui could not end the failed frame")

    def close(self):
        if self.probe is not None:
            self.probe.close()
        self.imgui_renderer.shutdown()
        from .ui.host import destroy_imgui

        destroy_imgui()
        self.window_frame.release()
        self.renderer.release()
        self.glfw.destroy_window(self.window)
        self.glfw.terminate()


def run_window(state=None, options=None, probe=None):
    """Open the window and run until it is closed; returns the exit code."""
    viewer = ViewerWindow(state or ViewerState(), options or WindowOptions(), probe)
    try:
        return viewer.run()
    finally:
        viewer.close()
