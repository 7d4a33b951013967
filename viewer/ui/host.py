"""What the window and headless mode share around the panels.

Each host makes its own imgui renderer (GlfwRenderer in the window,
ProgrammablePipelineRenderer headless); both call :func:`create_imgui`,
:func:`draw_frame_ui` and :class:`WindowFrame`, so a headless snapshot with
panels is the window's picture, pixel for pixel.
"""

from imgui_bundle import imgui, implot

from ..render import OffscreenTarget
from .panels import draw_panels
from .style import apply_style

BASE_FONT_SIZE = 17.0


def create_imgui(display):
    """A fresh imgui context (and implot's, for the panels' plots), a scalable font, our style; no imgui.ini."""
    imgui.create_context()
    implot.create_context()
    io = imgui.get_io()
    io.set_ini_filename(None)
    io.fonts.add_font_default_vector()
    imgui.get_style().font_size_base = BASE_FONT_SIZE
    apply_style(display.ui_scale, display.background)


def destroy_imgui():
    """The end of :func:`create_imgui`'s contexts."""
    implot.destroy_context()
    imgui.destroy_context()


def draw_frame_ui(ui, display_size, dt):
    """One imgui frame of panels for a window of ``display_size`` (logical pixels).

    The theme and text size follow the state: when a panel, a key or a
    loaded file changed them, they are applied here, before the frame.
    """
    display = ui.state.display
    if ui.applied_style != (ui.text_scale, display.background):
        apply_style(ui.text_scale, display.background)
        ui.applied_style = (ui.text_scale, display.background)
    io = imgui.get_io()
    io.display_size = imgui.ImVec2(*display_size)
    io.delta_time = max(dt, 1e-4)
    ui.display_width = float(display_size[0])
    imgui.new_frame()
    draw_panels(ui, display_size[1])
    imgui.render()
    return imgui.get_draw_data()


def scene_viewport(ui, framebuffer_size, display_size, panels=True):
    """(x, y, w, h) in framebuffer pixels: the area right of the panel column.

    The panel width is in logical pixels; on a high-DPI screen the framebuffer
    has more pixels than the window, so it is scaled by their ratio.
    """
    fb_w, fb_h = framebuffer_size
    if not panels:
        return 0, 0, fb_w, fb_h
    ratio = fb_w / max(display_size[0], 1)
    left = min(int(round(ui.panel_width(display_size[0]) * ratio)), fb_w - 1)
    return left, 0, fb_w - left, fb_h


class WindowFrame:
    """Composes one window frame: the scene right of the panel column, then the panels.

    The scene is rendered offscreen (anti-aliased with MSAA), resolved and
    copied into its viewport; the panels are drawn on top without MSAA (imgui
    smooths its own shapes and text).  The window's own framebuffer needs no
    multisampling, which on software rendering costs more than the whole
    scene.
    """

    def __init__(self, ctx, renderer):
        self.ctx = ctx
        self.renderer = renderer  # a viewer.render.SceneRenderer
        self._target = None

    def _scene_target(self, size, samples):
        target = self._target
        if target is None or target.size != tuple(size) or target.samples != min(samples, self.ctx.max_samples):
            if target is not None:
                target.release()
            target = self._target = OffscreenTarget(self.ctx, size, samples)
        return target

    def draw(self, ui, framebuffer, framebuffer_size, display_size, draw_data, imgui_renderer):
        """Draw into ``framebuffer``; returns the scene viewport (x, y, w, h)."""
        x, y, w, h = scene_viewport(ui, framebuffer_size, display_size)
        target = self._scene_target((w, h), ui.state.display.msaa_samples)
        self.renderer.render(ui.session.scene(), target.framebuffer)
        framebuffer.use()
        self.ctx.viewport = (0, 0, *framebuffer_size)
        framebuffer.clear(0.5, 0.5, 0.5, 1.0)
        target.present(framebuffer, (x, y))
        framebuffer.use()
        self.ctx.viewport = (0, 0, *framebuffer_size)
        imgui_renderer.render(draw_data)
        return x, y, w, h

    def release(self):
        if self._target is not None:
            self._target.release()
            self._target = None
