"""The panels' look: colours, the theme and text size, and small text helpers (imgui)."""

from imgui_bundle import imgui

RED = imgui.ImVec4(0.80, 0.10, 0.10, 1.0)
ORANGE = imgui.ImVec4(0.75, 0.42, 0.0, 1.0)
GREEN = imgui.ImVec4(0.10, 0.55, 0.15, 1.0)
GRAY = imgui.ImVec4(0.45, 0.45, 0.50, 1.0)


def apply_style(ui_scale, background):
    """Theme and text size; the host calls it whenever either changes in the state."""
    if background == "dark":
        imgui.style_colors_dark()
    else:
        imgui.style_colors_light()
    style = imgui.get_style()
    style.font_scale_main = ui_scale
    style.window_rounding = 0.0
    style.frame_rounding = 3.0


def wrapped(colour, text):
    """``text`` in ``colour``, wrapped at the panel's edge; nothing when it is empty."""
    if text:
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(colour, text)
        imgui.pop_text_wrap_pos()


def show_error(text):
    wrapped(RED, text)


def show_note(text):
    wrapped(ORANGE, text)
