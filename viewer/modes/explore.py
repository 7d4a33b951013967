"""The explore mode: the lecture's practice scene, one orientation, every representation.

The scene: the world axes, the lecture's four cubes turned by the
orientation R, the object's own axes and the ground grid, seen by the orbit
camera.  Its animation is the lecture's practice motion: one Euler angle
follows time (``xang = t``, one radian per second).
"""

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .. import scene as sd
from ..keys import KeyBinding
from ..representations import wrap180
from ..settings import Boolean, Choice, Number, setting
from . import parts


@dataclass
class ExploreSettings:
    """The explore mode's section of the state: the practice animation."""

    playing: bool = setting(False, Boolean())  # space plays / pauses
    speed_deg_per_s: float = setting(57.3, Number(-720.0, 720.0))  # xang = t: one radian per second
    angle_index: int = setting(2, Choice(0, 1, 2))  # the third angle: roll (x) for ZYX
    show_rotation_axis: bool = setting(True, Boolean())  # the axis u, the angle's arc, v = angle u


def build_scene(state, settings, t):
    """The picture of ``state``: one view through the orbit camera (t plays no part here).

    The angle's arc turns with the camera (parts.angle_arc faces it), so it is made every frame;
    everything else is cached while only the camera moves."""
    display = state.display
    show_rotation_axis = settings.show_rotation_axis
    items = _items(
        np.ascontiguousarray(state.orientation, dtype=np.float64).tobytes(),
        display.show_global_axes,
        display.show_cubes,
        display.show_local_axes,
        display.show_grid,
        display.background,
        display.ui_scale,
        show_rotation_axis,
    )
    camera = sd.ViewCamera.orbit(state.camera)
    items = list(items)
    if show_rotation_axis:
        items += parts.angle_arc(state.orientation, camera.eye, display.background, display.ui_scale)
    view = sd.View(camera, items)
    return sd.Scene([view], background=parts.BACKGROUNDS[display.background])


@lru_cache(maxsize=4)
def _items(matrix_bytes, global_axes, cubes, local_axes, grid, background, ui_scale, rotation_axis):
    """The scene's items, which do not depend on the camera: made once while only the camera moves (a drag)."""
    R = np.frombuffer(matrix_bytes).reshape(3, 3)
    items = []
    if global_axes:
        items += parts.global_axes(True, background, ui_scale)
    if cubes:
        items += parts.lecture_cubes(parts.model_matrix(R))
    if local_axes:
        items += parts.local_axes(R, background, True, ui_scale)
    if rotation_axis:
        items += parts.rotation_axis_and_vector(R, background, ui_scale)
    if grid:
        items.append(parts.ground_grid(background))
    return tuple(items)


def advance(session, settings, dt):
    """Move the animated Euler angle by speed * dt, through the panels' sync model."""
    if not settings.playing or dt <= 0:
        return
    # From the continuous triple, not the canonical readout: an animated pitch runs on past 90 (the readout
    # then shows the canonical triple, with yaw and roll flipped), instead of bouncing back at 90.
    angles = np.array(session.sync.euler_continuous_deg, dtype=float)
    angles[settings.angle_index] = wrap180(angles[settings.angle_index] + settings.speed_deg_per_s * dt)
    session.sync.set_euler(angles, keep_messages=True)


def is_animating(settings):
    return settings.playing


def play(settings):
    settings.playing = True


def _toggle_play(ui, key, shift):
    settings = ui.state.settings(ExploreSettings)
    settings.playing = not settings.playing


KEYS = (KeyBinding(("space",), "space", "play / pause the animation", _toggle_play),)
