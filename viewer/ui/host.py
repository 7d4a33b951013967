"""What the window and headless mode share around the panels: imgui's context and frame, and where
the scene goes beside the panel column.

Each host makes its own imgui renderer (GlfwRenderer in the window,
ProgrammablePipelineRenderer headless); both call :func:`create_imgui`,
:func:`draw_frame_ui` and viewer.window_frame.WindowFrame (the GL side), so
a headless snapshot with panels is the window's picture, pixel for pixel.
"""

from imgui_bundle import imgui, implot

from .panels import draw_panels
from .style import apply_style, route_chart_wheel

BASE_FONT_SIZE = 17.0


def create_imgui(display):
    """A fresh imgui context (and implot's, for the panels' plots), a scalable font, our style; no imgui.ini."""
    imgui.create_context()
    implot.create_context()
    io = imgui.get_io()
    io.set_ini_filename(None)
    io.fonts.flags |= imgui.ImFontAtlasFlags_.no_baked_lines  # lines drawn as shapes: window_frame.NearestSampling
    io.fonts.add_font_default_vector()
    imgui.get_style().font_size_base = BASE_FONT_SIZE
    apply_style(display.ui_scale, display.background)
    route_chart_wheel()  # the wheel over a chart scrolls the column; Ctrl + wheel zooms the chart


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
    ui.host.display_width = float(display_size[0])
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
