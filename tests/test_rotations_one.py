"""The one-rotation paths give the batch kernels' numbers.

A public function given ONE rotation (a (3, 3) matrix, a (4,) quaternion, a
(3,) Euler triple) runs a Python-float copy of its batch formula (the
``_..._of_one`` functions), because numpy's cost per call on one rotation is
most of a frame's work.  Here each is held to the batch kernel itself, run on
the same rotations as one batch (shape (n, 3, 3) ...): at most one unit in
the last place apart (on this project's machines: the same bits), on many
random rotations and on the hard cases: the identity, half-turns about the
axes and the diagonals, Euler angles at and next to gimbal lock, tiny angles,
and -0.0.  The tests also check that the one-rotation path was taken (its
function returns a result, not None) where it should be, so they cannot pass
by both sides being the batch code.
"""

import numpy as np
import pytest

from viewer import rotations as rot
from viewer.rotations.axis_angle import _matrix_to_axis_angle_of_one
from viewer.rotations.euler import _matrix_to_euler_of_one
from viewer.rotations.matrices import _geodesic_angle_of_one
from viewer.rotations.quaternions import _quat_matrix_of_one, _quat_to_axis_angle_of_one, _rotation_quat_of_one

RNG = np.random.default_rng(27)
ORDERS = rot.EULER_ORDERS


def _random_quaternions(n):
    q = RNG.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def _hard_matrices():
    """The identity (also with -0.0 entries), half-turns about axes and diagonals, tiny and near-pi angles."""
    mats = [np.eye(3), np.array([[1.0, -0.0, 0.0], [-0.0, 1.0, -0.0], [0.0, -0.0, 1.0]])]
    mats += [np.diag(d) for d in ([1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0])]
    axes = [[1, 1, 0], [1, 0, 1], [0, 1, 1], [1, 1, 1], [-1, 1, 1], [1, -1, 1], [1, 1, -1], [1, 2, 3], [0, 0, 1]]
    for axis in axes:
        for angle in (np.pi, np.pi - 1e-9, np.pi / 2, 1e-8, 1e-12, 1e-160, 2e-252, -0.0, 3.0):
            mats.append(rot.axis_angle_to_matrix(np.array(axis, float)[None], np.array([angle]))[0])
    for order in ORDERS:  # at and next to gimbal lock, both conventions
        lock = np.pi / 2 if order[0] != order[2] else 0.0
        for b in (lock, lock + 1e-9, lock - 1e-13, -lock, np.pi - 1e-10 if order[0] == order[2] else -lock):
            for intrinsic in (True, False):
                mats.append(rot.euler_to_matrix(np.array([[0.7, b, -0.4]]), order, intrinsic=intrinsic)[0])
    return mats


MATRICES = _hard_matrices() + list(rot.quat_to_matrix(_random_quaternions(300)))
STACK = np.stack(MATRICES)


def assert_same(one, batch):
    """The same shape and dtype, and at most 1 ulp apart (also where the numbers are 0 or -0.0)."""
    one, batch = np.asarray(one), np.asarray(batch)
    assert one.shape == batch.shape and one.dtype == batch.dtype == np.float64
    np.testing.assert_array_max_ulp(one, batch, maxulp=1)


def test_check_rotation_matrix_of_one_matches_and_still_refuses():
    for R in MATRICES:
        assert rot.check_rotation_matrix(R) is R  # a checked C-contiguous float64 array comes back as it is
    with pytest.raises(ValueError, match="not a rotation matrix"):
        rot.check_rotation_matrix(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="not a rotation matrix"):
        rot.check_rotation_matrix(2.0 * np.eye(3))


def test_matrix_to_quat_of_one_matches_the_batch_kernel():
    assert all(_rotation_quat_of_one(R.tolist()) is not None for R in MATRICES)
    assert_same([rot.matrix_to_quat(R) for R in MATRICES], rot.matrix_to_quat(STACK))


def test_matrix_to_axis_angle_of_one_matches_the_batch_kernel():
    taken = sum(_matrix_to_axis_angle_of_one(R.tolist()) is not None for R in MATRICES)
    ones = [rot.matrix_to_axis_angle(R) for R in MATRICES]
    u, theta = rot.matrix_to_axis_angle(STACK)
    assert_same([one[0] for one in ones], u)
    assert_same([one[1] for one in ones], theta)
    assert all(type(one[1]) is np.float64 for one in ones)
    assert_same([rot.matrix_to_rotvec(R) for R in MATRICES], rot.matrix_to_rotvec(STACK))
    assert taken >= len(MATRICES) - 20  # only the 1e-160 and 2e-252 turns (norms numpy rescales) go the batch way


@pytest.mark.parametrize("order", ORDERS)
def test_matrix_to_euler_of_one_matches_the_batch_kernel(order):
    assert all(_matrix_to_euler_of_one(R.tolist(), order) is not None for R in MATRICES)
    for intrinsic in (True, False):
        assert_same(
            [rot.matrix_to_euler(R, order, intrinsic=intrinsic) for R in MATRICES],
            rot.matrix_to_euler(STACK, order, intrinsic=intrinsic),
        )


@pytest.mark.parametrize("order", ORDERS)
def test_euler_to_matrix_of_one_matches_the_batch_kernel(order):
    lock = np.pi / 2 if order[0] != order[2] else 0.0
    angles = list(RNG.uniform(-4.0, 4.0, size=(60, 3)))
    angles += [
        np.array(a) for a in ([0.0, 0.0, 0.0], [-0.0, -0.0, -0.0], [np.pi, lock, -np.pi], [0.3, lock + 1e-9, 1.2])
    ]
    angles += [np.array([1e3, -2e-12, 1e-300]), np.array([0.5, -lock, 2.0])]
    for intrinsic in (True, False):
        assert_same(
            [rot.euler_to_matrix(a, order, intrinsic=intrinsic) for a in angles],
            rot.euler_to_matrix(np.stack(angles), order, intrinsic=intrinsic),
        )


def _hard_quaternions():
    qs = [[1.0, 0.0, 0.0, 0.0], [-1.0, -0.0, 0.0, -0.0], [0.0, 1.0, 0.0, 0.0], [0.0, -1.0, 1.0, 0.0]]
    qs += [[-0.0, 0.0, -1.0, 1.0], [0.0, -0.5, 0.5, -0.5], [1e-16, 0.0, -1.0, 0.0], [-0.5, 0.5, 0.5, 0.5]]
    qs += [[1.0, 1e-12, 0.0, 0.0], [1.0, 1e-170, 0.0, 0.0], [3.0, 4.0, 0.0, 12.0], [1e-200, 1e-200, 0.0, 0.0]]
    qs += [[2.0, -1.0, 0.5, 0.25], [1e200, 1.0, 0.0, 0.0]]
    scale = RNG.uniform(0.3, 3.0, size=(300, 1))
    return [np.array(q) for q in qs] + list(_random_quaternions(300) * scale)


QUATERNIONS = _hard_quaternions()


def test_quat_to_matrix_of_one_matches_the_batch_kernel():
    taken = sum(_quat_matrix_of_one(*q.tolist()) is not None for q in QUATERNIONS)
    assert_same([rot.quat_to_matrix(q) for q in QUATERNIONS], rot.quat_to_matrix(np.stack(QUATERNIONS)))
    assert taken >= len(QUATERNIONS) - 3  # 1e-200 and 1e200 components (numpy rescales) go the batch way


def test_quat_to_axis_angle_of_one_matches_the_batch_kernel():
    taken = sum(_quat_to_axis_angle_of_one(*q.tolist()) is not None for q in QUATERNIONS)
    ones = [rot.quat_to_axis_angle(q) for q in QUATERNIONS]
    u, theta = rot.quat_to_axis_angle(np.stack(QUATERNIONS))
    assert_same([one[0] for one in ones], u)
    assert_same([one[1] for one in ones], theta)
    assert taken >= len(QUATERNIONS) - 4
    with pytest.raises(ValueError, match="zero quaternion"):
        rot.quat_to_axis_angle([0.0, 0.0, 0.0, 0.0])


def test_geodesic_angle_of_one_matches_the_batch_kernel():
    pairs = [(a, b) for a, c in zip(MATRICES, MATRICES[::-1]) for b in (c, a, a.T)]
    taken = sum(_geodesic_angle_of_one(a, b) is not None for a, b in pairs)
    assert_same(
        [rot.geodesic_angle(a, b) for a, b in pairs],
        rot.geodesic_angle(np.stack([a for a, _ in pairs]), np.stack([b for _, b in pairs])),
    )
    assert (
        taken >= len(pairs) - 60
    )  # only R0 against R0^T of a 1e-160 or 2e-252 turn (a norm numpy rescales) goes the batch way


ANGLES = np.concatenate([RNG.uniform(-7.0, 7.0, 200), [0.0, -0.0, np.pi, -np.pi, np.pi / 2, 1e-300, 1e-9, 1e3, 1e20]])


@pytest.mark.parametrize("axis", "XYZ")
def test_elementary_rotation_of_one_angle_matches_the_batch(axis):
    assert_same([rot.rot_about(axis, a) for a in ANGLES], rot.rot_about(axis, ANGLES))
    assert_same([rot.rot_about(axis, float(a)) for a in ANGLES], rot.rot_about(axis, ANGLES))


@pytest.mark.parametrize("order", ("ZYX", "ZXZ"))
def test_is_gimbal_locked_of_one_triple_matches_the_batch(order):
    lock = np.pi / 2 if order[0] != order[2] else 0.0
    middle = np.concatenate(
        [lock + np.array([0.0, 1e-7, -1e-7, 1e-5, -1e-5, 2e-6]), -lock + np.array([0.0, 1e-6]), ANGLES]
    )
    triples = np.stack([np.full_like(middle, 0.3), middle, np.full_like(middle, -1.1)], axis=-1)
    batch = rot.is_gimbal_locked(triples, order)
    ones = [rot.is_gimbal_locked(t, order) for t in triples]
    assert all(type(one) is np.bool_ for one in ones)
    np.testing.assert_array_equal(ones, batch)
    assert batch[:3].all() and not batch[3:5].any()  # the tolerance 1e-6 decides, as documented
