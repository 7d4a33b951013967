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

import importlib
from dataclasses import dataclass, field
from typing import Callable, Optional

from imgui_bundle import imgui

from .. import gl_platform, keys, modes
from ..session import Session
from ..state import UI_SCALE_RANGE
from .style import GRAY, RED, wrapped

PANEL_WIDTH = 460.0  # at UI scale 1


@dataclass
class HostActions:
    """What the panels and keys may ask of the host; a host that cannot do one leaves it None."""
    toggle_fullscreen: Optional[Callable[[], None]] = None
    screenshot: Optional[Callable[[], str]] = None       # () -> a message for the panel
    save_state: Optional[Callable[[str], None]] = None   # (path) -> None
    load_state: Optional[Callable[[str], None]] = None   # (path) -> None
    quit: Optional[Callable[[], None]] = None
    copy_text: Optional[Callable[[str], None]] = None    # (text) -> None: onto the system clipboard


@dataclass
class UIContext:
    """What the panels work on: the session (state, sync, clock) and the UI's own settings."""
    session: Session
    actions: HostActions = field(default_factory=HostActions)
    step_deg: float = 15.0
    state_path: str = "viewer-state.json"
    message: str = ""              # last host message ("saved ...", errors)
    frame_error: str = ""          # the last exception of a frame, shown until dismissed
    show_help: bool = False
    applied_style: tuple = ()      # (text scale, background) last given to apply_style
    code_target: str = "scipy"     # the library the conventions section writes code for
    content_scale: float = 1.0     # the display's scaling (Windows 150 %, a HiDPI X11 desktop); 1 headless

    @property
    def state(self):
        return self.session.state

    @property
    def sync(self):
        return self.session.sync

    @property
    def text_scale(self):
        """The panels' text size: the state's UI scale times the display's scaling."""
        return self.state.display.ui_scale * self.content_scale

    def panel_width(self):
        return PANEL_WIDTH * self.text_scale


def mode_panel_sections(mode):
    """The (title, function) sections of ``mode``'s panel module."""
    return importlib.import_module(f"{__package__}.{mode.panel}").SECTIONS


def sections(session):
    """Every section the column shows now: the lesson's (if one runs), the mode's, then the common ones."""
    from .lesson_panel import SECTIONS as LESSON_SECTIONS

    return (LESSON_SECTIONS if session.lesson is not None else ()) + mode_panel_sections(session.mode) + COMMON_SECTIONS


# --------------------------------------------------------------------------
# The sections every mode shows
# --------------------------------------------------------------------------

def mode_menu(ui):
    current = ui.session.mode
    if imgui.begin_combo("mode", current.title):
        for mode in modes.REGISTRY.values():
            clicked, _ = imgui.selectable(mode.title, mode is current)
            if clicked:
                ui.session.set_mode(mode.name)
        imgui.end_combo()
    wrapped(GRAY, current.summary)


def view_panel(ui):
    camera, display = ui.state.camera, ui.state.display
    for name, attribute, low, high, fmt in (("azimuth", "azimuth_deg", -180.0, 180.0, "%.0f deg"),
                                            ("elevation", "elevation_deg", -89.0, 89.0, "%.0f deg"),
                                            ("distance", "distance", 1.5, 20.0, "%.2f")):
        moved, value = imgui.slider_float(name, getattr(camera, attribute), low, high, fmt)
        if moved:  # written back only when moved (imgui works in single precision)
            setattr(camera, attribute, float(value))
    if imgui.button("reset camera (R)"):
        ui.session.reset_camera()
    _, display.show_global_axes = imgui.checkbox("global axes", display.show_global_axes)
    imgui.same_line()
    _, display.show_local_axes = imgui.checkbox("local axes", display.show_local_axes)
    imgui.same_line()
    _, display.show_grid = imgui.checkbox("grid", display.show_grid)
    changed, dark = imgui.checkbox("dark background", display.background == "dark")
    if changed:
        display.background = "dark" if dark else "light"
    moved, scale = imgui.slider_float("text size", display.ui_scale, *UI_SCALE_RANGE, "%.2fx")
    if moved:
        display.ui_scale = float(scale)


def classroom_panel(ui):
    actions = ui.actions
    if actions.toggle_fullscreen:  # a headless host has no window to make fullscreen
        if imgui.button("fullscreen (F11)"):
            actions.toggle_fullscreen()
        imgui.same_line()
    if actions.screenshot:
        if imgui.button("screenshot (F12)"):
            ui.message = actions.screenshot()
        imgui.same_line()
    if imgui.button("help (H)"):
        ui.show_help = not ui.show_help
    _, ui.state_path = imgui.input_text("state file", ui.state_path)
    if actions.save_state and actions.load_state:
        shortcut = gl_platform.current().shortcut
        if imgui.button(f"save ({shortcut}+S)"):
            actions.save_state(ui.state_path)
        imgui.same_line()
        if imgui.button(f"load ({shortcut}+O)"):
            actions.load_state(ui.state_path)
    wrapped(GRAY, ui.message)


COMMON_SECTIONS = (
    ("View", view_panel),
    ("Classroom", classroom_panel),
)


def draw_panels(ui, height):
    """All panels in one column at the left edge, ``height`` pixels tall."""
    imgui.set_next_window_pos(imgui.ImVec2(0, 0), imgui.Cond_.always)
    imgui.set_next_window_size(imgui.ImVec2(ui.panel_width(), height), imgui.Cond_.always)
    flags = imgui.WindowFlags_.no_move | imgui.WindowFlags_.no_resize | imgui.WindowFlags_.no_collapse
    imgui.begin("Orientation", None, flags)
    try:
        imgui.push_item_width(-imgui.get_content_region_avail().x * 0.42)
        if len(modes.REGISTRY) > 1:  # a menu of one mode would only take room
            mode_menu(ui)
        for title, panel in sections(ui.session):
            imgui.set_next_item_open(True, imgui.Cond_.once)
            if imgui.collapsing_header(title):
                imgui.push_id(title)
                try:
                    panel(ui)
                finally:
                    imgui.pop_id()
        imgui.pop_item_width()
    finally:
        imgui.end()
    if ui.show_help:
        help_overlay(ui)
    if ui.frame_error:
        error_overlay(ui)


def help_overlay(ui):
    io = imgui.get_io()
    imgui.set_next_window_pos(imgui.ImVec2(io.display_size.x * 0.5, io.display_size.y * 0.5),
                              imgui.Cond_.always, imgui.ImVec2(0.5, 0.5))
    opened, keep = imgui.begin("Keys", True, imgui.WindowFlags_.always_auto_resize | imgui.WindowFlags_.no_collapse)
    if opened:
        if imgui.begin_table("keys", 2):
            for key, meaning in keys.help_rows(ui.session.mode, ui.session.lesson is not None,
                                               gl_platform.current().shortcut):
                imgui.table_next_row()
                imgui.table_next_column()
                imgui.text(key)
                imgui.table_next_column()
                imgui.text(meaning)
            imgui.end_table()
    imgui.end()
    if keep is False:
        ui.show_help = False


def error_overlay(ui):
    io = imgui.get_io()
    imgui.set_next_window_pos(imgui.ImVec2(ui.panel_width() + 10, io.display_size.y - 10),
                              imgui.Cond_.always, imgui.ImVec2(0.0, 1.0))
    imgui.begin("A frame failed", None, imgui.WindowFlags_.always_auto_resize | imgui.WindowFlags_.no_collapse)
    imgui.text_colored(RED, ui.frame_error)
    imgui.text("The viewer keeps running; details are in the log.")
    if imgui.button("dismiss"):
        ui.frame_error = ""
    imgui.end()
