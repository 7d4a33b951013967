"""Interpolation: slerp on matrices and quaternions, nlerp, and the naive lerps the lecture warns about.

scipy is the oracle for slerp: Slerp(times=[0, 1], rotations=[r0, r1]) and the
formula r0 * (r0.inv() * r1) ** t. Angles between rotations are measured by
scipy too (``relative_angle``), not by the module's geodesic_angle.
"""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

from rotation_helpers import (
    PI,
    assert_quats_equal_up_to_sign,
    assert_rotation_matrices,
    assert_unit_quaternions,
    normalize,
    random_rotations,
    random_unit_vectors,
    relative_angle,
    scipy_from_wxyz,
    scipy_quat_wxyz,
    step_angles,
)
from viewer import rotations as rot

STEPS = np.linspace(0.0, 1.0, 11)  # ten equal time steps


def quat_path_matrices(q):
    """Matrices for a path of quaternions, converted by scipy."""
    return scipy_from_wxyz(q).as_matrix()


def random_quat_pairs(n, seed):
    """Pairs of non-unit quaternions; about half of the pairs have dot(q0, q1) < 0."""
    rng = np.random.default_rng(seed)
    q0 = scipy_quat_wxyz(random_rotations(n, seed)) * rng.uniform(0.1, 10, size=(n, 1))
    q1 = scipy_quat_wxyz(random_rotations(n, seed + 1)) * rng.uniform(0.1, 10, size=(n, 1))
    return q0, q1


# ---------------------------------------------------------------------------
# The lecture's worked example and the naive lerps
# ---------------------------------------------------------------------------


def test_lecture_lerp_of_identity_and_quarter_turn_is_not_a_rotation():
    """Lecture: halfway between I and a 90 degree turn about x, element-wise lerp gives a non-rotation."""
    expected = np.array(
        [
            [1.0, 0.0, 0.0],
            [0.0, 0.5, -0.5],
            [0.0, 0.5, 0.5],
        ]
    )
    quarter_turn_x = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    M = rot.lerp_matrix(np.eye(3), quarter_turn_x, 0.5)
    np.testing.assert_allclose(M, expected, rtol=0, atol=1e-15)
    np.testing.assert_allclose(rot.lerp_matrix(np.eye(3), rot.rot_x(PI / 2), 0.5), expected, rtol=0, atol=1e-12)
    assert not rot.is_rotation_matrix(M)
    # Why not: its columns have length sqrt(1/2) and its determinant is 1/2.
    np.testing.assert_allclose(np.linalg.norm(M[:, 1]), np.sqrt(0.5), rtol=1e-12)
    np.testing.assert_allclose(np.linalg.det(M), 0.5, rtol=1e-12)
    # slerp, in contrast, gives the 45 degree rotation.
    np.testing.assert_allclose(rot.slerp(np.eye(3), quarter_turn_x, 0.5), rot.rot_x(PI / 4), rtol=0, atol=1e-12)


def test_naive_lerps_are_element_wise():
    rng = np.random.default_rng(80)
    A, B = rng.normal(size=(2, 3, 3))
    a0, a1 = rng.uniform(-PI, PI, size=(2, 3))
    v0, v1 = rng.normal(size=(2, 3))
    for t in (0.0, 0.25, 0.5, 1.0, 1.5):
        np.testing.assert_allclose(rot.lerp_matrix(A, B, t), (1 - t) * A + t * B, rtol=0, atol=1e-14)
        np.testing.assert_allclose(rot.lerp_euler(a0, a1, t), (1 - t) * a0 + t * a1, rtol=0, atol=1e-14)
        np.testing.assert_allclose(rot.lerp_rotvec(v0, v1, t), (1 - t) * v0 + t * v1, rtol=0, atol=1e-14)


def test_lerp_euler_does_not_wrap_angles():
    """From -170 to +170 degrees of yaw the naive lerp goes through 0, the long way round."""
    a0, a1 = np.deg2rad([-170.0, 10.0, 0.0]), np.deg2rad([170.0, 10.0, 0.0])
    np.testing.assert_allclose(rot.lerp_euler(a0, a1, 0.5), np.deg2rad([0.0, 10.0, 0.0]), rtol=0, atol=1e-15)


def test_naive_lerps_broadcast_over_times():
    t = np.linspace(0, 1, 5)
    assert rot.lerp_matrix(np.eye(3), rot.rot_x(1.0), t).shape == (5, 3, 3)
    assert rot.lerp_euler(np.zeros(3), np.ones(3), t).shape == (5, 3)
    assert rot.lerp_rotvec(np.zeros(3), np.ones(3), t).shape == (5, 3)
    np.testing.assert_allclose(rot.lerp_euler(np.zeros(3), np.ones(3), t), np.outer(t, np.ones(3)), atol=1e-15)


# ---------------------------------------------------------------------------
# Constant angular speed: slerp has it, the naive lerps do not
# ---------------------------------------------------------------------------


def speed_ratio(path_matrices):
    steps = step_angles(path_matrices)
    return steps.max() / steps.min()


def test_lerp_euler_speed_is_not_constant_near_gimbal_lock():
    """Lecture: interpolate yaw-pitch-roll from (0, 0, 0) to (90, 89, 90) degrees, pitch heading into gimbal lock.

    Equal time steps turn the body by 15 degrees at the start but only 9 at the end.
    slerp between the same two orientations turns by the same angle every step.
    """
    a0, a1 = np.deg2rad([0.0, 0.0, 0.0]), np.deg2rad([90.0, 89.0, 90.0])
    euler_path = Rotation.from_euler("ZYX", rot.lerp_euler(a0, a1, STEPS)).as_matrix()
    assert speed_ratio(euler_path) > 1.5

    R0, R1 = Rotation.from_euler("ZYX", [a0, a1]).as_matrix()
    slerp_path = rot.slerp(R0, R1, STEPS)
    np.testing.assert_allclose(step_angles(slerp_path), relative_angle(R0, R1) / 10, rtol=0, atol=1e-9)
    # Same endpoints, different paths: the Euler path is longer than the geodesic.
    np.testing.assert_allclose(euler_path[[0, -1]], slerp_path[[0, -1]], rtol=0, atol=1e-9)
    assert step_angles(euler_path).sum() > relative_angle(R0, R1) + np.deg2rad(10)


def test_lerp_euler_near_gimbal_lock_takes_a_detour():
    """(-90, 89, 90) and (90, 89, -90) degrees are only 2 degrees apart, but lerp_euler sweeps a full turn."""
    a0, a1 = np.deg2rad([-90.0, 89.0, 90.0]), np.deg2rad([90.0, 89.0, -90.0])
    R0, R1 = Rotation.from_euler("ZYX", [a0, a1]).as_matrix()
    np.testing.assert_allclose(relative_angle(R0, R1), np.deg2rad(2.0), rtol=0, atol=1e-9)
    euler_path = Rotation.from_euler("ZYX", rot.lerp_euler(a0, a1, STEPS)).as_matrix()
    assert step_angles(euler_path).sum() > np.deg2rad(300)
    np.testing.assert_allclose(step_angles(rot.slerp(R0, R1, STEPS)).sum(), np.deg2rad(2.0), rtol=0, atol=1e-9)


def test_lerp_rotvec_speed_is_not_constant():
    """From 3 rad about x to 3 rad about y: equal steps of the vector turn the body by 20.5 down to 20.0 degrees."""
    v0, v1 = np.array([3.0, 0.0, 0.0]), np.array([0.0, 3.0, 0.0])
    rotvec_path = Rotation.from_rotvec(rot.lerp_rotvec(v0, v1, STEPS)).as_matrix()
    assert speed_ratio(rotvec_path) > 1.02

    R0, R1 = Rotation.from_rotvec([v0, v1]).as_matrix()
    assert speed_ratio(rot.slerp(R0, R1, STEPS)) < 1 + 1e-9


def test_lerp_rotvec_goes_the_long_way_across_pi():
    """(pi - 0.1) about +z and about -z are 0.2 rad apart, but the vector lerp passes through the identity."""
    v0, v1 = np.array([0.0, 0.0, PI - 0.1]), np.array([0.0, 0.0, -(PI - 0.1)])
    R0, R1 = Rotation.from_rotvec([v0, v1]).as_matrix()
    np.testing.assert_allclose(rot.lerp_rotvec(v0, v1, 0.5), [0.0, 0.0, 0.0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(relative_angle(R0, rot.slerp(R0, R1, 0.5)), 0.1, rtol=0, atol=1e-9)
    np.testing.assert_allclose(rot.slerp(R0, R1, 0.5), np.diag([-1.0, -1.0, 1.0]), rtol=0, atol=1e-9)


def test_nlerp_speed_is_not_constant_but_quat_slerp_is():
    q0 = np.array([1.0, 0.0, 0.0, 0.0])
    q1 = rot.axis_angle_to_quat([0.0, 0.0, 1.0], np.deg2rad(170))
    assert speed_ratio(quat_path_matrices(rot.nlerp(q0, q1, STEPS))) > 1.2
    assert speed_ratio(quat_path_matrices(rot.quat_slerp(q0, q1, STEPS))) < 1 + 1e-9


# ---------------------------------------------------------------------------
# slerp on matrices
# ---------------------------------------------------------------------------


def test_slerp_matches_scipy_slerp():
    r0s, r1s = random_rotations(50, seed=81), random_rotations(50, seed=82)
    for r0, r1 in zip(r0s, r1s):
        expected = Slerp([0.0, 1.0], Rotation.concatenate([r0, r1]))(STEPS).as_matrix()
        np.testing.assert_allclose(rot.slerp(r0.as_matrix(), r1.as_matrix(), STEPS), expected, rtol=0, atol=1e-9)


def test_slerp_matches_the_power_formula_including_extrapolation():
    """slerp(R0, R1, t) = R0 (R0^T R1)^t, here compared with scipy's r0 * (r0.inv() * r1) ** t."""
    rng = np.random.default_rng(83)
    r0s, r1s = random_rotations(300, seed=84), random_rotations(300, seed=85)
    t = rng.uniform(-0.5, 1.5, size=300)
    expected = np.array([(r0 * (r0.inv() * r1) ** ti).as_matrix() for r0, r1, ti in zip(r0s, r1s, t)])
    np.testing.assert_allclose(rot.slerp(r0s.as_matrix(), r1s.as_matrix(), t), expected, rtol=0, atol=1e-9)


def test_slerp_endpoints_and_constant_speed():
    R0, R1 = random_rotations(200, seed=86).as_matrix(), random_rotations(200, seed=87).as_matrix()
    np.testing.assert_allclose(rot.slerp(R0, R1, 0.0), R0, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rot.slerp(R0, R1, 1.0), R1, rtol=0, atol=1e-10)
    total = relative_angle(R0, R1)
    for R0_i, R1_i, total_i in zip(R0[:50], R1[:50], total[:50]):
        path = rot.slerp(R0_i, R1_i, STEPS)
        assert_rotation_matrices(path, atol=1e-12)
        np.testing.assert_allclose(step_angles(path), total_i / 10, rtol=0, atol=1e-9)


def test_slerp_between_equal_and_nearly_equal_rotations():
    R0 = random_rotations(20, seed=88).as_matrix()
    for tiny in (0.0, 1e-300, 1e-12):
        R1 = R0 @ Rotation.from_rotvec(tiny * random_unit_vectors(20, np.random.default_rng(89))).as_matrix()
        for t in STEPS:
            result = rot.slerp(R0, R1, t)
            assert np.all(np.isfinite(result))
            np.testing.assert_allclose(result, R0, rtol=0, atol=1e-11)


def test_slerp_across_a_half_turn():
    """The midpoint of a half-turn is a quarter-turn from both ends, whichever way the module turns."""
    R0 = random_rotations(20, seed=90).as_matrix()
    R1 = R0 @ np.diag([1.0, -1.0, -1.0])
    middle = rot.slerp(R0, R1, 0.5)
    assert_rotation_matrices(middle, atol=1e-12)
    np.testing.assert_allclose(relative_angle(R0, middle), PI / 2, rtol=0, atol=1e-9)
    np.testing.assert_allclose(relative_angle(middle, R1), PI / 2, rtol=0, atol=1e-9)
    np.testing.assert_allclose(rot.slerp(R0, R1, 1.0), R1, rtol=0, atol=1e-10)


@pytest.mark.parametrize("delta", [1e-12, 1e-9, 1e-6])
def test_slerp_just_below_a_half_turn(delta):
    r0 = random_rotations(20, seed=91)
    r1 = r0 * Rotation.from_rotvec((PI - delta) * random_unit_vectors(20, np.random.default_rng(92)))
    for t in (0.25, 0.5, 1.0):
        expected = np.array([(a * (a.inv() * b) ** t).as_matrix() for a, b in zip(r0, r1)])
        np.testing.assert_allclose(rot.slerp(r0.as_matrix(), r1.as_matrix(), t), expected, rtol=0, atol=1e-8)


def test_slerp_shapes():
    R0, R1 = random_rotations(4, seed=93).as_matrix(), random_rotations(4, seed=94).as_matrix()
    assert rot.slerp(R0[0], R1[0], np.linspace(0, 1, 5)).shape == (5, 3, 3)
    assert rot.slerp(R0, R1, 0.3).shape == (4, 3, 3)
    assert rot.slerp(R0[0], R1[0], 0.3).shape == (3, 3)
    per_pair = rot.slerp(R0, R1, np.array([0.0, 0.25, 0.5, 1.0]))
    assert per_pair.shape == (4, 3, 3)
    for i, t in enumerate([0.0, 0.25, 0.5, 1.0]):
        np.testing.assert_allclose(per_pair[i], rot.slerp(R0[i], R1[i], t), rtol=0, atol=1e-14)
    grid = rot.slerp(R0, R1, np.linspace(0, 1, 5)[:, None])
    assert grid.shape == (5, 4, 3, 3)
    np.testing.assert_allclose(grid[2, 3], rot.slerp(R0[3], R1[3], 0.5), rtol=0, atol=1e-14)


# ---------------------------------------------------------------------------
# quat_slerp
# ---------------------------------------------------------------------------


def test_quat_slerp_matches_scipy_slerp():
    q0, q1 = random_quat_pairs(100, seed=95)
    assert (np.sum(q0 * q1, axis=-1) < 0).sum() > 20  # plenty of pairs that need the sign flip
    for a, b in zip(q0, q1):
        expected = Slerp([0.0, 1.0], scipy_from_wxyz(np.stack([a, b])))(STEPS).as_matrix()
        path = rot.quat_slerp(a, b, STEPS)
        assert_unit_quaternions(path)
        np.testing.assert_allclose(quat_path_matrices(path), expected, rtol=0, atol=1e-9)


def test_quat_slerp_endpoints_keep_the_sign_of_q0_and_flip_q1_for_the_short_arc():
    q0, q1 = random_quat_pairs(300, seed=96)
    sign = np.where(np.sum(q0 * q1, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    np.testing.assert_allclose(rot.quat_slerp(q0, q1, 0.0), normalize(q0), rtol=0, atol=1e-12)
    np.testing.assert_allclose(rot.quat_slerp(q0, q1, 1.0), sign * normalize(q1), rtol=0, atol=1e-12)
    # The long way keeps q1 as it is.
    np.testing.assert_allclose(rot.quat_slerp(q0, q1, 1.0, shortest=False), normalize(q1), rtol=0, atol=1e-12)


def test_quat_slerp_takes_the_short_arc():
    q0, q1 = random_quat_pairs(300, seed=97)
    short_angle = relative_angle(quat_path_matrices(q0), quat_path_matrices(q1))  # in [0, pi]
    for a, b, angle in zip(q0[:50], q1[:50], short_angle[:50]):
        steps = step_angles(quat_path_matrices(rot.quat_slerp(a, b, STEPS)))
        np.testing.assert_allclose(steps, angle / 10, rtol=0, atol=1e-9)


def test_quat_slerp_long_arc():
    """shortest=False with dot < 0 turns the other way round the same axis: 2 pi - angle instead of angle."""
    q0, q1 = random_quat_pairs(300, seed=98)
    negative = np.sum(q0 * q1, axis=-1) < 0
    q0, q1 = q0[negative][:50], q1[negative][:50]
    for a, b in zip(q0, q1):
        r0, r1 = scipy_from_wxyz(a), scipy_from_wxyz(b)
        relative = (r0.inv() * r1).as_rotvec()  # short arc: angle * axis, angle <= pi
        angle = np.linalg.norm(relative)
        axis = relative / angle
        long_way = -(2 * PI - angle) * axis
        expected = np.array([(r0 * Rotation.from_rotvec(t * long_way)).as_matrix() for t in STEPS])
        path = rot.quat_slerp(a, b, STEPS, shortest=False)
        assert_unit_quaternions(path)
        np.testing.assert_allclose(quat_path_matrices(path), expected, rtol=0, atol=1e-9)


def test_quat_slerp_long_arc_is_the_great_circle_through_q1():
    """The same on the unit sphere in 4D: q(t) = cos(t W) q0 + sin(t W) p, p = unit part of q1 orthogonal to q0."""
    q0, q1 = normalize([1.0, 0.2, -0.3, 0.1]), normalize([-0.8, 0.4, 0.3, -0.2])
    dot = np.dot(q0, q1)
    assert dot < 0
    W = np.arccos(dot)
    p = normalize(q1 - dot * q0)
    t = np.linspace(0, 1, 7)[:, None]
    expected = np.cos(t * W) * q0 + np.sin(t * W) * p
    np.testing.assert_allclose(rot.quat_slerp(q0, q1, t[:, 0], shortest=False), expected, rtol=0, atol=1e-12)
    # With the sign flip it is the great circle through -q1 instead.
    W_short = np.arccos(-dot)
    p_short = normalize(-q1 + dot * q0)
    expected_short = np.cos(t * W_short) * q0 + np.sin(t * W_short) * p_short
    np.testing.assert_allclose(rot.quat_slerp(q0, q1, t[:, 0]), expected_short, rtol=0, atol=1e-12)


def test_quat_slerp_long_arc_flag_is_irrelevant_for_positive_dot():
    q0, q1 = random_quat_pairs(300, seed=99)
    positive = np.sum(q0 * q1, axis=-1) > 0
    t = 0.3
    np.testing.assert_allclose(
        rot.quat_slerp(q0[positive], q1[positive], t, shortest=False),
        rot.quat_slerp(q0[positive], q1[positive], t),
        rtol=0,
        atol=1e-12,
    )


@pytest.mark.parametrize("tiny", [0.0, 1e-300, 1e-15, 1e-12, 1e-9])
@pytest.mark.parametrize("antipodal", [False, True], ids=["parallel", "antipodal"])
def test_quat_slerp_nearly_parallel_inputs_give_no_nan(tiny, antipodal):
    rng = np.random.default_rng(100)
    q0 = scipy_quat_wxyz(random_rotations(20, seed=101))
    q1 = normalize(q0 + tiny * rng.normal(size=q0.shape))
    if antipodal:
        q1 = -q1  # the same rotations again; the shortest arc is nearly zero length
    for t in STEPS:
        result = rot.quat_slerp(q0, q1, t)
        assert np.all(np.isfinite(result)), f"NaN at t={t}"
        assert_unit_quaternions(result)
        np.testing.assert_allclose(result, q0, rtol=0, atol=1e-8)
        if not antipodal:
            np.testing.assert_allclose(rot.quat_slerp(q0, q1, t, shortest=False), q0, rtol=0, atol=1e-8)


def test_quat_slerp_normalises_its_inputs():
    q0, q1 = random_quat_pairs(200, seed=102)
    t = np.random.default_rng(103).uniform(0, 1, size=200)
    np.testing.assert_allclose(
        rot.quat_slerp(q0, q1, t), rot.quat_slerp(normalize(q0), normalize(q1), t), rtol=0, atol=1e-12
    )


def test_quat_slerp_shapes():
    q0, q1 = normalize([1.0, 0.1, 0.2, 0.3]), normalize([0.5, -0.5, 0.1, 0.0])
    assert rot.quat_slerp(q0, q1, np.linspace(0, 1, 5)).shape == (5, 4)
    assert rot.quat_slerp(q0, q1, 0.5).shape == (4,)
    assert rot.nlerp(q0, q1, np.linspace(0, 1, 5)).shape == (5, 4)


# ---------------------------------------------------------------------------
# nlerp
# ---------------------------------------------------------------------------


def test_nlerp_is_normalised_lerp_on_the_short_arc():
    q0, q1 = random_quat_pairs(300, seed=104)
    u0, u1 = normalize(q0), normalize(q1)  # unit inputs: how nlerp weighs non-unit ones is not specified
    sign = np.where(np.sum(u0 * u1, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    for t in (0.0, 0.3, 0.5, 1.0):
        result = rot.nlerp(u0, u1, t)
        assert_unit_quaternions(result)
        expected = normalize((1 - t) * u0 + t * sign * u1)
        assert_quats_equal_up_to_sign(result, expected, atol=1e-12)


def test_nlerp_endpoints_and_midpoint():
    """nlerp and slerp agree at t = 0, 1/2 and 1; in between nlerp runs at a varying speed."""
    q0, q1 = random_quat_pairs(200, seed=105)
    q0, q1 = normalize(q0), normalize(q1)
    assert_quats_equal_up_to_sign(rot.nlerp(q0, q1, 0.0), normalize(q0), atol=1e-12)
    assert_quats_equal_up_to_sign(rot.nlerp(q0, q1, 1.0), normalize(q1), atol=1e-12)
    assert_quats_equal_up_to_sign(rot.nlerp(q0, q1, 0.5), rot.quat_slerp(q0, q1, 0.5), atol=1e-12)


def test_interpolated_rotations_are_rotations():
    R0, R1 = random_rotations(100, seed=106).as_matrix(), random_rotations(100, seed=107).as_matrix()
    q0, q1 = random_quat_pairs(100, seed=108)
    for t in (-0.5, 0.0, 0.3, 0.5, 0.9, 1.0, 2.0):
        assert_rotation_matrices(rot.slerp(R0, R1, t), atol=1e-12)
        assert_unit_quaternions(rot.quat_slerp(q0, q1, t))
        assert_unit_quaternions(rot.quat_slerp(q0, q1, t, shortest=False))
    for t in (0.0, 0.3, 0.5, 1.0):
        assert_unit_quaternions(rot.nlerp(normalize(q0), normalize(q1), t))


# ---------------------------------------------------------------------------
# One slerp: the matrix slerp is the quaternion arc, the long way round, its axis
# ---------------------------------------------------------------------------


def test_matrix_slerp_is_the_quaternion_slerp_of_the_ends():
    """slerp(R0, R1, t) and quat_slerp(q0, q1, t) are one arc: the same matrices, also far outside [0, 1]."""
    r0, r1 = random_rotations(200, seed=120), random_rotations(200, seed=121)
    q0, q1 = scipy_quat_wxyz(r0), scipy_quat_wxyz(r1)
    for t in (-3.0, 0.25, 0.5, 0.9, 40.0):
        np.testing.assert_allclose(
            rot.slerp(r0.as_matrix(), r1.as_matrix(), t),
            rot.quat_to_matrix(rot.quat_slerp(q0, q1, t)),
            rtol=0,
            atol=1e-12,
        )


def test_matrix_slerp_the_long_way_round_turns_by_two_pi_minus_the_angle():
    r0 = random_rotations(50, seed=122)
    r1 = r0 * Rotation.from_rotvec(0.8 * random_unit_vectors(50, np.random.default_rng(123)))
    R0, R1 = r0.as_matrix(), r1.as_matrix()
    path = rot.slerp(R0[:, None], R1[:, None], STEPS, shortest=False)  # (50, 11, 3, 3)
    np.testing.assert_allclose(path[:, 0], R0, rtol=0, atol=1e-12)
    np.testing.assert_allclose(path[:, -1], R1, rtol=0, atol=1e-12)
    steps = relative_angle(path[:, :-1], path[:, 1:])
    np.testing.assert_allclose(steps, (2 * PI - 0.8) / 10, rtol=0, atol=1e-9)  # evenly, 2 pi - 0.8 in all
    axis = rot.SlerpPath(R0, R1).axis
    long_way = R0 @ rot.axis_angle_to_matrix(axis, -(2 * PI - 0.8) * 0.3)  # about the same axis, the other way
    np.testing.assert_allclose(rot.slerp(R0, R1, 0.3, shortest=False), long_way, rtol=0, atol=1e-12)
    # equal ends: the long way is a full turn, about x
    R = R0[0]
    np.testing.assert_allclose(rot.slerp(R, R, 0.25, shortest=False), R @ rot.rot_x(PI / 2), rtol=0, atol=1e-12)


def test_a_slerp_path_is_slerp_and_its_axis_is_the_turn_slerp_makes_also_at_a_half_turn():
    r0 = random_rotations(50, seed=124)
    half = np.diag([1.0, -1.0, -1.0])  # exactly pi about x: the direction comes from the quaternions' signs
    for R0, R1 in (
        (r0.as_matrix(), random_rotations(50, seed=125).as_matrix()),
        (r0.as_matrix(), r0.as_matrix() @ half),
    ):
        path = rot.SlerpPath(R0, R1)
        axis, angle = path.axis, path.angle
        np.testing.assert_array_equal(path(STEPS[:, None]), rot.slerp(R0, R1, STEPS[:, None]))
        np.testing.assert_allclose(np.linalg.norm(axis, axis=-1), 1.0, rtol=0, atol=1e-15)
        np.testing.assert_allclose(R0 @ rot.axis_angle_to_matrix(axis, angle), R1, rtol=0, atol=1e-12)
        np.testing.assert_allclose(angle, rot.geodesic_angle(R0, R1), rtol=0, atol=1e-12)
        for t in (0.1, 0.5):  # right-handed about +axis, the way slerp turns
            np.testing.assert_allclose(
                rot.slerp(R0, R1, t), R0 @ rot.axis_angle_to_matrix(axis, t * angle), rtol=0, atol=1e-12
            )
    path = rot.SlerpPath(np.eye(3), np.eye(3), shortest=False)
    axis, angle = path.axis, path.angle
    np.testing.assert_array_equal(axis, [1.0, 0.0, 0.0])
    assert angle == 0.0
    np.testing.assert_allclose(path(0.25), rot.rot_x(PI / 2), rtol=0, atol=1e-15)  # the long way: a full turn about x


def test_a_slerp_path_refuses_bad_input_as_slerp_does():
    with pytest.raises(ValueError, match="R0 is not a rotation matrix"):
        rot.SlerpPath(2 * np.eye(3), np.eye(3))
    with pytest.raises(ValueError, match="R1 must have shape"):
        rot.SlerpPath(np.eye(3), np.eye(4))
    path = rot.SlerpPath(np.eye(3), rot.rot_x(2.0))
    with pytest.raises(ValueError, match="NaN or infinity"):
        path([0.5, np.nan])
    with pytest.raises(ValueError, match="overflow"):
        path(1.7e308)  # t theta = 3.4e308: no double
    with pytest.raises(TypeError):
        path("half")
    quarter = rot.SlerpPath(np.eye(3), [[1, 0, 0], [0, 0, -1], [0, 1, 0]])  # exact: its angle is float pi/2
    np.testing.assert_allclose(quarter(1e300), rot.rot_x(1e300 * (PI / 2)), rtol=0, atol=1e-15)
