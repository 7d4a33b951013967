"""The explore mode's key vectors as the class sees them: v, u and the angle's arc.

Each test measures pixels: the picture with the item, minus the picture without it
(tests/key_vectors.py), at the lecture-hall settings (1280x800, UI scale 2), where
v used to be hidden inside the cubes and the arc seen edge-on.
"""

import numpy as np
import pytest

from key_vectors import coloured, pixels, shown_along, visible_mask
from viewer import rotations as rot
from viewer import scene as sd
from viewer.modes import explore, parts
from viewer.state import Camera, ViewerState

HALL = (1280, 800)
CUBES_REACH = parts.CUBE_SCALE * (parts.CUBE_OFFSET + 1.0)  # 0.875: the coloured cubes' far faces

ORIENTATIONS = {
    # the default (the lecture's ZYX 30, 30, 0): a turn of 42.2 deg, v 0.74 long, inside the cubes
    "lecture_42_deg": rot.euler_to_matrix(np.radians([30.0, 30.0, 0.0]), "ZYX"),
    "20_deg": rot.axis_angle_to_matrix([1.0, 2.0, 0.5], np.radians(20.0)),
}


def hall_state(R):
    state = ViewerState()
    state.orientation = R
    state.display.ui_scale = 2.0
    return state


def is_arc(item):
    """The arc's bold polyline and its head (the faint full circle is not the arc)."""
    orange = np.allclose(item.color[:3], parts.ROTATION_AXIS_COLOR) if hasattr(item, "color") else False
    return (
        orange
        and item.color[3] == 1.0
        and ((isinstance(item, sd.Polyline) and len(item.points) > 2) or getattr(item, "mesh", "") == "cone")
    )


def face_on_chord_px(R, view_camera, size):
    """The arc's chord 2 r sin(theta / 2) in pixels, if it were seen face-on at its centre's depth."""
    u, theta = rot.matrix_to_axis_angle(R)
    center = parts.arc_center(u, view_camera.eye)
    chord = 2.0 * parts.arc_radius(theta) * np.sin(theta / 2.0)
    right = np.linalg.inv(view_camera.view)[:3, 0]  # the camera's right in world space
    a, b = pixels([center - 0.5 * chord * right, center + 0.5 * chord * right], view_camera, size)
    return float(np.linalg.norm(b - a))


@pytest.mark.parametrize("name", sorted(ORIENTATIONS))
def test_v_shows_along_its_whole_length_through_the_cubes(name, headless):
    R = ORIENTATIONS[name]
    u, theta = rot.matrix_to_axis_angle(R)
    assert theta < CUBES_REACH  # the case in point: v ends inside the cubes
    hall = hall_state(R)
    scene = explore.build_scene(hall, hall.settings(explore.ExploreSettings), 0.0)
    mask = visible_mask(headless, scene, coloured(parts.ROTATION_VECTOR_COLOR), HALL)
    tail, tip = pixels([np.zeros(3), theta * u], scene.views[0].camera, HALL)
    length = float(np.linalg.norm(tip - tail))
    # Before: 30 % (42 deg) and 25 % (20 deg) of the way showed, 328 and 51 pixels.
    assert shown_along(mask, tail, tip) >= 0.95, f"v shows along {shown_along(mask, tail, tip):.0%} of its length"
    assert mask.sum() >= 4.0 * length, f"v: {mask.sum()} pixels for {length:.0f} px of length"


@pytest.mark.parametrize("name", sorted(ORIENTATIONS))
def test_the_arc_spans_its_chord_in_the_default_picture(name, headless):
    R = ORIENTATIONS[name]
    hall = hall_state(R)
    scene = explore.build_scene(hall, hall.settings(explore.ExploreSettings), 0.0)
    mask = visible_mask(headless, scene, is_arc, HALL)
    ys, xs = np.nonzero(mask)
    extent = float(np.hypot(np.ptp(xs), np.ptp(ys)))
    chord = face_on_chord_px(R, scene.views[0].camera, HALL)
    assert chord > 40.0  # a chord that reads at the back of the room, seen face-on
    assert extent >= 0.7 * chord, f"the arc spans {extent:.0f} px of its {chord:.0f} px chord: a stub"


def test_the_arc_is_never_seen_as_a_stub_from_any_orbit_camera():
    """Over orientations and orbit cameras, the arc's picture spans at least 60 % of its face-on chord
    (seen edge-on, 71 %: its middle 45 deg from the circle's point nearest the eye)."""
    rng = np.random.default_rng(21)
    orientations = [
        *ORIENTATIONS.values(),
        rot.axis_angle_to_matrix([1, 1, 0], np.pi),
        *(rot.quat_to_matrix(q) for q in rng.normal(size=(12, 4))),
    ]
    worst = np.inf
    for R in orientations:
        for azimuth in range(-180, 180, 30):
            for elevation in (-30, 0, 20, 45, 70):
                camera = sd.ViewCamera.orbit(Camera(azimuth_deg=azimuth, elevation_deg=elevation))
                arc = next(
                    item
                    for item in parts.angle_arc(R, camera.eye)
                    if isinstance(item, sd.Polyline) and item.color[3] == 1.0
                )
                points = pixels(arc.points, camera, HALL)
                extent = np.max(np.linalg.norm(points[:, None] - points[None], axis=-1))
                worst = min(worst, extent / face_on_chord_px(R, camera, HALL))
    assert worst >= 0.6, f"somewhere the arc spans only {worst:.0%} of its chord"


def test_the_arc_turns_by_theta_about_u_the_right_hand_way():
    R = ORIENTATIONS["lecture_42_deg"]
    u, theta = rot.matrix_to_axis_angle(R)
    eye = sd.ViewCamera.orbit(Camera()).eye
    arc = next(item for item in parts.angle_arc(R, eye) if isinstance(item, sd.Polyline) and item.color[3] == 1.0)
    center = parts.arc_center(u, eye)
    start, end = arc.points[0] - center, arc.points[-1] - center
    assert abs(start @ u) < 1e-12 and abs(end @ u) < 1e-12  # in the plane perpendicular to u
    np.testing.assert_allclose(rot.axis_angle_to_matrix(u, theta) @ start, end, atol=1e-12)


def test_u_and_v_are_drawn_through_what_hides_them():
    items = parts.rotation_axis(ORIENTATIONS["lecture_42_deg"], eye=(3.0, 2.0, 4.0))
    keys = [
        item
        for item in items
        if isinstance(item, (sd.MeshItem, sd.Polyline))
        and (
            coloured(parts.ROTATION_VECTOR_COLOR)(item)
            or is_arc(item)
            or (isinstance(item, sd.Polyline) and len(item.points) == 2)
        )
    ]
    assert keys and all(item.xray for item in keys)
