"""viewer.interpolation: slerp against every naive lerp, each as the lecture defines it.

Oracles: scipy's Slerp and Rotation for the rotations, textbook formulas
written out here for the naive lerps, and the lecture's own worked example.
"""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation, Slerp

from rotation_helpers import CONVENTION_IDS, CONVENTIONS, scipy_sequence
from viewer import interpolation as it
from viewer import rotations as rot

T = np.linspace(0.0, 1.0, 41)
pairs = st.integers(0, 2**31 - 1).map(lambda seed: Rotation.random(2, random_state=seed).as_matrix())

HARD_PAIRS = {
    "identity-to-x90": (np.eye(3), Rotation.from_euler("x", 90, degrees=True).as_matrix()),
    "half-turn": (np.eye(3), Rotation.from_rotvec([0, np.pi, 0]).as_matrix()),
    "near-half-turn": (np.eye(3), Rotation.from_rotvec([0, 0, np.pi - 1e-9]).as_matrix()),
    "dot-below-zero": (
        Rotation.from_quat([0, 0, 0.6, 0.8]).as_matrix(),
        Rotation.from_quat([0, 0.3, -0.9, 0.3]).as_matrix(),
    ),
    "both-near-the-lock": (
        Rotation.from_euler("ZYX", [10, 85, 0], degrees=True).as_matrix(),
        Rotation.from_euler("ZYX", [170, 85, 30], degrees=True).as_matrix(),
    ),
    "past-the-lock": (np.eye(3), Rotation.from_euler("y", 100, degrees=True).as_matrix()),
    "equal": (Rotation.from_euler("ZYX", [10, 20, 30], degrees=True).as_matrix(),) * 2,
}


def wxyz(R):
    x, y, z, w = Rotation.from_matrix(R).as_quat()
    return np.array([w, x, y, z])


@given(pairs)
def test_slerp_is_scipys_slerp_and_turns_at_constant_speed(pair):
    R0, R1 = pair
    expected = Slerp([0, 1], Rotation.from_matrix([R0, R1]))(T).as_matrix()
    path = it.interpolate("slerp", R0, R1, T)
    np.testing.assert_allclose(path, expected, atol=1e-12)
    _, speed = it.angular_speed(path, T)
    angle = rot.geodesic_angle(R0, R1)
    np.testing.assert_allclose(speed, angle, atol=1e-9)


def test_the_lectures_example_element_wise_lerp_of_i_and_rx90():
    R0, R1 = HARD_PAIRS["identity-to-x90"]
    M = it.interpolate("matrix_lerp", R0, R1, 0.5)
    np.testing.assert_allclose(M, [[1, 0, 0], [0, 0.5, -0.5], [0, 0.5, 0.5]], atol=1e-15)
    assert not rot.is_rotation_matrix(M) and np.linalg.det(M) == pytest.approx(0.5)


@pytest.mark.parametrize("method", it.METHODS)
@pytest.mark.parametrize("pair", sorted(HARD_PAIRS))
def test_every_method_starts_at_r0_and_ends_at_r1(method, pair):
    R0, R1 = HARD_PAIRS[pair]
    path = it.interpolate(method, R0, R1, T)
    assert path.shape == (len(T), 3, 3) and np.all(np.isfinite(path))
    np.testing.assert_allclose(path[0], R0, atol=1e-12)
    np.testing.assert_allclose(path[-1], R1, atol=1e-7)  # near-half-turn: rotvec_lerp's log near pi


@pytest.mark.parametrize("method", ["slerp", "nlerp", "euler_lerp", "rotvec_lerp"])
@given(pair=pairs)
def test_the_rotation_methods_stay_rotations(method, pair):
    assert rot.is_rotation_matrix(it.interpolate(method, *pair, T)).all()


@given(pairs)
def test_quat_lerp_is_the_sandwich_map_of_the_lerped_quaternion(pair):
    R0, R1 = pair
    q0, q1 = wxyz(R0), wxyz(R1)
    if np.dot(q0, q1) < 0:
        q1 = -q1
    for t in (0.25, 0.5, 0.8):
        q = (1 - t) * q0 + t * q1
        n2 = q @ q
        expected = n2 * Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix()
        M = it.interpolate("quat_lerp", R0, R1, t)
        np.testing.assert_allclose(M, expected, atol=1e-12)
        assert np.linalg.det(M) == pytest.approx(n2**3, rel=1e-9)  # it shrinks where |q| < 1
        assert n2 <= 1.0 + 1e-12


def test_quat_to_matrix_without_normalising_is_q_p_q_conjugate():
    q = np.array([0.3, -0.5, 0.2, 0.1])
    p = np.array([0.7, -1.1, 0.4])

    # q p q* with Hamilton products written out: the oracle
    def mul(a, b):
        w1, x1, y1, z1 = a
        w2, x2, y2, z2 = b
        return np.array(
            [
                w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
            ]
        )

    expected = mul(mul(q, np.concatenate([[0], p])), q * [1, -1, -1, -1])[1:]
    np.testing.assert_allclose(rot.quat_sandwich_matrix(q) @ p, expected, atol=1e-15)
    np.testing.assert_array_equal(rot.quat_sandwich_matrix(np.zeros(4)), np.zeros((3, 3)))
    with pytest.raises(ValueError):
        rot.quat_to_matrix(np.zeros(4))


def test_nlerp_follows_slerps_path_at_another_pace():
    R0, R1 = HARD_PAIRS["dot-below-zero"]
    axis, _ = rot.matrix_to_axis_angle(R0.T @ R1)
    n = it.interpolate("nlerp", R0, R1, T)
    s = it.interpolate("slerp", R0, R1, T)
    for M in n[1:-1]:
        a, _ = rot.matrix_to_axis_angle(R0.T @ M)
        np.testing.assert_allclose(a, axis, atol=1e-9)  # on the same great circle
    _, speed_n = it.angular_speed(n, T)
    _, speed_s = it.angular_speed(s, T)
    assert np.ptp(speed_n) > 0.05 and np.ptp(speed_s) < 1e-9  # uneven against constant


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_euler_lerp_lerps_the_angles_as_they_come(order, intrinsic):
    R0, R1 = HARD_PAIRS["both-near-the-lock"]
    a0 = Rotation.from_matrix(R0).as_euler(scipy_sequence(order, intrinsic))
    a1 = Rotation.from_matrix(R1).as_euler(scipy_sequence(order, intrinsic))
    expected = Rotation.from_euler(scipy_sequence(order, intrinsic), 0.3 * a0 + 0.7 * a1).as_matrix()
    got = it.interpolate("euler_lerp", R0, R1, 0.7, order=order, intrinsic=intrinsic)
    # scipy and viewer.rotations agree on the angles away from the lock, so the lerps agree
    np.testing.assert_allclose(got, expected, atol=1e-9)


def test_rotvec_lerp_spaces_equal_length_vectors_unevenly():
    """Two rotation vectors of 170 degrees: evenly spaced vectors, unevenly spaced orientations."""
    v0, v1 = np.radians([170.0, 0, 0]), np.radians([0, 170.0, 0])
    R0, R1 = rot.rotvec_to_matrix(v0), rot.rotvec_to_matrix(v1)
    path = it.interpolate("rotvec_lerp", R0, R1, T)
    np.testing.assert_allclose(path[20], Rotation.from_rotvec((v0 + v1) / 2).as_matrix(), atol=1e-12)
    _, speed = it.angular_speed(path, T)
    assert np.ptp(speed) / speed.mean() > 0.02  # 3 % fastest against slowest; slerp: 1e-9


def test_slerp_the_long_way_round():
    R0, R1 = HARD_PAIRS["identity-to-x90"]
    path = it.interpolate("slerp", R0, R1, T, shortest=False)
    np.testing.assert_allclose(path[-1], R1, atol=1e-12)
    _, speed = it.angular_speed(path, T)
    np.testing.assert_allclose(speed, 2 * np.pi - np.pi / 2, atol=1e-9)  # 270 degrees, evenly
    np.testing.assert_allclose(path[20], Rotation.from_euler("x", -135, degrees=True).as_matrix(), atol=1e-12)


def test_the_short_way_switch_matters_when_q0_dot_q1_is_negative():
    R0, R1 = HARD_PAIRS["dot-below-zero"]
    q0, q1 = rot.matrix_to_quat(R0), rot.matrix_to_quat(R1)
    assert np.dot(q0, q1) < 0
    short = it.interpolate("nlerp", R0, R1, 0.5)
    long = it.interpolate("nlerp", R0, R1, 0.5, shortest=False)
    assert rot.geodesic_angle(short, long) > 0.5


def test_matrix_lerp_through_a_singular_matrix_is_finite():
    R0, R1 = HARD_PAIRS["half-turn"]
    M = it.interpolate("matrix_lerp", R0, R1, 0.5)
    assert np.all(np.isfinite(M)) and abs(np.linalg.det(M)) < 1e-15


def test_unknown_methods_and_bad_input_are_refused():
    with pytest.raises(ValueError, match="use one of slerp, nlerp, quat_lerp, matrix_lerp, euler_lerp, rotvec_lerp"):
        it.interpolate("squad", np.eye(3), np.eye(3), 0.5)
    with pytest.raises(ValueError, match="t must be finite"):
        it.interpolate("slerp", np.eye(3), np.eye(3), np.nan)
    with pytest.raises(ValueError, match="not a rotation"):
        it.interpolate("slerp", np.eye(3) * 2, np.eye(3), 0.5)


@pytest.mark.parametrize("pair", sorted(HARD_PAIRS))
def test_slerp_the_long_way_on_every_hard_pair(pair):
    R0, R1 = HARD_PAIRS[pair]
    path = it.interpolate("slerp", R0, R1, T, shortest=False)
    np.testing.assert_allclose(path[0], R0, atol=1e-12)
    np.testing.assert_allclose(path[-1], R1, atol=1e-9)
    _, speed = it.angular_speed(path, T)
    long_angle = 2 * np.pi - rot.geodesic_angle(R0, R1)
    # constant speed of 2 pi minus the short angle (each step is below pi, so it is measured right)
    np.testing.assert_allclose(speed, long_angle, atol=1e-6)


def test_at_an_exact_half_turn_slerp_and_nlerp_turn_the_same_way():
    R0, R1 = rot.rot_x(2.0), rot.rot_x(2.0 + np.pi)
    half_s, half_n = it.interpolate("slerp", R0, R1, 0.5), it.interpolate("nlerp", R0, R1, 0.5)
    np.testing.assert_allclose(half_s, half_n, atol=1e-12)  # both through the same half-way orientation


def test_quat_lerp_without_the_switch_takes_the_other_sign():
    R0, R1 = HARD_PAIRS["dot-below-zero"]
    q0, q1 = rot.matrix_to_quat(R0), rot.matrix_to_quat(R1)
    q = 0.5 * q0 + 0.5 * q1  # no flip: the long way
    expected = (q @ q) * Rotation.from_quat([q[1], q[2], q[3], q[0]]).as_matrix()
    np.testing.assert_allclose(it.interpolate("quat_lerp", R0, R1, 0.5, shortest=False), expected, atol=1e-12)


@given(pairs)
def test_path_length_is_the_turn_for_slerp_and_never_less_for_the_others(pair):
    R0, R1 = pair
    turn = rot.geodesic_angle(R0, R1)
    assert it.path_length(it.interpolate("slerp", R0, R1, T)) == pytest.approx(turn, abs=1e-9)
    for method in it.METHODS:
        assert it.path_length(it.interpolate(method, R0, R1, T)) >= turn - 1e-9  # the triangle inequality
    m = it.measure("slerp", R0, R1)
    assert m.ratio == pytest.approx(1.0, abs=1e-9) and m.speed_ratio == pytest.approx(1.0, abs=1e-6)


def test_path_length_and_speed_ratio_against_scipys_angles():
    """ZYX (0, 0, 0) to (180, 80, 180): Euler lerp's path, summed step by step with scipy's magnitudes."""
    R0, R1 = np.eye(3), Rotation.from_euler("ZYX", [180, 80, 180], degrees=True).as_matrix()
    t = np.linspace(0, 1, 201)
    angles = Rotation.from_euler("ZYX", np.outer(t, np.radians([180, 80, 180])))
    steps = (angles[:-1].inv() * angles[1:]).magnitude()
    m = it.measure("euler_lerp", R0, R1, samples=201)
    assert m.turn == pytest.approx(np.radians(100), abs=1e-12)  # it is Ry(100 deg)
    assert m.path == pytest.approx(steps.sum(), abs=1e-12)
    assert m.ratio == pytest.approx(steps.sum() / np.radians(100), abs=1e-12)
    assert m.speed_ratio == pytest.approx(steps.max() / steps.min(), rel=1e-9)
    # the speed formula of a ZYX lerp at constant rates: |w|^2 = a'^2 + b'^2 + c'^2 - 2 a' c' sin b
    a, b, c = np.radians([180, 80, 180])
    fastest, slowest = np.sqrt(a * a + b * b + c * c), np.sqrt(a * a + b * b + c * c - 2 * a * c * np.sin(b))
    assert m.speed_ratio == pytest.approx(fastest / slowest, rel=0.01)
    assert m.ratio > 1.5 and m.speed_ratio > 1.5


def test_a_path_that_stops_has_an_infinite_speed_ratio():
    path = np.broadcast_to(np.eye(3), (5, 3, 3))
    assert it.speed_ratio(path, np.linspace(0, 1, 5)) == np.inf and it.path_length(path) == 0.0


@pytest.mark.parametrize("shortest", [True, False])
@pytest.mark.parametrize("pair", sorted(HARD_PAIRS))
def test_the_labs_slerp_is_the_one_slerp_of_viewer_rotations(pair, shortest):
    """One slerp for the math, the lab and the lessons: the lab's numbers are rot.slerp's, bit for bit,
    and its axis arrow is the axis that slerp turns about."""
    R0, R1 = HARD_PAIRS[pair]
    np.testing.assert_array_equal(
        it.interpolate("slerp", R0, R1, T, shortest=shortest), rot.slerp(R0, R1, T, shortest=shortest)
    )
    ends = it.Interpolation(R0, R1, shortest=shortest)
    np.testing.assert_allclose(
        ends.at("slerp", 0.5),
        R0
        @ rot.axis_angle_to_matrix(
            ends.slerp_axis, 0.5 * (ends.relative_angle if shortest else ends.relative_angle - 2 * np.pi)
        ),
        atol=1e-12,
    )
