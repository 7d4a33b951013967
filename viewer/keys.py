"""The one table of key bindings: the window's key handler and the help overlay both read it.

Keys are named as the window reports them, with no glfw here: letters
"A".."Z", digits "0".."9", "left" "right" "up" "down", "space", "escape", "tab",
"page_up" "page_down" "home", "+" and "-" (the main and the keypad
keys alike), "F1".."F12".  While a lesson runs its keys come first, so
space, the left/right arrows and page up/down (what a presenter's clicker
sends) move through its steps.  An action is
``action(ui, key, shift)``, with ``ui`` the panels' context
(viewer.ui.panels.UIContext: the session, the host's actions and the help
flag).  A mode adds rows through its registry entry (``Mode.keys``).
"""

import time
from collections.abc import Callable
from dataclasses import dataclass

from . import orbit


@dataclass(frozen=True)
class KeyBinding:
    keys: tuple  # the key names that trigger it
    label: str  # how the help overlay writes the keys
    does: str  # what it does, for the help overlay
    action: Callable  # (ui, key, shift) -> None
    ctrl: bool | None = None  # True: only with ctrl (cmd on macOS) held; False: only without; None: either


# Mouse input is handled by the window itself; listed here so the help shows it.
MOUSE_HELP = (
    ("left drag", "orbit the camera"),
    ("right or middle drag", "pan"),
    ("shift + left drag", "pan"),
    ("wheel", "zoom"),
)

_ARROWS = {"left": "left", "right": "right", "up": "up", "down": "down"}
_STEPS = {
    "1": (0, "global"),
    "2": (1, "global"),
    "3": (2, "global"),
    "4": (0, "local"),
    "5": (1, "local"),
    "6": (2, "local"),
}


def _arrow(ui, key, shift):
    orbit.arrow_key(ui.state.camera, _ARROWS[key])


def _step(ui, key, shift):
    axis, frame = _STEPS[key]
    ui.sync.step(axis, -ui.step_deg if shift else ui.step_deg, frame)


def _text_size(ui, key, shift):
    ui.session.scale_text(1.15 if key == "+" else 1 / 1.15)


QUIT_CONFIRM_SECONDS = 3.0  # a second Esc within this quits


def _escape(ui, key, shift):
    """Esc undoes one thing at a time: the help, then fullscreen, and only a second Esc quits."""
    now = time.monotonic()
    if ui.show_help:
        ui.show_help = False
    elif ui.actions.is_fullscreen and ui.actions.is_fullscreen() and ui.actions.toggle_fullscreen:
        ui.actions.toggle_fullscreen()
    elif ui.quit_asked_at is not None and now - ui.quit_asked_at <= QUIT_CONFIRM_SECONDS:
        ui.quit_asked_at = None
        if ui.actions.quit:
            ui.actions.quit()
    elif ui.actions.quit:
        ui.quit_asked_at = now  # the panels show "press Esc again to quit" until then


def quit_pending(ui):
    """True while a second Esc would quit."""
    return ui.quit_asked_at is not None and time.monotonic() - ui.quit_asked_at <= QUIT_CONFIRM_SECONDS


def _toggle_panels(ui, key, shift):
    ui.layout.panels_shown = not ui.layout.panels_shown


def _copy_code(ui, key, shift):
    from .conventions import code_for

    if ui.actions.copy_text:
        ui.actions.copy_text(code_for(ui.state, ui.sync.euler_deg, ui.code_target))
        ui.message = f"copied the {ui.code_target} code for this orientation"


def _toggle_help(ui, key, shift):
    ui.show_help = not ui.show_help


def _host(name, *args):
    """An action that calls the host's ``name`` (fullscreen, screenshot, ...), if it has one."""

    def action(ui, key, shift):
        method = getattr(ui.actions, name)
        if method:
            method(*(getattr(ui, a) for a in args))

    return action


CAMERA_KEYS = (
    KeyBinding(("left", "right"), "left/right arrows", "camera angle (as in the lecture)", _arrow),
    KeyBinding(("up", "down"), "up/down arrows", "camera height (as in the lecture)", _arrow),
    KeyBinding(("R",), "R", "reset the camera", lambda ui, key, shift: ui.session.reset_camera()),
)

RESET_KEYS = (
    KeyBinding(
        ("0",),
        "0",
        "reset the orientation (the lecture's ZYX 30, 30, 0)",
        lambda ui, key, shift: ui.session.reset_orientation(),
        ctrl=False,
    ),
)

ORIENTATION_KEYS = (
    KeyBinding(("1", "2", "3"), "1 2 3 / shift+1 2 3", "turn +/- about global x y z", _step, ctrl=False),
    KeyBinding(("4", "5", "6"), "4 5 6 / shift+4 5 6", "turn +/- about local x y z", _step, ctrl=False),
)

CLASSROOM_KEYS = (
    KeyBinding(("M",), "M", "next teaching mode", lambda ui, key, shift: ui.session.next_mode()),
    KeyBinding(("tab",), "Tab", "hide / show the panels (a full-window scene)", _toggle_panels),
    KeyBinding(("+", "-"), "+ / -", "bigger / smaller text", _text_size),
    KeyBinding(("F11", "F"), "F11 or F", "fullscreen", _host("toggle_fullscreen")),
    KeyBinding(("F12", "P"), "F12 or P", "screenshot PNG of the window", _host("screenshot")),
    KeyBinding(
        ("C",),
        "C",
        "copy the orientation as code (the library chosen under Conventions and code)",
        _copy_code,
        ctrl=False,
    ),
    KeyBinding(("S",), "ctrl+S", "save the state file", _host("save_state", "state_path"), ctrl=True),
    KeyBinding(("O",), "ctrl+O", "load the state file", _host("load_state", "state_path"), ctrl=True),
    KeyBinding(("H", "F1"), "H or F1", "this help", _toggle_help),
    KeyBinding(("escape",), "Esc", "close the help, leave fullscreen; twice: quit", _escape),
)


def _lesson(name):
    """An action that calls the lesson player's ``name`` (next, previous, restart) on the session."""

    def action(ui, key, shift):
        getattr(ui.session.lesson, name)(ui.session)

    return action


def _pause_lesson(ui, key, shift):
    ui.session.lesson.paused = not ui.session.lesson.paused


LESSON_KEYS = (
    KeyBinding(("space", "right", "page_down"), "space, right, page down", "next step of the lesson", _lesson("next")),
    KeyBinding(("left", "page_up"), "left, page up", "previous step", _lesson("previous")),
    KeyBinding(("home",), "Home", "this step again from its start", _lesson("restart")),
    KeyBinding(("A",), "A", "pause / go on with the step's animation", _pause_lesson),
)


def bindings(mode, lesson=False):
    """Every binding in force in ``mode`` (a viewer.modes.Mode), in the help's order; a lesson's keys first."""
    return (
        (LESSON_KEYS if lesson else ())
        + CAMERA_KEYS
        + RESET_KEYS
        + tuple(mode.keys)
        + ORIENTATION_KEYS
        + CLASSROOM_KEYS
    )


def help_rows(mode, lesson=False, shortcut="ctrl"):
    """(keys, what they do) rows for the help overlay: the mouse, then every key binding.

    ``shortcut`` is how the user's system names the modifier ("cmd" on macOS).
    """
    rows = []
    taken: set[tuple] = set()  # (key, ctrl) already listed
    for b in bindings(mode, lesson):  # a key the lesson took is not listed again for the mode
        free = [k for k in b.keys if (k, b.ctrl) not in taken]
        taken.update((k, b.ctrl) for k in b.keys)
        if free:
            rows.append((b.label.replace("ctrl+", f"{shortcut}+"), b.does))
    return MOUSE_HELP + tuple(rows)


def press(ui, key, ctrl=False, shift=False):
    """Run the binding of ``key`` in the session's current mode (and lesson); True if there was one."""
    if key != "escape":
        ui.quit_asked_at = None  # any other key: the class stays
    for binding in bindings(ui.session.mode, ui.session.lesson is not None):
        if key in binding.keys and binding.ctrl in (None, bool(ctrl)):
            binding.action(ui, key, shift)
            return True
    return False
