"""The rotation spaces' panel: what moves in the spaces, which spaces show, and the orientation itself."""

from imgui_bundle import imgui

from ..interpolation import METHODS
from ..modes import gimbal, space
from ..modes.interpolate import COLORS, InterpolateSettings
from . import style
from .interpolate_panel import ends_panel
from .orientation_panels import axis_angle_panel, euler_panel, quaternion_panel, rotvec_panel
from .style import wrapped

GRAY = imgui.ImVec4(0.55, 0.55, 0.6, 1.0)
#: what each choice of ``paths`` moves (in the order of viewer.modes.space.PATHS)
PATH_NAMES = dict(
    zip(space.PATHS, ("a steady turn about an axis", "the interpolation lab's methods", "the gimbal sweep by the lock"))
)


def spaces_panel(ui):
    """The three spaces (on or off), what moves in them, play and the trail."""
    settings = ui.state.settings(space.SpaceSettings)
    for k, name in enumerate(space.SPACES):
        if k:
            imgui.same_line()
        _, value = style.checkbox(name, getattr(settings, name))
        setattr(settings, name, value)
    _, settings.in_a_row = style.checkbox("in one row", settings.in_a_row)
    names = [PATH_NAMES[p] for p in space.PATHS]
    changed, index = style.combo("moves", space.PATHS.index(settings.paths), names)
    if changed:
        settings.paths, settings.playing = space.PATHS[index], False
    clicked, playing = style.checkbox("play (space)", settings.playing)
    if clicked:
        settings.playing = playing
        if playing and settings.paths == "turn":
            space.start_turn(ui.session, settings)
    if settings.paths == "turn":
        imgui.text("turn axis (world)")
        moved, axis = imgui.input_float3("##turn_axis", list(settings.turn_axis), "%.2f")
        if moved and any(abs(a) > 1e-9 for a in axis):
            settings.turn_axis = tuple(float(a) for a in axis)
        moved, speed = imgui.slider_float("speed", settings.turn_speed_deg_per_s, -180.0, 180.0, "%.0f deg/s")
        if moved:
            settings.turn_speed_deg_per_s = float(speed)
        wrapped(GRAY, f"turned {space.turn_angle_deg(settings):.0f} deg so far")
    elif settings.paths == "lab":
        lab_t_and_methods(ui)
    else:
        g = ui.state.settings(gimbal.GimbalSettings)
        moved, distance = imgui.slider_float("pass the lock at", g.pass_distance_deg, 0.0, 20.0, "%.1f deg")
        if moved:
            g.pass_distance_deg = float(distance)
        wrapped(GRAY, "0: the sweep goes through the lock, where the box shows its line")
    moved, trail = imgui.slider_float("trail", settings.trail_s, 0.0, 10.0, "%.1f s")
    if moved:
        settings.trail_s = float(trail)


def lab_t_and_methods(ui):
    """The lab's t (play above moves it) and the methods whose paths the spaces draw."""
    lab = ui.state.settings(InterpolateSettings)
    moved, t = imgui.slider_float("t", lab.t, 0.0, 1.0, "%.3f")
    if moved:
        lab.t = float(min(max(t, 0.0), 1.0))
    for k, method in enumerate(METHODS):
        if k % 2:
            imgui.same_line(ui.panel_width() * 0.5)
        imgui.push_style_color(imgui.Col_.check_mark, imgui.ImVec4(*COLORS[method], 1.0))
        _, shown = imgui.checkbox(method, getattr(lab, method))
        imgui.pop_style_color()
        setattr(lab, method, shown)


def lab_ends_section(ui):
    """The lab's two ends (with its presets), when the spaces draw the lab's paths."""
    if ui.state.settings(space.SpaceSettings).paths != "lab":
        wrapped(GRAY, "shown when 'moves' is the interpolation lab's methods")
        return
    ends_panel(ui)


SECTIONS = (
    ("Rotation spaces", spaces_panel),
    ("The lab's two ends", lab_ends_section),
    ("Euler angles", euler_panel),
    ("Axis-angle", axis_angle_panel),
    ("Rotation vector", rotvec_panel),
    ("Unit quaternion (N: show -q)", quaternion_panel),
)
