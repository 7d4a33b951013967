"""Interpolating orientations: slerp, and the naive lerps the lecture warns about.

There is one slerp, on unit quaternions: the great circle from q0 through q1,
    q(t) = cos(t W) q0 + sin(t W) p,
with W the angle between q0 and q1 and p the unit quaternion at right angles
to q0 in their plane (``_arc_to``, ``_along_arc``).  It is the lecture's
sin((1 - t) W) / sin W q0 + sin(t W) / sin W q1 written so that it keeps its
digits at any t, also far outside [0, 1], and at W = 0.
:func:`quat_slerp` is that arc; the matrix :func:`slerp` is R0 times the arc
from the identity to the relative quaternion r of R0^T R1, which is the
lecture's R0 (R0^T R1)^t.  :class:`SlerpPath` is the same with its ends made
ready once, for a window that asks for a new t every frame.  The lessons
call :func:`slerp`, the interpolation lab (viewer/interpolation.py) a
:class:`SlerpPath`.

The naive ones: :func:`nlerp` (the same path, uneven speed), :func:`lerp_quat`
(leaves the unit sphere), :func:`lerp_matrix` (leaves the rotations),
:func:`lerp_euler` and :func:`lerp_rotvec` (rotations, but neither the
shortest path nor an even speed).
"""

import numpy as np

from .core import _as_array, _dot, _in_blocks, _norm, _public
from .matrices import check_rotation_matrix
from .quaternions import _as_quat, _normalize_quat, _rotation_quat, quat_to_matrix


def _times(t):
    return _as_array(t, "t")


_IDENTITY_QUAT = np.array([1.0, 0.0, 0.0, 0.0])


def _arc_to(q0, q1, fallback):
    """``(W, p)``: the angle W in [0, pi] from unit q0 to unit q1 (..., 4), and the direction p to go.

    With d = q1 - q0, its part at right angles to q0 is d - (q0 . d) q0 =
    q1 - cos(W) q0 = sin(W) p, so W = atan2(|that|, q0 . q1) and p is it
    normalised: accurate for W near 0 (d carries the digits of a small
    difference).  Where q1 = +-q0 there is no such part: p is ``fallback``
    (zeros: q1 = q0 stays put; a unit quaternion at right angles to q0: the
    way a full turn goes when q1 = -q0).
    """
    d = q1 - q0
    across = d - _dot(q0, d)[..., None] * q0
    n = _norm(across)[..., None]
    W = np.arctan2(n, _dot(q0, q1)[..., None])
    return W, np.where(n > 0, across / np.where(n > 0, n, 1.0), fallback)


def _along_arc(q0, p, W, t):
    """q(t) = cos(t W) q0 + sin(t W) p: the one slerp (t (..., 1) broadcasts against q0, p (..., 4)).

    sin and cos reduce any finite angle t W exactly; ValueError where t W overflows.
    """
    with np.errstate(over="ignore"):
        angle = t * W
    if not np.all(np.isfinite(angle)):
        raise ValueError(
            "t is too large: t times the angle between q0 and q1 overflows "
            "double precision, so slerp has no finite answer"
        )
    return _normalize_quat(np.cos(angle) * q0 + np.sin(angle) * p)


_X_TURN = np.array([0.0, 1.0, 0.0, 0.0])  # (0, x): the direction from 1 to turn about x


def _relative_quat(R0, R1):
    """The relative quaternion r = q0* q1 of R0^T R1, for rotations R0, R1 already checked.

    q1 -> -q1 where q0 . q1 < 0, so r has w >= 0: the turn of at most pi.
    r = (w0 w1 + v0 . v1, (w0 v1 - w1 v0) - v0 x v1), the Hamilton product
    written so that equal ends give exactly r = (1, 0, 0, 0): the long way
    between them is then a full turn about x, not about an axis of rounding noise.
    """
    if R0.shape == R1.shape:  # both in one call: half the cost for a single pair
        q0, q1 = _rotation_quat(np.stack([R0, R1]))
    else:
        q0, q1 = _rotation_quat(R0), _rotation_quat(R1)
    dot = np.sum(q0 * q1, axis=-1, keepdims=True)
    q1 = np.where(dot < 0, -q1, q1)
    (w0, v0), (w1, v1) = (q0[..., :1], q0[..., 1:]), (q1[..., :1], q1[..., 1:])
    return np.concatenate([np.abs(dot), (w0 * v1 - w1 * v0) - np.cross(v0, v1)], axis=-1)


@_public
@_in_blocks((4,), (4,), ())
def quat_slerp(q0, q1, t, *, shortest=True):
    """Slerp of quaternions (w, x, y, z): the great-circle arc from q0 to q1.

    q(t) = sin((1 - t) W) / sin W q0 + sin(t W) / sin W q1 = cos(t W) q0 + sin(t W) p,
    with W the angle between the unit quaternions and p the unit quaternion at
    right angles to q0 towards q1 (the second form is the one computed; it
    needs no division by sin W).  With ``shortest`` (default) q1 is replaced
    by -q1 when q0 . q1 < 0, so the path is the shorter rotation (q and -q are
    one orientation).  With ``shortest=False`` the path may be the long way
    round; exactly antipodal q0, q1 then have no unique arc and raise ValueError.
    Returns unit quaternions, shape broadcast of (..., 4) and t.
    Magnitudes: any finite q0, q1 and t; ValueError where t W overflows.
    """
    q0, q1 = _normalize_quat(_as_quat(q0, "q0")), _normalize_quat(_as_quat(q1, "q1"))
    t = _times(t)[..., None]
    if shortest:
        q1 = np.where(np.sum(q0 * q1, axis=-1, keepdims=True) < 0, -q1, q1)
    elif np.any(_norm(q0 + q1) == 0):
        raise ValueError(
            "q0 and q1 are antipodal (q1 = -q0): the long arc between them "
            "is a full turn about no particular axis; use shortest=True"
        )
    W, p = _arc_to(q0, q1, np.zeros(4))
    return _along_arc(q0, p, W, t)


@_public
@_in_blocks((3, 3), (3, 3), ())
def slerp(R0, R1, t, *, shortest=True):
    """Spherical linear interpolation of rotation matrices: R0 (R0^T R1)^t.

    ``(R0^T R1)^t = exp(t log(R0^T R1))`` scales the rotation angle theta of
    the difference by t (the lecture's slide).  t = 0 gives R0, t = 1 gives R1,
    and the angular speed is constant.  Computed as :func:`quat_slerp` from the
    identity to the relative quaternion r = q0* q1 of R0^T R1 (q1 = -q1 where
    q0 . q1 < 0, as in nlerp, so at a difference of exactly pi slerp and nlerp
    turn the same way): R0 R(slerp(1, r, t)).
    ``shortest=False`` goes the long way round: by t (theta - 2 pi) about the
    same axis (the arc from 1 to -r); for R0 = R1 that is a full turn about x.
    ``t`` may be a scalar or an array that broadcasts against the leading
    dimensions of R0 and R1.  (:class:`SlerpPath` makes the ends ready once,
    for many calls with the same R0 and R1.)
    Magnitudes: any finite t (the angle t theta is reduced modulo 2 pi);
    ValueError where t theta overflows.
    """
    return SlerpPath(R0, R1, shortest=shortest)(t)


class SlerpPath:
    """:func:`slerp` from R0 to R1 with the ends made ready once: ``SlerpPath(R0, R1)(t) == slerp(R0, R1, t)``.

    Only the part that depends on t is left for each call (a window drawing
    a frame at a time).  ``axis`` and ``angle`` are the turn slerp makes,
    R1 = R0 Rot(axis, angle): the axis in R0's frame (R0 @ axis in the world),
    right-handed the way slerp turns, also at a half-turn (no sign tie-break,
    unlike :func:`matrix_to_axis_angle`); the angle in [0, pi]; the x axis
    and 0 for equal ends.  With ``shortest=False`` the path turns by
    angle - 2 pi about the same axis.
    Magnitudes: R0 and R1 must be rotations; any finite t, as for :func:`slerp`.
    """

    @_public
    def __init__(self, R0, R1, *, shortest=True):
        self.R0 = check_rotation_matrix(R0, "R0")
        R1 = check_rotation_matrix(R1, "R1")
        self.shortest = shortest
        r = _relative_quat(self.R0, R1)
        W, p = _arc_to(_IDENTITY_QUAT, r, _X_TURN)
        self.axis, self.angle = np.ascontiguousarray(p[..., 1:]), 2.0 * W[..., 0]
        # the long way: the arc from 1 to -r, the same rotation (a full turn about x where r = 1)
        self._W, self._p = (W, p) if shortest else _arc_to(_IDENTITY_QUAT, -r, _X_TURN)

    @_public
    def __call__(self, t):
        """The (..., 3, 3) rotation at ``t`` (scalar or array, broadcast against the ends)."""
        t = _times(t)[..., None]
        with np.errstate(over="ignore"):
            if not np.all(np.isfinite(t * (2.0 * self._W))):
                raise ValueError(
                    "t is too large: t times the angle between R0 and R1 overflows "
                    "double precision (above 1.8e308 radians), so slerp has no finite answer"
                )
        return self.R0 @ quat_to_matrix(_along_arc(_IDENTITY_QUAT, self._p, self._W, t))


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
        raise ValueError(
            "t is too large: (1 - t) x0 + t x1 overflows double precision "
            "(above 1.8e308), so the lerp has no finite answer"
        )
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
