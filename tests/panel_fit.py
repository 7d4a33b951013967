"""Which panel text does not fit its column: imgui's widget calls watched while real panels are drawn.

imgui clips what runs past a window's edge (or a frame's) without a word, so
the check measures what each call drew, right after it, in imgui's own units:

* an item (text, button, checkbox, slider and its label, ...) must end at or
  before the column's right edge (the content region's, left of the scrollbar);
* the text inside a frame must fit the frame: a combo's preview left of its
  arrow, a slider's value, each field of a row of numbers, a header's title.

Each misfit is recorded with the panel file and line that drew it.
"""

import contextlib
import os
import sys

from imgui_bundle import imgui

SLACK = 0.5  # pixels: imgui's own rounding

# Calls that add one item whose rectangle holds all of its text.
ITEMS = (
    "text",
    "text_colored",
    "text_wrapped",
    "text_disabled",
    "button",
    "small_button",
    "checkbox",
    "radio_button",
    "slider_float",
    "slider_int",
    "input_text",
    "input_float",
    "input_float3",
    "input_float4",
    "progress_bar",
    "selectable",
    "tree_node",
    "combo",
    "begin_combo",
)


def _caller():
    """(file name, line) of the panel code that made the call."""
    frame = sys._getframe(2)
    while frame and os.path.basename(frame.f_code.co_filename) == os.path.basename(__file__):
        frame = frame.f_back
    return os.path.basename(frame.f_code.co_filename), frame.f_lineno


def _right_edge():
    """The x where the window's content region ends (the cursor is at a line's start after an item)."""
    return imgui.get_cursor_screen_pos().x + imgui.get_content_region_avail().x


def _visible(label):
    return str(label).split("##")[0]


class Misfits:
    """The misfits found while active: [(file, line, what, text, pixels too wide)]."""

    def __init__(self):
        self.found = []

    def add(self, what, text, excess):
        if excess > SLACK:
            self.found.append((*_caller(), what, text, round(excess, 1)))

    def by_file(self, *names):
        return [m for m in self.found if m[0] in names]


def _frame_text_excess(name, args):
    """How far the text inside the framed widget ``name(*args)`` overruns its frame (before the call)."""
    style = imgui.get_style()
    pad = style.frame_padding.x
    width = imgui.calc_item_width()
    if name == "begin_combo":
        preview = args[1]
        return "combo preview", preview, pad + imgui.calc_text_size(preview).x + imgui.get_frame_height() - width
    if name == "slider_float":
        value, fmt = args[1], (args[4] if len(args) > 4 else "%.3f")
        text = fmt % value
        return "slider value", text, 2 * pad + imgui.calc_text_size(text).x - width
    if name in ("input_float3", "input_float4"):
        values, fmt = args[1], (args[2] if len(args) > 2 else "%.3f")
        n = len(values)
        field = (width - style.item_inner_spacing.x * (n - 1)) / n
        text = max((fmt % v for v in values), key=lambda t: imgui.calc_text_size(t).x)
        return "number field", text, 2 * pad + imgui.calc_text_size(text).x - field
    if name == "collapsing_header":
        title = _visible(args[0])
        avail = imgui.get_content_region_avail().x
        return "header", title, 2 * pad + imgui.get_font_size() + imgui.calc_text_size(title).x - avail
    return None


@contextlib.contextmanager
def watching_panels():
    """Inside: every imgui widget call of the panels is measured; yields the Misfits."""
    misfits = Misfits()
    originals = {}

    def wrap(name, original):
        def call(*args, **kwargs):
            framed = _frame_text_excess(name, args) if args else None
            result = original(*args, **kwargs)
            if framed is not None:
                misfits.add(*framed)
            if name in ITEMS:
                text = _visible(args[1] if name == "text_colored" else args[0]) if args else ""
                misfits.add(f"{name} past the column's edge", text, imgui.get_item_rect_max().x - _right_edge())
            return result

        return call

    for name in ITEMS + ("collapsing_header",):
        originals[name] = getattr(imgui, name)
        setattr(imgui, name, wrap(name, originals[name]))
    try:
        yield misfits
    finally:
        for name, original in originals.items():
            setattr(imgui, name, original)
