"""Each shipped example state (``--state NAME``) opens on a picture that keeps what its name promises.

Measured at the lecture-hall settings (1280x800, UI scale 2): the key vectors and their
labels inside the frame and visible, the gimbal rings not edge-on.  (gimbal-lock and the
two interpolation states are checked with their modes.)
"""

import numpy as np
import pytest

from key_vectors import coloured, pixels, shown_along, visible_mask
from viewer import rotations as rot
from viewer import scene as sd
from viewer.modes import gimbal, parts
from viewer.session import Session
from viewer.state_file import load_state, resolve_state_path

HALL = (1280, 800)
MARGIN = 40  # pixels: a label anchored this close to the edge is (partly) cut off
EXPLORE_STATES = ("arbitrary-axis", "double-cover", "half-turn", "practice")


def opened(name):
    state = load_state(resolve_state_path(name))
    state.display.ui_scale = 2.0
    return Session(state)


def labels(scene):
    return {item.text: item for item in scene.views[0].items if isinstance(item, sd.Label)}


@pytest.mark.parametrize("name", EXPLORE_STATES)
def test_an_explore_example_shows_v_u_and_the_angle_inside_the_frame(name, headless):
    session = opened(name)
    scene = session.scene()
    camera = scene.views[0].camera
    u, theta = rot.matrix_to_axis_angle(session.state.orientation)
    shown = labels(scene)
    degrees = f"{np.degrees(theta):.1f} deg"
    for text in ("u", "v", degrees):
        x, y = pixels([shown[text].position], camera, HALL)[0]
        assert MARGIN <= x <= HALL[0] - MARGIN and MARGIN <= y <= HALL[1] - MARGIN, (
            f"{name}: '{text}' at {x:.0f}, {y:.0f}"
        )
    mask = visible_mask(headless, scene, coloured(parts.ROTATION_VECTOR_COLOR), HALL)
    tail, tip = pixels([np.zeros(3), theta * u], camera, HALL)
    assert shown_along(mask, tail, tip) >= 0.95, f"{name}: v shows along {shown_along(mask, tail, tip):.0%}"


def test_half_turn_keeps_its_angle_label_clear_of_the_axis_labels():
    scene = opened("half-turn").scene()
    camera = scene.views[0].camera
    shown = labels(scene)
    angle = pixels([shown["180.0 deg"].position], camera, HALL)[0]
    for text in ("x", "y", "z", "x'", "y'", "z'", "u", "v"):
        other = pixels([shown[text].position], camera, HALL)[0]
        # 1.5 label heights apart (labels are 40 px high at UI scale 2): the old camera put it over z'
        assert np.linalg.norm(other - angle) > 1.5 * shown[text].size, f"'180.0 deg' over '{text}'"


def ring_axis_ratio(ring, camera):
    """minor / major axis of a gimbal ring's picture (from the spread of its projected points)."""
    hinge, normal = ring.axis, ring.normal
    side = parts.cross3(normal, hinge)
    angles = np.linspace(0.0, 2 * np.pi, 72, endpoint=False)
    points = ring.radius * (np.outer(np.cos(angles), hinge) + np.outer(np.sin(angles), side))
    projected = pixels(points, camera, HALL)
    spread = np.linalg.eigvalsh(np.cov((projected - projected.mean(axis=0)).T))
    return float(np.sqrt(spread[0] / spread[1]))


def test_zxz_lock_shows_its_rings_as_rings_not_a_line():
    session = opened("zxz-lock")
    state = session.state
    assert state.mode == "gimbal" and rot.is_gimbal_locked(np.radians(state.euler.angles_deg), "ZXZ")
    camera = sd.ViewCamera.orbit(state.camera)
    rings = gimbal.rig(state.euler.angles_deg, state.euler.order, state.euler.intrinsic)
    ratios = [ring_axis_ratio(ring, camera) for ring in rings]
    # The default camera (elevation 20) sees the two rings of the lock at 0.03: a line.
    assert min(ratios) >= 0.4, f"a ring seen nearly edge-on: minor / major = {np.round(ratios, 2)}"


def test_double_cover_opens_with_w_below_zero_and_show_minus_q_flips_it_and_back():
    session = opened("double-cover")
    sync = session.sync
    q, R = np.array(sync.quat), session.state.orientation.copy()
    file_q = rot.quat_normalize([-0.8660254037844387, 0.0, 0.0, 0.5])
    np.testing.assert_allclose(rot.quat_to_matrix(file_q), R, atol=1e-12)  # the file's q < 0 is this rotation
    np.testing.assert_allclose(q, file_q, atol=1e-15)  # ... and it opens showing it, w < 0, as the README says
    assert q[0] < 0
    sync.negate_quaternion()
    assert sync.quat[0] > 0 and np.array_equal(sync.quat, -q)
    assert sync.notes["quaternion"].startswith("showing -q (w >= 0)"), sync.notes["quaternion"]
    np.testing.assert_array_equal(session.state.orientation, R)  # nothing moves
    sync.negate_quaternion()
    assert np.array_equal(sync.quat, q) and sync.quat[0] < 0
    assert sync.notes["quaternion"].startswith("showing q again (w < 0)"), sync.notes["quaternion"]
