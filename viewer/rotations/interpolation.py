"""Interpolating orientations: slerp, and the naive lerps the lecture warns about.

There is one slerp: :func:`quat_slerp`, the great-circle arc between unit
quaternions, careful at any t.  The matrix :func:`slerp` is that arc from the
identity to the relative quaternion r = q0* q1, multiplied onto R0:
R0 (R0^T R1)^t; the interpolation lab (viewer/interpolation.py) and the
lessons call it.

The naive ones: :func:`nlerp` (the same path, uneven speed), :func:`lerp_quat`
(leaves the unit sphere), :func:`lerp_matrix` (leaves the rotations),
:func:`lerp_euler` and :func:`lerp_rotvec` (rotations, but neither the
shortest path nor an even speed).
"""


import numpy as np

from .axis_angle import _axis_angle_matrix, matrix_to_axis_angle
from .core import _as_array, _in_blocks, _norm, _public, _unit
from .matrices import _transpose, check_rotation_matrix
from .quaternions import _as_quat, _normalize_quat


def _times(t):
    return _as_array(t, "t")


# Beyond this |t|, quat_slerp turns by the angle t W directly: its everyday
# formula loses digits there (1 - t absorbs the 1 from |t| = 2^53 on).
_FAR_T = 1e3


@_public
@_in_blocks((3, 3), (3, 3), ())
def slerp(R0, R1, t):
    """Spherical linear interpolation of rotation matrices: R0 (R0^T R1)^t.

    ``(R0^T R1)^t = exp(t log(R0^T R1))`` scales the rotation angle of the
    difference by t (the lecture's slide).  t = 0 gives R0, t = 1 gives R1, and
    the angular speed is constant.  ``t`` may be a scalar or an array that
    broadcasts against the leading dimensions of R0 and R1.  At a difference of
    exactly pi the direction follows the sign rule of :func:`matrix_to_rotvec`.
    Magnitudes: any finite t (the angle t theta is reduced modulo 2 pi);
    ValueError where t theta overflows.
    """
    R0, R1 = check_rotation_matrix(R0, "R0"), check_rotation_matrix(R1, "R1")
    t = _times(t)
    u, theta = matrix_to_axis_angle(_transpose(R0) @ R1)
    with np.errstate(over="ignore"):
        angle = t * theta
    if not np.all(np.isfinite(angle)):
        raise ValueError("t is too large: t times the angle between R0 and R1 overflows "
                         "double precision (above 1.8e308 radians), so slerp has no finite answer")
    return R0 @ _axis_angle_matrix(u, angle)


@_public
@_in_blocks((4,), (4,), ())
def quat_slerp(q0, q1, t, *, shortest=True):
    """Slerp of quaternions (w, x, y, z): the great-circle arc from q0 to q1.

    q(t) = sin((1 - t) W) / sin W q0 + sin(t W) / sin W q1, with W the angle
    between the unit quaternions.  With ``shortest`` (default) q1 is replaced
    by -q1 when q0 . q1 < 0, so the path is the shorter rotation (q and -q are
    one orientation).  Nearly equal inputs fall back to (1 - t) q0 + t q1.
    With ``shortest=False`` the path may be the long way round; exactly
    antipodal q0, q1 then have no unique arc and raise ValueError.
    Returns unit quaternions, shape broadcast of (..., 4) and t.
    Magnitudes: any finite q0, q1 and t (beyond |t| = 1e3 as
    cos(t W) q0 + sin(t W) q_perp); ValueError where t W overflows.
    """
    q0, q1 = _normalize_quat(_as_quat(q0, "q0")), _normalize_quat(_as_quat(q1, "q1"))
    t = _times(t)[..., None]
    dot = np.sum(q0 * q1, axis=-1, keepdims=True)
    if shortest:
        q1 = np.where(dot < 0, -q1, q1)
    elif np.any(_norm(q0 + q1) == 0):
        raise ValueError("q0 and q1 are antipodal (q1 = -q0): the long arc between them "
                         "is a full turn about no particular axis; use shortest=True")
    # W = 2 atan2(|q1 - q0|, |q1 + q0|): accurate for W near 0 and near pi.
    W = 2.0 * np.arctan2(_norm(q1 - q0), _norm(q1 + q0))[..., None]
    far = np.abs(t) > _FAR_T
    with np.errstate(all="ignore"):  # the far rows are redone below
        tiny = W < 1e-9
        safe = np.where(tiny, 1.0, np.sin(W))
        w0, w1 = np.sin((1.0 - t) * W) / safe, np.sin(t * W) / safe
        # nearly equal ends: (1 - t) q0 + t q1, as q0 + t (q1 - q0), which is q0 where q1 = q0
        q = np.where(tiny, q0 + t * (q1 - q0), w0 * q0 + w1 * q1)
    if np.any(far):
        with np.errstate(over="ignore"):
            angle = t * W
        if not np.all(np.isfinite(angle)):
            raise ValueError("t is too large: t times the angle between q0 and q1 overflows "
                             "double precision, so slerp has no finite answer")
        # q_perp: the unit quaternion at right angles to q0 towards q1 (0 where q1 = q0).
        d = q1 - q0
        perp = _unit(d - np.sum(q0 * d, axis=-1, keepdims=True) * q0, np.zeros(4))
        q = np.where(far, np.cos(angle) * q0 + np.sin(angle) * perp, q)
    return _normalize_quat(q)


@_public
def nlerp(q0, q1, t):
    """Normalised lerp of quaternions (w, x, y, z) along the shorter arc.

    normalize((1 - t) q0 + t q1), with q1 -> -q1 if q0 . q1 < 0.  Same path as
    slerp, but the angular speed is not constant.
    Magnitudes: any finite q0, q1 and t (beyond |t| = 1 as q0 + t (q1 - q0), which is
    q0 for q1 = q0, scaled down by |t| where it overflows).
    """
    q0, q1 = _normalize_quat(_as_quat(q0, "q0")), _normalize_quat(_as_quat(q1, "q1"))
    t = _times(t)[..., None]
    q1 = np.where(np.sum(q0 * q1, axis=-1, keepdims=True) < 0, -q1, q1)
    far = np.abs(t) > 1
    with np.errstate(all="ignore"):  # the far rows are redone just below
        q = (1.0 - t) * q0 + t * q1
        if np.any(far):
            d = q1 - q0
            along = q0 + t * d
            # where t d overflows: the same direction, divided by |t|
            along = np.where(np.isfinite(along), along, q0 / np.abs(t) + np.sign(t) * d)
            q = np.where(far, along, q)
    return _normalize_quat(q)


@_public
def lerp_quat(q0, q1, t, *, shortest=True):
    """Naive component-wise lerp (1 - t) q0 + t q1 of quaternions (w, x, y, z): NOT unit length.

    With ``shortest`` q1 -> -q1 when q0 . q1 < 0 (as nlerp and slerp do).  The
    result leaves the unit sphere between the ends (|q| < 1), which is why
    nlerp normalises it.  q0, q1 are normalised first; shapes (..., 4).
    Magnitudes: any finite t; ValueError where the result overflows.
    """
    q0, q1 = _normalize_quat(_as_quat(q0, "q0")), _normalize_quat(_as_quat(q1, "q1"))
    t = _times(t)[..., None]
    if shortest:
        q1 = np.where(np.sum(q0 * q1, axis=-1, keepdims=True) < 0, -q1, q1)
    return _lerp(q0, q1, t)


def _lerp(x0, x1, t):
    """(1 - t) x0 + t x1, exact at t = 0 and 1; ValueError where the result overflows.

    For |t| > 1, or where the lecture's formula overflows on the way, it is
    x0 + t (x1 - x0), which keeps x0 for x0 = x1 at any t; where that overflows
    on the way too, (x0 + t h) + t h with h = x1 / 2 - x0 / 2, which does not.
    """
    with np.errstate(all="ignore"):  # every overflow is redone or refused below
        x = (1.0 - t) * x0 + t * x1
        redo = (np.abs(t) > 1) | ~np.isfinite(x)
        if np.any(redo):
            y = x0 + t * (x1 - x0)
            h = 0.5 * x1 - 0.5 * x0
            y = np.where(np.isfinite(y), y, (x0 + t * h) + t * h)
            x = np.where(redo, y, x)
    if not np.all(np.isfinite(x)):
        raise ValueError("t is too large: (1 - t) x0 + t x1 overflows double precision "
                         "(above 1.8e308), so the lerp has no finite answer")
    return x


@_public
def lerp_matrix(R0, R1, t):
    """Naive element-wise lerp (1 - t) R0 + t R1 of matrices: NOT a rotation.

    The lecture's warning: lerp(I, Rx(90 deg), 0.5) = [[1, 0, 0], [0, .5, -.5],
    [0, .5, .5]], for which R R^T != I.  Shapes (..., 3, 3).
    Magnitudes: any finite inputs; ValueError where the result overflows.
    """
    R0, R1 = _as_array(R0, "R0", (3, 3)), _as_array(R1, "R1", (3, 3))
    return _lerp(R0, R1, _times(t)[..., None, None])


@_public
def lerp_euler(a0, a1, t):
    """Naive element-wise lerp of Euler angle triples (..., 3).

    A rotation at every t, but the angular speed is not constant, and near
    gimbal lock the motion is jerky (the lecture's warning).
    Magnitudes: any finite inputs; ValueError where the result overflows.
    """
    a0, a1 = _as_array(a0, "a0", (3,)), _as_array(a1, "a1", (3,))
    return _lerp(a0, a1, _times(t)[..., None])


@_public
def lerp_rotvec(v0, v1, t):
    """Naive element-wise lerp of rotation vectors (..., 3).

    Evenly spaced vectors, but not evenly spaced orientations (the lecture's
    warning).  Magnitudes: any finite inputs; ValueError where the result overflows.
    """
    v0, v1 = _as_array(v0, "v0", (3,)), _as_array(v1, "v1", (3,))
    return _lerp(v0, v1, _times(t)[..., None])
