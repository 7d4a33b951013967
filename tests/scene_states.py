"""Named ViewerStates that the rendering tests share."""

import numpy as np

from viewer import rotations as rot
from viewer.state import ViewerState


def _state(R, **display):
    state = ViewerState()
    state.orientation = np.asarray(R, dtype=float)
    for name, value in display.items():
        setattr(state.display, name, value)
    return state


def _deg(*angles):
    return np.radians(angles)


# The golden-image set: each name is a file tests/snapshots/<name>.png.
NAMED_STATES = {
    "identity": lambda: _state(np.eye(3)),
    "lecture_zyx_30_30_0": lambda: _state(rot.euler_to_matrix(_deg(30, 30, 0), "ZYX")),
    "half_turn_axis_110": lambda: _state(rot.axis_angle_to_matrix([1, 1, 0], np.pi)),
    "gimbal_locked_zyx_40_90_25": lambda: _state(rot.euler_to_matrix(_deg(40, 90, 25), "ZYX")),
    "xyz_20_40_60_intrinsic": lambda: _state(rot.euler_to_matrix(_deg(20, 40, 60), "XYZ", intrinsic=True)),
    "xyz_20_40_60_extrinsic": lambda: _state(rot.euler_to_matrix(_deg(20, 40, 60), "XYZ", intrinsic=False)),
    "zxz_45_60_30_dark": lambda: _state(rot.euler_to_matrix(_deg(45, 60, 30), "ZXZ"), background="dark"),
}


def cubes_only(R):
    """Only the four cubes on the plain background: for pixel-classifying tests."""
    return _state(R, show_global_axes=False, show_local_axes=False, show_grid=False)


def axes_only():
    """Only the global axes: for checking where each axis is drawn."""
    return _state(np.eye(3), show_cubes=False, show_local_axes=False, show_grid=False)


# Full-window snapshots with the side panels (tests/test_panels_headless.py).
PANEL_SIZE = (1024, 640)


def panel_state(**display):
    state = ViewerState()
    for name, value in display.items():
        setattr(state.display, name, value)
    return state


def _gimbal_locked_dark():
    """ZYX (40, 90, 25): the panel must show these angles, not (15, 90, 0) of the same matrix."""
    state = panel_state(background="dark")
    state.orientation = rot.euler_to_matrix(_deg(40, 90, 25), "ZYX")
    state.euler.angles_deg = (40.0, 90.0, 25.0)
    return state


PANEL_STATES = {
    "panels_lecture": lambda: panel_state(),
    "panels_gimbal_locked_dark": _gimbal_locked_dark,
}
