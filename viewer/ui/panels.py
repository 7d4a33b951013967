"""The imgui side panels: every representation of the one orientation, in sync.

``draw_panels(ui)`` draws one frame of panels.  It reads and edits the
orientation only through ``ui.sync`` (viewer.sync.OrientationSync), the
camera and display through ``ui.state``, and asks the host (window or
headless) for host things (fullscreen, screenshot, files) through
``ui.actions``.  No glfw and no OpenGL here: the same function draws the
panels in the window and in a headless snapshot.
"""

from dataclasses import dataclass, field

import numpy as np
from imgui_bundle import imgui

from .. import representations as rep
from .. import rotations as rot
from ..state import UI_SCALE_RANGE, Camera

# ZYX (yaw-pitch-roll) and ZXZ first, as the lecture introduces them.
ORDER_MENU = ("ZYX", "ZXZ") + tuple(o for o in rot.EULER_ORDERS if o not in ("ZYX", "ZXZ"))
ORDER_LABELS = {"ZYX": "ZYX (yaw-pitch-roll)", "ZXZ": "ZXZ (classic Euler)"}

RED = imgui.ImVec4(0.80, 0.10, 0.10, 1.0)
ORANGE = imgui.ImVec4(0.75, 0.42, 0.0, 1.0)
GREEN = imgui.ImVec4(0.10, 0.55, 0.15, 1.0)
GRAY = imgui.ImVec4(0.45, 0.45, 0.50, 1.0)

PANEL_WIDTH = 460.0  # at UI scale 1

KEYS_HELP = (
    ("left drag", "orbit the camera"),
    ("right/middle drag, shift+drag", "pan"),
    ("wheel", "zoom"),
    ("left/right arrows", "camera angle (as in the lecture)"),
    ("up/down arrows", "camera height (as in the lecture)"),
    ("R", "reset the camera"),
    ("space", "play / pause the animation"),
    ("1 2 3 / shift+1 2 3", "turn +/- about global x y z"),
    ("4 5 6 / shift+4 5 6", "turn +/- about local x y z"),
    ("+ / -", "bigger / smaller text"),
    ("F11 or F", "fullscreen"),
    ("F12 or P", "screenshot PNG of the window"),
    ("ctrl+S / ctrl+O", "save / load the state file"),
    ("H or F1", "this help"),
    ("Esc", "close help, or quit"),
)


@dataclass
class Animation:
    """The lecture's practice motion: one Euler angle follows time."""
    playing: bool = False
    speed_deg_per_s: float = 57.3  # the lecture's xang = t: one radian per second
    angle_index: int = 2           # the third angle: roll (x) for ZYX


@dataclass
class HostActions:
    """What the panels may ask of the host; a host that cannot do one leaves it None."""
    toggle_fullscreen: object = None
    screenshot: object = None      # () -> path written
    save_state: object = None      # (path) -> None
    load_state: object = None      # (path) -> None


@dataclass
class UIContext:
    state: object                  # viewer.state.ViewerState
    sync: object                   # viewer.sync.OrientationSync
    actions: HostActions = field(default_factory=HostActions)
    animation: Animation = field(default_factory=Animation)
    step_deg: float = 15.0
    state_path: str = "viewer-state.json"
    message: str = ""              # last host message ("saved ...", errors)
    frame_error: str = ""          # the last exception of a frame, shown until dismissed
    show_help: bool = False
    want_quit: bool = False

    def panel_width(self):
        return PANEL_WIDTH * self.state.display.ui_scale


def apply_style(ui_scale, background):
    """Theme and text size; called when either changes."""
    if background == "dark":
        imgui.style_colors_dark()
    else:
        imgui.style_colors_light()
    style = imgui.get_style()
    style.font_scale_main = ui_scale
    style.window_rounding = 0.0
    style.frame_rounding = 3.0


def _error(text):
    if text:
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(RED, text)
        imgui.pop_text_wrap_pos()


def _note(text):
    if text:
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(ORANGE, text)
        imgui.pop_text_wrap_pos()


def _vector(values, digits=3):
    return "(" + ", ".join(f"{v:.{digits}f}" for v in values) + ")"


# --------------------------------------------------------------------------
# One function per panel
# --------------------------------------------------------------------------

def euler_panel(ui):
    sync, euler = ui.sync, ui.state.euler
    if imgui.begin_combo("order", ORDER_LABELS.get(euler.order, euler.order)):
        for order in ORDER_MENU:
            clicked, _ = imgui.selectable(ORDER_LABELS.get(order, order), order == euler.order)
            if clicked:
                sync.set_convention(order=order)
        imgui.end_combo()
    if imgui.radio_button("intrinsic (new axes)", euler.intrinsic):
        sync.set_convention(intrinsic=True)
    imgui.same_line()
    if imgui.radio_button("extrinsic (fixed)", not euler.intrinsic):
        sync.set_convention(intrinsic=False)

    angles = [float(a) for a in sync.euler_deg]
    names = {"ZYX": ("yaw (z)", "pitch (y)", "roll (x)")}.get(
        euler.order, tuple(f"{'abc'[n]} ({axis.lower()})" for n, axis in enumerate(euler.order)))
    edited = list(angles)
    changed = False
    for n in range(3):
        moved, value = imgui.slider_float(names[n], angles[n], -180.0, 180.0, "%.1f deg")
        if moved:  # only the moved slider: the others keep full precision
            edited[n], changed = value, True
    typed, values = imgui.input_float3("type (deg)", angles, "%.2f",
                                       imgui.InputTextFlags_.enter_returns_true)
    if typed:
        edited, changed = list(values), True
    if changed:
        sync.set_euler(edited)
    _error(sync.errors["euler"])
    if sync.readout.gimbal_locked:
        _note("GIMBAL LOCK: the first and third axes line up; one degree of freedom is lost")

    factors = sync.euler_factors()
    formula = "R = " + " ".join(name for name, _ in factors)
    imgui.text(formula)
    if imgui.tree_node("factors and their product"):
        for name, M in factors + [("R", ui.state.orientation)]:
            imgui.text(name + " =")
            for row in M:
                imgui.text("   " + "  ".join(f"{v:7.3f}" for v in row))
        imgui.tree_pop()


def axis_angle_panel(ui):
    sync = ui.sync
    axis, angle = sync.axis_angle
    typed, new_axis = imgui.input_float3("axis", [float(a) for a in axis], "%.3f",
                                         imgui.InputTextFlags_.enter_returns_true)
    moved, new_angle = imgui.slider_float("angle", float(angle), 0.0, 360.0, "%.1f deg")
    if typed or moved:
        sync.set_axis_angle(new_axis if typed else axis, new_angle)
    _note(sync.notes["axis_angle"])
    _error(sync.errors["axis_angle"])


def rotvec_panel(ui):
    sync = ui.sync
    v = [float(a) for a in sync.rotvec_deg]
    typed, new_v = imgui.input_float3("v = angle * axis", v, "%.2f", imgui.InputTextFlags_.enter_returns_true)
    if typed:
        sync.set_rotvec(new_v)
    imgui.text_colored(GRAY, f"|v| = {np.linalg.norm(v):.2f} deg (angles in degrees)")
    _error(sync.errors["rotvec"])


def quaternion_panel(ui):
    sync = ui.sync
    q = [float(a) for a in sync.quat]
    # imgui's ImVec4 has fields x, y, z, w; here they simply carry w, x, y, z in that order.
    typed, fields = imgui.input_float4("(w, x, y, z)", imgui.ImVec4(*q), "%.3f",
                                       imgui.InputTextFlags_.enter_returns_true)
    if typed:
        sync.set_quaternion([fields.x, fields.y, fields.z, fields.w])
    if imgui.button("show -q"):
        sync.negate_quaternion()
    imgui.same_line()
    imgui.text_colored(GRAY, "q and -q: one orientation")
    _note(sync.notes["quaternion"])
    _error(sync.errors["quaternion"])


def matrix_panel(ui):
    sync = ui.sync
    draft = np.array(sync.matrix_draft, dtype=float)
    edited = draft.copy()
    changed = False
    for i in range(3):
        typed, row = imgui.input_float3(f"row {i + 1}", [float(v) for v in draft[i]], "%.4f",
                                        imgui.InputTextFlags_.enter_returns_true)
        if typed:
            edited[i], changed = row, True
    if changed:
        sync.edit_matrix(edited)
    M = np.asarray(sync.matrix_draft, dtype=float)
    error = float(np.abs(M @ M.T - np.eye(3)).max())
    det = float(np.linalg.det(M))
    colour = RED if sync.errors["matrix"] else GREEN
    imgui.text_colored(colour, f"max |R R^T - I| = {error:.2e}   det R = {det:.6f}")
    _error(sync.errors["matrix"])  # typed NaN, or not a rotation
    if sync.matrix_problems and imgui.button("project to the nearest rotation"):
        sync.project_matrix()
    _note(sync.notes["matrix"])


def compose_panel(ui):
    _, ui.step_deg = imgui.slider_float("step", ui.step_deg, 1.0, 90.0, "%.0f deg")
    for frame, formula in (("global", "R <- R_step R"), ("local", "R <- R R_step")):
        imgui.text(f"about the {frame} axes:  {formula}")
        for axis, name in enumerate("xyz"):
            if axis:
                imgui.same_line()
            if imgui.button(f"+{name}##{frame}"):
                ui.sync.step(axis, ui.step_deg, frame)
            imgui.same_line()
            if imgui.button(f"-{name}##{frame}"):
                ui.sync.step(axis, -ui.step_deg, frame)


def animation_panel(ui):
    anim = ui.animation
    _, anim.playing = imgui.checkbox("play (space)", anim.playing)
    _, anim.speed_deg_per_s = imgui.slider_float("speed", anim.speed_deg_per_s, -180.0, 180.0, "%.1f deg/s")
    names = [f"{'first second third'.split()[n]} angle ({axis.lower()})"
             for n, axis in enumerate(ui.state.euler.order)]
    _, anim.angle_index = imgui.combo("animated", anim.angle_index, names)


def advance_animation(ui, dt):
    """Move the animated Euler angle by speed * dt (the lecture's xang = t)."""
    anim = ui.animation
    if not anim.playing or dt <= 0:
        return
    angles = np.array(ui.sync.euler_deg, dtype=float)
    angles[anim.angle_index] += anim.speed_deg_per_s * dt
    angles[anim.angle_index] = rep.wrap180(angles[anim.angle_index])
    ui.sync.set_euler(angles, keep_messages=True)


def view_panel(ui):
    state, camera, display = ui.state, ui.state.camera, ui.state.display
    for name, attribute, low, high, fmt in (("azimuth", "azimuth_deg", -180.0, 180.0, "%.0f deg"),
                                            ("elevation", "elevation_deg", -89.0, 89.0, "%.0f deg"),
                                            ("distance", "distance", 1.5, 20.0, "%.2f")):
        moved, value = imgui.slider_float(name, getattr(camera, attribute), low, high, fmt)
        if moved:  # written back only when moved (imgui works in single precision)
            setattr(camera, attribute, float(value))
    if imgui.button("reset camera (R)"):
        state.camera = Camera()
    _, display.show_global_axes = imgui.checkbox("global axes", display.show_global_axes)
    imgui.same_line()
    _, display.show_local_axes = imgui.checkbox("local axes", display.show_local_axes)
    imgui.same_line()
    _, display.show_grid = imgui.checkbox("grid", display.show_grid)
    dark = display.background == "dark"
    changed, dark = imgui.checkbox("dark background", dark)
    if changed:
        display.background = "dark" if dark else "light"
        apply_style(display.ui_scale, display.background)
    moved, scale = imgui.slider_float("text size", display.ui_scale, *UI_SCALE_RANGE, "%.2fx")
    if moved:
        display.ui_scale = float(scale)
        apply_style(display.ui_scale, display.background)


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
        if imgui.button("save (ctrl+S)"):
            actions.save_state(ui.state_path)
        imgui.same_line()
        if imgui.button("load (ctrl+O)"):
            actions.load_state(ui.state_path)
    if ui.message:
        imgui.push_text_wrap_pos(0.0)
        imgui.text_colored(GRAY, ui.message)
        imgui.pop_text_wrap_pos()


SECTIONS = (
    ("Euler angles", euler_panel),
    ("Axis-angle", axis_angle_panel),
    ("Rotation vector", rotvec_panel),
    ("Unit quaternion", quaternion_panel),
    ("Rotation matrix", matrix_panel),
    ("Compose a step", compose_panel),
    ("Animate", animation_panel),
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
        for title, panel in SECTIONS:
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
            for key, meaning in KEYS_HELP:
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
