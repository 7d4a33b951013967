"""The lecture's rotation math, in pure numpy.

Conventions (the same table is in README.md):

* Right-handed coordinates; **active** rotations of **column** vectors: ``v' = R v``.
* Angles are in **radians** here (the UI and the command line speak degrees).
* Matrices are ``(..., 3, 3)`` float64.  Every function broadcasts over the
  leading dimensions: ``(..., 3, 3)``, ``(..., 4)``, ``(..., 3)``; scalars give
  shape ``()``.  Results are always float64.
* Quaternions are ``(w, x, y, z)``, **scalar first**, as in the lecture:
  ``q = (cos(theta/2), u sin(theta/2))``.  scipy and glTF use ``(x, y, z, w)``:
  convert with :func:`quat_to_xyzw` / :func:`quat_from_xyzw`.
* Composition: ``R_a @ R_b`` applies ``R_b`` first in the global frame, which is
  the same as adding ``R_b`` in the local frame of ``R_a`` (the lecture's
  ``R_a (+) R_b``).
* Euler angles: ``order`` is one of the 12 strings in :data:`EULER_ORDERS`;
  intrinsic (about the axes of the rotating frame, the lecture's convention) or
  extrinsic (about the fixed global axes) is the keyword ``intrinsic``, never
  the letter case.
* Bad input (NaN/inf, wrong trailing shape, zero quaternion, zero axis with a
  non-zero angle, an unknown order, a matrix that is not a rotation) raises
  ``ValueError`` saying what was wrong and what is accepted.  Nothing is
  silently returned as NaN and nothing is silently orthonormalised: call
  :func:`orthonormalize` yourself to project a matrix to the nearest rotation.
  Input that is not real numbers (bool, complex, strings, other objects) raises
  ``TypeError``.

Magnitudes: every finite double is valid input, from the smallest subnormal
(5e-324) to the largest (1.8e308), also mixed in one vector.  The fast formulas
run with floating-point errors raising; the inputs that trip them are recomputed
on a careful path: quaternions and vectors scaled by a power of two (exact)
before a norm is taken, the quaternion product term by term as mantissa and
exponent, angles beyond pi reduced modulo 2 pi exactly as ``atan2(sin a, cos a)``
(numpy's sin and cos reduce any finite argument correctly).  Where the true
result is no finite double (``|rotvec|`` or a quaternion product above 1.8e308,
the inverse of a quaternion of norm 1e-320, slerp at ``t = 1e308``) a
``ValueError`` says so.  No public function lets a numpy ``RuntimeWarning`` escape.

This module imports numpy only; it knows nothing of OpenGL, windows or panels.
"""

import functools
import math
import numbers

import numpy as np

__all__ = [
    "EULER_ORDERS", "ROTATION_ATOL", "check_rotation_matrix",
    "rot_x", "rot_y", "rot_z", "rot_about", "skew",
    "euler_to_matrix", "matrix_to_euler", "is_gimbal_locked", "euler_rate_matrix",
    "axis_angle_to_matrix", "matrix_to_axis_angle",
    "rotvec_to_matrix", "matrix_to_rotvec",
    "quat_to_matrix", "matrix_to_quat", "quat_multiply", "quat_conjugate",
    "quat_inverse", "quat_normalize", "quat_rotate", "axis_angle_to_quat",
    "quat_to_axis_angle", "quat_to_xyzw", "quat_from_xyzw",
    "is_rotation_matrix", "rotation_defects", "orthonormalize", "geodesic_angle",
    "slerp", "quat_slerp", "nlerp", "lerp_quat", "lerp_matrix", "lerp_euler", "lerp_rotvec",
]

#: The 12 valid Euler orders: the same axis never appears twice in a row.
#: The first six are Tait-Bryan angles (three different axes), the last six
#: proper Euler angles (first axis = last axis).
EULER_ORDERS = (
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
    "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ",
)

#: Default tolerance for "is this a rotation matrix?" (R R^T = I, det R = 1).
ROTATION_ATOL = 1e-6

_AXIS_INDEX = {"X": 0, "Y": 1, "Z": 2}

# Below this, cos(middle angle) (Tait-Bryan) or sin(middle angle) (proper
# Euler) counts as exactly zero in matrix_to_euler: gimbal lock.  It only has
# to catch rounding noise (~1e-16); the angles reproduce R either way.
_LOCK_TOL = 1e-13


# --------------------------------------------------------------------------
# Input checking (one place turns user input into float64 arrays) and
# floating-point errors.
# --------------------------------------------------------------------------

# The fast formulas run under this: any overflow, underflow, 0/0 or x/0 stops
# them with a FloatingPointError, and those inputs are recomputed on a scaled
# path (``_scaled``) under np.errstate(all="ignore").  Entering it costs a few
# microseconds a call (a block of 6144 rotations takes ~0.5 ms).
_STRICT = {"over": "raise", "under": "raise", "invalid": "raise", "divide": "raise"}

# np.frexp exponent given to zero terms, so they never decide a scale.
_NO_EXPONENT = -(2 ** 30)


def _public(function):
    """Decorator of every public function: no numpy RuntimeWarning escapes it.

    The function runs with overflow, invalid operations (0/0, inf - inf) and
    division by zero raising; underflow to a subnormal or zero is a correct
    rounding and stays silent.  Each function catches the FloatingPointErrors
    of its fast formulas itself and recomputes (see ``_STRICT``); one that
    still gets here means the input has no finite answer: a ValueError.
    """
    @functools.wraps(function)
    def public(*args, **kwargs):
        try:
            with np.errstate(over="raise", invalid="raise", divide="raise", under="ignore"):
                return function(*args, **kwargs)
        except FloatingPointError as exc:
            raise ValueError(f"{function.__name__}: no finite double-precision result "
                             f"for this input ({exc})") from None
    return public


# Python's own number types, which np.asarray turns into int64/float64 as they are.
_PLAIN_NUMBERS = frozenset((float, int))


def _reject_non_real(x, name):
    """TypeError unless ``x`` (anything but an ndarray) holds only real numbers.

    Looked at before numpy converts ``x``, because ``np.asarray([1.0, True])``
    silently gives a float array.  A flat list of floats and ints costs one
    ``set(map(type, x))``; nested lists are walked list by list.  Types numpy
    may still convert (array-likes, numpy scalars) are left to the dtype check.
    """
    kind = type(x)
    if kind in _PLAIN_NUMBERS:
        return
    if kind is list or kind is tuple:
        if not set(map(type, x)) <= _PLAIN_NUMBERS:
            for element in x:
                if type(element) not in _PLAIN_NUMBERS:
                    _reject_non_real(element, name)
        return
    if isinstance(x, (bool, np.bool_)):
        raise TypeError(f"{name} must be real numbers (int or float), not the bool {x!r}")
    if isinstance(x, (str, bytes)) or (isinstance(x, numbers.Complex) and not isinstance(x, numbers.Real)):
        raise TypeError(f"{name} must be real numbers (int or float), not the "
                        f"{type(x).__name__} {x!r}")
    if isinstance(x, np.ndarray) and x.dtype.kind not in "fiu":
        _check_real_dtype(x, name)


def _check_real_dtype(a, name):
    """TypeError unless the array ``a`` holds real numbers: an int or float dtype, or objects that are.

    bool, complex, string, void, datetime ... arrays are refused; an object
    array passes only if every element is a ``numbers.Real`` that is not a bool.
    """
    kind = a.dtype.kind
    if kind in "fiu":
        return
    if kind == "O":
        for element in a.flat:
            if type(element) not in _PLAIN_NUMBERS and (
                    isinstance(element, (bool, np.bool_)) or not isinstance(element, numbers.Real)):
                raise TypeError(f"{name} must be real numbers (int or float), but it holds "
                                f"the {type(element).__name__} {element!r}")
        return
    raise TypeError(f"{name} must be real numbers (int or float), not an array of dtype {a.dtype}")


def _real_array(x, name):
    """``x`` as a float64 array (any values, any shape); TypeError if it is not real numbers."""
    if type(x) is not np.ndarray:
        _reject_non_real(x, name)
        try:
            x = np.asarray(x)
        except (TypeError, ValueError) as exc:  # ragged nesting and the like
            raise ValueError(f"{name} must be an array of real numbers ({exc})") from None
    if x.dtype == np.float64:
        return x
    _check_real_dtype(x, name)
    try:
        with np.errstate(over="ignore"):  # a long double beyond the range: refused just below
            a = x.astype(np.float64)
    except (OverflowError, TypeError, ValueError) as exc:  # e.g. a Python int of 400 digits
        raise ValueError(f"{name} holds a number outside the range of a double "
                         f"(|x| <= 1.8e308) ({exc})") from None
    if x.dtype.kind == "f" and not np.isfinite(a).all() and np.isfinite(x).all():
        raise ValueError(f"{name} holds a number outside the range of a double (|x| <= 1.8e308)")
    return a


def _as_array(x, name, trailing=(), *, check_finite=True):
    """``x`` as a finite float64 array whose shape ends with ``trailing``.

    The one input gate: TypeError for anything but real numbers, ValueError
    for a wrong trailing shape or NaN/infinity.  ``check_finite=False`` leaves
    NaN/infinity to the caller, which must then call ``_check_finite`` itself
    (quat_to_matrix and rotvec_to_matrix do, on the sums of squares they
    compute anyway: a quarter or a third of the work of looking at every number).
    """
    a = _real_array(x, name)
    n = len(trailing)
    if a.ndim < n or a.shape[a.ndim - n:] != tuple(trailing):
        want = "(..., " + ", ".join(map(str, trailing)) + ")" if n else "any shape"
        raise ValueError(f"{name} must have shape {want}, got shape {a.shape}")
    if check_finite:
        _check_finite(a, name)
    return a


def _check_finite(a, name):
    """ValueError unless every number in ``a`` is finite."""
    if not np.isfinite(a).all():
        raise ValueError(f"{name} contains NaN or infinity; only finite numbers are accepted")


@_public
def check_rotation_matrix(R, name="R", atol=ROTATION_ATOL):
    """``R`` as a C-contiguous float64 ``(..., 3, 3)`` array, or ValueError if it is not a rotation.

    The message says what fails (R R^T = I or det R = +1) and how to fix it.
    An input that is already such an array is returned as it is (not copied).
    Magnitudes: any finite R (a huge or tiny one is reported as no rotation).
    """
    R = _as_array(R, name, (3, 3))
    error, det = _defects(R)
    ok = (error <= atol) & (np.abs(det - 1.0) <= atol)
    if not np.all(ok):
        ortho, det = error[~ok][0], det[~ok][0]
        raise ValueError(
            f"{name} is not a rotation matrix: max |R R^T - I| = {ortho:.3g}, "
            f"det R = {det:.6g} (need R R^T = I and det R = +1 "
            f"within {atol:g}); orthonormalize(R) gives the nearest rotation")
    return np.ascontiguousarray(R)


# Below this, sin(theta) or |w| of a unit quaternion is rounding noise of a
# half-turn: the axis sign tie-break at angle pi applies (u and -u are one rotation).
_HALF_TURN_TOL = 1e-15

# Large batches are processed this many rotations at a time (see _in_blocks and
# _blockwise); of 4096, 6144, 8192 and 12288, 6144 measured fastest (benchmarks/).
_BLOCK = 6144


def _in_blocks(*trailing_shapes):
    """Decorator: run a function on blocks of ``_BLOCK`` items of a large batch.

    Every function here works element-wise over the leading dimensions, so
    splitting a batch of 10^6 rotations into blocks and joining the results
    gives the same numbers.  It is 2-3x faster because numpy's temporaries
    then stay in the CPU cache.  ``trailing_shapes`` gives the core shape of
    each leading positional argument, e.g. ``(4,)`` for quaternions.
    Inputs of the wrong shape or type go straight to the function, which names them.
    """
    def decorate(function):
        @functools.wraps(function)
        def blocked(*args, **kwargs):
            n = len(trailing_shapes)
            try:
                arrays = [_real_array(a, "input") for a in args[:n]]
            except (TypeError, ValueError):
                return function(*args, **kwargs)  # which raises, naming the argument
            if len(arrays) < n or any(
                    a.ndim < len(t) or a.shape[a.ndim - len(t):] != t
                    for a, t in zip(arrays, trailing_shapes)):
                return function(*args, **kwargs)
            lead = np.broadcast_shapes(*(a.shape[:a.ndim - len(t)] for a, t in zip(arrays, trailing_shapes)))
            size = math.prod(lead)
            if size <= 2 * _BLOCK:
                return function(*arrays, *args[n:], **kwargs)
            flat = [np.broadcast_to(a, lead + t).reshape((size,) + t) for a, t in zip(arrays, trailing_shapes)]
            outputs = None
            for start in range(0, size, _BLOCK):
                result = function(*(f[start:start + _BLOCK] for f in flat), *args[n:], **kwargs)
                parts = result if isinstance(result, tuple) else (result,)
                if outputs is None:
                    outputs = [np.empty((size,) + p.shape[1:], p.dtype) for p in parts]
                for out, part in zip(outputs, parts):
                    out[start:start + len(part)] = part
            outputs = tuple(out.reshape(lead + out.shape[1:]) for out in outputs)
            return outputs if isinstance(result, tuple) else outputs[0]
        return blocked
    return decorate


def _blockwise(kernel, x, core_shape):
    """``kernel(rows, out)`` on blocks of ``_BLOCK`` rows of ``x`` (..., k); returns (..., *core_shape).

    The same blocking as ``_in_blocks``, for a kernel that writes its result
    into ``out``, a block of the one result array: no copying afterwards.
    """
    result = np.empty(x.shape[:-1] + core_shape)
    rows, out = x.reshape(-1, x.shape[-1]), result.reshape((-1,) + core_shape)
    for start in range(0, len(rows), _BLOCK):
        kernel(rows[start:start + _BLOCK], out[start:start + _BLOCK])
    return result


def _check_order(order):
    if not isinstance(order, str) or order not in EULER_ORDERS:
        raise ValueError(
            f"unknown Euler order {order!r}; use one of the 12 orders "
            f"{', '.join(EULER_ORDERS)} (upper case; choose intrinsic/extrinsic "
            f"with the keyword intrinsic=True/False)")
    return order


def _fast_or_careful(fast, careful, overflow=None):
    """``fast()`` with floating-point errors raising; on one, ``careful()`` (the scaled path) instead.

    ValueError(``overflow``) where even the careful result is not finite: the
    true answer is no double.  ``overflow=None``: the careful path's result is
    always finite (it raises itself where it is not), so it is not looked at again.
    """
    try:
        with np.errstate(**_STRICT):
            return fast()
    except FloatingPointError:
        pass
    with np.errstate(all="ignore"):
        result = careful()
    if overflow is not None and not np.all(np.isfinite(result)):
        raise ValueError(overflow)
    return result


def _scaled(v):
    """``(s, e)`` with ``v = s 2^e`` row by row, ``max |s_i|`` in [0.5, 1) (s = 0, e = 0 for a zero row).

    Scaling by a power of two is exact, except for components more than 2^1074
    times smaller than the largest, which underflow; they are below the last
    digit of anything computed from the row (a norm, a unit vector).  Call under
    np.errstate(all="ignore").
    """
    e = np.frexp(np.max(np.abs(v), axis=-1))[1]
    return np.ldexp(v, -e[..., None]), e


def _sum_squares(v):
    """sum v_i^2 over a short last axis (faster than np.sum there)."""
    return sum(v[..., i] * v[..., i] for i in range(v.shape[-1]))


def _norm(v):
    """Euclidean norm over the last axis, exact for tiny and huge vectors.

    Where ``sum v_i^2`` under- or overflows, ``|v| = 2^e |s|`` with
    ``v = 2^e s`` (see ``_scaled``) is used instead, so a vector of 1e-200s is
    not zero.  inf only where |v| itself exceeds the largest double.
    """
    with np.errstate(all="ignore"):  # rescued just below
        n = np.array(np.sqrt(_sum_squares(v)))
        rescue = (n < 1e-150) | ~np.isfinite(n)
        if np.any(rescue):
            s, e = _scaled(v[rescue])
            n[rescue] = np.ldexp(np.sqrt(_sum_squares(s)), e)
    return n


def _unit(v, fallback):
    """v / |v| over the last axis, or ``fallback`` where v is zero.

    Tiny and huge vectors (|v| outside [1e-150, 1e150]) are scaled by a power of
    two first, so the result is a unit vector for v ~ 1e-320 and v ~ 1e308.
    """
    with np.errstate(all="ignore"):  # the bad rows are redone just below
        n = np.sqrt(_sum_squares(v))[..., None]
        u = v / n
        bad = ~((n > 1e-150) & (n < 1e150))[..., 0]
        if np.any(bad):
            s, _ = _scaled(v[bad])
            ns = np.sqrt(_sum_squares(s))[..., None]
            u[bad] = np.where(ns > 0, s / np.where(ns > 0, ns, 1.0), fallback)
    return u


def _dot(a, b):
    """a . b over the last axis of (..., 3) arrays (faster than np.sum for 3 terms)."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def _argmax(values):
    """Index of the largest of a list of equally shaped arrays (first one wins ties).

    Faster than np.argmax over a short last axis, which numpy loops slowly.
    """
    best, index = values[0], np.zeros(np.shape(values[0]), dtype=np.intp)
    for n, value in enumerate(values[1:], start=1):
        index = np.where(value > best, n, index)
        best = np.maximum(best, value)
    return index


def _pick(index, options):
    """options[index] element-wise: the option chosen by ``index`` at each position."""
    return np.select([index == n for n in range(len(options))], options)


def _half_turn_sign(v):
    """-1 or +1 so that the largest-magnitude component of v (..., 3) becomes positive.

    The sign tie-break at a half-turn, where u and -u are the same rotation.
    """
    k = np.argmax(np.abs(v), axis=-1)
    lead = np.take_along_axis(v, k[..., None], axis=-1)[..., 0]
    return np.where(lead < 0, -1.0, 1.0)


# --------------------------------------------------------------------------
# Elementary rotations and the cross-product matrix
# --------------------------------------------------------------------------

def _elementary(axis, angle):
    """Rotation by ``angle`` about the coordinate axis 0 (x), 1 (y) or 2 (z).

    Built on the rule ``R e_axis = e_axis``; the other two basis vectors turn
    by ``angle`` in their plane (right-hand rule).
    """
    angle = _as_array(angle, "angle")
    c, s = np.cos(angle), np.sin(angle)
    i, j = (axis + 1) % 3, (axis + 2) % 3
    R = np.zeros(angle.shape + (3, 3))
    R[..., axis, axis] = 1.0
    R[..., i, i] = c
    R[..., i, j] = -s
    R[..., j, i] = s
    R[..., j, j] = c
    return R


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
    return np.stack([R[..., 2, 1] - R[..., 1, 2],
                     R[..., 0, 2] - R[..., 2, 0],
                     R[..., 1, 0] - R[..., 0, 1]], axis=-1)


def _transpose(R):
    return np.swapaxes(R, -1, -2)


# --------------------------------------------------------------------------
# Euler angles
# --------------------------------------------------------------------------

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
    if proper:      # m = i: e_i x e_j = s e_k
        col = cc * R[..., :, j] - s * sc * R[..., :, k]
    else:           # m = k: e_k x e_j = -s e_i
        col = cc * R[..., :, j] + s * sc * R[..., :, i]
    # R_i(a) e_j = cos a e_j + s sin a e_k
    a = np.arctan2(s * col[..., k], col[..., j])
    return np.stack([_wrap_pi(a), b, _wrap_pi(c)], axis=-1)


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


# --------------------------------------------------------------------------
# Axis-angle and rotation vectors (exp and log)
# --------------------------------------------------------------------------

def _unit_axis(axis, angle, name="axis"):
    """Normalise ``axis`` (..., 3) at any magnitude; a zero axis is allowed only with angle 0."""
    axis = _as_array(axis, name, (3,))
    angle = _as_array(angle, "angle")
    if np.any(np.all(axis == 0, axis=-1) & (angle != 0)):
        raise ValueError(f"{name} is the zero vector, which has no direction; "
                         f"give a non-zero axis (it is normalised) or angle 0")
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
            raise ValueError("rotvec is too long: its length |v| exceeds the largest double "
                             "(1.8e308), so its angle is not a number")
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


def _sum_squares_rows(v):
    """x^2 + y^2 + ... of the rows of v (k, n): the squared norms of the n columns."""
    total = v[0] * v[0]
    for row in v[1:]:
        total += row * row
    return total


def _put_quat_matrix(w, v, n2, R):
    """R = I + s w [v]x + s [v]x^2, s = 2 / |q|^2, into R (n, 3, 3) for quaternions q = (w, v).

    ``w`` (n,), ``v`` rows (x, y, z) (3, n), ``n2`` = |q|^2.  In the notation
    of ``_put_rotation``: a = s w v and S = s v v^T.
    """
    s = 2.0 / n2
    vs = v * s
    (x, y, _), (_, ys, zs) = v, vs
    o = (x * ys, x * zs, y * zs)
    a = v * (w * s)
    vs *= v  # (x xs, y ys, z zs): in place, so fewer temporaries compete for the CPU cache
    _put_rotation(a, vs, o, R)


def _put_rotation(a, d, o, R):
    """R = I + [a]x + S - (tr S) I, written into R (n, 3, 3).

    ``a`` = (a1, a2, a3) and the symmetric S (diagonal ``d``, off-diagonal
    ``o`` = (S12, S13, S23)) are rows (3, n).  The quaternion matrix
    (a = s w v, S = s v v^T) and Rodrigues' (a = A v, S = B v v^T) have this form:
    [[1 - (S22 + S33), S12 - a3,        S13 + a2       ],
     [S12 + a3,        1 - (S11 + S33), S23 - a1       ],
     [S13 - a2,        S23 + a1,        1 - (S11 + S22)]].
    """
    (a1, a2, a3), (d1, d2, d3), (s12, s13, s23) = a, d, o
    np.subtract(1.0, d2 + d3, out=R[:, 0, 0])
    np.subtract(s12, a3, out=R[:, 0, 1])
    np.add(s13, a2, out=R[:, 0, 2])
    np.add(s12, a3, out=R[:, 1, 0])
    np.subtract(1.0, d1 + d3, out=R[:, 1, 1])
    np.subtract(s23, a1, out=R[:, 1, 2])
    np.subtract(s13, a2, out=R[:, 2, 0])
    np.add(s23, a1, out=R[:, 2, 1])
    np.subtract(1.0, d1 + d2, out=R[:, 2, 2])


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
    v = _vee(R)
    sin_theta = 0.5 * _norm(v)
    cos_theta = np.clip(0.5 * (R[..., 0, 0] + R[..., 1, 1] + R[..., 2, 2] - 1.0), -1.0, 1.0)
    theta = np.arctan2(sin_theta, cos_theta)

    # (iii) and (i): the skew-symmetric part, accurate unless theta is near pi.
    u_skew = _unit(v, np.array([1.0, 0.0, 0.0]))

    # (ii): column k of B = (R + R^T)/2 - cos(theta) I, accurate unless theta is near 0.
    k = _argmax([R[..., 0, 0], R[..., 1, 1], R[..., 2, 2]])
    s01, s02, s12 = [0.5 * (R[..., i, j] + R[..., j, i]) for i, j in ((0, 1), (0, 2), (1, 2))]
    col = np.stack([_pick(k, [R[..., 0, 0] - cos_theta, s01, s02]),
                    _pick(k, [s01, R[..., 1, 1] - cos_theta, s12]),
                    _pick(k, [s02, s12, R[..., 2, 2] - cos_theta])], axis=-1)
    col_norm = _norm(col)
    u_sym = col / np.where(col_norm > 0, col_norm, 1.0)[..., None]  # component k > 0
    # The sign of u agrees with v, unless v is rounding noise (theta = pi to
    # within 1e-15): then the tie-break stands (the component k of u_sym > 0).
    flip = (_dot(u_sym, v) < 0) & (sin_theta > _HALF_TURN_TOL)
    u_sym = np.where(flip[..., None], -u_sym, u_sym)

    u = np.where((cos_theta < 0)[..., None], u_sym, u_skew)
    return u, theta


@_public
@_in_blocks((3, 3))
def matrix_to_rotvec(R):
    """log: the rotation vector ``theta u`` of ``R``, with theta in [0, pi].

    See :func:`matrix_to_axis_angle` for the algorithm and the sign at pi.
    Magnitudes: R must be a rotation; a tiny rotation keeps its digits (1e-320 stays 1e-320).
    """
    u, theta = matrix_to_axis_angle(R)
    return u * theta[..., None]


# --------------------------------------------------------------------------
# Unit quaternions (w, x, y, z)
# --------------------------------------------------------------------------

def _as_quat(q, name="q"):
    return _as_array(q, name, (4,))


_ZERO_QUATERNION = ("q is the zero quaternion (0, 0, 0, 0), which is no rotation; "
                    "give a non-zero quaternion (w, x, y, z) (it is normalised)")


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
    return _fast_or_careful(lambda: q * _CONJUGATE / _sum_squares(q)[..., None], careful,
                            "q is too small to invert: 1 / |q| overflows double precision "
                            "(|q| must be above ~5.6e-309); normalise q first")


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
    return _fast_or_careful(lambda: _hamilton(a, b), lambda: _hamilton_scaled(a, b),
                            "the product a b overflows double precision (|a| |b| is above "
                            "1.8e308); normalise a or b first")


def _hamilton(a, b):
    w1, x1, y1, z1 = (a[..., n] for n in range(4))
    w2, x2, y2, z2 = (b[..., n] for n in range(4))
    return np.stack([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
                     w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                     w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2], axis=-1)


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
    return _fast_or_careful(lambda: _rotate(q, v), careful,
                            "the rotated vector overflows double precision: a component of "
                            "R v exceeds 1.8e308 (|v| is too large)")


def _rotate(q, v):
    """q (0, v) q* for unit q, without its w component."""
    p = np.concatenate([np.zeros(v.shape[:-1] + (1,)), v], axis=-1)
    return np.ascontiguousarray(_hamilton(_hamilton(q, p), q * _CONJUGATE)[..., 1:])


@_public
def quat_to_matrix(q, *, normalize=True):
    """Rotation matrix of the quaternion q = (w, x, y, z), normalised first.

    R = I + 2 w [v]x + 2 [v]x^2 with v = (x, y, z), written out:
    [[1 - 2(y^2 + z^2), 2(xy - wz),       2(xz + wy)],
     [2(xy + wz),       1 - 2(x^2 + z^2), 2(yz - wx)],
     [2(xz - wy),       2(yz + wx),       1 - 2(x^2 + y^2)]].
    For a non-unit q every 2 becomes 2 / |q|^2.  q and -q give the same matrix.

    ``normalize=False``: the matrix of the map p -> q p q* itself, which for
    a non-unit q is |q|^2 times the rotation of q / |q| (a rotation and a
    uniform scale; the zero matrix for q = 0):
    [[w^2 + x^2 - y^2 - z^2, 2(xy - wz), 2(xz + wy)], [2(xy + wz), w^2 - x^2 + y^2 - z^2, ...], ...].
    ``q``: (..., 4); returns (..., 3, 3).
    Magnitudes: any finite q from 5e-324 to 1.8e308 gives its rotation; with
    ``normalize=False``, ValueError where |q|^2 overflows.
    """
    if not normalize:
        return _quat_sandwich_matrix(_as_quat(q))
    q = _as_array(q, "q", (4,), check_finite=False)  # NaN and inf: refused by _quat_matrix
    return _blockwise(_quat_matrix, q, (3, 3))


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


@_in_blocks((4,))
def _quat_sandwich_matrix(q):
    """The matrix of p -> q p q* for any quaternion q (..., 4), not normalised.

    Tiny or huge q: M(2^e s) = 4^e M(s); ValueError where an entry overflows.
    """
    def careful():
        s, e = _scaled(q)
        return np.ldexp(_sandwich(s), 2 * e[..., None, None])
    return _fast_or_careful(lambda: _sandwich(q), careful,
                            "q is too large for normalize=False: the matrix of p -> q p q* "
                            "has entries of size |q|^2, which overflow double precision")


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
    d0, d1, d2 = R[..., 0, 0], R[..., 1, 1], R[..., 2, 2]
    t = d0 + d1 + d2
    A, B, C = R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]
    D, E, F = R[..., 0, 1] + R[..., 1, 0], R[..., 0, 2] + R[..., 2, 0], R[..., 1, 2] + R[..., 2, 1]
    K = [[1 + t, A, B, C],
         [A, 1 + 2 * d0 - t, D, E],
         [B, D, 1 + 2 * d1 - t, F],
         [C, E, F, 1 + 2 * d2 - t]]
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
    q = _canonical_quat(_normalize_quat(_as_quat(q)))
    v = q[..., 1:]
    theta = 2.0 * np.arctan2(_norm(v), q[..., 0])
    u = _unit(v, np.array([1.0, 0.0, 0.0]))
    # w within rounding noise of 0: a half-turn, where the tie-break decides the sign.
    half_turn = np.abs(q[..., 0]) <= _HALF_TURN_TOL
    return np.where(half_turn[..., None], u * _half_turn_sign(u)[..., None], u), theta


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


# --------------------------------------------------------------------------
# Properties of rotation matrices
# --------------------------------------------------------------------------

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
    error = max(abs(a * a + b * b + c * c - 1.0), abs(d * d + e * e + f * f - 1.0), abs(g * g + h * h + i * i - 1.0),
                abs(a * d + b * e + c * f), abs(a * g + b * h + c * i), abs(d * g + e * h + f * i))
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
    M = _transpose(R0) @ R1
    sin_theta = 0.5 * _norm(_vee(M))
    cos_theta = 0.5 * (np.trace(M, axis1=-2, axis2=-1) - 1.0)
    return np.arctan2(sin_theta, cos_theta)


# --------------------------------------------------------------------------
# Interpolation: the right ones (slerp) and the naive ones the lecture warns about
# --------------------------------------------------------------------------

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
