"""Unit quaternions q = (w, x, y, z) = (cos(theta/2), u sin(theta/2)), scalar first as in the lecture.

The algebra (``quat_multiply``, ``quat_conjugate``, ``quat_inverse``,
``quat_normalize``), rotating vectors by the sandwich p' = q p q*
(``quat_rotate``), the conversions to and from matrices and axis-angle, and
the reordering to scipy's and glTF's (x, y, z, w).  ``quat_to_matrix`` gives
the rotation of q / |q|; ``quat_sandwich_matrix`` the matrix of p -> q p q*
itself, which for a non-unit q also scales by |q|^2.
"""

import functools
import math

import numpy as np

from .axis_angle import _norm_of_one, _unit_axis
from .core import (
    _HALF_TURN_TOL,
    _NO_EXPONENT,
    _STRICT,
    _argmax,
    _as_array,
    _blockwise,
    _check_finite,
    _fast_or_careful,
    _half_turn_sign,
    _in_blocks,
    _norm,
    _pick,
    _public,
    _put_quat_matrix,
    _scaled,
    _sum_squares,
    _sum_squares_rows,
    _unit,
)
from .matrices import check_rotation_matrix


def _as_quat(q, name="q"):
    return _as_array(q, name, (4,))


_ZERO_QUATERNION = (
    "q is the zero quaternion (0, 0, 0, 0), which is no rotation; "
    "give a non-zero quaternion (w, x, y, z) (it is normalised)"
)


@_public
def quat_normalize(q):
    """q / |q| for quaternions (w, x, y, z); the zero quaternion is an error.

    Magnitudes: exact for any finite q from 5e-324 to 1.8e308 (a tiny or huge q
    is divided by a power of two near its largest component first).
    """
    return _normalize_quat(_as_quat(q))


def _normalize_quat(q):
    try:
        with np.errstate(**_STRICT):
            return q / np.sqrt(_sum_squares(q))[..., None]
    except FloatingPointError:  # |q|^2 under- or overflows, or q = 0
        pass
    with np.errstate(all="ignore"):
        s, _ = _scaled(q)
        n = np.sqrt(_sum_squares(s))[..., None]  # in [0.5, 2], or 0
    if np.any(n == 0):
        raise ValueError(_ZERO_QUATERNION)
    return s / n


_CONJUGATE = np.array([1.0, -1.0, -1.0, -1.0])


@_public
def quat_conjugate(q):
    """q* = (w, -x, -y, -z) for quaternions (w, x, y, z).  Magnitudes: any finite q."""
    q = _as_quat(q)
    return q * _CONJUGATE


@_public
def quat_inverse(q):
    """q^-1 = q* / |q|^2 for quaternions (w, x, y, z); equals q* for unit q.

    Magnitudes: exact for any finite q (tiny results underflow to subnormals or
    0); ValueError where 1 / |q| overflows (|q| below ~5.6e-309).
    """
    q = _as_quat(q)

    def careful():
        s, e = _scaled(q)  # q^-1 = 2^-e s* / |s|^2
        n2 = _sum_squares(s)[..., None]
        if np.any(n2 == 0):
            raise ValueError(_ZERO_QUATERNION)
        return np.ldexp(s * _CONJUGATE / n2, -e[..., None])

    return _fast_or_careful(
        lambda: q * _CONJUGATE / _sum_squares(q)[..., None],
        careful,
        "q is too small to invert: 1 / |q| overflows double precision (|q| must be above ~5.6e-309); normalise q first",
    )


# The Hamilton product term by term: component c of a b is the sum of sign a_i b_j.
_HAMILTON_TERMS = (
    ((1, 0, 0), (-1, 1, 1), (-1, 2, 2), (-1, 3, 3)),
    ((1, 0, 1), (1, 1, 0), (1, 2, 3), (-1, 3, 2)),
    ((1, 0, 2), (-1, 1, 3), (1, 2, 0), (1, 3, 1)),
    ((1, 0, 3), (1, 1, 2), (-1, 2, 1), (1, 3, 0)),
)


@_public
@_in_blocks((4,), (4,))
def quat_multiply(a, b):
    """Hamilton product a b of quaternions (w, x, y, z).

    (w1, v1)(w2, v2) = (w1 w2 - v1.v2, w1 v2 + w2 v1 + v1 x v2), with
    i^2 = j^2 = k^2 = ijk = -1.  The rotation of a b applies b first.
    Magnitudes: exact for any finite a, b (q times the identity is q, bit for
    bit); tiny products underflow to subnormals or 0; ValueError where the
    product itself overflows (|a| |b| above ~1.8e308).
    """
    a, b = _as_quat(a, "a"), _as_quat(b, "b")
    return _fast_or_careful(
        lambda: _hamilton(a, b),
        lambda: _hamilton_scaled(a, b),
        "the product a b overflows double precision (|a| |b| is above 1.8e308); normalise a or b first",
    )


def _hamilton(a, b):
    w1, x1, y1, z1 = (a[..., n] for n in range(4))
    w2, x2, y2, z2 = (b[..., n] for n in range(4))
    return np.stack(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ],
        axis=-1,
    )


def _hamilton_scaled(a, b):
    """The Hamilton product with no intermediate over- or underflow.

    Each term a_i b_j is kept as mantissa times 2^exponent (np.frexp); the four
    terms of a component are added at the scale of the largest, in the order
    of ``_hamilton``, and only the sum is scaled back (np.ldexp, one rounding
    into the double range: inf where the component overflows).
    """
    fa, ea = np.frexp(a)
    fb, eb = np.frexp(b)
    components = []
    for terms in _HAMILTON_TERMS:
        f = [sign * fa[..., i] * fb[..., j] for sign, i, j in terms]
        e = [np.where(fk == 0, _NO_EXPONENT, ea[..., i] + eb[..., j]) for fk, (_, i, j) in zip(f, terms)]
        top = functools.reduce(np.maximum, e)
        total = sum(np.ldexp(fk, ek - top) for fk, ek in zip(f, e))
        components.append(np.ldexp(total, top))
    return np.stack(components, axis=-1)


@_public
def quat_rotate(q, v):
    """Rotate vectors v (..., 3) by quaternions q (w, x, y, z): p' = q p q^-1, p = (0, v).

    q need not be unit (it is normalised).  Magnitudes: any finite q and v (v
    is scaled by a power of two while it turns); ValueError where a rotated
    component overflows (|v| above 1.8e308).
    """
    q = _normalize_quat(_as_quat(q))
    v = _as_array(v, "v", (3,))

    def careful():
        s, e = _scaled(v)
        return np.ldexp(_rotate(q, s), e[..., None])

    return _fast_or_careful(
        lambda: _rotate(q, v),
        careful,
        "the rotated vector overflows double precision: a component of R v exceeds 1.8e308 (|v| is too large)",
    )


def _rotate(q, v):
    """q (0, v) q* for unit q, without its w component."""
    p = np.concatenate([np.zeros(v.shape[:-1] + (1,)), v], axis=-1)
    return np.ascontiguousarray(_hamilton(_hamilton(q, p), q * _CONJUGATE)[..., 1:])


@_public
def quat_to_matrix(q):
    """Rotation matrix of the quaternion q = (w, x, y, z), normalised first.

    R = I + 2 w [v]x + 2 [v]x^2 with v = (x, y, z), written out:
    [[1 - 2(y^2 + z^2), 2(xy - wz),       2(xz + wy)],
     [2(xy + wz),       1 - 2(x^2 + z^2), 2(yz - wx)],
     [2(xz - wy),       2(yz + wx),       1 - 2(x^2 + y^2)]].
    For a non-unit q every 2 becomes 2 / |q|^2.  q and -q give the same matrix.
    (The map p -> q p q* of a non-unit q itself is :func:`quat_sandwich_matrix`.)
    ``q``: (..., 4); returns (..., 3, 3).
    Magnitudes: any finite q from 5e-324 to 1.8e308 gives its rotation.
    """
    q = _as_array(q, "q", (4,), check_finite=False)  # NaN and inf: refused by _quat_matrix
    if q.shape == (4,):
        one = _quat_matrix_of_one(*q.tolist())
        if one is not None:
            return one
    return _blockwise(_quat_matrix, q, (3, 3))


# One-rotation paths in Python floats take only components of these magnitudes (or 0): then no
# product or sum in their formulas under- or overflows, which would send numpy's fast path to its
# careful one (see core._STRICT); anything else goes the batch way.
_ONE_SMALLEST, _ONE_LARGEST = 2.0**-300, 2.0**300


def _plain_magnitudes(values):
    return all(v == 0.0 or _ONE_SMALLEST <= abs(v) <= _ONE_LARGEST for v in values)


def _quat_matrix_of_one(w, x, y, z):
    """:func:`quat_to_matrix` of one quaternion, in Python floats: ``_quat_matrix``'s fast formula
    (``core._put_quat_matrix`` and ``core._put_rotation``) operation by operation, so the same bits,
    without numpy's cost per call on one rotation (the conventions panel's misreadings, every frame).
    None for NaN, infinity or magnitudes numpy would rescale: the batch path takes over (and refuses)."""
    n2 = w * w + x * x + y * y + z * z
    if not (math.isfinite(n2) and 2.0**-10 <= n2 <= 2.0**10 and _plain_magnitudes((w, x, y, z))):
        return None
    s = 2.0 / n2
    xs, ys, zs = x * s, y * s, z * s
    s12, s13, s23 = x * ys, x * zs, y * zs
    ws = w * s
    a1, a2, a3 = x * ws, y * ws, z * ws
    d1, d2, d3 = xs * x, ys * y, zs * z
    return np.array(
        [
            [1.0 - (d2 + d3), s12 - a3, s13 + a2],
            [s12 + a3, 1.0 - (d1 + d3), s23 - a1],
            [s13 - a2, s23 + a1, 1.0 - (d1 + d2)],
        ]
    )


def _quat_matrix(q, R):
    """The rotation matrices of the quaternions q (n, 4), written into R (n, 3, 3).

    ValueError for NaN or infinity in q: |q|^2 is NaN or inf exactly there
    (where it overflows instead, a FloatingPointError leads to the careful path).
    """

    def fast():
        rows = q.T.copy()  # w, x, y, z: contiguous, so numpy runs faster than on columns
        n2 = _sum_squares_rows(rows)
        _check_finite(n2, "q")
        _put_quat_matrix(rows[0], rows[1:], n2, R)

    def careful():  # zero, tiny or huge |q|^2, or a tiny product
        _check_finite(q, "q")
        rows = _scaled(q)[0].T.copy()  # 2^k q gives the same matrix as q, bit for bit
        n2 = _sum_squares_rows(rows)
        if np.any(n2 == 0):
            raise ValueError(_ZERO_QUATERNION)
        _put_quat_matrix(rows[0], rows[1:], n2, R)

    _fast_or_careful(fast, careful)


@_public
@_in_blocks((4,))
def quat_sandwich_matrix(q):
    """The matrix M of the sandwich p -> q p q* for any quaternion q = (w, x, y, z), NOT normalised.

    M = (w^2 - |v|^2) I + 2 v v^T + 2 w [v]x with v = (x, y, z), written out:
    [[w^2 + x^2 - y^2 - z^2, 2(xy - wz),            2(xz + wy)],
     [2(xy + wz),            w^2 - x^2 + y^2 - z^2, 2(yz - wx)],
     [2(xz - wy),            2(yz + wx),            w^2 - x^2 - y^2 + z^2]].
    M = |q|^2 R(q / |q|): a rotation only for a unit q; otherwise the rotation
    and a uniform scale by |q|^2 (the zero matrix for q = 0).  This is what
    q p q* does to a vector when q is not unit, e.g. the naive quaternion lerp
    between two unit quaternions, which shrinks the cube it turns.
    ``q``: (..., 4); returns (..., 3, 3).
    Magnitudes: tiny or huge q are scaled, M(2^e s) = 4^e M(s); ValueError where
    an entry overflows (|q|^2 above 1.8e308).
    """
    q = _as_quat(q)

    def careful():
        s, e = _scaled(q)
        return np.ldexp(_sandwich(s), 2 * e[..., None, None])

    return _fast_or_careful(
        lambda: _sandwich(q),
        careful,
        "q is too large: the matrix of p -> q p q* has entries of size |q|^2, which overflow double precision",
    )


def _sandwich(q):
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    ww, xx, yy, zz = w * w, x * x, y * y, z * z
    M = np.empty(q.shape[:-1] + (3, 3))
    M[..., 0, 0] = ww + xx - yy - zz
    M[..., 0, 1] = 2 * (x * y - w * z)
    M[..., 0, 2] = 2 * (x * z + w * y)
    M[..., 1, 0] = 2 * (x * y + w * z)
    M[..., 1, 1] = ww - xx + yy - zz
    M[..., 1, 2] = 2 * (y * z - w * x)
    M[..., 2, 0] = 2 * (x * z - w * y)
    M[..., 2, 1] = 2 * (y * z + w * x)
    M[..., 2, 2] = ww - xx - yy + zz
    return M


def _canonical_quat(q):
    """The one of q, -q with w > 0; at w = 0 exactly the largest |x|, |y|, |z| is made positive."""
    sign = np.where(q[..., 0] < 0, -1.0, 1.0)
    half_turn = q[..., 0] == 0
    if np.any(half_turn):
        sign[half_turn] = _half_turn_sign(q[half_turn][..., 1:])
    return q * sign[..., None]


@_public
@_in_blocks((3, 3))
def matrix_to_quat(R):
    """Unit quaternion (w, x, y, z) of the rotation ``R``, with w >= 0.

    Shepperd's method.  With ``A = R32 - R23``, ``B = R13 - R31``,
    ``C = R21 - R12``, ``D = R12 + R21``, ``E = R13 + R31``, ``F = R23 + R32``
    and ``t = tr R``, the symmetric matrix 4 q q^T is
        [[1 + t, A,              B,              C            ],
         [A,     1 + 2 R11 - t,  D,              E            ],
         [B,     D,              1 + 2 R22 - t,  F            ],
         [C,     E,              F,              1 + 2 R33 - t]].
    Every row is a multiple of q; the row with the largest diagonal entry is
    the best conditioned, so q = that row, normalised.  At w = 0 (half-turns)
    the largest-magnitude of x, y, z is made positive.
    ``R``: (..., 3, 3), must be a rotation; returns (..., 4).
    Magnitudes: a rotation's entries are at most 1; a tiny rotation keeps its digits.
    """
    R = check_rotation_matrix(R)
    if R.shape == (3, 3):
        one = _rotation_quat_of_one(R.tolist())
        if one is not None:
            return one
    return _rotation_quat(R)


def _canonical_sign_of_one(w, x, y, z):
    """``_canonical_quat``'s sign for one quaternion: -1 where w < 0; at w = 0 the sign that makes the
    largest of |x|, |y|, |z| (the first of equals, as np.argmax) positive."""
    if w != 0.0:
        return -1.0 if w < 0 else 1.0
    lead = max((x, y, z), key=abs)  # the first of the largest, as np.argmax
    return -1.0 if lead < 0 else 1.0


def _rotation_quat_of_one(R):
    """:func:`_rotation_quat` of one checked rotation ``R`` (nested lists), in Python floats.

    The panels read one orientation's quaternion every frame; numpy's cost per
    call on one matrix (~0.15 ms) is most of the work.  Shepperd's method as
    in the batch code, entry by entry and in the same order, so the same bits.
    None where the row's norm is so tiny that ``_norm`` rescales (never for a rotation).
    """
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = R
    t = r00 + r11 + r22
    A, B, C = r21 - r12, r02 - r20, r10 - r01
    D, E, F = r01 + r10, r02 + r20, r12 + r21
    K = ((1 + t, A, B, C), (A, 1 + 2 * r00 - t, D, E), (B, D, 1 + 2 * r11 - t, F), (C, E, F, 1 + 2 * r22 - t))
    row, best = 0, K[0][0]
    for m in (1, 2, 3):
        if K[m][m] > best:
            row, best = m, K[m][m]
    w, x, y, z = K[row]
    n = math.sqrt(w * w + x * x + y * y + z * z)
    if n < 1e-150 or not math.isfinite(n):
        return None
    w, x, y, z = w / n, x / n, y / n, z / n
    sign = _canonical_sign_of_one(w, x, y, z)
    return np.array([w * sign, x * sign, y * sign, z * sign])


def _rotation_quat(R):
    """:func:`matrix_to_quat` of rotation matrices R that are already checked."""
    d0, d1, d2 = R[..., 0, 0], R[..., 1, 1], R[..., 2, 2]
    t = d0 + d1 + d2
    A, B, C = R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]
    D, E, F = R[..., 0, 1] + R[..., 1, 0], R[..., 0, 2] + R[..., 2, 0], R[..., 1, 2] + R[..., 2, 1]
    K = [[1 + t, A, B, C], [A, 1 + 2 * d0 - t, D, E], [B, D, 1 + 2 * d1 - t, F], [C, E, F, 1 + 2 * d2 - t]]
    row = _argmax([K[n][n] for n in range(4)])
    q = np.stack([_pick(row, [K[n][c] for n in range(4)]) for c in range(4)], axis=-1)
    q /= _norm(q)[..., None]
    return _canonical_quat(q)


@_public
def axis_angle_to_quat(axis, angle):
    """q = (cos(theta/2), u sin(theta/2)) with u = axis / |axis|; (..., 3), (...) -> (..., 4).

    Magnitudes: any finite axis and angle (sin and cos reduce theta/2 exactly).
    """
    u, angle = _unit_axis(axis, angle)
    half = 0.5 * np.asarray(angle)[..., None]
    u, half = np.broadcast_arrays(u, half)
    return np.concatenate([np.cos(half[..., :1]), u * np.sin(half)], axis=-1)


@_public
def quat_to_axis_angle(q):
    """``(unit_axis, angle)`` of the quaternion q = (w, x, y, z), angle in [0, pi].

    q is normalised and replaced by -q if w < 0 (q and -q are one rotation),
    then theta = 2 atan2(|v|, w) and u = v / |v|.  At angle 0 the axis is
    (1, 0, 0); at angle pi the largest-magnitude component of u is positive.
    Magnitudes: any finite non-zero q (normalised exactly, see :func:`quat_normalize`).
    """
    q = _as_quat(q)
    if q.shape == (4,):
        one = _quat_to_axis_angle_of_one(*q.tolist())
        if one is not None:
            return one
    q = _canonical_quat(_normalize_quat(q))
    v = q[..., 1:]
    theta = 2.0 * np.arctan2(_norm(v), q[..., 0])
    u = _unit(v, np.array([1.0, 0.0, 0.0]))
    # w within rounding noise of 0: a half-turn, where the tie-break decides the sign.
    half_turn = np.abs(q[..., 0]) <= _HALF_TURN_TOL
    return np.where(half_turn[..., None], u * _half_turn_sign(u)[..., None], u), theta


def _quat_to_axis_angle_of_one(w, x, y, z):
    """:func:`quat_to_axis_angle` of one quaternion, in Python floats: the batch code's steps (normalise,
    the canonical sign, 2 atan2(|v|, w), v / |v|, the half-turn tie-break) in the same order, so the same
    bits, without numpy's cost per call (the panels' readout, every frame).  None for magnitudes numpy
    would rescale, NaN or infinity: the batch path takes over."""
    if not _plain_magnitudes((w, x, y, z)):
        return None
    n = math.sqrt(w * w + x * x + y * y + z * z)
    if n == 0.0:
        return None  # the zero quaternion: the batch path says why it is refused
    w, x, y, z = w / n, x / n, y / n, z / n
    sign = _canonical_sign_of_one(w, x, y, z)
    w, x, y, z = w * sign, x * sign, y * sign, z * sign
    norm = _norm_of_one(x, y, z)
    if norm is None:
        return None
    theta = 2.0 * math.atan2(norm, w)
    u = [x / norm, y / norm, z / norm] if norm > 0 else [1.0, 0.0, 0.0]
    if abs(w) <= _HALF_TURN_TOL:
        tie = -1.0 if max(u, key=abs) < 0 else 1.0
        u = [c * tie for c in u]
    return np.array(u), np.float64(theta)


@_public
def quat_to_xyzw(q):
    """Reorder (w, x, y, z) -> (x, y, z, w), the order of scipy and glTF.  Magnitudes: any finite q."""
    q = _as_quat(q)
    return np.concatenate([q[..., 1:], q[..., :1]], axis=-1)


@_public
def quat_from_xyzw(q):
    """Reorder (x, y, z, w) (scipy, glTF) -> (w, x, y, z), the order used here.  Magnitudes: any finite q."""
    q = _as_quat(q)
    return np.concatenate([q[..., 3:], q[..., :3]], axis=-1)
