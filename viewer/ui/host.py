"""What the window and headless mode share around the panels.

Each host makes its own imgui renderer (GlfwRenderer in the window,
ProgrammablePipelineRenderer headless); both call :func:`create_imgui`,
:func:`draw_frame_ui` and :func:`scene_viewport`, so a headless snapshot
with panels is the window's picture.
"""

from imgui_bundle import imgui

from .panels import apply_style, draw_panels

BASE_FONT_SIZE = 17.0


def create_imgui(display):
    """A fresh imgui context with a scalable font and our style; no imgui.ini file."""
    imgui.create_context()
    io = imgui.get_io()
    io.set_ini_filename(None)
    io.fonts.add_font_default_vector()
    imgui.get_style().font_size_base = BASE_FONT_SIZE
    apply_style(display.ui_scale, display.background)


def draw_frame_ui(ui, display_size, dt):
    """One imgui frame of panels for a window of ``display_size`` (logical pixels)."""
    io = imgui.get_io()
    io.display_size = imgui.ImVec2(*display_size)
    io.delta_time = max(dt, 1e-4)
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
    left = min(int(round(ui.panel_width() * ratio)), fb_w - 1)
    return left, 0, fb_w - left, fb_h
