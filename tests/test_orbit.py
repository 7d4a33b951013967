"""viewer.orbit: the orbit camera's response to mouse drags, the wheel and the arrow keys.

Screen-space checks use viewer.camera.project_to_pixels (x right, y down,
origin top-left), the same transform as the vertex shader.
"""

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from viewer import camera as cam
from viewer import orbit
from viewer.state import Camera


def pixels(camera, points, width, height):
    V, P = cam.view_projection(camera, width / height)
    return cam.project_to_pixels(np.asarray(points, dtype=float), V, P, width, height)


def eye_of(camera):
    return cam.orbit_eye(camera.azimuth_deg, camera.elevation_deg, camera.distance, camera.target)


def wrapped_difference(a, b):
    """a - b mapped to [-180, 180): 0 when a and b are the same direction (an oracle of its own)."""
    return (a - b + 180.0) % 360.0 - 180.0


cameras = st.builds(
    Camera,
    azimuth_deg=st.floats(-180.0, 180.0, exclude_max=True),
    elevation_deg=st.floats(-89.0, 89.0),
    distance=st.floats(1.2, 60.0),
    target=st.tuples(*[st.floats(-10.0, 10.0)] * 3),
    fovy_deg=st.floats(10.0, 120.0),
)


# ---------------------------------------------------------------------------
# orbit(): left drag
# ---------------------------------------------------------------------------


def test_orbit_turns_by_0_4_degrees_per_pixel():
    c = Camera(azimuth_deg=35.0, elevation_deg=20.0)
    orbit.orbit(c, 10.0, 0.0)
    assert c.azimuth_deg == pytest.approx(31.0, abs=1e-12)  # drag right: azimuth decreases
    assert c.elevation_deg == 20.0
    orbit.orbit(c, 0.0, 25.0)
    assert c.elevation_deg == pytest.approx(30.0, abs=1e-12)  # drag down: camera goes up
    assert c.azimuth_deg == pytest.approx(31.0, abs=1e-12)
    assert c.distance == Camera().distance and c.target == Camera().target


@pytest.mark.parametrize(
    "dx, dy, moves", [(8.0, 0.0, (1, 0)), (-8.0, 0.0, (-1, 0)), (0.0, 8.0, (0, 1)), (0.0, -8.0, (0, -1))]
)
def test_orbit_moves_the_near_side_of_the_scene_with_the_mouse(dx, dy, moves):
    """Drag right = the scene turns right: its side facing the camera follows the mouse; the target stays put."""
    W, H = 800, 600
    c = Camera(azimuth_deg=35.0, elevation_deg=20.0, distance=5.0, target=(0.3, -0.2, 0.1))
    eye, target = eye_of(c), np.array(c.target)
    near = target + 1.0 * (eye - target) / np.linalg.norm(eye - target)  # between camera and target
    far = target - 1.0 * (eye - target) / np.linalg.norm(eye - target)  # behind the target
    before = pixels(c, [target, near, far], W, H)
    assert np.allclose(before, [[W / 2, H / 2]] * 3, atol=1e-9)
    orbit.orbit(c, dx, dy)
    after = pixels(c, [target, near, far], W, H)
    assert np.allclose(after[0], [W / 2, H / 2], atol=1e-9), "orbit must turn about the target"
    shift_near, shift_far = after[1] - before[1], after[2] - before[2]
    direction = np.array(moves, dtype=float)
    along = np.dot(shift_near, direction)
    across = shift_near[0] * direction[1] - shift_near[1] * direction[0]
    assert along > 1.0 and abs(across) < 0.05 * along, f"near point moved by {shift_near}"
    assert np.dot(shift_far, direction) < -1.0, "the far side moves the other way"


@pytest.mark.parametrize("dy, expected", [(1000.0, 89.0), (-1000.0, -89.0), (172.5, 89.0), (-272.5, -89.0)])
def test_orbit_clamps_elevation_at_89(dy, expected):
    c = Camera(elevation_deg=20.0)
    orbit.orbit(c, 0.0, dy)
    assert c.elevation_deg == expected
    V, _ = cam.view_projection(c, 1.5)
    assert np.all(np.isfinite(V))


def test_orbit_at_the_clamp_stays_there_and_comes_back():
    c = Camera(elevation_deg=89.0)
    orbit.orbit(c, 0.0, 50.0)
    assert c.elevation_deg == 89.0
    orbit.orbit(c, 0.0, -10.0)
    assert c.elevation_deg == pytest.approx(85.0, abs=1e-12)


@given(st.floats(-89.0, 89.0), st.floats(-1e4, 1e4))
def test_orbit_elevation_is_the_clamped_sum(elevation, dy):
    c = Camera(elevation_deg=elevation)
    orbit.orbit(c, 0.0, dy)
    assert -89.0 <= c.elevation_deg <= 89.0
    assert c.elevation_deg == pytest.approx(min(max(elevation + 0.4 * dy, -89.0), 89.0), abs=1e-9)


@given(st.floats(-1000.0, 1000.0), st.floats(-1e4, 1e4))
@example(-180.0, 1e-13)  # -180 - 4e-14 rounds to the float just below -180
@example(170.0, -25.0)  # exactly +180 stays +180
@example(-180.0, 0.0)  # -180 is written +180
@example(180.0, -1e-13)  # 180 + 4e-14: np.mod rounds to 360 here
def test_orbit_wraps_azimuth_to_minus_180_exclusive_180_inclusive(azimuth, dx):
    """The one wrap of the project (representations.wrap180): (-180, 180], as the Euler angles."""
    c = Camera(azimuth_deg=azimuth)  # a loaded state may hold any azimuth
    orbit.orbit(c, dx, 0.0)
    assert isinstance(c.azimuth_deg, float)
    assert -180.0 < c.azimuth_deg <= 180.0, c.azimuth_deg
    assert abs(wrapped_difference(c.azimuth_deg, azimuth - 0.4 * dx)) < 1e-9


def test_orbit_wrap_examples():
    c = Camera(azimuth_deg=170.0)
    orbit.orbit(c, -25.0, 0.0)  # +10 degrees: 180 stays 180
    assert c.azimuth_deg == 180.0
    orbit.orbit(c, 25.0, 0.0)  # -10 degrees
    assert c.azimuth_deg == pytest.approx(170.0, abs=1e-12)
    c = Camera(azimuth_deg=-175.0)
    orbit.orbit(c, 25.0, 0.0)
    assert c.azimuth_deg == pytest.approx(175.0, abs=1e-12)


# ---------------------------------------------------------------------------
# pan(): right/middle drag
# ---------------------------------------------------------------------------


@given(cameras, st.floats(-500.0, 500.0), st.floats(-500.0, 500.0), st.integers(100, 4000), st.integers(100, 3000))
@example(Camera(), 37.0, -12.5, 800, 600)
@example(Camera(elevation_deg=89.0, azimuth_deg=-180.0), 200.0, 300.0, 1920, 1080)
@example(Camera(elevation_deg=-89.0, distance=60.0, fovy_deg=120.0), -500.0, 500.0, 100, 3000)
def test_pan_moves_the_target_point_by_exactly_the_dragged_pixels(camera, dx, dy, width, height):
    before_cam = dataclasses.replace(camera)
    point = np.array(camera.target, dtype=float)  # a world point at the target
    before = pixels(camera, point, width, height)
    assert np.allclose(before, [width / 2, height / 2], atol=1e-9 * max(width, height))
    eye_before = eye_of(camera)

    orbit.pan(camera, dx, dy, height, width)
    after = pixels(camera, point, width, height)
    moved = after - before
    tolerance = 1e-6 * max(1.0, math.hypot(dx, dy))
    assert np.abs(moved - [dx, dy]).max() <= tolerance, f"moved {moved}, dragged ({dx}, {dy})"

    # only the target moved, and the camera went with it: same view direction and distance
    assert (camera.azimuth_deg, camera.elevation_deg, camera.distance, camera.fovy_deg) == (
        before_cam.azimuth_deg,
        before_cam.elevation_deg,
        before_cam.distance,
        before_cam.fovy_deg,
    )
    assert isinstance(camera.target, tuple) and all(isinstance(t, float) for t in camera.target)
    shift = np.array(camera.target) - np.array(before_cam.target)
    assert np.allclose(eye_of(camera) - eye_before, shift, atol=1e-9)
    forward = (np.array(before_cam.target) - eye_before) / before_cam.distance
    assert abs(np.dot(shift, forward)) <= 1e-9 * max(1.0, np.linalg.norm(shift)), "left the view plane"
    # fovy spans the viewport's narrower side (a portrait viewport widens it to fit its width)
    world_per_pixel = 2 * camera.distance * math.tan(math.radians(camera.fovy_deg) / 2) / min(width, height)
    assert np.linalg.norm(shift) == pytest.approx(world_per_pixel * math.hypot(dx, dy), rel=1e-9, abs=1e-12)


def test_pan_right_moves_the_scene_right_and_the_target_left():
    c = Camera(azimuth_deg=0.0, elevation_deg=0.0, distance=5.0)  # looking down -z, right = +x
    orbit.pan(c, 10.0, 0.0, 600)
    assert c.target[0] < 0.0 and c.target[1] == pytest.approx(0.0, abs=1e-15)
    orbit.pan(c, -10.0, 0.0, 600)
    assert np.allclose(c.target, (0.0, 0.0, 0.0), atol=1e-15)
    orbit.pan(c, 0.0, 10.0, 600)  # drag down: the scene goes down
    assert c.target[1] > 0.0


def test_pan_with_a_zero_height_viewport_does_not_divide_by_zero():
    c = Camera()
    orbit.pan(c, 3.0, 4.0, 0)
    assert np.all(np.isfinite(c.target))


# ---------------------------------------------------------------------------
# zoom(): the wheel
# ---------------------------------------------------------------------------


def test_zoom_one_step_in_is_ten_percent_closer():
    c = Camera(distance=4.6)
    orbit.zoom(c, 1)
    assert c.distance == pytest.approx(4.6 * 0.9, rel=1e-15)
    orbit.zoom(c, -1)
    assert c.distance == pytest.approx(4.6, rel=1e-15)
    orbit.zoom(c, 3)
    assert c.distance == pytest.approx(4.6 * 0.9**3, rel=1e-15)


@given(st.floats(1.2, 60.0), st.integers(-40, 40) | st.floats(-40.0, 40.0))
def test_zoom_multiplies_by_0_9_per_step_and_clamps(distance, steps):
    c = Camera(distance=distance)
    orbit.zoom(c, steps)
    assert 1.2 <= c.distance <= 60.0
    assert c.distance == pytest.approx(min(max(distance * 0.9**steps, 1.2), 60.0), rel=1e-12)
    assert (steps > 0) <= (c.distance <= distance) and (steps < 0) <= (c.distance >= distance)


@pytest.mark.parametrize("steps, expected", [(100, 1.2), (-100, 60.0)])
def test_zoom_clamps(steps, expected):
    c = Camera(distance=4.6)
    orbit.zoom(c, steps)
    assert c.distance == expected
    orbit.zoom(c, steps)
    assert c.distance == expected


def test_zoom_clamps_a_distance_loaded_from_outside_the_range():
    c = Camera(distance=500.0)
    orbit.zoom(c, 1)
    assert c.distance == 60.0
    c = Camera(distance=0.5)
    orbit.zoom(c, -1)
    assert c.distance == 1.2


def test_fractional_wheel_steps_compose():
    a, b = Camera(distance=10.0), Camera(distance=10.0)
    orbit.zoom(a, 0.5)
    orbit.zoom(a, 0.5)
    orbit.zoom(b, 1)
    assert a.distance == pytest.approx(b.distance, rel=1e-14)


# ---------------------------------------------------------------------------
# arrow_key()
# ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "key, d_azimuth, d_elevation", [("right", 10.0, 0.0), ("left", -10.0, 0.0), ("up", 0.0, 5.0), ("down", 0.0, -5.0)]
)
def test_arrow_keys_step_the_camera(key, d_azimuth, d_elevation):
    c = Camera(azimuth_deg=35.0, elevation_deg=20.0)
    orbit.arrow_key(c, key)
    assert c.azimuth_deg == pytest.approx(35.0 + d_azimuth, abs=1e-12)
    assert c.elevation_deg == pytest.approx(20.0 + d_elevation, abs=1e-12)
    assert c.distance == Camera().distance and c.target == Camera().target


def test_arrow_keys_wrap_the_azimuth_and_clamp_the_elevation():
    c = Camera(azimuth_deg=175.0, elevation_deg=87.0)
    orbit.arrow_key(c, "right")
    assert c.azimuth_deg == pytest.approx(-175.0, abs=1e-12)
    orbit.arrow_key(c, "left")
    assert c.azimuth_deg == pytest.approx(175.0, abs=1e-12)
    orbit.arrow_key(c, "up")
    assert c.elevation_deg == 89.0
    c = Camera(azimuth_deg=170.0, elevation_deg=-87.0)
    orbit.arrow_key(c, "right")
    assert c.azimuth_deg == 180.0
    orbit.arrow_key(c, "down")
    assert c.elevation_deg == -89.0


def test_36_right_arrows_come_back_to_the_start():
    c = Camera(azimuth_deg=35.0)
    for _ in range(36):
        orbit.arrow_key(c, "right")
        assert -180.0 < c.azimuth_deg <= 180.0
    assert c.azimuth_deg == pytest.approx(35.0, abs=1e-9)


@given(st.floats(-1000.0, 1000.0), st.sampled_from(["left", "right"]))
@example(-190.00000000000003, "right")  # -190.00000000000003 + 10 + 180 is just below 0
def test_arrow_keys_keep_the_azimuth_in_range(azimuth, key):
    c = Camera(azimuth_deg=azimuth)
    orbit.arrow_key(c, key)
    assert -180.0 < c.azimuth_deg <= 180.0, c.azimuth_deg
    step = 10.0 if key == "right" else -10.0
    assert abs(wrapped_difference(c.azimuth_deg, azimuth + step)) < 1e-9


@pytest.mark.parametrize("key", ["a", "LEFT", "Right", "", None, "home", 263])
def test_unknown_keys_are_rejected_and_change_nothing(key):
    c = Camera(azimuth_deg=35.0, elevation_deg=20.0)
    before = dataclasses.replace(c)
    with pytest.raises(ValueError, match="left, right, up or down"):
        orbit.arrow_key(c, key)
    assert c == before
