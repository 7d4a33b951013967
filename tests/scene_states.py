"""Named ViewerStates that the rendering tests share."""

import numpy as np

from viewer import rotations as rot
from viewer.modes.explore import ExploreSettings
from viewer.modes.interpolate import InterpolateSettings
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


def gimbal_state(order, angles, intrinsic=True, grid=True):
    """The gimbal mode at Euler angles (degrees), seen from where all four cubes show."""
    state = ViewerState()
    state.mode = "gimbal"
    state.euler.order, state.euler.intrinsic = order, intrinsic
    state.euler.angles_deg = tuple(float(a) for a in angles)
    state.orientation = rot.euler_to_matrix(np.radians(angles), order, intrinsic=intrinsic)
    state.camera.azimuth_deg, state.camera.elevation_deg, state.camera.distance = 40.0, 25.0, 5.2
    state.display.show_grid = grid
    return state


NAMED_STATES.update(
    {
        "gimbal_zyx_30_40_20": lambda: gimbal_state("ZYX", (30, 40, 20)),
        "gimbal_zyx_locked_40_90_25": lambda: gimbal_state("ZYX", (40, 90, 25)),
        "gimbal_zxz_30_50_20": lambda: gimbal_state("ZXZ", (30, 50, 20)),
        "gimbal_zxz_locked_40_0_25": lambda: gimbal_state("ZXZ", (40, 0, 25)),
        "gimbal_xyz_extrinsic_locked_20_90_30": lambda: gimbal_state("XYZ", (20, 90, 30), intrinsic=False),
    }
)


def interpolate_state(preset, t=0.5, methods=None):
    """The interpolation lab on one of the lecture's cases at t, all methods (or ``methods``) shown."""
    from viewer.interpolation import METHODS
    from viewer.modes import interpolate

    state = ViewerState()
    state.mode = "interpolate"
    settings = state.settings(InterpolateSettings)
    interpolate.apply_preset(settings, preset)
    settings.t = t
    for method in METHODS:
        setattr(settings, method, methods is None or method in methods)
    return state


NAMED_STATES.update(
    {
        f"interpolate_{name.replace('-', '_')}": (lambda name=name: interpolate_state(name))
        for name in ("identity-to-x90", "equal-rotvecs", "near-gimbal-lock", "dot-below-zero", "near-half-turn")
    }
)


def space_state(paths="turn", R=None, **settings):
    """The rotation spaces: ``paths`` "turn" (the orientation R and its turn's loop), "lab" (the lab's
    identity-to-x90 at t = 0.3) or "gimbal" (ZYX (40, 90, 25), at the lock: the lock line)."""
    from viewer.modes.space import SpaceSettings

    state = interpolate_state("identity-to-x90", t=0.3) if paths == "lab" else ViewerState()
    if paths == "gimbal":
        state.orientation = rot.euler_to_matrix(_deg(40, 90, 25), "ZYX")
        state.euler.angles_deg = (40.0, 90.0, 25.0)
    elif R is not None:
        state.orientation = R
    state.mode = "space"
    state.display.ui_scale = 0.6  # the golden is 256x192: labels at UI scale 1 would hide the spaces
    space = state.settings(SpaceSettings)
    space.paths = paths
    for name, value in settings.items():
        setattr(space, name, value)
    return state


NAMED_STATES.update(
    {
        "space_turn_near_half_turn": lambda: space_state(R=rot.axis_angle_to_matrix([0.3, 1.0, 0.2], np.radians(170))),
        "space_lab_identity_to_x90": lambda: space_state("lab"),
        "space_gimbal_lock_line": lambda: space_state("gimbal"),
    }
)


def _without_rotation_axis(state):
    state.settings(ExploreSettings).show_rotation_axis = False  # its orange and purple would count as colours
    return state


def cubes_only(R):
    """Only the four cubes on the plain background: for pixel-classifying tests."""
    return _without_rotation_axis(_state(R, show_global_axes=False, show_local_axes=False, show_grid=False))


def axes_only():
    """Only the global axes (and their x, y, z labels): for checking where each axis is drawn."""
    return _without_rotation_axis(_state(np.eye(3), show_cubes=False, show_local_axes=False, show_grid=False))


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


def _gimbal_mode_locked():
    """The gimbal mode's panel at the ZYX lock: the meter, the exercise, the plot."""
    state = gimbal_state("ZYX", (40, 90, 25))
    state.display = panel_state().display
    return state


def _interpolate_mode():
    """The interpolation lab's panel on the lecture's matrix example, charts included."""
    state = interpolate_state("identity-to-x90")
    state.display = panel_state().display
    return state


def _space_mode():
    """The rotation spaces' panel and its three views, a turn near pi (UI scale 1)."""
    state = space_state(R=rot.axis_angle_to_matrix([0.3, 1.0, 0.2], np.radians(170)))
    state.display = panel_state().display
    return state


PANEL_STATES = {
    "panels_interpolate_mode": _interpolate_mode,
    "panels_space_mode": _space_mode,
    "panels_lecture": lambda: panel_state(),
    "panels_gimbal_locked_dark": _gimbal_locked_dark,
    "panels_gimbal_mode_locked": _gimbal_mode_locked,
}


#: Golden images of one step per lesson: name -> (lesson file from the repository root, step index).
LESSON_GOLDENS = {
    "lesson_01_the_rotation_between": ("lessons/01_orientation_vs_rotation.py", 2),
    "lesson_02_intrinsic_or_extrinsic": ("lessons/02_euler_angles.py", 6),
    "lesson_03_pitch_ninety": ("lessons/03_gimbal_lock.py", 2),
    "lesson_04_the_flip_at_pi": ("lessons/04_rotation_vectors.py", 3),
    "lesson_05_determinant_one": ("lessons/05_rotation_matrix_properties.py", 3),
    "lesson_06_naive_against_rodrigues": ("lessons/06_arbitrary_axis.py", 1),
    "lesson_07_composition": ("lessons/07_quaternions.py", 5),
    "lesson_08_round_trip_at_the_lock": ("lessons/08_conversions.py", 2),
    "lesson_09_nearest_neighbour": ("lessons/09_interpolation.py", 1),
    "lesson_10_log_case_half_turn": ("lessons/10_exp_and_log.py", 2),
    "lesson_11_exercise_rodrigues": ("lessons/11_exercise_rodrigues.py", 0),
    "lesson_12_exercise_matrix_log": ("lessons/12_exercise_matrix_log.py", 0),
    "lesson_13_exercise_slerp": ("lessons/13_exercise_slerp.py", 0),
    "lesson_14_exercise_euler_angles": ("lessons/14_exercise_euler_angles.py", 1),
}

# The steps that lessons 01-10 gained for the lecture items they lacked (issue 22): a golden each.
LESSON_GOLDENS.update(
    {
        "lesson_01_the_same_turn_in_the_world": ("lessons/01_orientation_vs_rotation.py", 3),
        "lesson_01_degrees_of_freedom_moving": ("lessons/01_orientation_vs_rotation.py", 5),
        "lesson_01_degrees_of_freedom_turning": ("lessons/01_orientation_vs_rotation.py", 6),
        "lesson_01_notation": ("lessons/01_orientation_vs_rotation.py", 7),
        "lesson_02_basic_rotations": ("lessons/02_euler_angles.py", 0),
        "lesson_02_twelve_orders": ("lessons/02_euler_angles.py", 5),
        "lesson_04_the_jump_at_180": ("lessons/04_rotation_vectors.py", 2),
        "lesson_05_closed_under_products": ("lessons/05_rotation_matrix_properties.py", 4),
        "lesson_07_complex_numbers": ("lessons/07_quaternions.py", 0),
        "lesson_07_i_j_k": ("lessons/07_quaternions.py", 1),
        "lesson_07_ij_against_ji": ("lessons/07_quaternions.py", 6),
        # ... and lessons 08-10 (and lesson 09's polynomial beside the spline)
        "lesson_08_how_many_numbers": ("lessons/08_conversions.py", 5),
        "lesson_08_drift_after_many_products": ("lessons/08_conversions.py", 6),
        "lesson_08_one_to_one_or_two_to_one": ("lessons/08_conversions.py", 7),
        "lesson_08_four_by_four": ("lessons/08_conversions.py", 8),
        "lesson_08_which_to_use": ("lessons/08_conversions.py", 9),
        "lesson_09_polynomial_and_spline": ("lessons/09_interpolation.py", 3),
        "lesson_09_rotation_vector_lerp": ("lessons/09_interpolation.py", 6),
        "lesson_10_beyond_zero_and_one": ("lessons/10_exp_and_log.py", 5),
    }
)

# The steps in the rotation spaces (the space mode) that lessons 03, 04, 07 and 09 gained (issue 25): a golden each.
LESSON_GOLDENS.update(
    {
        "lesson_03_the_lock_line": ("lessons/03_gimbal_lock.py", 6),
        "lesson_04_the_flip_in_the_ball": ("lessons/04_rotation_vectors.py", 5),
        "lesson_07_q_and_minus_q_among_all_rotations": ("lessons/07_quaternions.py", 7),
        "lesson_09_slerps_arc_against_the_chord": ("lessons/09_interpolation.py", 9),
    }
)
