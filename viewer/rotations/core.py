"""The numeric engine under every rotation function: input checking, floating-point care and blocks.

Nothing here is a rotation yet; the other modules (matrices, euler, axis_angle,
quaternions, interpolation) are written on top of it, and a student can read
them without it.  What it promises them:

* **One input gate** (``_as_array``): real numbers only (TypeError for bool,
  complex, strings), the right trailing shape and finite values (ValueError).
* **Every finite double is valid input**, from 5e-324 to 1.8e308.  Each
  public function runs its fast formula with floating-point errors raising
  (``_STRICT``, ``_fast_or_careful``); the rare inputs that trip it are
  recomputed on a careful path: scaled by a power of two (``_scaled``, exact)
  before a norm is taken (``_norm``, ``_unit``).  The ``_public`` decorator
  turns what is still left (no finite answer exists) into a ValueError, so
  **no numpy RuntimeWarning escapes** a public function.
* **Large batches in blocks** of ``_BLOCK`` rotations (``_in_blocks``,
  ``_blockwise``): the same numbers, 2-3x faster, because numpy's
  temporaries stay in the CPU cache.
* **One rotation in Python floats**: a public function given exactly one
  rotation (a (3, 3) matrix, a (4,) quaternion, a (3,) Euler triple, one
  angle) skips the blocking (``_is_one``) and runs a ``_..._of_one`` copy of
  its formula in plain floats, step by step in the batch's order, so the
  same bits (tests/test_rotations_one.py), without numpy's 50-250 us a call
  on one rotation (the window converts a few dozen single rotations a frame).
  Where a one-path would need a careful step (a tiny norm, a huge
  quaternion) it returns None and the batch formula runs.
* Kernels that write a rotation matrix I + [a]x + S - (tr S) I into a block
  (``_put_rotation``, ``_put_quat_matrix``): the one formula behind both
  Rodrigues' matrix and the quaternion matrix.

This module imports numpy and the standard library only.
"""

import functools
import math
import numbers
from typing import Any

import numpy as np

#: Default tolerance for "is this a rotation matrix?" (R R^T = I, det R = 1).
ROTATION_ATOL = 1e-6


# The fast formulas run under this: any overflow, underflow, 0/0 or x/0 stops
# them with a FloatingPointError, and those inputs are recomputed on a scaled
# path (``_scaled``) under np.errstate(all="ignore").  Entering it costs a few
# microseconds a call (a block of 6144 rotations takes ~0.5 ms).
_STRICT: dict[str, Any] = {"over": "raise", "under": "raise", "invalid": "raise", "divide": "raise"}


# np.frexp exponent given to zero terms, so they never decide a scale.
_NO_EXPONENT = -(2**30)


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
            raise ValueError(f"{function.__name__}: no finite double-precision result for this input ({exc})") from None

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
        raise TypeError(f"{name} must be real numbers (int or float), not the {type(x).__name__} {x!r}")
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
                isinstance(element, (bool, np.bool_)) or not isinstance(element, numbers.Real)
            ):
                raise TypeError(
                    f"{name} must be real numbers (int or float), but it holds the {type(element).__name__} {element!r}"
                )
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
        raise ValueError(f"{name} holds a number outside the range of a double (|x| <= 1.8e308) ({exc})") from None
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
    if a.ndim < n or a.shape[a.ndim - n :] != tuple(trailing):
        want = "(..., " + ", ".join(map(str, trailing)) + ")" if n else "any shape"
        raise ValueError(f"{name} must have shape {want}, got shape {a.shape}")
    if check_finite:
        _check_finite(a, name)
    return a


def _check_finite(a, name):
    """ValueError unless every number in ``a`` is finite."""
    if not np.isfinite(a).all():
        raise ValueError(f"{name} contains NaN or infinity; only finite numbers are accepted")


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
            if len(args) >= n and all(_is_one(a, t) for a, t in zip(args, trailing_shapes)):
                return function(*args, **kwargs)  # one rotation: nothing to block, nothing to broadcast
            try:
                arrays = [_real_array(a, "input") for a in args[:n]]
            except (TypeError, ValueError):
                return function(*args, **kwargs)  # which raises, naming the argument
            if len(arrays) < n or any(
                a.ndim < len(t) or a.shape[a.ndim - len(t) :] != t for a, t in zip(arrays, trailing_shapes)
            ):
                return function(*args, **kwargs)
            lead = np.broadcast_shapes(*(a.shape[: a.ndim - len(t)] for a, t in zip(arrays, trailing_shapes)))
            size = math.prod(lead)
            if size <= 2 * _BLOCK:
                return function(*arrays, *args[n:], **kwargs)
            flat = [np.broadcast_to(a, lead + t).reshape((size,) + t) for a, t in zip(arrays, trailing_shapes)]
            blocks: list[np.ndarray] = []  # one array per output of the function, made with the first block
            for start in range(0, size, _BLOCK):
                result = function(*(f[start : start + _BLOCK] for f in flat), *args[n:], **kwargs)
                parts = result if isinstance(result, tuple) else (result,)
                if not blocks:
                    blocks = [np.empty((size,) + p.shape[1:], p.dtype) for p in parts]
                for out, part in zip(blocks, parts):
                    out[start : start + len(part)] = part
            outputs = tuple(out.reshape(lead + out.shape[1:]) for out in blocks)
            return outputs if isinstance(result, tuple) else outputs[0]

        return blocked

    return decorate


def _is_one(a, core_shape):
    """True for a float64 ndarray of exactly ``core_shape``: one rotation, which goes past the blocking."""
    return type(a) is np.ndarray and a.shape == core_shape and a.dtype == np.float64


def _blockwise(kernel, x, core_shape):
    """``kernel(rows, out)`` on blocks of ``_BLOCK`` rows of ``x`` (..., k); returns (..., *core_shape).

    The same blocking as ``_in_blocks``, for a kernel that writes its result
    into ``out``, a block of the one result array: no copying afterwards.
    """
    result = np.empty(x.shape[:-1] + core_shape)
    rows, out = x.reshape(-1, x.shape[-1]), result.reshape((-1,) + core_shape)
    for start in range(0, len(rows), _BLOCK):
        kernel(rows[start : start + _BLOCK], out[start : start + _BLOCK])
    return result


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


def _sum_squares_rows(v):
    """x^2 + y^2 + ... of the rows of v (k, n): the squared norms of the n columns."""
    total = v[0] * v[0]
    for row in v[1:]:
        total += row * row
    return total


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
    """a . b over a short last axis, (..., 3) or (..., 4): faster than np.sum, which loops slowly there."""
    total = a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]
    for i in range(3, a.shape[-1]):
        total = total + a[..., i] * b[..., i]
    return total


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
    """options[index] element-wise: the option chosen by ``index`` at each position (one np.choose)."""
    return np.choose(index, options)


def _half_turn_sign(v):
    """-1 or +1 so that the largest-magnitude component of v (..., 3) becomes positive.

    The sign tie-break at a half-turn, where u and -u are the same rotation.
    """
    k = np.argmax(np.abs(v), axis=-1)
    lead = np.take_along_axis(v, k[..., None], axis=-1)[..., 0]
    return np.where(lead < 0, -1.0, 1.0)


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
