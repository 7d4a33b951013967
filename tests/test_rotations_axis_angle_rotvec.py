"""Axis-angle (Rodrigues) and rotation vectors (exp / log), checked against scipy.

The hard cases are angle 0, where the axis is undefined (the module returns (1, 0, 0)),
and angle pi, where the axis is defined only up to sign (the module makes the
largest-magnitude component positive).
"""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rotation_helpers import (
    PI,
    assert_rotation_matrices,
    canonical_axis_sign,
    half_turn,
    normalize,
    random_rotations,
    random_unit_vectors,
)
from viewer import rotations as rot

COORDINATE_HALF_TURNS = [
    (np.diag([1.0, -1.0, -1.0]), [1.0, 0.0, 0.0]),
    (np.diag([-1.0, 1.0, -1.0]), [0.0, 1.0, 0.0]),
    (np.diag([-1.0, -1.0, 1.0]), [0.0, 0.0, 1.0]),
]

# Half-turns about axes whose largest component is negative, with the axis the module must return.
TIE_BREAK_CASES = [
    ([2.0, -3.0, 6.0], [2.0, -3.0, 6.0]),
    ([-2.0, 3.0, -6.0], [2.0, -3.0, 6.0]),
    ([2.0, -6.0, 3.0], [-2.0, 6.0, -3.0]),
    ([-6.0, 2.0, 3.0], [6.0, -2.0, -3.0]),
]


# ---------------------------------------------------------------------------
# axis_angle_to_matrix
# ---------------------------------------------------------------------------


def test_axis_angle_to_matrix_matches_scipy():
    rng = np.random.default_rng(20)
    unit_axes = random_unit_vectors(1000, rng)
    axes = unit_axes * rng.uniform(0.01, 100, size=(1000, 1))  # not normalised: the module must normalise
    angles = rng.uniform(-2 * PI, 2 * PI, size=1000)
    expected = Rotation.from_rotvec(unit_axes * angles[:, None]).as_matrix()
    np.testing.assert_allclose(rot.axis_angle_to_matrix(axes, angles), expected, rtol=0, atol=1e-12)


def test_axis_angle_quarter_turn_about_z():
    R = rot.axis_angle_to_matrix([0.0, 0.0, 5.0], PI / 2)  # axis length 5 is normalised away
    np.testing.assert_allclose(R @ [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(R, rot.rot_z(PI / 2), rtol=0, atol=1e-15)


def test_zero_axis_with_zero_angle_is_the_identity():
    np.testing.assert_allclose(rot.axis_angle_to_matrix([0.0, 0.0, 0.0], 0.0), np.eye(3), rtol=0, atol=0)
    batch = rot.axis_angle_to_matrix(np.zeros((4, 3)), np.zeros(4))
    np.testing.assert_allclose(batch, np.broadcast_to(np.eye(3), (4, 3, 3)), rtol=0, atol=0)


def test_one_axis_many_angles_broadcasts():
    angles = np.array([0.0, 0.5, 1.0, 2.0])
    R = rot.axis_angle_to_matrix([0.0, 0.0, 1.0], angles)
    assert R.shape == (4, 3, 3)
    np.testing.assert_allclose(R, rot.rot_z(angles), rtol=0, atol=1e-15)


# ---------------------------------------------------------------------------
# matrix_to_axis_angle
# ---------------------------------------------------------------------------


def test_matrix_to_axis_angle_matches_scipy():
    r = random_rotations(1000, seed=21)
    axis, angle = rot.matrix_to_axis_angle(r.as_matrix())
    assert axis.shape == (1000, 3) and angle.shape == (1000,)
    np.testing.assert_allclose(np.linalg.norm(axis, axis=-1), 1.0, rtol=0, atol=1e-12)
    assert np.all((angle >= 0) & (angle <= PI))
    np.testing.assert_allclose(angle, r.magnitude(), rtol=0, atol=1e-9)
    np.testing.assert_allclose(axis * angle[:, None], r.as_rotvec(), rtol=0, atol=1e-9)


def test_identity_gives_axis_x_and_angle_zero():
    axis, angle = rot.matrix_to_axis_angle(np.eye(3))
    np.testing.assert_allclose(axis, [1.0, 0.0, 0.0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(angle, 0.0, rtol=0, atol=1e-15)
    axes, angles = rot.matrix_to_axis_angle(np.broadcast_to(np.eye(3), (4, 3, 3)))
    np.testing.assert_allclose(axes, np.tile([1.0, 0.0, 0.0], (4, 1)), rtol=0, atol=1e-15)
    np.testing.assert_allclose(angles, 0.0, rtol=0, atol=1e-15)


@pytest.mark.parametrize("magnitude", [1e-12, 1e-9, 1e-6])
def test_tiny_angles(magnitude):
    """The axis of a tiny rotation is poorly determined, but axis * angle must be accurate and finite."""
    v = magnitude * random_unit_vectors(20, np.random.default_rng(22))
    axis, angle = rot.matrix_to_axis_angle(Rotation.from_rotvec(v).as_matrix())
    assert np.all(np.isfinite(axis)) and np.all(np.isfinite(angle))
    np.testing.assert_allclose(np.linalg.norm(axis, axis=-1), 1.0, rtol=0, atol=1e-12)
    np.testing.assert_allclose(axis * angle[:, None], v, rtol=0, atol=1e-12)


@pytest.mark.parametrize("R, expected_axis", COORDINATE_HALF_TURNS)
def test_half_turn_about_a_coordinate_axis(R, expected_axis):
    axis, angle = rot.matrix_to_axis_angle(R)
    np.testing.assert_allclose(axis, expected_axis, rtol=0, atol=1e-12)
    np.testing.assert_allclose(angle, PI, rtol=0, atol=1e-12)


@pytest.mark.parametrize("axis_in, expected", TIE_BREAK_CASES)
def test_half_turn_axis_sign_tie_break(axis_in, expected):
    axis, angle = rot.matrix_to_axis_angle(half_turn(axis_in))
    np.testing.assert_allclose(axis, normalize(expected), rtol=0, atol=1e-12)
    np.testing.assert_allclose(angle, PI, rtol=0, atol=1e-9)


def test_half_turns_about_random_axes_use_the_tie_break():
    u = random_unit_vectors(200, np.random.default_rng(23))
    axis, angle = rot.matrix_to_axis_angle(half_turn(u))
    np.testing.assert_allclose(axis, canonical_axis_sign(u), rtol=0, atol=1e-12)
    np.testing.assert_allclose(angle, PI, rtol=0, atol=1e-9)


def test_rotations_by_float_pi_from_scipy():
    """scipy's matrix for angle pi is a half-turn only up to rounding, so the axis sign is free here."""
    u = random_unit_vectors(200, np.random.default_rng(24))
    R = Rotation.from_rotvec(PI * u).as_matrix()
    axis, angle = rot.matrix_to_axis_angle(R)
    np.testing.assert_allclose(angle, PI, rtol=0, atol=1e-9)
    sign = np.sign(np.sum(axis * u, axis=-1, keepdims=True))
    np.testing.assert_allclose(axis, sign * u, rtol=0, atol=1e-9)


@pytest.mark.parametrize("delta", [1e-12, 1e-9, 1e-6])
def test_angles_just_below_pi(delta):
    """Just below pi the axis sign is determined again: it must be the one we built the matrix with."""
    u = np.concatenate([np.eye(3), -np.eye(3), random_unit_vectors(100, np.random.default_rng(25))])
    R = Rotation.from_rotvec((PI - delta) * u).as_matrix()
    axis, angle = rot.matrix_to_axis_angle(R)
    np.testing.assert_allclose(angle, PI - delta, rtol=0, atol=1e-9)
    np.testing.assert_allclose(axis, u, rtol=0, atol=1e-9)


def test_axis_angle_round_trip_on_random_and_hard_matrices():
    rng = np.random.default_rng(26)
    R = np.concatenate(
        [
            random_rotations(300, seed=27).as_matrix(),
            half_turn(rng.normal(size=(20, 3))),
            np.array([m for m, _ in COORDINATE_HALF_TURNS]),
            np.eye(3)[None],
            Rotation.from_rotvec((PI - 1e-12) * random_unit_vectors(20, rng)).as_matrix(),
        ]
    )
    axis, angle = rot.matrix_to_axis_angle(R)
    np.testing.assert_allclose(rot.axis_angle_to_matrix(axis, angle), R, rtol=0, atol=1e-9)


# ---------------------------------------------------------------------------
# rotvec_to_matrix (exp) and matrix_to_rotvec (log)
# ---------------------------------------------------------------------------


def test_rotvec_to_matrix_matches_scipy():
    rng = np.random.default_rng(30)
    v = random_unit_vectors(1000, rng) * rng.uniform(0, 3 * PI, size=(1000, 1))
    np.testing.assert_allclose(rot.rotvec_to_matrix(v), Rotation.from_rotvec(v).as_matrix(), rtol=0, atol=1e-12)


def test_matrix_to_rotvec_matches_scipy():
    r = random_rotations(1000, seed=31)
    np.testing.assert_allclose(rot.matrix_to_rotvec(r.as_matrix()), r.as_rotvec(), rtol=0, atol=1e-9)


@pytest.mark.parametrize("magnitude", [0.0, 1e-300, 1e-20, 1e-9])
def test_zero_and_tiny_rotation_vectors(magnitude):
    """exp and log at and near the identity: no 0/0, no NaN."""
    directions = np.concatenate([np.eye(3), -np.eye(3), random_unit_vectors(10, np.random.default_rng(32))])
    v = magnitude * directions
    R = rot.rotvec_to_matrix(v)
    assert np.all(np.isfinite(R))
    np.testing.assert_allclose(R, Rotation.from_rotvec(v).as_matrix(), rtol=0, atol=1e-15)
    assert_rotation_matrices(R, atol=1e-14)
    back = rot.matrix_to_rotvec(R)
    assert np.all(np.isfinite(back))
    np.testing.assert_allclose(back, v, rtol=0, atol=1e-12)


def test_log_of_identity_is_zero():
    np.testing.assert_allclose(rot.matrix_to_rotvec(np.eye(3)), [0.0, 0.0, 0.0], rtol=0, atol=1e-15)


@pytest.mark.parametrize("R, expected_axis", COORDINATE_HALF_TURNS)
def test_rotvec_of_coordinate_half_turns(R, expected_axis):
    np.testing.assert_allclose(rot.matrix_to_rotvec(R), PI * np.array(expected_axis), rtol=0, atol=1e-12)
    np.testing.assert_allclose(rot.rotvec_to_matrix(PI * np.array(expected_axis)), R, rtol=0, atol=1e-15)


@pytest.mark.parametrize("axis_in, expected", TIE_BREAK_CASES)
def test_rotvec_at_pi_uses_the_axis_tie_break(axis_in, expected):
    np.testing.assert_allclose(rot.matrix_to_rotvec(half_turn(axis_in)), PI * normalize(expected), rtol=0, atol=1e-9)


def test_rotvec_at_pi_about_random_axes():
    u = random_unit_vectors(200, np.random.default_rng(33))
    np.testing.assert_allclose(rot.matrix_to_rotvec(half_turn(u)), PI * canonical_axis_sign(u), rtol=0, atol=1e-9)
    # exp at exactly pi gives the half-turn 2 u u^T - I, whichever sign of u is used.
    np.testing.assert_allclose(rot.rotvec_to_matrix(PI * u), half_turn(u), rtol=0, atol=1e-12)
    np.testing.assert_allclose(rot.rotvec_to_matrix(-PI * u), half_turn(u), rtol=0, atol=1e-12)


@pytest.mark.parametrize("delta", [1e-12, 1e-9, 1e-6])
def test_rotvec_just_below_pi(delta):
    u = np.concatenate([np.eye(3), -np.eye(3), random_unit_vectors(100, np.random.default_rng(34))])
    v = (PI - delta) * u
    R = Rotation.from_rotvec(v).as_matrix()
    np.testing.assert_allclose(rot.rotvec_to_matrix(v), R, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rot.matrix_to_rotvec(R), v, rtol=0, atol=1e-9)
    np.testing.assert_allclose(rot.matrix_to_rotvec(R), Rotation.from_matrix(R).as_rotvec(), rtol=0, atol=1e-9)


def test_rotvec_longer_than_pi_is_logged_back_into_the_ball():
    """log returns the equivalent rotation vector of length <= pi."""
    rng = np.random.default_rng(35)
    v = random_unit_vectors(300, rng) * rng.uniform(PI + 1e-3, 3 * PI, size=(300, 1))
    R = rot.rotvec_to_matrix(v)
    back = rot.matrix_to_rotvec(R)
    assert np.all(np.linalg.norm(back, axis=-1) <= PI + 1e-12)
    np.testing.assert_allclose(Rotation.from_rotvec(back).as_matrix(), R, rtol=0, atol=1e-9)
