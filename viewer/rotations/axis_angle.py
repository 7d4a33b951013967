"""Axis-angle and rotation vectors: Rodrigues' formula (exp) and the matrix logarithm (log).

A rotation by angle theta about the unit axis u is the matrix of Rodrigues'
formula, R = cos(theta) I + sin(theta) [u]x + (1 - cos theta) u u^T
(``axis_angle_to_matrix``).  The rotation vector v = theta u packs both in
one vector: ``rotvec_to_matrix`` is exp([v]x) and ``matrix_to_rotvec`` its
inverse, the logarithm, with theta in [0, pi] (``matrix_to_axis_angle`` gives
u and theta apart).
"""

import math

import numpy as np

from .core import (
    _HALF_TURN_TOL,
    _argmax,
    _as_array,
    _blockwise,
    _check_finite,
    _dot,
    _fast_or_careful,
    _in_blocks,
    _norm,
    _pick,
    _public,
    _put_quat_matrix,
    _scaled,
    _sum_squares_rows,
    _unit,
)
from .matrices import _vee, check_rotation_matrix


def _unit_axis(axis, angle, name="axis"):
    """Normalise ``axis`` (..., 3) at any magnitude; a zero axis is allowed only with angle 0."""
    axis = _as_array(axis, name, (3,))
    angle = _as_array(angle, "angle")
    if np.any(np.all(axis == 0, axis=-1) & (angle != 0)):
        raise ValueError(
            f"{name} is the zero vector, which has no direction; give a non-zero axis (it is normalised) or angle 0"
        )
    return _unit(axis, np.array([1.0, 0.0, 0.0])), angle


def _reduce_angle(angle):
    """``angle`` modulo 2 pi into (-pi, pi] where ``|angle| > pi``: ``atan2(sin a, cos a)``.

    Exact for any finite angle, because numpy's sin and cos reduce their
    argument with all the digits of pi (a float ``2 * np.pi`` could not).
    """
    turns = np.abs(angle) > np.pi
    if not np.any(turns):
        return angle
    return np.where(turns, np.arctan2(np.sin(angle), np.cos(angle)), angle)


def _axis_angle_matrix(u, angle):
    """Rodrigues for a unit axis ``u`` (..., 3) and any finite angle (...)."""
    return _rotvec_matrix(u * _reduce_angle(angle)[..., None])


@_public
@_in_blocks((3,), ())
def axis_angle_to_matrix(axis, angle):
    """Rotation by ``angle`` (radians) about ``axis``: Rodrigues' formula.

    R = cos(t) I + sin(t) [u]x + (1 - cos t) u u^T with u = axis / |axis|;
    written out, this is the lecture's matrix with entries such as
    R11 = cos t + ux^2 (1 - cos t) and R12 = ux uy (1 - cos t) - uz sin t.
    A zero axis is accepted only with angle 0.  (..., 3), (...) -> (..., 3, 3).
    Magnitudes: any finite axis and angle (an angle beyond pi is reduced modulo 2 pi first).
    """
    u, angle = _unit_axis(axis, angle)
    return _axis_angle_matrix(u, angle)


@_public
def rotvec_to_matrix(v):
    """exp: the rotation by angle t = |v| about v / |v|; v (..., 3) -> (..., 3, 3).

    Rodrigues' formula R = I + A [v]x + B [v]x^2 with A = sin(t) / t and
    B = (1 - cos t) / t^2 is the matrix of the unit quaternion
    (cos(t/2), sin(t/2) v / t), and so of any multiple of it, such as
        q = (t / tan(t/2), v),
    which needs one tangent instead of a sine and a cosine, and no division of
    v by t.  For tiny t, t / tan(t/2) = 2 - t^2/6 + ... (Taylor) is 2, so the
    zero vector gives the identity and a tiny v gives I + [v]x to the last digit.
    Magnitudes: exact from 5e-324 up; |v| beyond ~1e154 is reduced modulo 2 pi
    first; ValueError where |v| itself exceeds the largest double.
    """
    v = _as_array(v, "rotvec", (3,), check_finite=False)  # NaN and inf: refused by _rotvec_block
    return _rotvec_matrix(v)


def _rotvec_matrix(v):
    """The matrices of rotation vectors v (..., 3), a block of rows at a time."""
    return _blockwise(_rotvec_block, v, (3, 3))


def _rotvec_block(v, R):
    """The matrices of the rotation vectors v (n, 3), written into R (n, 3, 3).

    ValueError for NaN or infinity in v: |v|^2 is NaN or inf exactly there
    (where it overflows instead, a FloatingPointError leads to the careful path).
    """

    def fast():
        rows = v.T.copy()  # x, y, z: contiguous, so numpy runs faster than on columns
        t2 = _sum_squares_rows(rows)
        _check_finite(t2, "rotvec")
        t = np.sqrt(t2)
        w = t / np.tan(0.5 * t)  # 0/0 for v = 0: the careful path
        _put_quat_matrix(w, rows, w * w + t2, R)

    def careful():  # a zero, tiny or huge |v|: scale it, reduce t modulo 2 pi
        _check_finite(v, "rotvec")
        s, e = _scaled(v)
        ns2 = _dot(s, s)
        ns = np.sqrt(ns2)
        t, t2 = np.ldexp(ns, e), np.ldexp(ns2, 2 * e)  # t2 as on the fast path, where it is finite
        if not np.all(np.isfinite(t)):
            raise ValueError(
                "rotvec is too long: its length |v| exceeds the largest double (1.8e308), so its angle is not a number"
            )
        reduced = v
        turns = t > np.pi
        if np.any(turns):
            angle = np.arctan2(np.sin(t), np.cos(t))
            reduced = np.where(turns[..., None], s / ns[..., None] * angle[..., None], v)
            t = np.where(turns, np.abs(angle), t)
            t2 = np.where(turns, angle * angle, t2)
        # t / tan(t/2) = 2 - t^2/6 - ... is exactly 2 for t < 1e-150, also where t/2 is
        # subnormal and loses digits, or t = 0 (0/0).
        w = np.where(t < 1e-150, 2.0, t / np.tan(0.5 * t))
        _put_quat_matrix(w, reduced.T.copy(), w * w + t2, R)

    _fast_or_careful(fast, careful)


@_public
@_in_blocks((3, 3))
def matrix_to_axis_angle(R):
    """``(unit_axis, angle)`` of the rotation ``R``, angle in [0, pi].

    The lecture's logarithm, made robust: ``theta = atan2(|v|/2, (tr R - 1)/2)``
    with ``v = (R32 - R23, R13 - R31, R21 - R12) = 2 sin(theta) u``, then
      (i)   tr R = 3 (theta = 0): any axis; we return (1, 0, 0);
      (ii)  near tr R = -1 (theta > pi/2): u from the symmetric part
            (R + R^T)/2 - cos(theta) I = (1 - cos theta) u u^T, taking its
            column with the largest diagonal (the lecture's eqs. 3.63-3.65,
            which are this column at theta = pi), with the sign that agrees with v;
      (iii) otherwise u = v / |v|.
    At exactly theta = pi, u and -u are the same rotation: the tie-break makes
    the largest-magnitude component of u positive.
    ``R``: (..., 3, 3), must be a rotation.  Magnitudes: a tiny angle keeps its
    digits, down to subnormal ones.
    """
    R = check_rotation_matrix(R)
    if R.shape == (3, 3):
        one = _matrix_to_axis_angle_of_one(R.tolist())
        if one is not None:
            return one
    v = _vee(R)
    sin_theta = 0.5 * _norm(v)
    cos_theta = np.clip(0.5 * (R[..., 0, 0] + R[..., 1, 1] + R[..., 2, 2] - 1.0), -1.0, 1.0)
    theta = np.arctan2(sin_theta, cos_theta)

    # (iii) and (i): the skew-symmetric part, accurate unless theta is near pi.
    u_skew = _unit(v, np.array([1.0, 0.0, 0.0]))

    # (ii): column k of B = (R + R^T)/2 - cos(theta) I, accurate unless theta is near 0.
    k = _argmax([R[..., 0, 0], R[..., 1, 1], R[..., 2, 2]])
    s01, s02, s12 = [0.5 * (R[..., i, j] + R[..., j, i]) for i, j in ((0, 1), (0, 2), (1, 2))]
    col = np.stack(
        [
            _pick(k, [R[..., 0, 0] - cos_theta, s01, s02]),
            _pick(k, [s01, R[..., 1, 1] - cos_theta, s12]),
            _pick(k, [s02, s12, R[..., 2, 2] - cos_theta]),
        ],
        axis=-1,
    )
    col_norm = _norm(col)
    u_sym = col / np.where(col_norm > 0, col_norm, 1.0)[..., None]  # component k > 0
    # The sign of u agrees with v, unless v is rounding noise (theta = pi to
    # within 1e-15): then the tie-break stands (the component k of u_sym > 0).
    flip = (_dot(u_sym, v) < 0) & (sin_theta > _HALF_TURN_TOL)
    u_sym = np.where(flip[..., None], -u_sym, u_sym)

    u = np.where((cos_theta < 0)[..., None], u_sym, u_skew)
    return u, theta


def _norm_of_one(x, y, z):
    """|(x, y, z)| as ``core._norm`` and ``core._unit`` compute it, in floats; None where they rescale
    it (at most 1e-150, where the squares may have underflowed to 0, or 1e150 and more), unless the
    vector is exactly zero."""
    n = math.sqrt(x * x + y * y + z * z)
    if n <= 1e-150:
        return 0.0 if x == y == z == 0.0 else None
    return None if n >= 1e150 else n


def _matrix_to_axis_angle_of_one(R):
    """:func:`matrix_to_axis_angle` of one checked rotation ``R`` (nested lists), in Python floats.

    The scene draws one orientation's axis and angle every frame; numpy's cost
    per call on one matrix (~0.2 ms) is almost all of the work.  The same steps
    as the batch code above, branch by branch and in the same order, so the
    same bits (math.atan2 gives numpy's).  None where a norm is so tiny that
    ``_norm`` or ``_unit`` rescale it: the batch path takes over there.
    """
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = R
    v = (r21 - r12, r02 - r20, r10 - r01)
    n = _norm_of_one(*v)
    if n is None:
        return None
    sin_theta = 0.5 * n
    cos_theta = min(max(0.5 * (r00 + r11 + r22 - 1.0), -1.0), 1.0)
    theta = math.atan2(sin_theta, cos_theta)
    if cos_theta >= 0:  # (iii) and (i): the skew-symmetric part
        u = (v[0] / n, v[1] / n, v[2] / n) if n > 0 else (1.0, 0.0, 0.0)
        return np.array(u), np.float64(theta)
    # (ii): column k of (R + R^T)/2 - cos(theta) I, k the largest diagonal (the first of equals)
    k = 0
    if r11 > r00:
        k = 1
    if r22 > max(r00, r11):
        k = 2
    s01, s02, s12 = 0.5 * (r01 + r10), 0.5 * (r02 + r20), 0.5 * (r12 + r21)
    col = (
        (r00 - cos_theta, s01, s02),
        (s01, r11 - cos_theta, s12),
        (s02, s12, r22 - cos_theta),
    )[k]
    col_norm = _norm_of_one(*col)
    if col_norm is None:
        return None
    scale = col_norm if col_norm > 0 else 1.0
    u = (col[0] / scale, col[1] / scale, col[2] / scale)
    if u[0] * v[0] + u[1] * v[1] + u[2] * v[2] < 0 and sin_theta > _HALF_TURN_TOL:
        u = (-u[0], -u[1], -u[2])
    return np.array(u), np.float64(theta)


@_public
@_in_blocks((3, 3))
def matrix_to_rotvec(R):
    """log: the rotation vector ``theta u`` of ``R``, with theta in [0, pi].

    See :func:`matrix_to_axis_angle` for the algorithm and the sign at pi.
    Magnitudes: R must be a rotation; a tiny rotation keeps its digits (1e-320 stays 1e-320).
    """
    u, theta = matrix_to_axis_angle(R)
    return u * theta[..., None]
