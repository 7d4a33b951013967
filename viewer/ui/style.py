"""The panels' look: colours, the theme and text size, text helpers, widgets whose text fits the
column at any text size, and charts whose wheel scrolls the column (imgui, implot)."""

from imgui_bundle import imgui, implot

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


def opaque(rgb):
    """imgui's colour for an (r, g, b) triple in 0..1, fully opaque."""
    r, g, b = rgb
    return imgui.ImVec4(r, g, b, 1.0)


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
    flags = imgui.WindowFlags_.no_scrollbar | imgui.WindowFlags_.no_scroll_with_mouse | imgui.WindowFlags_.no_background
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


# -- widgets whose text fits the column at any text size ---------------------------------
# imgui clips what runs past the column's edge without a word.  Plain text wraps there (the column
# pushes a wrap position, viewer.ui.panels); these helpers do the same for the widgets' own text.


def fitted(label, room):
    """``label`` broken into lines no wider than ``room`` pixels (at word ends), as ``"lines###label"``.

    The widget's ID comes from the part after ``###``, the whole label, so it
    is the same wherever the lines break (a text size change keeps its state).
    """
    visible = label.split("##")[0]
    if imgui.calc_text_size(visible).x <= room:
        return f"{visible}###{label}"
    lines: list[str] = []
    for word in visible.split():
        if lines and imgui.calc_text_size(f"{lines[-1]} {word}").x <= room:
            lines[-1] += f" {word}"
        else:
            lines.append(word)
    return "\n".join(lines) + "###" + label


def button(label):
    """imgui.button, its label on two or more lines when one would run past the column's edge."""
    room = imgui.get_content_region_avail().x - 2 * imgui.get_style().frame_padding.x
    return imgui.button(fitted(label, room))


def _box_room():
    """The room for a checkbox's or radio button's text: the line, less the box before it."""
    return imgui.get_content_region_avail().x - imgui.get_frame_height() - imgui.get_style().item_inner_spacing.x


def checkbox(label, value):
    """imgui.checkbox, its label wrapped to the column (see :func:`fitted`)."""
    return imgui.checkbox(fitted(label, _box_room()), value)


def radio_button(label, active):
    """imgui.radio_button, its label wrapped to the column (see :func:`fitted`)."""
    return imgui.radio_button(fitted(label, _box_room()), active)


def _menu_label(label, preview):
    """The label to give a combo showing ``preview``: the label beside the menu when both fit at the
    column's item width; else the label is written on a line of its own, and the menu below it takes the
    column's width.  Either way its ID is the same (from ``###label``)."""
    style = imgui.get_style()
    width = imgui.calc_item_width()
    visible = label.split("##")[0]
    preview_fits = style.frame_padding.x + imgui.calc_text_size(preview).x + imgui.get_frame_height() <= width
    label_room = imgui.get_content_region_avail().x - width - style.item_inner_spacing.x
    label_fits = imgui.calc_text_size(visible).x <= label_room
    if preview_fits and label_fits:
        return f"{visible}###{label}"  # the ID after ###: the same on one line or two
    if visible:
        imgui.text(visible)
    imgui.set_next_item_width(-1.0)
    return "###" + label


def begin_combo(label, preview):
    """imgui.begin_combo, laid out so that the chosen entry and the label can be read (see :func:`_menu_label`)."""
    return imgui.begin_combo(_menu_label(label, preview), preview)


def combo(label, index, items):
    """imgui.combo, laid out as :func:`begin_combo`: (changed, index)."""
    return imgui.combo(_menu_label(label, items[index] if 0 <= index < len(items) else ""), index, items)


# -- charts in the column --------------------------------------------------------------------
# The wheel over a chart scrolls the column, as over any other panel; Ctrl + wheel zooms the chart.
# That is implot's input map (``zoom_mod``), set once per context by viewer.ui.host.create_imgui,
# so it holds for every chart; begin_chart sizes a chart and its legend for the text size.

CHART_ZOOM_MODIFIER = imgui.Key.mod_ctrl


def route_chart_wheel():
    """Make the current implot context zoom a chart only on Ctrl + wheel: the plain wheel scrolls the column.

    implot's default "override" modifier is Ctrl too (held, a chart ignores every input, to be dragged
    and dropped, which no panel does): it moves to Ctrl+Shift+Alt, out of the way.
    """
    inputs = implot.get_input_map()
    inputs.zoom_mod = CHART_ZOOM_MODIFIER
    inputs.override_mod = imgui.Key.mod_ctrl | imgui.Key.mod_shift | imgui.Key.mod_alt


def legend_fits_in_a_row(names):
    """True when ``names`` fit side by side (implot's horizontal legend) across the column's free width.

    An entry is its colour swatch (about a line high), its name and the spacing implot puts around it.
    """
    style = implot.get_style()
    swatch = imgui.get_text_line_height()
    entries = sum(
        swatch + style.legend_inner_padding.x + imgui.calc_text_size(name.split("##")[0]).x + style.legend_spacing.x
        for name in names
    )
    return entries + 2 * style.legend_padding.x <= imgui.get_content_region_avail().x


def begin_chart(title, height, ui_scale, legend=()):
    """implot.begin_plot for a chart the column's width and ``height * ui_scale`` pixels tall.

    ``legend``: the names of its series.  Their legend goes under the plot, in
    one row when they fit across the column, else one name a line (the chart
    growing by those lines), so that no entry is cut at a big text size.
    Call ``implot.end_plot()`` when it returns True, as after begin_plot.
    """
    row = legend_fits_in_a_row(legend)
    extra = 0.0 if row or not legend else len(legend) * imgui.get_text_line_height_with_spacing()
    if not implot.begin_plot(title, imgui.ImVec2(-1, height * ui_scale + extra)):
        return False
    if legend:
        flags = implot.LegendFlags_.outside | (implot.LegendFlags_.horizontal if row else 0)
        implot.setup_legend(implot.Location_.south, flags)
    return True
