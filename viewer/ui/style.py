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
    # A slider's value is written over its handle: a thin, see-through handle keeps every digit readable.
    style.grab_min_size = 5.0 * ui_scale
    for name in ("slider_grab", "slider_grab_active"):
        colour = style.color_(getattr(imgui.Col_, name))
        style.set_color_(getattr(imgui.Col_, name), imgui.ImVec4(colour.x, colour.y, colour.z, 0.45))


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


def message_area(name, messages, lines=2):
    """A fixed-height place for a panel's notes and errors, ``lines`` lines tall, empty or not.

    ``messages`` are (colour, text) pairs; the non-empty ones are wrapped in
    it, and what does not fit shows in a tooltip.  Because it never grows or
    shrinks, a note that appears never moves the widgets under the mouse.
    """
    height = lines * imgui.get_text_line_height_with_spacing()
    flags = (imgui.WindowFlags_.no_scrollbar | imgui.WindowFlags_.no_scroll_with_mouse
             | imgui.WindowFlags_.no_background)
    imgui.begin_child(f"##messages-{name}", imgui.ImVec2(0.0, height), 0, flags)
    for colour, text in messages:
        wrapped(colour, text)
    imgui.end_child()
    full = "\n".join(text for _, text in messages if text)
    if full and imgui.is_item_hovered():
        imgui.set_tooltip(full)


def same_line_if_fits(label, box=True):
    """Put the next widget (a button, checkbox or radio button called ``label``) on this line if it fits.

    At a big text size in a narrow column it goes to the next line instead of running past the edge.
    """
    style = imgui.get_style()
    width = imgui.calc_text_size(label.split("##")[0]).x + 2 * style.frame_padding.x
    if box:  # a checkbox's or radio button's box before its text
        width += imgui.get_frame_height() + style.item_inner_spacing.x
    imgui.same_line()
    if imgui.get_content_region_avail().x < width:
        imgui.new_line()
