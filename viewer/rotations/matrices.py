"""Rotation matrices: the elementary rotations, the cross-product matrix, and what makes a matrix a rotation.

* ``rot_x``, ``rot_y``, ``rot_z``, ``rot_about``: the basic rotations
  Rx, Ry, Rz (right-hand rule, active, column vectors: ``v' = R v``);
* ``skew``: [v]x with [v]x w = v x w;
* ``check_rotation_matrix``, ``is_rotation_matrix``, ``rotation_defects``:
  R R^T = I and det R = +1 (the lecture's SO(3));
* ``orthonormalize``: the nearest rotation; ``geodesic_angle``: the angle of
  R0^T R1, the distance between two orientations.

Rodrigues' formula R = cos(t) I + sin(t) [u]x + (1 - cos t) u u^T turns an
axis and an angle into a matrix, so it lives with them in
:mod:`viewer.rotations.axis_angle`; this module needs no axis or angle.
"""

import functools
import math

import numpy as np

from .core import ROTATION_ATOL, _as_array, _dot, _in_blocks, _norm, _public, _scaled

_AXIS_INDEX = {"X": 0, "Y": 1, "Z": 2}


def _elementary(axis, angle):
    """Rotation by ``angle`` about the coordinate axis 0 (x), 1 (y) or 2 (z).

    Built on the rule ``R e_axis = e_axis``; the other two basis vectors turn
    by ``angle`` in their plane (right-hand rule).
    """
    angle = _as_array(angle, "angle")
    if angle.shape == ():
        return _elementary_of_one(axis, float(angle))
    c, s = np.cos(angle), np.sin(angle)
    i, j = (axis + 1) % 3, (axis + 2) % 3
    R = np.zeros(angle.shape + (3, 3))
    R[..., axis, axis] = 1.0
    R[..., i, i] = c
    R[..., i, j] = -s
    R[..., j, i] = s
    R[..., j, j] = c
    return R


def _elementary_of_one(axis, angle):
    """:func:`_elementary` for one angle (a Python float): math.cos and math.sin give numpy's bits,
    and the matrix is made from a list, without numpy's cost of writing a (3, 3) array entry by entry
    (the Euler panel shows its three factors every frame, and the animation builds one triple's)."""
    c, s = math.cos(angle), math.sin(angle)
    i, j = (axis + 1) % 3, (axis + 2) % 3
    R = [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]
    R[axis][axis] = 1.0
    R[i][i], R[i][j], R[j][i], R[j][j] = c, -s, s, c
    return np.array(R)


@_public
def rot_x(angle):
    """Rx(t) = [[1, 0, 0], [0, cos t, -sin t], [0, sin t, cos t]]; shape (..., 3, 3).

    Magnitudes: any finite angle (sin and cos reduce it exactly).
    """
    return _elementary(0, angle)


@_public
def rot_y(angle):
    """Ry(t) = [[cos t, 0, sin t], [0, 1, 0], [-sin t, 0, cos t]]; shape (..., 3, 3).

    Magnitudes: any finite angle (sin and cos reduce it exactly).
    """
    return _elementary(1, angle)


@_public
def rot_z(angle):
    """Rz(t) = [[cos t, -sin t, 0], [sin t, cos t, 0], [0, 0, 1]]; shape (..., 3, 3).

    Magnitudes: any finite angle (sin and cos reduce it exactly).
    """
    return _elementary(2, angle)


_ELEMENTARY = {letter: functools.partial(_elementary, n) for letter, n in _AXIS_INDEX.items()}


@_public
def rot_about(axis, angle):
    """Rx, Ry or Rz by ``angle`` (radians) for ``axis`` "X", "Y" or "Z" (an Euler order's letters).

    Magnitudes: any finite angle.
    """
    if not isinstance(axis, str) or axis not in _ELEMENTARY:
        raise ValueError(f"axis must be 'X', 'Y' or 'Z', got {axis!r}")
    return _ELEMENTARY[axis](angle)


@_public
def skew(v):
    """The cross-product matrix [v]x, with [v]x w = v x w; shape (..., 3, 3).

    [v]x = [[0, -z, y], [z, 0, -x], [-y, x, 0]].  Magnitudes: any finite v (entries are copied).
    """
    v = _as_array(v, "v", (3,))
    x, y, z = v[..., 0], v[..., 1], v[..., 2]
    S = np.zeros(v.shape[:-1] + (3, 3))
    S[..., 0, 1], S[..., 0, 2] = -z, y
    S[..., 1, 0], S[..., 1, 2] = z, -x
    S[..., 2, 0], S[..., 2, 1] = -y, x
    return S


def _vee(R):
    """(R32 - R23, R13 - R31, R21 - R12), i.e. 2 sin(theta) u for a rotation."""
    return np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]], axis=-1)


def _transpose(R):
    return np.swapaxes(R, -1, -2)


@_public
def check_rotation_matrix(R, name="R", atol=ROTATION_ATOL):
    """``R`` as a C-contiguous float64 ``(..., 3, 3)`` array, or ValueError if it is not a rotation.

    The message says what fails (R R^T = I or det R = +1) and how to fix it.
    An input that is already such an array is returned as it is (not copied).
    Magnitudes: any finite R (a huge or tiny one is reported as no rotation).
    """
    R = _as_array(R, name, (3, 3))
    if R.shape == (3, 3):
        one = _defects_of_one(R)
        if one is not None and one[0] <= atol and abs(one[1] - 1.0) <= atol:
            return np.ascontiguousarray(R)
    error, det = _defects(R)
    ok = (error <= atol) & (np.abs(det - 1.0) <= atol)
    if not np.all(ok):
        ortho, det = error[~ok][0], det[~ok][0]
        raise ValueError(
            f"{name} is not a rotation matrix: max |R R^T - I| = {ortho:.3g}, "
            f"det R = {det:.6g} (need R R^T = I and det R = +1 "
            f"within {atol:g}); orthonormalize(R) gives the nearest rotation"
        )
    return np.ascontiguousarray(R)


@_public
def rotation_defects(R):
    """How far R is from a rotation: (max |R R^T - I|, det R), each of shape (...).

    R R^T = I says the rows are unit vectors at right angles to each other;
    det R = r1 . (r2 x r3) = +1 excludes reflections.  A rotation gives
    (0, 1) up to rounding.  ``R``: (..., 3, 3) finite.
    Magnitudes: any finite R; where R R^T or det R overflows (entries above
    ~1e102) that defect is inf or -inf, never NaN: the matrix is no rotation.
    """
    return _defects(_as_array(R, "R", (3, 3)))


@_in_blocks((3, 3))
def _defects(R):
    """(max |R R^T - I|, det R) for any finite R: inf where they overflow, never NaN."""
    if R.ndim == 2:
        one = _defects_of_one(R)
        if one is not None:
            return one
    try:
        with np.errstate(over="raise", invalid="raise", under="ignore"):
            return _defects_formula(R)
    except FloatingPointError:
        pass
    with np.errstate(all="ignore"):
        error, _ = _defects_formula(R)  # inf - inf = NaN only where R R^T overflows anyway
        s, e = _scaled(R.reshape(R.shape[:-2] + (9,)))  # det(2^e S) = 2^(3e) det(S)
        _, det = _defects_formula(s.reshape(R.shape))
        return np.where(np.isnan(error), np.inf, error), np.ldexp(det, 3 * e)


def _defects_of_one(R):
    """:func:`_defects` of one (3, 3) matrix, in Python floats: the same products and sums in the same
    order as ``_defects_formula``, so the same bits, without numpy's cost per call (the window checks a
    dozen single matrices a frame).  None where a number overflows: the numpy path takes over."""
    (a, b, c), (d, e, f), (g, h, i) = R.tolist()
    error = max(
        abs(a * a + b * b + c * c - 1.0),
        abs(d * d + e * e + f * f - 1.0),
        abs(g * g + h * h + i * i - 1.0),
        abs(a * d + b * e + c * f),
        abs(a * g + b * h + c * i),
        abs(d * g + e * h + f * i),
    )
    det = a * (e * i - f * h) + b * (f * g - d * i) + c * (d * h - e * g)  # r1 . (r2 x r3)
    if math.isfinite(error) and math.isfinite(det):
        return np.float64(error), np.float64(det)
    return None


def _defects_formula(R):
    r1, r2, r3 = R[..., 0, :], R[..., 1, :], R[..., 2, :]
    error = np.abs(_dot(r1, r1) - 1.0)
    for a, b, want in ((r2, r2, 1.0), (r3, r3, 1.0), (r1, r2, 0.0), (r1, r3, 0.0), (r2, r3, 0.0)):
        error = np.maximum(error, np.abs(_dot(a, b) - want))
    return error, _dot(r1, np.cross(r2, r3))


@_public
def is_rotation_matrix(R, *, atol=ROTATION_ATOL):
    """True where R R^T = I and det R = +1, both within ``atol`` (see :func:`rotation_defects`).

    ``R``: (..., 3, 3) finite; returns a bool array of shape (...).
    Magnitudes: any finite R (huge or tiny entries are simply not a rotation).
    """
    error, det = _defects(_as_array(R, "R", (3, 3)))
    return (error <= atol) & (np.abs(det - 1.0) <= atol)


@_public
def orthonormalize(R):
    """The rotation matrix nearest to R (in the Frobenius norm).

    R = U S V^T (SVD)  ->  U diag(1, 1, det(U V^T)) V^T, the special
    orthogonal polar factor.  The det term keeps the result a rotation
    (det +1) even when R is a reflection.  ``R``: (..., 3, 3).
    Magnitudes: any finite R (LAPACK's SVD scales tiny and huge matrices itself).
    """
    R = _as_array(R, "R", (3, 3))
    U, _, Vt = np.linalg.svd(R)
    d = np.sign(np.linalg.det(U @ Vt))
    d = np.where(d == 0, 1.0, d)
    U = U.copy()
    U[..., :, 2] *= d[..., None]
    return U @ Vt


@_public
@_in_blocks((3, 3), (3, 3))
def geodesic_angle(R0, R1):
    """The angle in [0, pi] of the rotation R0^T R1 (the distance on SO(3)).

    theta = atan2(|v|/2, (tr M - 1)/2) for M = R0^T R1: accurate at 0 and pi.
    Magnitudes: R0 and R1 must be rotations; a tiny angle keeps its digits.
    """
    R0, R1 = check_rotation_matrix(R0, "R0"), check_rotation_matrix(R1, "R1")
    if R0.shape == R1.shape == (3, 3):
        one = _geodesic_angle_of_one(R0, R1)
        if one is not None:
            return one
    M = _transpose(R0) @ R1
    sin_theta = 0.5 * _norm(_vee(M))
    cos_theta = 0.5 * (np.trace(M, axis1=-2, axis2=-1) - 1.0)
    return np.arctan2(sin_theta, cos_theta)


def _geodesic_angle_of_one(R0, R1):
    """:func:`geodesic_angle` of one pair of checked (3, 3) rotations, in Python floats.

    The window asks for a few single angles a frame (the conventions panel's
    misreadings), and numpy's cost per call on one matrix (about 0.1 ms) is far
    more than the arithmetic.  The same operations in the same order as the
    batch formula, so the same bits: M = R0^T R1 by the same numpy product (its
    sums may be fused multiply-adds, which plain floats cannot copy), then
    sin = |vee(M)| / 2 and cos = (tr M - 1) / 2 in floats and math.atan2
    (numpy's arctan2 gives the same bits).  None where |vee(M)| is below 1e-150
    and vee(M) is not exactly 0: ``_norm`` rescales there, and the batch path takes over.
    """
    (a, b, c), (d, e, f), (g, h, i) = (_transpose(R0) @ R1).tolist()
    x, y, z = h - f, c - g, d - b
    n = math.sqrt(x * x + y * y + z * z)
    if n < 1e-150 and not x == y == z == 0.0:  # the squares may have underflowed: _norm rescales
        return None
    return np.float64(math.atan2(0.5 * n, 0.5 * (a + e + i - 1.0)))
