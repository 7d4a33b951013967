"""The imgui side panel column: the lesson's and the mode's sections, then the view and classroom ones.

``draw_panels(ui, height)`` draws one frame of panels: a running lesson's
section first (viewer/ui/lesson_panel.py), then the current mode's sections
from its panel module (``viewer/ui/<Mode.panel>.py``, a tuple ``SECTIONS``
of (title, function)), then the view and classroom ones; every function takes the one
:class:`UIContext`.  Panels read and edit the orientation only through
``ui.sync``, the rest of the state through ``ui.state``, and ask the host
(window or headless) for host things through ``ui.actions``.  No glfw and no
OpenGL here: the same function draws the panels in the window and in a
headless snapshot.
"""

import zlib
from collections.abc import Callable
from dataclasses import dataclass, field

from imgui_bundle import imgui

from .. import gl_platform, keys, modes
from ..antialiasing import ANTIALIASING_CHOICES
from ..session import Session
from ..state import MSAA_CHOICES, UI_SCALE_RANGE
from . import style
from .style import GRAY, RED, same_line_if_fits, wrapped

PANEL_WIDTH = 460.0  # at UI scale 1, in a window wide enough
MIN_PANEL_WIDTH = 220.0  # at UI scale 1: the narrowest the user may drag it
MAX_PANEL_FRACTION = 0.45  # of the window's width: the scene keeps the rest, whatever the text size
STRIP_WIDTH = 34.0  # at UI scale 1: the collapsed panel, one button wide
# The column (open or a strip) has no imgui background: the host paints it, one clear of the column's
# rectangle in imgui's window colour (viewer.window_frame), where imgui's would be a blended quad the
# column's size, which software OpenGL pays for pixel by pixel.  The same picture: the column's windows
# begin with a fully transparent background colour, which imgui leaves out, drawing the rest of their
# frame (border, title bar, the resize edge's highlight) as always.
HOST_PAINTS_COLUMN = True
SECTION_REFRESH_FRAMES = 30  # a section out of view is still drawn (and measured) once in this many frames


@dataclass
class HostActions:
    """What the panels and keys may ask of the host; a host that cannot do one leaves it None."""

    toggle_fullscreen: Callable[[], None] | None = None
    is_fullscreen: Callable[[], bool] | None = None
    screenshot: Callable[[], str] | None = None  # () -> a message for the panel
    save_state: Callable[[str], None] | None = None  # (path) -> None
    load_state: Callable[[str], None] | None = None  # (path) -> None
    quit: Callable[[], None] | None = None
    copy_text: Callable[[str], None] | None = None  # (text) -> None: onto the system clipboard


@dataclass
class HostFrame:
    """What the host tells the panels about where they are drawn (the window sets it; headless keeps these)."""

    display_width: float = 1280.0  # the window's width in logical pixels, set every frame
    content_scale: float = 1.0  # the display's scaling (Windows 150 %, a HiDPI X11 desktop); 1 headless
    antialiasing_auto: str = "every frame"  # what display.antialiasing "auto" means on this renderer


@dataclass
class Layout:
    """Where the panels are: the column (shown, a strip, the width dragged to) and the windows over the scene."""

    panels_shown: bool = True  # Tab hides the panel column (a full-window scene) and shows it again
    panels_collapsed: bool = False  # the column as a strip one button wide
    panel_user_width: float | None = None  # the width the user dragged the edge to, at UI scale 1
    overlay_rects: list = field(default_factory=list)  # (x, y, w, h) of the windows over the scene, last frame


@dataclass
class UIContext:
    """What the panels work on: the session (state, sync, clock), the host, the layout and the UI's own state."""

    session: Session
    actions: HostActions = field(default_factory=HostActions)  # what the panels and keys may ask of the host
    host: HostFrame = field(default_factory=HostFrame)  # what the host tells them
    layout: Layout = field(default_factory=Layout)  # where the column and the overlays are
    # the user's choices on the panels
    step_deg: float = 15.0  # degrees a step of the angle keys and buttons turns
    state_path: str = "viewer-state.json"
    code_target: str = "scipy"  # the library the conventions section writes code for
    # what the panels show besides the state
    message: str = ""  # last host message ("saved ...", errors)
    frame_error: str = ""  # the last exception of a frame, shown until dismissed
    show_help: bool = False
    # kept from one frame to the next
    applied_style: tuple = ()  # (text scale, background) last given to apply_style
    quit_asked_at: float | None = None  # when Esc last asked "quit?" (viewer clock), or None
    drafts: dict = field(default_factory=dict)  # rows being typed, not yet committed (viewer.ui.rows)
    frames_drawn: int = 0  # draw_panels calls: a row's draft is dropped when its row was not drawn
    section_heights: dict = field(default_factory=dict)  # (mode, title, width, text scale) -> (height, settled, frame)

    @property
    def state(self):
        return self.session.state

    @property
    def sync(self):
        return self.session.sync

    @property
    def text_scale(self):
        """The panels' text size: the state's UI scale times the display's scaling."""
        return self.state.display.ui_scale * self.host.content_scale

    def takes_pointer(self, x, y, display_width=None):
        """True when the pointer at (x, y) (window pixels) is over the panels or a window over the scene.

        The window asks this at the moment of a click or a wheel turn: imgui's
        own want_capture_mouse is a frame old, so a turn just as the pointer
        crosses the panel's edge would go to the wrong side.
        """
        if x < self.panel_width(display_width):
            return True
        return any(left <= x < left + w and top <= y < top + h for left, top, w, h in self.layout.overlay_rects)

    def panel_width(self, display_width=None):
        """The panel column's width in logical pixels: it grows with the text size, but never takes
        more than MAX_PANEL_FRACTION of the window; 0 when hidden, a strip when collapsed."""
        width = self.host.display_width if display_width is None else display_width
        if not self.layout.panels_shown:
            return 0.0
        if self.layout.panels_collapsed:
            return min(STRIP_WIDTH * self.text_scale, 0.5 * width)
        wanted = (self.layout.panel_user_width or PANEL_WIDTH) * self.text_scale
        low, high = self.panel_width_limits(width)
        return float(round(min(max(wanted, low), high)))

    def panel_width_limits(self, display_width):
        """(narrowest, widest) the open column may be, in logical pixels."""
        high = MAX_PANEL_FRACTION * display_width
        return min(MIN_PANEL_WIDTH * self.text_scale, high), high


def mode_panel_sections(mode):
    """The (title, function) sections of ``mode``'s panel (named by its registry row)."""
    return mode.panel()


def sections(session):
    """Every section the column shows now: the lesson's (if one runs), the mode's, then the common ones."""
    from .lesson_panel import SECTIONS as LESSON_SECTIONS

    return (LESSON_SECTIONS if session.lesson is not None else ()) + mode_panel_sections(session.mode) + COMMON_SECTIONS


# --------------------------------------------------------------------------
# The sections every mode shows
# --------------------------------------------------------------------------


def mode_menu(ui):
    current = ui.session.mode
    if style.begin_combo("mode", current.title):
        for mode in modes.REGISTRY.values():
            clicked, _ = imgui.selectable(mode.title, mode is current)
            if clicked:
                ui.session.set_mode(mode.name)
        imgui.end_combo()
    wrapped(GRAY, current.summary)


def view_panel(ui):
    camera, display = ui.state.camera, ui.state.display
    for name, attribute, low, high, fmt in (
        ("azimuth", "azimuth_deg", -180.0, 180.0, "%.0f deg"),
        ("elevation", "elevation_deg", -89.0, 89.0, "%.0f deg"),
        ("distance", "distance", 1.5, 20.0, "%.2f"),
    ):
        moved, value = imgui.slider_float(name, getattr(camera, attribute), low, high, fmt)
        if moved:  # written back only when moved (imgui works in single precision)
            setattr(camera, attribute, float(value))
    if style.button("reset camera (R)"):
        ui.session.reset_camera()
    same_line_if_fits("reset orientation (0)", box=False)
    if style.button("reset orientation (0)"):
        ui.session.reset_orientation()
    _, display.show_global_axes = style.checkbox("global axes", display.show_global_axes)
    same_line_if_fits("local axes")
    _, display.show_local_axes = style.checkbox("local axes", display.show_local_axes)
    same_line_if_fits("grid")
    _, display.show_grid = style.checkbox("grid", display.show_grid)
    changed, dark = style.checkbox("dark background", display.background == "dark")
    if changed:
        display.background = "dark" if dark else "light"
    moved, scale = imgui.slider_float("text size", display.ui_scale, *UI_SCALE_RANGE, "%.2fx")
    if moved:
        display.ui_scale = float(scale)
    antialiasing_row(ui)


def antialiasing_row(ui):
    """MSAA samples and when they are used (viewer.antialiasing); "auto" names what it chose here."""
    display = ui.state.display
    samples = list(MSAA_CHOICES)
    labels = ["off" if n == 0 else f"{n}x" for n in samples]
    index = samples.index(display.msaa_samples) if display.msaa_samples in samples else 0
    changed, index = style.combo("anti-aliasing", index, labels)
    if changed:
        display.msaa_samples = samples[index]
    if display.msaa_samples:
        choices = list(ANTIALIASING_CHOICES)
        chosen = ui.host.antialiasing_auto  # what "auto" means on this renderer (the host says; headless: every frame)
        names = [f"auto ({chosen})" if c == "auto" else c for c in choices]
        index = choices.index(display.antialiasing) if display.antialiasing in choices else 0
        changed, index = style.combo("smooth when", index, names)
        if changed:
            display.antialiasing = choices[index]
        if imgui.is_item_hovered():
            imgui.set_tooltip(
                "when still: frames that move skip anti-aliasing (fast on software OpenGL); the "
                "still picture is always smooth. auto: when still on software OpenGL, else every frame"
            )


def classroom_panel(ui):
    actions = ui.actions
    if actions.toggle_fullscreen:  # a headless host has no window to make fullscreen
        if style.button("fullscreen (F11)"):
            actions.toggle_fullscreen()
        same_line_if_fits("screenshot (F12)" if actions.screenshot else "help (H)", box=False)
    if actions.screenshot:
        if style.button("screenshot (F12)"):
            ui.message = actions.screenshot()
        same_line_if_fits("help (H)", box=False)
    if style.button("help (H)"):
        ui.show_help = not ui.show_help
    _, ui.state_path = imgui.input_text("state file", ui.state_path)
    if actions.save_state and actions.load_state:
        shortcut = gl_platform.current().shortcut
        if style.button(f"save ({shortcut}+S)"):
            actions.save_state(ui.state_path)
        same_line_if_fits(f"load ({shortcut}+O)", box=False)
        if style.button(f"load ({shortcut}+O)"):
            actions.load_state(ui.state_path)
    wrapped(GRAY, ui.message)


COMMON_SECTIONS = (
    ("View", view_panel),
    ("Classroom", classroom_panel),
)


def _remember_overlay():
    """Call inside an overlay's begin/end: its rectangle, for UIContext.takes_pointer."""
    pos, size = imgui.get_window_pos(), imgui.get_window_size()
    return pos.x, pos.y, size.x, size.y


def draw_panels(ui, height):
    """All panels in one column at the left edge, ``height`` pixels tall (none when hidden with Tab)."""
    ui.layout.overlay_rects = []
    ui.frames_drawn += 1
    if ui.layout.panels_shown and ui.layout.panels_collapsed:
        _strip(ui, height)
    elif ui.layout.panels_shown:
        _column(ui, height)
    if ui.show_help:
        help_overlay(ui)
    if ui.frame_error:
        error_overlay(ui)
    if keys.quit_pending(ui):
        quit_overlay(ui)
    # A row that was not drawn this frame (its section folded, the panels hidden, another mode) drops
    # its draft: it could neither be committed nor be seen, and must not apply itself later.
    for key in [key for key, draft in ui.drafts.items() if draft["drawn"] != ui.frames_drawn]:
        del ui.drafts[key]


def quit_overlay(ui):
    """Esc was pressed once: say that a second one quits, in the middle of the scene."""
    io = imgui.get_io()
    scene_left = ui.panel_width()
    imgui.set_next_window_pos(
        imgui.ImVec2(scene_left + (io.display_size.x - scene_left) * 0.5, io.display_size.y * 0.5),
        imgui.Cond_.always,
        imgui.ImVec2(0.5, 0.5),
    )
    flags = (
        imgui.WindowFlags_.always_auto_resize
        | imgui.WindowFlags_.no_collapse
        | imgui.WindowFlags_.no_move
        | imgui.WindowFlags_.no_title_bar
        | imgui.WindowFlags_.no_inputs
    )
    imgui.begin("Quit?", None, flags)
    imgui.text_colored(RED, "Press Esc again to quit.")
    imgui.text("Any other key: stay.")
    imgui.end()


def _begin_column_window(name, flags):
    """imgui.begin for a window of the column, its background left to the host (HOST_PAINTS_COLUMN)."""
    if not HOST_PAINTS_COLUMN:
        return imgui.begin(name, None, flags)
    imgui.push_style_color(imgui.Col_.window_bg, imgui.ImVec4(0.0, 0.0, 0.0, 0.0))
    try:
        return imgui.begin(name, None, flags)  # the window's frame is drawn here, in begin
    finally:
        imgui.pop_style_color()


def _strip(ui, height):
    """The collapsed column: one button that opens it again."""
    imgui.set_next_window_pos(imgui.ImVec2(0, 0), imgui.Cond_.always)
    imgui.set_next_window_size(imgui.ImVec2(ui.panel_width(), height), imgui.Cond_.always)
    flags = (
        imgui.WindowFlags_.no_move
        | imgui.WindowFlags_.no_resize
        | imgui.WindowFlags_.no_collapse
        | imgui.WindowFlags_.no_title_bar
        | imgui.WindowFlags_.no_scrollbar
    )
    _begin_column_window("Panels (collapsed)", flags)
    if imgui.button(">"):
        ui.layout.panels_collapsed = False
    if imgui.is_item_hovered():
        imgui.set_tooltip("show the panels (Tab hides them, for a full-window scene)")
    imgui.end()


def _column(ui, height):
    width = ui.panel_width()
    imgui.set_next_window_pos(imgui.ImVec2(0, 0), imgui.Cond_.always)
    imgui.set_next_window_size(imgui.ImVec2(width, height), imgui.Cond_.always)
    low, high = ui.panel_width_limits(ui.host.display_width)
    imgui.set_next_window_size_constraints(imgui.ImVec2(low, height), imgui.ImVec2(high, height))
    flags = imgui.WindowFlags_.no_move | imgui.WindowFlags_.no_collapse
    _begin_column_window("Orientation", flags)
    try:
        dragged = imgui.get_window_width()
        if abs(dragged - width) > 0.5:  # the user dragged the right edge: keep that width (per text size)
            ui.layout.panel_user_width = dragged / ui.text_scale
        if imgui.small_button("<< collapse"):
            ui.layout.panels_collapsed = True
        if imgui.is_item_hovered():
            imgui.set_tooltip("fold the panels to a strip; Tab hides them all; drag the bottom-right corner to resize")
        imgui.push_item_width(-imgui.get_content_region_avail().x * 0.42)
        imgui.push_text_wrap_pos(0.0)  # every line of text wraps at the column's edge, at any text size
        if len(modes.REGISTRY) > 1:  # a menu of one mode would only take room
            mode_menu(ui)
        for title, panel in sections(ui.session):
            imgui.set_next_item_open(True, imgui.Cond_.once)
            if imgui.collapsing_header(title):
                _section(ui, title, panel)
        imgui.pop_text_wrap_pos()
        imgui.pop_item_width()
    finally:
        imgui.end()


def _section(ui, title, panel):
    """An open section's contents, or, while all of it lies outside the column's visible part, a blank
    of the height it had when last drawn: a column scrolled to its top does not compute the readouts,
    code and formulas of the sections below the window's edge every frame (imgui would draw none of
    their pixels anyway).  Drawn in full while a row is being typed or a widget is held, whenever its
    height for this mode, width and text size is not known yet (the same in two frames running: a
    widget may size itself on its second frame), and once every SECTION_REFRESH_FRAMES frames, which
    measures it again (its text may have grown meanwhile: a warning, a lesson's next step)."""
    key = (ui.session.mode.name, title, round(imgui.get_window_width()), ui.text_scale)
    top = imgui.get_cursor_pos_y()  # window coordinates, scrolling included
    height, settled, drawn_at = ui.section_heights.get(key, (None, False, 0))
    fresh = ui.frames_drawn - drawn_at < SECTION_REFRESH_FRAMES
    if settled and fresh and not ui.drafts and not imgui.is_any_item_active():
        seen_from = imgui.get_scroll_y()
        seen_to = seen_from + imgui.get_window_height()
        if top > seen_to or top + height < seen_from:
            spacing = imgui.get_style().item_spacing.y  # a dummy, as every item, is followed by it
            imgui.dummy(imgui.ImVec2(0.0, max(height - spacing, 0.0)))
            return
    imgui.push_id(title)
    try:
        panel(ui)
    finally:
        imgui.pop_id()
    drawn = imgui.get_cursor_pos_y() - top
    # settled: the same height two frames running; the sections' next measuring frames spread by
    # their titles (not all sections in one frame: a frame of a whole column's work every so often)
    now_settled = drawn == height
    spread = zlib.crc32(title.encode()) % SECTION_REFRESH_FRAMES if now_settled and not settled else 0
    ui.section_heights[key] = (drawn, now_settled, ui.frames_drawn - spread)


def help_overlay(ui):
    """The keys, in a window that fits the screen at any text size: the keys' column as wide as its
    longest entry, the other column wrapped when the window would be wider than 90 % of the screen;
    taller than the screen, it scrolls."""
    io = imgui.get_io()
    rows = keys.help_rows(ui.session.mode, ui.session.lesson is not None, gl_platform.current().shortcut)
    gap, pad = 12.0 * ui.text_scale, imgui.get_style().window_padding.x
    key_width = max(imgui.calc_text_size(key).x for key, _ in rows)
    meaning_width = max(imgui.calc_text_size(meaning).x for _, meaning in rows)
    natural = key_width + meaning_width + 4 * gap + 2 * pad + imgui.get_style().scrollbar_size
    width = min(natural, io.display_size.x * 0.9)
    imgui.set_next_window_pos(
        imgui.ImVec2(io.display_size.x * 0.5, io.display_size.y * 0.5), imgui.Cond_.always, imgui.ImVec2(0.5, 0.5)
    )
    imgui.set_next_window_size(imgui.ImVec2(width, 0.0), imgui.Cond_.always)  # height 0: fits its rows
    imgui.set_next_window_size_constraints(imgui.ImVec2(width, 0), imgui.ImVec2(width, io.display_size.y * 0.9))
    opened, keep = imgui.begin("Keys", True, imgui.WindowFlags_.no_collapse | imgui.WindowFlags_.no_resize)
    if opened:
        flags = imgui.TableFlags_.sizing_fixed_fit | imgui.TableFlags_.row_bg | imgui.TableFlags_.pad_outer_x
        imgui.push_style_var(imgui.StyleVar_.cell_padding, imgui.ImVec2(gap, 2.0 * ui.text_scale))
        if imgui.begin_table("keys", 2, flags):
            imgui.table_setup_column("key", imgui.TableColumnFlags_.width_fixed, key_width)
            imgui.table_setup_column("does", imgui.TableColumnFlags_.width_stretch)
            for key, meaning in rows:
                imgui.table_next_row()
                imgui.table_next_column()
                imgui.text(key)
                imgui.table_next_column()
                imgui.text_wrapped(meaning)
            imgui.end_table()
        imgui.pop_style_var()
    ui.layout.overlay_rects.append(_remember_overlay())
    imgui.end()
    if keep is False:
        ui.show_help = False


def error_overlay(ui):
    io = imgui.get_io()
    imgui.set_next_window_pos(
        imgui.ImVec2(ui.panel_width() + 10, io.display_size.y - 10), imgui.Cond_.always, imgui.ImVec2(0.0, 1.0)
    )
    imgui.begin("A frame failed", None, imgui.WindowFlags_.always_auto_resize | imgui.WindowFlags_.no_collapse)
    imgui.text_colored(RED, ui.frame_error)
    imgui.text("The viewer keeps running; details are in the log.")
    if imgui.button("dismiss"):
        ui.frame_error = ""
    ui.layout.overlay_rects.append(_remember_overlay())
    imgui.end()
