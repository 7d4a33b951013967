"""Quaternions (w, x, y, z), checked against scipy (which stores (x, y, z, w)).

q and -q are the same rotation. matrix_to_quat picks w >= 0; when w is exactly
0 (a half-turn) it makes the largest-magnitude component of (x, y, z) positive.
"""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rotation_helpers import (
    PI,
    assert_quats_equal_up_to_sign,
    assert_rotation_matrices,
    assert_unit_quaternions,
    canonical_axis_sign,
    elementary,
    half_turn,
    normalize,
    random_rotations,
    random_unit_vectors,
    scipy_from_wxyz,
    scipy_quat_wxyz,
)
from viewer import rotations as rot

ONE = np.array([1.0, 0.0, 0.0, 0.0])
I = np.array([0.0, 1.0, 0.0, 0.0])  # noqa: E741 (the quaternion i, the lecture's name)
J = np.array([0.0, 0.0, 1.0, 0.0])
K = np.array([0.0, 0.0, 0.0, 1.0])


def random_unit_quats(n, seed):
    return scipy_quat_wxyz(random_rotations(n, seed))


def random_scaled_quats(n, seed):
    """Random non-unit quaternions of both signs."""
    rng = np.random.default_rng(seed)
    q = random_unit_quats(n, seed)
    return q * rng.uniform(1e-3, 1e3, size=(n, 1)) * rng.choice([-1.0, 1.0], size=(n, 1))


# ---------------------------------------------------------------------------
# (w, x, y, z) <-> (x, y, z, w)
# ---------------------------------------------------------------------------


def test_xyzw_converters():
    np.testing.assert_array_equal(rot.quat_to_xyzw([1.0, 2.0, 3.0, 4.0]), [2.0, 3.0, 4.0, 1.0])
    np.testing.assert_array_equal(rot.quat_from_xyzw([2.0, 3.0, 4.0, 1.0]), [1.0, 2.0, 3.0, 4.0])
    q = np.random.default_rng(40).normal(size=(2, 5, 4))
    np.testing.assert_array_equal(rot.quat_from_xyzw(rot.quat_to_xyzw(q)), q)
    np.testing.assert_array_equal(rot.quat_to_xyzw(q), np.roll(q, -1, axis=-1))


# ---------------------------------------------------------------------------
# quat_to_matrix / matrix_to_quat
# ---------------------------------------------------------------------------


def test_quat_to_matrix_matches_scipy_for_non_unit_quaternions():
    q = random_scaled_quats(1000, seed=41)
    np.testing.assert_allclose(rot.quat_to_matrix(q), scipy_from_wxyz(q).as_matrix(), rtol=0, atol=1e-12)


def test_quat_to_matrix_known_values():
    np.testing.assert_allclose(rot.quat_to_matrix(ONE), np.eye(3), rtol=0, atol=0)
    np.testing.assert_allclose(rot.quat_to_matrix(I), np.diag([1.0, -1.0, -1.0]), rtol=0, atol=0)
    np.testing.assert_allclose(rot.quat_to_matrix(J), np.diag([-1.0, 1.0, -1.0]), rtol=0, atol=0)
    np.testing.assert_allclose(rot.quat_to_matrix(K), np.diag([-1.0, -1.0, 1.0]), rtol=0, atol=0)
    theta = 0.7
    q = [np.cos(theta / 2), 0.0, 0.0, np.sin(theta / 2)]
    np.testing.assert_allclose(rot.quat_to_matrix(q), elementary("Z", theta), rtol=0, atol=1e-15)


def test_q_and_minus_q_give_the_same_matrix():
    q = random_scaled_quats(100, seed=42)
    np.testing.assert_allclose(rot.quat_to_matrix(-q), rot.quat_to_matrix(q), rtol=0, atol=1e-15)


def test_tiny_quaternion_is_not_zero():
    """1e-200 * (1, 2, 3, 4) has a squared norm that underflows to 0, but it is a valid quaternion."""
    tiny = 1e-200 * np.array([1.0, 2.0, 3.0, 4.0])
    expected = scipy_from_wxyz([1.0, 2.0, 3.0, 4.0]).as_matrix()
    np.testing.assert_allclose(rot.quat_to_matrix(tiny), expected, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rot.quat_normalize(tiny), normalize([1.0, 2.0, 3.0, 4.0]), rtol=0, atol=1e-12)
    np.testing.assert_allclose(rot.quat_rotate(tiny, [1.0, 0.0, 0.0]), expected[:, 0], rtol=0, atol=1e-12)


def test_matrix_to_quat_matches_scipy():
    r = random_rotations(1000, seed=43)
    q = rot.matrix_to_quat(r.as_matrix())
    assert_unit_quaternions(q)
    assert np.all(q[:, 0] >= 0), "matrix_to_quat must return w >= 0"
    assert_quats_equal_up_to_sign(q, scipy_quat_wxyz(r), atol=1e-12)


@pytest.mark.parametrize(
    "R, expected",
    [
        (np.eye(3), ONE),
        (np.diag([1.0, -1.0, -1.0]), I),
        (np.diag([-1.0, 1.0, -1.0]), J),
        (np.diag([-1.0, -1.0, 1.0]), K),
    ],
)
def test_matrix_to_quat_coordinate_half_turns(R, expected):
    np.testing.assert_allclose(rot.matrix_to_quat(R), expected, rtol=0, atol=1e-15)


@pytest.mark.parametrize("axis", [[2.0, -3.0, 6.0], [-2.0, 3.0, -6.0], [2.0, -6.0, 3.0], [-6.0, 2.0, 3.0]])
def test_matrix_to_quat_half_turn_sign_tie_break(axis):
    """w == 0, so the sign is fixed by the largest-magnitude component of (x, y, z), which must be positive."""
    q = rot.matrix_to_quat(half_turn(axis))
    np.testing.assert_allclose(q, np.concatenate([[0.0], canonical_axis_sign(normalize(axis))]), rtol=0, atol=1e-9)


def test_matrix_to_quat_half_turns_about_random_axes():
    u = random_unit_vectors(200, np.random.default_rng(44))
    q = rot.matrix_to_quat(half_turn(u))
    expected = np.concatenate([np.zeros((200, 1)), canonical_axis_sign(u)], axis=-1)
    np.testing.assert_allclose(q, expected, rtol=0, atol=1e-9)


def test_matrix_to_quat_near_half_turns():
    """Every branch of a robust conversion is used: half-turns about x, y, z and random axes, at and near pi."""
    rng = np.random.default_rng(45)
    u = np.concatenate([np.eye(3), -np.eye(3), random_unit_vectors(100, rng)])
    for angle in (PI, PI - 1e-12, PI - 1e-9, PI - 1e-6, PI - 0.1):
        r = Rotation.from_rotvec(angle * u)
        q = rot.matrix_to_quat(r.as_matrix())
        assert_unit_quaternions(q)
        assert np.all(q[:, 0] >= 0)
        assert_quats_equal_up_to_sign(q, scipy_quat_wxyz(r), atol=1e-12)


def test_matrix_to_quat_elementary_half_turns():
    for R, expected in [(rot.rot_x(PI), I), (rot.rot_y(PI), J), (rot.rot_z(PI), K)]:
        np.testing.assert_allclose(rot.matrix_to_quat(R), expected, rtol=0, atol=1e-12)


# ---------------------------------------------------------------------------
# quat_multiply, conjugate, inverse, normalize
# ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    "a, b, expected",
    [
        (I, J, K),
        (J, K, I),
        (K, I, J),  # ij = k, jk = i, ki = j
        (J, I, -K),
        (K, J, -I),
        (I, K, -J),  # and anticommutative
        (I, I, -ONE),
        (J, J, -ONE),
        (K, K, -ONE),  # i^2 = j^2 = k^2 = -1
        (ONE, np.array([1.0, 2.0, 3.0, 4.0]), np.array([1.0, 2.0, 3.0, 4.0])),
    ],
)
def test_hamilton_product_table(a, b, expected):
    np.testing.assert_array_equal(rot.quat_multiply(a, b), expected)


def test_quat_multiply_matches_scipy_composition():
    """scipy's r_a * r_b is the Hamilton product a b (sign included) and applies b first."""
    ra, rb = random_rotations(1000, seed=46), random_rotations(1000, seed=47)
    a, b = scipy_quat_wxyz(ra), scipy_quat_wxyz(rb)
    ab = rot.quat_multiply(a, b)
    np.testing.assert_allclose(ab, scipy_quat_wxyz(ra * rb), rtol=0, atol=1e-12)
    np.testing.assert_allclose(scipy_from_wxyz(ab).as_matrix(), ra.as_matrix() @ rb.as_matrix(), rtol=0, atol=1e-12)


def test_quat_multiply_is_not_commutative():
    a = rot.axis_angle_to_quat([1.0, 0.0, 0.0], PI / 2)
    b = rot.axis_angle_to_quat([0.0, 0.0, 1.0], PI / 2)
    assert np.max(np.abs(rot.quat_multiply(a, b) - rot.quat_multiply(b, a))) > 0.5


def test_quat_conjugate():
    np.testing.assert_array_equal(rot.quat_conjugate([1.0, 2.0, 3.0, 4.0]), [1.0, -2.0, -3.0, -4.0])
    q = random_unit_quats(50, seed=48)
    np.testing.assert_allclose(
        rot.quat_to_matrix(rot.quat_conjugate(q)),
        np.swapaxes(scipy_from_wxyz(q).as_matrix(), -1, -2),
        rtol=0,
        atol=1e-12,
    )


def test_quat_inverse():
    np.testing.assert_allclose(
        rot.quat_inverse([1.0, 2.0, 3.0, 4.0]), np.array([1.0, -2.0, -3.0, -4.0]) / 30, rtol=1e-15, atol=0
    )
    q = random_scaled_quats(500, seed=49)
    identity = np.broadcast_to(ONE, q.shape)
    np.testing.assert_allclose(rot.quat_multiply(q, rot.quat_inverse(q)), identity, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rot.quat_multiply(rot.quat_inverse(q), q), identity, rtol=0, atol=1e-12)
    unit = random_unit_quats(50, seed=50)
    np.testing.assert_allclose(rot.quat_inverse(unit), rot.quat_conjugate(unit), rtol=0, atol=1e-15)


def test_quat_normalize():
    q = random_scaled_quats(500, seed=51)
    n = rot.quat_normalize(q)
    assert_unit_quaternions(n)
    np.testing.assert_allclose(n * np.linalg.norm(q, axis=-1, keepdims=True), q, rtol=1e-12, atol=0)


# ---------------------------------------------------------------------------
# quat_rotate
# ---------------------------------------------------------------------------


def test_quat_rotate_matches_scipy_and_the_matrix():
    rng = np.random.default_rng(52)
    q = random_scaled_quats(1000, seed=53)  # not unit: quat_rotate normalises q
    v = rng.normal(size=(1000, 3)) * 10
    rotated = rot.quat_rotate(q, v)
    np.testing.assert_allclose(rotated, scipy_from_wxyz(q).apply(v), rtol=0, atol=1e-11)
    np.testing.assert_allclose(rotated, np.einsum("nij,nj->ni", rot.quat_to_matrix(q), v), rtol=0, atol=1e-11)


def test_quat_rotate_quarter_turn_about_z():
    q = [np.cos(PI / 4), 0.0, 0.0, np.sin(PI / 4)]
    np.testing.assert_allclose(rot.quat_rotate(q, [1.0, 0.0, 0.0]), [0.0, 1.0, 0.0], rtol=0, atol=1e-15)


def test_one_quaternion_rotates_many_vectors():
    q = np.array([1.0, 2.0, 3.0, 4.0])
    v = np.random.default_rng(54).normal(size=(7, 3))
    rotated = rot.quat_rotate(q, v)
    assert rotated.shape == (7, 3)
    np.testing.assert_allclose(rotated, scipy_from_wxyz(q).apply(v), rtol=0, atol=1e-12)


# ---------------------------------------------------------------------------
# axis_angle_to_quat / quat_to_axis_angle
# ---------------------------------------------------------------------------


def test_axis_angle_to_quat_is_the_half_angle_formula():
    """For angles in [-pi, pi], q = (cos(angle / 2), sin(angle / 2) * unit_axis), sign included."""
    rng = np.random.default_rng(55)
    unit = random_unit_vectors(500, rng)
    axes = unit * rng.uniform(0.01, 100, size=(500, 1))
    angles = rng.uniform(-PI, PI, size=500)
    expected = np.concatenate([np.cos(angles / 2)[:, None], np.sin(angles / 2)[:, None] * unit], axis=-1)
    np.testing.assert_allclose(rot.axis_angle_to_quat(axes, angles), expected, rtol=0, atol=1e-12)


def test_axis_angle_to_quat_matches_scipy_and_axis_angle_to_matrix():
    rng = np.random.default_rng(56)
    unit = random_unit_vectors(500, rng)
    angles = rng.uniform(-3 * PI, 3 * PI, size=500)
    q = rot.axis_angle_to_quat(unit * 3.0, angles)
    assert_unit_quaternions(q)
    assert_quats_equal_up_to_sign(q, scipy_quat_wxyz(Rotation.from_rotvec(unit * angles[:, None])), atol=1e-12)
    np.testing.assert_allclose(rot.quat_to_matrix(q), rot.axis_angle_to_matrix(unit, angles), rtol=0, atol=1e-12)


def test_quat_to_axis_angle_matches_scipy():
    q = random_scaled_quats(1000, seed=57)
    axis, angle = rot.quat_to_axis_angle(q)
    np.testing.assert_allclose(np.linalg.norm(axis, axis=-1), 1.0, rtol=0, atol=1e-12)
    assert np.all((angle >= 0) & (angle <= PI))
    np.testing.assert_allclose(axis * angle[:, None], scipy_from_wxyz(q).as_rotvec(), rtol=0, atol=1e-9)


def test_q_and_minus_q_give_the_same_axis_angle():
    q = random_scaled_quats(500, seed=58)
    axis, angle = rot.quat_to_axis_angle(q)
    axis_neg, angle_neg = rot.quat_to_axis_angle(-q)
    np.testing.assert_allclose(axis_neg, axis, rtol=0, atol=1e-12)
    np.testing.assert_allclose(angle_neg, angle, rtol=0, atol=1e-12)


@pytest.mark.parametrize("axis", [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [2.0, -3.0, 6.0], [2.0, -6.0, 3.0]])
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_quat_to_axis_angle_half_turn(axis, sign):
    q = sign * np.concatenate([[0.0], normalize(axis)])
    out_axis, out_angle = rot.quat_to_axis_angle(q)
    np.testing.assert_allclose(out_axis, canonical_axis_sign(normalize(axis)), rtol=0, atol=1e-12)
    np.testing.assert_allclose(out_angle, PI, rtol=0, atol=1e-12)


def test_quat_to_axis_angle_of_the_identity():
    for q in (ONE, -ONE, 5.0 * ONE):
        axis, angle = rot.quat_to_axis_angle(q)
        assert np.all(np.isfinite(axis))
        np.testing.assert_allclose(np.linalg.norm(axis), 1.0, rtol=0, atol=1e-12)
        np.testing.assert_allclose(angle, 0.0, rtol=0, atol=1e-15)


def test_quat_to_axis_angle_tiny_angle():
    axis, angle = rot.quat_to_axis_angle([1.0, 1e-20, 0.0, 0.0])
    np.testing.assert_allclose(axis, [1.0, 0.0, 0.0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(angle, 2e-20, rtol=0, atol=1e-15)


def test_matrix_and_quaternion_outputs_are_valid():
    q = random_scaled_quats(300, seed=59)
    assert_rotation_matrices(rot.quat_to_matrix(q), atol=1e-12)
    assert_unit_quaternions(rot.matrix_to_quat(rot.quat_to_matrix(q)))
    assert_unit_quaternions(rot.quat_normalize(q))


def test_the_sandwich_matrix_of_a_non_unit_quaternion_scales_by_its_squared_norm():
    """quat_sandwich_matrix(q) = |q|^2 quat_to_matrix(q): the rotation of q / |q| and a scale; a rotation only for unit q."""
    rng = np.random.default_rng(7)
    q = rng.normal(size=(50, 4)) * rng.uniform(0.1, 3.0, size=(50, 1))
    n2 = np.sum(q * q, axis=-1)
    M = rot.quat_sandwich_matrix(q)
    np.testing.assert_allclose(M, n2[:, None, None] * rot.quat_to_matrix(q), rtol=0, atol=1e-13)
    np.testing.assert_allclose(np.linalg.det(M), n2**3, rtol=1e-12)  # volume scales by |q|^6
    assert not rot.is_rotation_matrix(M).any()
    unit = q / np.sqrt(n2)[:, None]
    np.testing.assert_allclose(rot.quat_sandwich_matrix(unit), rot.quat_to_matrix(unit), rtol=0, atol=1e-15)
    with pytest.raises(TypeError):
        rot.quat_to_matrix(q, normalize=False)  # the old flag is gone: one function, one meaning
