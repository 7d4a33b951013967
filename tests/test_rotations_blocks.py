"""Large batches: quat_to_matrix and rotvec_to_matrix work on blocks of rows.

A block with one awkward row (zero, subnormal, huge, or a product that underflows) is
recomputed on the careful path; the ordinary rows of that block must come out exactly
as they do alone, and NaN or infinity must be refused wherever in the batch it hides.
The oracles here are the module's own single-row results, scipy, and I + [v]x.
"""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rotation_helpers import scipy_from_wxyz
from viewer import rotations as rot
from viewer.rotations.core import _BLOCK

pytestmark = pytest.mark.filterwarnings("error")

BLOCK = _BLOCK  # rows per block; the batches below span four blocks
N = 3 * BLOCK + 7

AWKWARD_QUATS = [[0.0, 0.0, 0.0, 1e-320], [1e300, 1.0, 0.0, 0.0], [1.0, 1e-200, 0.0, 0.0], [5e-324, 5e-324, 0.0, 0.0]]
AWKWARD_ROTVECS = [[0.0, 0.0, 0.0], [1e-320, 0.0, 0.0], [1.0, 1e-200, 0.0], [1e200, 0.0, 0.0], [1e-310, 2e-310, 0.0]]


def batch_with(awkward, ordinary, at):
    x = ordinary.copy()
    x[at : at + len(awkward)] = awkward
    return x


def frozen(a):
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


@pytest.mark.parametrize("at", [0, BLOCK + 100, N - 4])
def test_quaternion_rows_of_a_batch_do_not_depend_on_their_neighbours(at):
    q = batch_with(AWKWARD_QUATS, np.random.default_rng(1).normal(size=(N, 4)), at)
    R = rot.quat_to_matrix(frozen(q))
    assert R.shape == (N, 3, 3) and R.flags.c_contiguous
    rows = list(range(at - 3, at + len(AWKWARD_QUATS) + 3)) + [1, BLOCK, N - 1]
    for i in sorted({i for i in rows if 0 <= i < N}):
        np.testing.assert_array_equal(R[i], rot.quat_to_matrix(q[i]), err_msg=f"row {i}")
    ordinary = np.ones(N, dtype=bool)
    ordinary[at : at + len(AWKWARD_QUATS)] = False
    np.testing.assert_allclose(R[ordinary], scipy_from_wxyz(q[ordinary]).as_matrix(), rtol=0, atol=1e-15)


@pytest.mark.parametrize("at", [0, BLOCK + 100, N - 5])
def test_rotation_vector_rows_of_a_batch_do_not_depend_on_their_neighbours(at):
    rng = np.random.default_rng(2)
    u = rng.normal(size=(N, 3))
    v = u / np.linalg.norm(u, axis=1)[:, None] * rng.uniform(0, np.pi, N)[:, None]  # |v| <= pi: never reduced
    v = batch_with(AWKWARD_ROTVECS, v, at)
    R = rot.rotvec_to_matrix(frozen(v))
    rows = list(range(at - 3, at + len(AWKWARD_ROTVECS) + 3)) + [1, BLOCK, N - 1]
    for i in sorted({i for i in rows if 0 <= i < N}):
        np.testing.assert_array_equal(R[i], rot.rotvec_to_matrix(v[i]), err_msg=f"row {i}")
    ordinary = np.ones(N, dtype=bool)
    ordinary[at : at + len(AWKWARD_ROTVECS)] = False
    np.testing.assert_allclose(R[ordinary], Rotation.from_rotvec(v[ordinary]).as_matrix(), rtol=0, atol=1e-14)


@pytest.mark.parametrize("function, width, name", [(rot.quat_to_matrix, 4, "q"), (rot.rotvec_to_matrix, 3, "rotvec")])
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("with_awkward_row", [False, True])
def test_non_finite_numbers_anywhere_in_a_batch_are_refused(function, width, name, bad, with_awkward_row):
    x = np.random.default_rng(3).normal(size=(N, width))
    for at in (0, BLOCK + 1, N - 1):
        y = x.copy()
        if with_awkward_row:  # the same block then takes the careful path
            y[at - 1 if at else 1] = 1e300
        y[at, width - 1] = bad
        with pytest.raises(ValueError, match=rf"^{name} contains NaN or infinity"):
            function(frozen(y))


@pytest.mark.parametrize(
    "v", [[5e-324, 0.0, 1e-323], [1e-310, -2e-310, 3e-310], [1e-200, 3e-200, -2e-200], [0.0, 0.0, 0.0]]
)
def test_a_tiny_rotation_vector_gives_identity_plus_its_skew_matrix_exactly(v):
    x, y, z = v
    expected = np.array([[1.0, -z, y], [z, 1.0, -x], [-y, x, 1.0]])
    np.testing.assert_array_equal(rot.rotvec_to_matrix(v), expected)
    np.testing.assert_array_equal(rot.rotvec_to_matrix(np.tile(v, (N, 1)))[[0, BLOCK, N - 1]], [expected] * 3)


def test_the_rotation_vector_is_the_quaternion_t_cot_half_t_and_v():
    """exp(v) is the matrix of (cos(t/2), sin(t/2) v / t), and so of (t / tan(t/2), v)."""
    rng = np.random.default_rng(4)
    v = rng.normal(size=(1000, 3)) * rng.uniform(1e-3, 3, size=(1000, 1))
    t = np.linalg.norm(v, axis=1)
    R = rot.rotvec_to_matrix(v)
    np.testing.assert_allclose(R, rot.quat_to_matrix(np.c_[t / np.tan(t / 2), v]), rtol=0, atol=2e-15)
    np.testing.assert_allclose(
        R, rot.quat_to_matrix(np.c_[np.cos(t / 2), np.sin(t / 2)[:, None] * v / t[:, None]]), rtol=0, atol=2e-15
    )
    assert math.isclose(rot.rotvec_to_matrix([0.0, 0.0, np.pi])[0, 0], -1.0, abs_tol=1e-15)
