"""Euler angles: three turns about coordinate axes, in one of 12 orders, and gimbal lock.

``euler_to_matrix`` and ``matrix_to_euler`` (intrinsic by default, the
lecture's convention, or extrinsic with ``intrinsic=False``),
``is_gimbal_locked`` (the middle angle at its singular value) and
``euler_rate_matrix`` (angle rates to angular velocity; rank 2 at the lock).
"""

import math

import numpy as np

from .core import _as_array, _in_blocks, _public
from .matrices import _AXIS_INDEX, _ELEMENTARY, _elementary_of_one, check_rotation_matrix

#: The 12 valid Euler orders: the same axis never appears twice in a row.
#: The first six are Tait-Bryan angles (three different axes), the last six
#: proper Euler angles (first axis = last axis).
EULER_ORDERS = (
    "XYZ",
    "XZY",
    "YXZ",
    "YZX",
    "ZXY",
    "ZYX",
    "XYX",
    "XZX",
    "YXY",
    "YZY",
    "ZXZ",
    "ZYZ",
)


# Below this, cos(middle angle) (Tait-Bryan) or sin(middle angle) (proper
# Euler) counts as exactly zero in matrix_to_euler: gimbal lock.  It only has
# to catch rounding noise (~1e-16); the angles reproduce R either way.
_LOCK_TOL = 1e-13


def _check_order(order):
    if not isinstance(order, str) or order not in EULER_ORDERS:
        raise ValueError(
            f"unknown Euler order {order!r}; use one of the 12 orders "
            f"{', '.join(EULER_ORDERS)} (upper case; choose intrinsic/extrinsic "
            f"with the keyword intrinsic=True/False)"
        )
    return order


@_public
@_in_blocks((3,))
def euler_to_matrix(angles, order="ZYX", *, intrinsic=True):
    """Rotation matrix of Euler angles ``(a, b, c)`` (radians) in ``order``.

    Intrinsic (default; the lecture's convention): rotate about axis ``order[0]``
    by ``a``, then about the *new* ``order[1]`` axis by ``b``, then about the
    newest ``order[2]`` axis by ``c``:  ``R = R_o1(a) R_o2(b) R_o3(c)``.
    ZYX gives yaw-pitch-roll ``R = Rz(yaw) Ry(pitch) Rx(roll)``; ZXZ gives
    ``R = Rz(alpha) Rx(beta) Rz(gamma)``.

    Extrinsic: rotate about the *fixed global* axes in the order given:
    ``R = R_o3(c) R_o2(b) R_o1(a)``.  (Extrinsic XYZ equals intrinsic ZYX with
    the angles reversed.)

    ``angles``: (..., 3); returns (..., 3, 3).  Magnitudes: any finite angles.
    """
    order = _check_order(order)
    angles = _as_array(angles, "angles", (3,))
    if angles.shape == (3,):
        # one triple (the animation's, every frame): three matrices from lists; the products stay numpy's
        R1, R2, R3 = (_elementary_of_one(_AXIS_INDEX[axis], a) for axis, a in zip(order, angles.tolist()))
    else:
        R1, R2, R3 = (_ELEMENTARY[axis](angles[..., n]) for n, axis in enumerate(order))
    return R1 @ R2 @ R3 if intrinsic else R3 @ R2 @ R1


def _cyclic_sign(i, j, k):
    """+1 if (i, j, k) is a cyclic permutation of (0, 1, 2), else -1 (e_i x e_j = sign e_k)."""
    return 1.0 if (j - i) % 3 == 1 else -1.0


def _wrap_pi(angle):
    """Map atan2's -pi to +pi so that angles lie in (-pi, pi]."""
    return np.where(angle <= -np.pi, angle + 2 * np.pi, angle)


@_public
@_in_blocks((3, 3))
def matrix_to_euler(R, order="ZYX", *, intrinsic=True):
    """Euler angles ``(a, b, c)`` (radians) of the rotation ``R`` in ``order``.

    The inverse of :func:`euler_to_matrix` with the same ``order`` and
    ``intrinsic``.  Ranges: ``a`` and ``c`` in (-pi, pi]; ``b`` in
    [-pi/2, pi/2] for Tait-Bryan orders (three different axes) and in [0, pi]
    for proper Euler orders (first axis = last axis).

    Gimbal lock (``cos b = 0`` for Tait-Bryan, ``sin b = 0`` for proper Euler):
    only ``a + c`` or ``a - c`` is defined.  The angle of the factor applied
    first to a vector (the rightmost factor: ``c`` when intrinsic, ``a`` when
    extrinsic) is set to 0 and the other outer angle carries the rotation, so
    the angles always reproduce ``R``.  For intrinsic ZYX: roll = 0.

    Method (intrinsic, axes ``i, j`` and rightmost axis ``m``): ``b`` and ``c``
    from row ``i`` of R, which does not depend on ``a``; then ``a`` from column
    ``j`` of ``R R_m(c)^T = R_i(a) R_j(b)``.  That last step absorbs any
    rounding in ``c``, which keeps the result exact even next to gimbal lock.
    ``R``: (..., 3, 3), must be a rotation; returns (..., 3).
    Magnitudes: a rotation's entries are at most 1; tiny angles keep their digits.
    """
    order = _check_order(order)
    R = check_rotation_matrix(R)
    if not intrinsic:
        # R = R_o3(c) R_o2(b) R_o1(a) is the intrinsic reversed order with (c, b, a).
        # (a copy: a reversed view has negative strides, which np.frombuffer and serialisers refuse)
        return np.ascontiguousarray(matrix_to_euler(R, order[::-1], intrinsic=True)[..., ::-1])

    if R.shape == (3, 3):
        return _matrix_to_euler_of_one(R.tolist(), order)
    i, j = _AXIS_INDEX[order[0]], _AXIS_INDEX[order[1]]
    proper = order[0] == order[2]
    k = 3 - i - j if proper else _AXIS_INDEX[order[2]]  # the axis not in (i, j)
    s = _cyclic_sign(i, j, k)
    Rij, Rik, Rii = R[..., i, j], R[..., i, k], R[..., i, i]

    if proper:
        # Row i = (cos b) e_i + (sin b sin c) e_j + s (sin b cos c) e_k.
        sin_b = np.hypot(Rij, Rik)
        b = np.arctan2(sin_b, Rii)
        c = np.arctan2(Rij, s * Rik)
        locked = sin_b <= _LOCK_TOL
    else:
        # Row i = (cos b cos c) e_i - s (cos b sin c) e_j + s (sin b) e_k.
        cos_b = np.hypot(Rii, Rij)
        b = np.arctan2(s * Rik, cos_b)
        c = np.arctan2(-s * Rij, Rii)
        locked = cos_b <= _LOCK_TOL
    c = np.where(locked, 0.0, c)

    # Column j of R R_m(c)^T, where R_m(c)^T e_j = cos c e_j - sin c (e_m x e_j).
    cc, sc = np.cos(c)[..., None], np.sin(c)[..., None]
    if proper:  # m = i: e_i x e_j = s e_k
        col = cc * R[..., :, j] - s * sc * R[..., :, k]
    else:  # m = k: e_k x e_j = -s e_i
        col = cc * R[..., :, j] + s * sc * R[..., :, i]
    # R_i(a) e_j = cos a e_j + s sin a e_k
    a = np.arctan2(s * col[..., k], col[..., j])
    return np.stack([_wrap_pi(a), b, _wrap_pi(c)], axis=-1)


def _matrix_to_euler_of_one(R, order):
    """Intrinsic :func:`matrix_to_euler` of one checked rotation ``R`` (nested lists), in Python floats.

    The panels read one orientation's Euler angles every frame; numpy's cost
    per call on one matrix (~0.1 ms) is most of the work.  The same formula,
    step by step and in the same order as the batch code above, so the same
    bits: math.atan2, cos and sin give numpy's; np.hypot is used as it is
    (math.hypot rounds differently).
    """
    i, j = _AXIS_INDEX[order[0]], _AXIS_INDEX[order[1]]
    proper = order[0] == order[2]
    k = 3 - i - j if proper else _AXIS_INDEX[order[2]]
    s = _cyclic_sign(i, j, k)
    Rij, Rik, Rii = R[i][j], R[i][k], R[i][i]
    if proper:
        sin_b = float(np.hypot(Rij, Rik))
        b = math.atan2(sin_b, Rii)
        c = math.atan2(Rij, s * Rik)
        locked = sin_b <= _LOCK_TOL
    else:
        cos_b = float(np.hypot(Rii, Rij))
        b = math.atan2(s * Rik, cos_b)
        c = math.atan2(-s * Rij, Rii)
        locked = cos_b <= _LOCK_TOL
    if locked:
        c = 0.0
    cc, sc = math.cos(c), math.sin(c)
    other = i if not proper else k  # column j of R R_m(c)^T: cc R[:, j] -+ s sc R[:, other]
    if proper:
        col_j, col_k = cc * R[j][j] - s * sc * R[j][other], cc * R[k][j] - s * sc * R[k][other]
    else:
        col_j, col_k = cc * R[j][j] + s * sc * R[j][other], cc * R[k][j] + s * sc * R[k][other]
    a = math.atan2(s * col_k, col_j)
    return np.array([a + 2 * np.pi if a <= -np.pi else a, b, c + 2 * np.pi if c <= -np.pi else c])


@_public
def is_gimbal_locked(angles, order="ZYX", *, atol=1e-6):
    """True where the middle Euler angle sits at a singular value of ``order``.

    Tait-Bryan orders lock at ``b = +-pi/2`` (``|cos b| <= atol``), proper Euler
    orders at ``b = 0`` or ``pi`` (``|sin b| <= atol``): then the first and third
    rotation axes line up and one degree of freedom is lost.  Intrinsic and
    extrinsic lock at the same middle angle.  ``angles``: (..., 3).
    Magnitudes: any finite angles.
    """
    order = _check_order(order)
    b = _as_array(angles, "angles", (3,))[..., 1]
    if b.shape == ():  # one triple (the panels' readout): math's sin and cos, numpy's bits
        b = float(b)
        return np.bool_(abs(math.sin(b) if order[0] == order[2] else math.cos(b)) <= atol)
    if order[0] == order[2]:
        return np.abs(np.sin(b)) <= atol
    return np.abs(np.cos(b)) <= atol


@_public
def euler_rate_matrix(angles, order="ZYX", *, intrinsic=True):
    """J with omega = J @ (da, db, dc)/dt: the world-frame angular velocity of Euler angle rates.

    The columns of J are the world directions of the three rotation axes,
    each carried by the rotations before it.  Intrinsic,
    ``R = R1(a) R2(b) R3(c)``:  J = [e1,  R1(a) e2,  R1(a) R2(b) e3];
    extrinsic, ``R = R3(c) R2(b) R1(a)``:  J = [R3(c) R2(b) e1,  R3(c) e2,  e3],
    with e1, e2, e3 the unit vectors of ``order``'s letters.  (From
    dR/dt R^T = [omega]x, differentiating the product factor by factor.)

    At gimbal lock the first and third columns are parallel: J has rank 2,
    and no choice of rates turns about the direction perpendicular to all
    three columns (the "lost" direction).  ``angles``: (..., 3), radians;
    returns (..., 3, 3).  Magnitudes: any finite angles.
    """
    order = _check_order(order)
    angles = _as_array(angles, "angles", (3,))
    axes = [np.eye(3)[_AXIS_INDEX[axis]] for axis in order]
    R1, R2, R3 = (_ELEMENTARY[axis](angles[..., n]) for n, axis in enumerate(order))
    if intrinsic:
        columns = [np.broadcast_to(axes[0], angles.shape), R1 @ axes[1], R1 @ R2 @ axes[2]]
    else:
        columns = [R3 @ R2 @ axes[0], R3 @ axes[1], np.broadcast_to(axes[2], angles.shape)]
    return np.stack(columns, axis=-1)
