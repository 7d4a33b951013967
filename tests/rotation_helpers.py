"""Shared helpers for the ``viewer.rotations`` tests.

Nothing in this file uses ``viewer.rotations``. The expected values come from
scipy (``scipy.spatial.transform.Rotation``) or from textbook formulas written
out in numpy, so a bug in the module can't hide by also being in the oracle.

Conventions are the module's: right-handed, active rotations ``v' = R v``,
radians, quaternions ``(w, x, y, z)``. scipy stores quaternions as
``(x, y, z, w)``; ``to_xyzw`` / ``to_wxyz`` below convert between the two.
"""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

PI = np.pi

TAIT_BRYAN_ORDERS = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")
PROPER_EULER_ORDERS = ("XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ")
ALL_ORDERS = TAIT_BRYAN_ORDERS + PROPER_EULER_ORDERS

# The 24 Euler conventions: each of the 12 orders about rotating axes
# (intrinsic) or about the fixed world axes (extrinsic).
CONVENTIONS = [(order, intrinsic) for order in ALL_ORDERS for intrinsic in (True, False)]
CONVENTION_IDS = [f"{order}-{'intrinsic' if intrinsic else 'extrinsic'}" for order, intrinsic in CONVENTIONS]


# ---------------------------------------------------------------------------
# Euler-angle bookkeeping
# ---------------------------------------------------------------------------


def is_tait_bryan(order: str) -> bool:
    """Tait-Bryan orders use three different axes (ZYX); proper Euler orders repeat the first (ZXZ)."""
    return order[0] != order[2]


def scipy_sequence(order: str, intrinsic: bool) -> str:
    """scipy spells intrinsic sequences in upper case and extrinsic ones in lower case."""
    return order.upper() if intrinsic else order.lower()


def gimbal_lock_middle_angles(order: str) -> tuple[float, float]:
    """The two values of the middle angle at which the first and third axes line up."""
    return (PI / 2, -PI / 2) if is_tait_bryan(order) else (0.0, PI)


def middle_angle_range(order: str) -> tuple[float, float]:
    """Closed range of the middle angle returned by ``matrix_to_euler``."""
    return (-PI / 2, PI / 2) if is_tait_bryan(order) else (0.0, PI)


def first_applied_index(intrinsic: bool) -> int:
    """Index of the angle whose factor is rightmost in the product, so it acts on the vector first.

    intrinsic: R = R1(a) R2(b) R3(c) -> c (index 2);
    extrinsic: R = R3(c) R2(b) R1(a) -> a (index 0).
    """
    return 2 if intrinsic else 0


def assert_euler_angles_in_range(angles, order: str, atol: float = 1e-12) -> None:
    """First and third angles in (-pi, pi]; middle in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper)."""
    angles = np.asarray(angles)
    for k in (0, 2):
        outer = angles[..., k]
        assert np.all(outer > -PI), f"angle {k} must be > -pi (use +pi instead), got min {outer.min()!r}"
        assert np.all(outer <= PI), f"angle {k} must be <= pi, got max {outer.max()!r}"
    lo, hi = middle_angle_range(order)
    middle = angles[..., 1]
    assert np.all(middle >= lo - atol), f"middle angle below {lo}: min {middle.min()!r}"
    assert np.all(middle <= hi + atol), f"middle angle above {hi}: max {middle.max()!r}"


# ---------------------------------------------------------------------------
# Textbook matrices, written out (do not use the module's rot_x/rot_y/rot_z)
# ---------------------------------------------------------------------------


def elementary_from_cos_sin(axis: str, c, s) -> np.ndarray:
    """Rx, Ry or Rz built from given cosine and sine, so exact 0 / +-1 entries stay exact."""
    c = np.asarray(c, dtype=float)
    s = np.asarray(s, dtype=float)
    one, zero = np.ones_like(c), np.zeros_like(c)
    if axis == "X":
        rows = [[one, zero, zero], [zero, c, -s], [zero, s, c]]
    elif axis == "Y":
        rows = [[c, zero, s], [zero, one, zero], [-s, zero, c]]
    elif axis == "Z":
        rows = [[c, -s, zero], [s, c, zero], [zero, zero, one]]
    else:
        raise AssertionError(f"bad axis {axis!r}")
    # rows[i][j] has the shape of the angle; move the 3x3 to the end.
    return np.moveaxis(np.array(rows), (0, 1), (-2, -1))


def elementary(axis: str, angle) -> np.ndarray:
    """Textbook rotation by ``angle`` about the world axis "X", "Y" or "Z"."""
    angle = np.asarray(angle, dtype=float)
    return elementary_from_cos_sin(axis, np.cos(angle), np.sin(angle))


def reference_euler_matrix(angles, order: str, intrinsic: bool, middle_cos_sin=None) -> np.ndarray:
    """R = R_o1(a) R_o2(b) R_o3(c) (intrinsic) or R_o3(c) R_o2(b) R_o1(a) (extrinsic).

    ``middle_cos_sin`` = (cos b, sin b) overrides the middle angle with exact values,
    e.g. (0, 1) for an exact pitch of +90 degrees.
    """
    angles = np.asarray(angles, dtype=float)
    m1 = elementary(order[0], angles[..., 0])
    if middle_cos_sin is None:
        m2 = elementary(order[1], angles[..., 1])
    else:
        c, s = middle_cos_sin
        m2 = np.broadcast_to(elementary_from_cos_sin(order[1], c, s), m1.shape)
    m3 = elementary(order[2], angles[..., 2])
    return m1 @ m2 @ m3 if intrinsic else m3 @ m2 @ m1


def half_turn(axis) -> np.ndarray:
    """2 u u^T - I: the half-turn (rotation by pi) about ``axis``.

    Exactly symmetric in floating point, so it really is a rotation by pi, not by pi minus a rounding error.
    """
    u = np.asarray(axis, dtype=float)
    u = u / np.linalg.norm(u, axis=-1, keepdims=True)
    return 2.0 * u[..., :, None] * u[..., None, :] - np.eye(3)


def canonical_axis_sign(axis) -> np.ndarray:
    """The sign convention for axes at angle pi: flip so the largest-magnitude component is positive."""
    axis = np.asarray(axis, dtype=float)
    index = np.argmax(np.abs(axis), axis=-1)[..., None]
    largest = np.take_along_axis(axis, index, axis=-1)
    return np.where(largest < 0, -axis, axis)


def normalize(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


# ---------------------------------------------------------------------------
# scipy glue
# ---------------------------------------------------------------------------


def to_xyzw(q) -> np.ndarray:
    """(w, x, y, z) -> scipy's (x, y, z, w)."""
    return np.roll(np.asarray(q, dtype=float), -1, axis=-1)


def to_wxyz(q) -> np.ndarray:
    """scipy's (x, y, z, w) -> (w, x, y, z)."""
    return np.roll(np.asarray(q, dtype=float), 1, axis=-1)


def scipy_from_wxyz(q) -> Rotation:
    return Rotation.from_quat(to_xyzw(q))


def scipy_quat_wxyz(r: Rotation) -> np.ndarray:
    """scipy's quaternion for ``r`` in (w, x, y, z) order, sign as scipy stores it."""
    return to_wxyz(r.as_quat(canonical=False))


def random_rotations(n: int, seed: int) -> Rotation:
    """``n`` rotations uniformly distributed over SO(3), reproducible from ``seed``."""
    return Rotation.random(n, rng=np.random.default_rng(seed))


def random_unit_vectors(n: int, rng: np.random.Generator) -> np.ndarray:
    return normalize(rng.normal(size=(n, 3)))


def relative_angle(R0, R1) -> np.ndarray:
    """Angle in [0, pi] of the rotation R0^T R1, computed by scipy (independent of geodesic_angle)."""
    R0 = np.asarray(R0, dtype=float)
    R1 = np.asarray(R1, dtype=float)
    relative = np.swapaxes(R0, -1, -2) @ R1
    return Rotation.from_matrix(relative).magnitude()


def step_angles(matrices) -> np.ndarray:
    """Angles between consecutive rotations of a path of shape (n, 3, 3)."""
    matrices = np.asarray(matrices, dtype=float)
    return relative_angle(matrices[:-1], matrices[1:])


# ---------------------------------------------------------------------------
# Assertions
# ---------------------------------------------------------------------------


def assert_rotation_matrices(R, atol: float = 1e-10) -> None:
    """Check R R^T = I, det R = +1 and that every entry is finite."""
    R = np.asarray(R)
    assert R.shape[-2:] == (3, 3), f"expected (..., 3, 3), got {R.shape}"
    assert np.all(np.isfinite(R)), "rotation matrix contains NaN or inf"
    RRt = R @ np.swapaxes(R, -1, -2)
    np.testing.assert_allclose(
        RRt, np.broadcast_to(np.eye(3), RRt.shape), rtol=0, atol=atol, err_msg="R R^T is not the identity"
    )
    np.testing.assert_allclose(np.linalg.det(R), 1.0, rtol=0, atol=atol, err_msg="det R is not +1")


def assert_unit_quaternions(q, atol: float = 1e-12) -> None:
    q = np.asarray(q)
    assert q.shape[-1] == 4, f"expected (..., 4), got {q.shape}"
    assert np.all(np.isfinite(q)), "quaternion contains NaN or inf"
    np.testing.assert_allclose(np.linalg.norm(q, axis=-1), 1.0, rtol=0, atol=atol, err_msg="|q| != 1")


def assert_quats_equal_up_to_sign(actual, desired, atol: float) -> None:
    """q and -q are the same rotation: compare each actual quaternion with +-desired, whichever is closer."""
    actual = np.asarray(actual, dtype=float)
    desired = np.asarray(desired, dtype=float)
    actual, desired = np.broadcast_arrays(actual, desired)
    sign = np.where(np.sum(actual * desired, axis=-1, keepdims=True) < 0, -1.0, 1.0)
    np.testing.assert_allclose(actual, sign * desired, rtol=0, atol=atol)


def wrap_to_pi(angle) -> np.ndarray:
    """Map angles to [-pi, pi)."""
    return (np.asarray(angle, dtype=float) + PI) % (2 * PI) - PI


def assert_angles_close(actual, desired, atol: float) -> None:
    """Compare angles modulo 2 pi, so -pi and pi count as equal."""
    difference = wrap_to_pi(np.asarray(actual, dtype=float) - np.asarray(desired, dtype=float))
    np.testing.assert_allclose(difference, 0.0, rtol=0, atol=atol)


# ---------------------------------------------------------------------------
# hypothesis strategies
# ---------------------------------------------------------------------------


def floats(lo: float, hi: float):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


def vectors(lo: float = -10.0, hi: float = 10.0):
    return st.tuples(floats(lo, hi), floats(lo, hi), floats(lo, hi)).map(lambda v: np.array(v, dtype=float))


angles = floats(-PI, PI)
euler_triples = st.tuples(angles, angles, angles).map(lambda a: np.array(a, dtype=float))
times = floats(0.0, 1.0)

unit_quaternions = (
    st.tuples(floats(-1, 1), floats(-1, 1), floats(-1, 1), floats(-1, 1))
    .map(lambda q: np.array(q, dtype=float))
    .filter(lambda q: np.linalg.norm(q) > 0.1)
    .map(normalize)
)

# Non-unit quaternions of either sign: the module must normalise them.
scaled_quaternions = st.tuples(unit_quaternions, floats(1e-3, 1e3), st.sampled_from([1.0, -1.0])).map(
    lambda args: args[0] * args[1] * args[2]
)

rotation_matrices = unit_quaternions.map(lambda q: scipy_from_wxyz(q).as_matrix())

nonzero_axes = vectors(-10, 10).filter(lambda v: np.linalg.norm(v) > 1e-3)


def rotation_vectors(max_norm: float):
    return vectors(-max_norm, max_norm).filter(lambda v: np.linalg.norm(v) <= max_norm)


def canonical_euler_triples(order: str, margin: float = 1e-3):
    """Angles inside the range matrix_to_euler returns, at least ``margin`` away from its edges and from gimbal lock."""
    lo, hi = middle_angle_range(order)
    outer = floats(-PI + margin, PI - margin)
    middle = floats(lo + margin, hi - margin)
    return st.tuples(outer, middle, outer).map(lambda a: np.array(a, dtype=float))
