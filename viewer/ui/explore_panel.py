"""The explore mode's panel: every representation of the one orientation, and the animation."""

from imgui_bundle import imgui

from ..modes.explore import ExploreSettings
from . import style
from .conventions_panel import conventions_panel
from .orientation_panels import (
    axis_angle_panel,
    compose_panel,
    euler_panel,
    matrix_panel,
    quaternion_panel,
    rotvec_panel,
)


def rotation_axis_switch(ui):
    """The drawing of the axis, the angle's arc and v = angle * axis in the scene (on by default)."""
    settings = ui.state.settings(ExploreSettings)
    _, settings.show_rotation_axis = style.checkbox("draw the axis, the angle and v", settings.show_rotation_axis)


def axis_angle_section(ui):
    axis_angle_panel(ui)
    rotation_axis_switch(ui)


def rotvec_section(ui):
    rotvec_panel(ui)
    rotation_axis_switch(ui)


def animation_panel(ui):
    anim = ui.state.settings(ExploreSettings)
    _, anim.playing = style.checkbox("play (space)", anim.playing)
    moved, speed = imgui.slider_float("speed", anim.speed_deg_per_s, -180.0, 180.0, "%.1f deg/s")
    if moved:  # written back only when moved (imgui works in single precision)
        anim.speed_deg_per_s = float(speed)
    names = [f"{'first second third'.split()[n]} angle ({axis.lower()})" for n, axis in enumerate(ui.state.euler.order)]
    _, anim.angle_index = style.combo("animated", anim.angle_index, names)


SECTIONS = (
    ("Euler angles", euler_panel),
    ("Axis-angle", axis_angle_section),
    ("Rotation vector", rotvec_section),
    ("Unit quaternion", quaternion_panel),
    ("Rotation matrix", matrix_panel),
    ("Compose a step", compose_panel),
    ("Animate", animation_panel),
    ("Conventions and code", conventions_panel),
)
