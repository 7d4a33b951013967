"""is_rotation_matrix, orthonormalize and geodesic_angle."""

import warnings

import numpy as np
import pytest
import scipy.linalg
from scipy.spatial.transform import Rotation

from rotation_helpers import (
    PI,
    assert_rotation_matrices,
    elementary,
    random_rotations,
    random_unit_vectors,
    relative_angle,
)
from viewer import rotations as rot
from viewer.rotations.matrices import _defects

# ---------------------------------------------------------------------------
# is_rotation_matrix
# ---------------------------------------------------------------------------


def test_rotations_are_accepted():
    assert rot.is_rotation_matrix(np.eye(3))
    assert rot.is_rotation_matrix(np.eye(3, dtype=int))
    assert rot.is_rotation_matrix(np.diag([1.0, -1.0, -1.0]))
    result = rot.is_rotation_matrix(random_rotations(1000, seed=60).as_matrix())
    assert result.shape == (1000,)
    assert result.dtype == np.bool_
    assert result.all()


def test_single_matrix_gives_a_0d_bool():
    result = np.asarray(rot.is_rotation_matrix(np.eye(3)))
    assert result.shape == ()
    assert result.dtype == np.bool_


@pytest.mark.parametrize(
    "name, M",
    [
        ("reflection (det -1)", np.diag([1.0, 1.0, -1.0])),
        ("point reflection -I", -np.eye(3)),
        ("scaled identity", 2.0 * np.eye(3)),
        ("zero matrix", np.zeros((3, 3))),
        ("shear", np.array([[1.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])),
        ("lecture lerp midpoint", np.array([[1.0, 0.0, 0.0], [0.0, 0.5, -0.5], [0.0, 0.5, 0.5]])),
        ("rotation + 1e-3", elementary("Z", 0.3) + 1e-3),
    ],
)
def test_non_rotations_are_rejected(name, M):
    assert not rot.is_rotation_matrix(M), name


def test_atol():
    M = elementary("X", 1.0) + 1e-9
    assert rot.is_rotation_matrix(M)
    assert not rot.is_rotation_matrix(elementary("X", 1.0) + 1e-3)
    assert rot.is_rotation_matrix(elementary("X", 1.0) + 1e-3, atol=1e-2)
    assert not rot.is_rotation_matrix(M, atol=1e-12)


def test_mixed_batch():
    good = random_rotations(3, seed=61).as_matrix()
    batch = np.stack([good, np.stack([np.diag([1.0, 1.0, -1.0]), good[1], 3 * good[2]])])  # (2, 3, 3, 3)
    np.testing.assert_array_equal(rot.is_rotation_matrix(batch), [[True, True, True], [False, True, False]])


@pytest.mark.parametrize(
    "M",
    [
        1e300 * np.eye(3),
        1e-300 * np.eye(3),
        np.full((3, 3), 1e200),
        np.ones((3, 3)),
        np.arange(9.0).reshape(3, 3),
    ],
)
def test_never_raises_for_finite_input(M):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # overflow warnings are fine, exceptions are not
        assert not rot.is_rotation_matrix(M)


# ---------------------------------------------------------------------------
# orthonormalize
# ---------------------------------------------------------------------------


def test_orthonormalize_keeps_rotations():
    R = random_rotations(200, seed=62).as_matrix()
    np.testing.assert_allclose(rot.orthonormalize(R), R, rtol=0, atol=1e-12)


def test_orthonormalize_is_the_polar_factor():
    """For det > 0 the nearest rotation is the orthogonal factor U of the polar decomposition M = U P."""
    rng = np.random.default_rng(63)
    R = random_rotations(200, seed=64).as_matrix()
    M = R + 0.05 * rng.normal(size=R.shape)
    assert np.all(np.linalg.det(M) > 0)
    result = rot.orthonormalize(M)
    assert_rotation_matrices(result, atol=1e-12)
    expected = np.array([scipy.linalg.polar(m)[0] for m in M])
    np.testing.assert_allclose(result, expected, rtol=0, atol=1e-10)


def test_orthonormalize_fixes_a_negative_determinant():
    """diag(3, 2, -1) = U S V^T with singular values 3, 2, 1: flipping the smallest one gives the identity."""
    np.testing.assert_allclose(rot.orthonormalize(np.diag([3.0, 2.0, -1.0])), np.eye(3), rtol=0, atol=1e-12)


def test_orthonormalize_general_matrices():
    rng = np.random.default_rng(65)
    M = rng.normal(size=(300, 3, 3))
    assert (np.linalg.det(M) < 0).any() and (np.linalg.det(M) > 0).any()
    result = rot.orthonormalize(M)
    assert_rotation_matrices(result, atol=1e-12)
    # Reference: SVD polar factor with det fixed to +1, from scipy's SVD.
    for m, r in zip(M, result):
        U, _, Vt = scipy.linalg.svd(m)
        D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt))])
        np.testing.assert_allclose(r, U @ D @ Vt, rtol=0, atol=1e-10)
    # And it really is nearest: no random rotation is closer in the Frobenius norm.
    candidates = random_rotations(500, seed=66).as_matrix()
    for m, r in zip(M[:20], result[:20]):
        best = np.linalg.norm(r - m)
        assert np.all(np.linalg.norm(candidates - m, axis=(-2, -1)) >= best - 1e-12)


def test_orthonormalize_keeps_batch_shape():
    M = np.random.default_rng(67).normal(size=(2, 5, 3, 3))
    result = rot.orthonormalize(M)
    assert result.shape == (2, 5, 3, 3)
    np.testing.assert_allclose(result[1, 3], rot.orthonormalize(M[1, 3]), rtol=0, atol=1e-14)


# ---------------------------------------------------------------------------
# geodesic_angle
# ---------------------------------------------------------------------------


def test_geodesic_angle_matches_scipy():
    R0 = random_rotations(1000, seed=68).as_matrix()
    R1 = random_rotations(1000, seed=69).as_matrix()
    angle = rot.geodesic_angle(R0, R1)
    assert angle.shape == (1000,)
    assert np.all((angle >= 0) & (angle <= PI))
    np.testing.assert_allclose(angle, relative_angle(R0, R1), rtol=0, atol=1e-9)


@pytest.mark.parametrize("theta", [-3.0, -1.0, 1e-3, 0.5, 2.0, 3.1, PI])
def test_geodesic_angle_of_an_elementary_rotation(theta):
    np.testing.assert_allclose(rot.geodesic_angle(np.eye(3), elementary("Z", theta)), abs(theta), rtol=0, atol=1e-9)


def test_geodesic_angle_of_a_half_turn():
    np.testing.assert_allclose(rot.geodesic_angle(np.eye(3), np.diag([1.0, -1.0, -1.0])), PI, rtol=0, atol=1e-12)


def test_geodesic_angle_to_itself_is_zero():
    # 1e-7: an implementation via arccos(trace) is only accurate to ~sqrt(machine eps) here, and that is fine.
    R = random_rotations(100, seed=70).as_matrix()
    np.testing.assert_allclose(rot.geodesic_angle(R, R), 0.0, rtol=0, atol=1e-7)


def test_geodesic_angle_is_symmetric_and_bi_invariant():
    R0 = random_rotations(200, seed=71).as_matrix()
    R1 = random_rotations(200, seed=72).as_matrix()
    Q = random_rotations(200, seed=73).as_matrix()
    angle = rot.geodesic_angle(R0, R1)
    np.testing.assert_allclose(rot.geodesic_angle(R1, R0), angle, rtol=0, atol=1e-9)
    np.testing.assert_allclose(rot.geodesic_angle(Q @ R0, Q @ R1), angle, rtol=0, atol=1e-9)
    np.testing.assert_allclose(rot.geodesic_angle(R0 @ Q, R1 @ Q), angle, rtol=0, atol=1e-9)


def test_geodesic_angle_broadcasts():
    R1 = Rotation.from_rotvec(np.outer(np.linspace(0.1, 3.0, 5), [0.0, 1.0, 0.0])).as_matrix()
    angle = rot.geodesic_angle(np.eye(3), R1)
    assert angle.shape == (5,)
    np.testing.assert_allclose(angle, np.linspace(0.1, 3.0, 5), rtol=0, atol=1e-9)
    assert np.shape(rot.geodesic_angle(np.eye(3), np.eye(3))) == ()


def test_geodesic_angle_of_small_rotations():
    v = 1e-5 * random_unit_vectors(10, np.random.default_rng(74))
    angle = rot.geodesic_angle(np.eye(3), Rotation.from_rotvec(v).as_matrix())
    np.testing.assert_allclose(angle, 1e-5, rtol=0, atol=1e-7)


def test_one_matrix_is_checked_with_the_very_bits_of_a_batch():
    """check_rotation_matrix takes a Python-float path for a single matrix: same defects, same verdicts."""
    rng = np.random.default_rng(11)
    near = rot.quat_to_matrix(rng.normal(size=(300, 4)))
    at_the_edge = near + rng.choice([-1.0, 1.0], size=(300, 3, 3)) * rot.ROTATION_ATOL * rng.uniform(
        0.3, 0.7, (300, 1, 1)
    )
    wild = rng.normal(size=(300, 3, 3)) * 10.0 ** rng.uniform(-320, 308, size=(300, 1, 1))
    for M in np.concatenate([near, at_the_edge, wild, [np.full((3, 3), 1e200), np.diag([1e-320] * 3)]]):
        one, batch = _defects(M), _defects(M[None])
        np.testing.assert_array_equal(np.array(one), np.array([batch[0][0], batch[1][0]]))
        assert rot.is_rotation_matrix(M[None])[0] == _accepted(M)


def _accepted(M):
    try:
        rot.check_rotation_matrix(M)
        return True
    except ValueError:
        return False
