"""Hostile input (issue 12): the math is right or refuses, at every magnitude.

Inputs span the whole double range, from the smallest subnormal (5e-324) to
the largest finite double (1.8e308), alone and mixed in one vector.  Every
public function either raises ValueError (only where no finite answer
exists) or returns the right answer.  The oracles do not use the module:

* exact rational arithmetic (``fractions.Fraction``) for everything that is
  rational: the quaternion product, the inverse q* / |q|^2, the unnormalised
  sandwich matrix, the lerps;
* for the rest, the input rescaled by a power of two into the normal range
  (exact), then scipy or a textbook formula, with ``math.cos`` / ``math.sin``
  / ``math.hypot`` for huge angles and lengths.

Warnings are errors here: no RuntimeWarning may escape a public function.
Every input is passed read-only, so a function that wrote into one fails.
Also here: complex, string, boolean and object input is a TypeError.
"""

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from rotation_helpers import (
    PI,
    assert_rotation_matrices,
    floats,
    normalize,
    reference_euler_matrix,
    rotation_matrices,
    scipy_from_wxyz,
)
from test_rotations_plain_arrays import CALLS
from viewer import rotations as rot

pytestmark = pytest.mark.filterwarnings("error")

# A third of the profile's examples per property (50 in "ci"): there are many properties, and
# each example spans the double range anyway.  HYPOTHESIS_PROFILE=dev runs more.
fewer_examples = settings(max_examples=max(10, settings.default.max_examples // 3))

DBL_MAX = float(np.finfo(float).max)
TINY = 5e-324  # the smallest subnormal, 2^-1074
EPS = float(np.finfo(float).eps)
TINY_FRACTION = Fraction(TINY)
IDENTITY_Q = np.array([1.0, 0.0, 0.0, 0.0])


# ---------------------------------------------------------------------------
# Strategies: magnitudes from 5e-324 to 1.8e308
# ---------------------------------------------------------------------------

EDGES = [TINY, 1e-320, 2.2250738585072014e-308, 1e-300, 1e-154, 1e-8, 1.0, 1e8, 1e154, 1e300, 1.7e308, DBL_MAX]
magnitudes = st.one_of(st.integers(-323, 308).map(lambda k: float(f"1e{k}")), st.sampled_from(EDGES))
signs = st.sampled_from([1.0, -1.0])
signed_magnitudes = st.tuples(signs, magnitudes).map(lambda a: a[0] * a[1])

# One component: zero, an ordinary number, or anything from subnormal to huge.
components = st.one_of(
    st.just(0.0),
    floats(-10, 10),
    signed_magnitudes,
    st.tuples(floats(0.1, 1.0), signed_magnitudes).map(lambda a: a[0] * a[1]),
)


def directions(n):
    """Unit-ish vectors of length n with no tiny components (0 or |c| >= 1e-3)."""
    part = st.one_of(st.just(0.0), floats(1e-3, 1.0), floats(-1.0, -1e-3))
    return st.lists(part, min_size=n, max_size=n).map(np.array).filter(lambda v: np.abs(v).max() > 0.1)


def extreme_vectors(n):
    """Length-n vectors whose components are anything from 5e-324 to 1.8e308, or mixed."""
    mixed = st.lists(components, min_size=n, max_size=n).map(np.array)
    scaled = st.tuples(directions(n), magnitudes).map(lambda a: a[0] * a[1])
    return st.one_of(mixed, scaled)


def nonzero(strategy):
    return strategy.filter(lambda v: np.any(v != 0))


quats, vecs = extreme_vectors(4), extreme_vectors(3)
times = st.one_of(floats(0, 1), floats(-3, 3), signed_magnitudes)


# ---------------------------------------------------------------------------
# Oracles and checks
# ---------------------------------------------------------------------------


def frozen(x):
    """A read-only float64 copy: a function that writes into its input fails."""
    a = np.array(x, dtype=float)
    a.setflags(write=False)
    return a


def rescaled(x):
    """x times the power of two that brings its largest component into [0.5, 1): exact, in the normal range."""
    x = np.asarray(x, dtype=float)
    m = np.abs(x).max()
    return x if m == 0 else np.array([math.ldexp(c, -math.frexp(m)[1]) for c in x.ravel()]).reshape(x.shape)


def unit(x):
    return normalize(rescaled(x))


def rodrigues(u, c, s):
    """cos t I + sin t [u]x + (1 - cos t) u u^T from a unit axis and given cos t, sin t."""
    u = np.asarray(u, dtype=float)
    K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
    return c * np.eye(3) + s * K + (1 - c) * np.outer(u, u)


def exact(x):
    return [Fraction(float(c)) for c in np.ravel(x)]


def answer_or_refusal(function, args, values, scales, kwargs=None):
    """function(*args), which must be a ValueError if an exact value is beyond the largest double.

    Within rounding (8 eps times its scale) of that limit either is right; returns None if refused.
    """
    limit = Fraction(DBL_MAX)
    slack = [8 * Fraction(EPS) * b for b in scales]
    if any(abs(v) > limit + e for v, e in zip(values, slack)):
        with pytest.raises(ValueError, match=r"(?i)overflow|too small|too large"):
            function(*args, **(kwargs or {}))
        return None
    try:
        return function(*args, **(kwargs or {}))
    except ValueError:
        assert any(abs(v) > limit - e for v, e in zip(values, slack)), "refused a representable answer"
        return None


def assert_exactly_close(actual, exact_values, bounds, ulps=4):
    """|actual - exact| <= ulps eps bound + 2 * 2^-1074 for each component, in exact arithmetic."""
    for a, e, b in zip(np.ravel(actual), exact_values, bounds):
        assert math.isfinite(a)
        error = abs(Fraction(float(a)) - e)
        assert error <= ulps * Fraction(EPS) * b + 2 * TINY_FRACTION, (float(a), float(e), float(error))


def plain(*arrays):
    for a in arrays:
        a = np.asarray(a)
        assert a.dtype == np.float64 and a.flags.c_contiguous


# ---------------------------------------------------------------------------
# The examples of issue 12, one by one
# ---------------------------------------------------------------------------

H, S = 1.7e308, TINY
TURN_120_ABOUT_111 = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
RX90 = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # exact: its angle is float pi/2


def test_huge_quaternion_is_the_turn_of_its_direction():
    np.testing.assert_allclose(rot.quat_normalize([H] * 4), [0.5] * 4, rtol=0, atol=3e-16)
    np.testing.assert_allclose(rot.quat_to_matrix([H] * 4), TURN_120_ABOUT_111, rtol=0, atol=1e-15)
    np.testing.assert_allclose(rot.quat_to_matrix([H] * 4), rot.quat_to_matrix([1, 1, 1, 1]), rtol=0, atol=1e-15)
    np.testing.assert_array_equal(rot.quat_to_matrix([H, S, 0, 0]), np.eye(3))
    np.testing.assert_array_equal(rot.quat_normalize([H, S, 0, 0]), IDENTITY_Q)
    axis, angle = rot.quat_to_axis_angle([H] * 4)
    np.testing.assert_allclose(axis, [3**-0.5] * 3, rtol=0, atol=1e-15)
    assert angle == pytest.approx(2 * PI / 3, abs=1e-15)


def test_subnormal_quaternion_is_the_turn_of_its_direction():
    # |q| = 5e-324 sqrt(2) rounds back to 5e-324: dividing by it gave a matrix that is no rotation.
    np.testing.assert_array_equal(rot.quat_to_matrix([S, S, 0, 0]), rot.quat_to_matrix([1, 1, 0, 0]))
    np.testing.assert_allclose(rot.quat_to_matrix([S, S, 0, 0]), RX90, rtol=0, atol=1e-15)
    np.testing.assert_allclose(rot.quat_normalize([S, S, 0, 0]), [0.5**0.5] * 2 + [0, 0], rtol=0, atol=3e-16)


def test_huge_rotation_vectors_and_angles():
    R = rot.rotvec_to_matrix([1e154] * 3)
    assert_rotation_matrices(R, atol=1e-14)
    u = np.full(3, 3**-0.5)
    np.testing.assert_allclose(R @ u, u, rtol=0, atol=1e-15)
    t = math.hypot(1e154, 1e154, 1e154)
    np.testing.assert_allclose(R, rodrigues(u, math.cos(t), math.sin(t)), rtol=0, atol=1e-14)
    with pytest.raises(ValueError, match=r"(?i)length.*exceeds|overflow"):
        rot.rotvec_to_matrix([H] * 3)  # |v| = 2.9e308: the angle itself is not a double
    np.testing.assert_allclose(
        rot.axis_angle_to_matrix([1, 1, 1], 1e300), rodrigues(u, math.cos(1e300), math.sin(1e300)), rtol=0, atol=1e-14
    )
    np.testing.assert_allclose(
        rot.axis_angle_to_matrix([H] * 3, 1.0), rot.axis_angle_to_matrix([1, 1, 1], 1.0), rtol=0, atol=1e-15
    )
    np.testing.assert_allclose(
        rot.axis_angle_to_quat([H] * 3, 1e300), [math.cos(5e299)] + [math.sin(5e299) * 3**-0.5] * 3, rtol=0, atol=1e-15
    )


def test_slerp_and_nlerp_at_huge_t():
    e0, e1 = IDENTITY_Q, np.array([0.0, 1.0, 0.0, 0.0])  # W = float pi/2 exactly
    np.testing.assert_allclose(
        rot.quat_slerp([H] * 4, e0, 0.5), rot.quat_slerp([1, 1, 1, 1], e0, 0.5), rtol=0, atol=1e-15
    )
    for t in (1e10, 1e300, 1e308):
        a = t * (PI / 2)
        np.testing.assert_allclose(rot.quat_slerp(e0, e1, t), [math.cos(a), math.sin(a), 0, 0], rtol=0, atol=1e-15)
        np.testing.assert_allclose(
            rot.slerp(np.eye(3), RX90, t), rodrigues([1, 0, 0], math.cos(a), math.sin(a)), rtol=0, atol=1e-15
        )
        np.testing.assert_array_equal(rot.quat_slerp(e1, e1, t), e1)
        np.testing.assert_array_equal(rot.nlerp(e1, e1, t), e1)
    np.testing.assert_allclose(rot.nlerp(e0, e1, H), [-(0.5**0.5), 0.5**0.5, 0, 0], rtol=0, atol=3e-16)
    for t in (H, -DBL_MAX):
        with pytest.raises(ValueError, match=r"(?i)overflow"):
            rot.quat_slerp(e0, e1, t)  # t W = 2.7e308
        with pytest.raises(ValueError, match=r"(?i)overflow"):
            rot.slerp(np.eye(3), RX90, t)


def test_quaternion_product_inverse_and_rotation_at_the_edges():
    with pytest.raises(ValueError, match=r"(?i)product.*overflow"):
        rot.quat_multiply([H] * 4, [H] * 4)
    np.testing.assert_array_equal(rot.quat_multiply([H] * 4, IDENTITY_Q), [H] * 4)
    np.testing.assert_array_equal(rot.quat_multiply(IDENTITY_Q, [H, -S, S, 0]), [H, -S, S, 0])
    np.testing.assert_array_equal(rot.quat_multiply([S] * 4, [S] * 4), [0.0] * 4)  # 2.5e-647 underflows to 0
    np.testing.assert_array_equal(
        rot.quat_multiply([1e-160, 0, 0, 0], [1e-160, 0, 0, 0]), [float(Fraction(1e-160) ** 2), 0, 0, 0]
    )  # a correctly rounded subnormal
    with pytest.raises(ValueError, match=r"(?i)too small to invert|overflow"):
        rot.quat_inverse([S, 0, 0, 0])
    inverse = rot.quat_inverse([H] * 4)  # 1 / (4 * 1.7e308) = 1.47e-309, subnormal
    np.testing.assert_array_equal(inverse, [float(1 / (4 * Fraction(H)))] + [-float(1 / (4 * Fraction(H)))] * 3)
    np.testing.assert_allclose(rot.quat_rotate([H] * 4, [H, 0, 0]), [0, H, 0], rtol=1e-15, atol=1e-300)
    np.testing.assert_array_equal(rot.quat_rotate([S, 0, 0, 0], [DBL_MAX, -S, 0]), [DBL_MAX, -S, 0])
    z45 = [math.cos(PI / 8), 0, 0, math.sin(PI / 8)]
    with pytest.raises(ValueError, match=r"(?i)overflow"):
        rot.quat_rotate(z45, [DBL_MAX, DBL_MAX, 0])  # R v = (0, 1.41 DBL_MAX, 0)
    with pytest.raises(ValueError, match=r"(?i)overflow"):
        rot.quat_sandwich_matrix([H] * 4)
    np.testing.assert_array_equal(rot.quat_sandwich_matrix([S, 0, 0, 0]), np.zeros((3, 3)))


def test_lerps_at_huge_t():
    np.testing.assert_array_equal(rot.lerp_euler([1, 2, 3], [1, 2, 3], 1e300), [1, 2, 3])
    np.testing.assert_array_equal(rot.lerp_matrix(np.eye(3), 2 * np.eye(3), H), (1 + H) * np.eye(3))
    np.testing.assert_array_equal(
        rot.lerp_rotvec([S, 0, 0], [0, 0, 0], 1e300), [float((1 - Fraction(1e300)) * S), 0, 0]
    )  # -4.9e-24: S is not lost
    for function, x0, x1 in (
        (rot.lerp_euler, [1, 0, 0], [-1, 0, 0]),
        (rot.lerp_rotvec, [0, H, 0], [0, -H, 0]),
        (rot.lerp_matrix, np.eye(3), -np.eye(3)),
        (rot.lerp_quat, [0.6, 0.8, 0, 0], [0.8, -0.6, 0, 0]),
    ):
        with pytest.raises(ValueError, match=r"(?i)overflow"):
            function(x0, x1, -DBL_MAX)


def test_huge_matrices_are_no_rotations():
    huge = np.full((3, 3), 1e300)
    assert not rot.is_rotation_matrix(huge)
    with pytest.raises(ValueError, match=r"not a rotation matrix"):
        rot.check_rotation_matrix(huge)
    assert rot.rotation_defects(huge) == (np.inf, 0.0)  # det of the rank-1 matrix is exactly 0
    assert rot.rotation_defects(np.diag([1e200, -1e200, 1e200])) == (np.inf, -np.inf)
    np.testing.assert_allclose(rot.orthonormalize(np.diag([H, H, H])), np.eye(3), rtol=0, atol=1e-15)


# ---------------------------------------------------------------------------
# Quaternions at every magnitude
# ---------------------------------------------------------------------------


@fewer_examples
@given(quats)
def test_normalize_matrix_and_axis_angle_of_any_quaternion(q):
    q = frozen(q)
    if not np.any(q):
        for function in (rot.quat_normalize, rot.quat_to_matrix, rot.quat_to_axis_angle):
            with pytest.raises(ValueError, match="zero"):
                function(q)
        return
    n = rot.quat_normalize(q)
    np.testing.assert_allclose(np.linalg.norm(n), 1.0, rtol=0, atol=1e-15)
    np.testing.assert_allclose(n, unit(q), rtol=0, atol=1e-15)
    R = rot.quat_to_matrix(q)
    assert_rotation_matrices(R, atol=1e-14)
    np.testing.assert_allclose(R, scipy_from_wxyz(rescaled(q)).as_matrix(), rtol=0, atol=1e-14)
    axis, angle = rot.quat_to_axis_angle(q)
    assert 0 <= angle <= PI
    np.testing.assert_allclose(np.linalg.norm(axis), 1.0, rtol=0, atol=1e-15)
    np.testing.assert_allclose(rot.axis_angle_to_matrix(axis, angle), R, rtol=0, atol=1e-12)
    plain(n, R, axis, angle)


@fewer_examples
@given(directions(4), st.integers(-1000, 1000), st.integers(-305, 300))
def test_scaled_quaternions_give_the_same_rotation(q, k, ten):
    """2^k q: bit for bit the same matrix and unit quaternion; 10^k q: the same to 1e-15."""
    R = rot.quat_to_matrix(frozen(q))
    np.testing.assert_array_equal(rot.quat_to_matrix(frozen(np.ldexp(q, k))), R)
    np.testing.assert_array_equal(rot.quat_normalize(frozen(np.ldexp(q, k))), rot.quat_normalize(q))
    np.testing.assert_allclose(rot.quat_to_matrix(frozen(q * float(f"1e{ten}"))), R, rtol=0, atol=1e-15)


def exact_hamilton(a, b):
    """The exact product a b and, per component, the sum of |terms| (the rounding scale)."""
    w1, x1, y1, z1 = exact(a)
    w2, x2, y2, z2 = exact(b)
    rows = [
        (w1 * w2, -x1 * x2, -y1 * y2, -z1 * z2),
        (w1 * x2, x1 * w2, y1 * z2, -z1 * y2),
        (w1 * y2, -x1 * z2, y1 * w2, z1 * x2),
        (w1 * z2, x1 * y2, -y1 * x2, z1 * w2),
    ]
    return [sum(r) for r in rows], [sum(abs(t) for t in r) for r in rows]


@fewer_examples
@given(quats, quats)
def test_quaternion_product_is_exact_or_refused(a, b):
    product, scale = exact_hamilton(a, b)
    ours = answer_or_refusal(rot.quat_multiply, (frozen(a), frozen(b)), product, scale)
    if ours is not None:
        plain(ours)
        assert_exactly_close(ours, product, scale)


@fewer_examples
@given(quats)
def test_identity_is_neutral_bit_for_bit(q):
    np.testing.assert_array_equal(rot.quat_multiply(frozen(q), IDENTITY_Q), q)
    np.testing.assert_array_equal(rot.quat_multiply(IDENTITY_Q, frozen(q)), q)
    np.testing.assert_array_equal(rot.quat_conjugate(frozen(q)), q * [1, -1, -1, -1])
    np.testing.assert_array_equal(rot.quat_from_xyzw(rot.quat_to_xyzw(frozen(q))), q)


@fewer_examples
@given(nonzero(quats))
def test_inverse_is_exact_or_refused(q):
    values = exact(q)
    n2 = sum(c * c for c in values)
    inverse = [values[0] / n2] + [-c / n2 for c in values[1:]]
    scale = [max(abs(c) for c in inverse)] * 4
    ours = answer_or_refusal(rot.quat_inverse, (frozen(q),), inverse, scale)
    if ours is not None:
        plain(ours)
        assert_exactly_close(ours, inverse, scale, ulps=8)


@fewer_examples
@given(quats)
def test_sandwich_matrix_is_exact_or_refused(q):
    w, x, y, z = exact(q)
    M = [
        w * w + x * x - y * y - z * z,
        2 * (x * y - w * z),
        2 * (x * z + w * y),
        2 * (x * y + w * z),
        w * w - x * x + y * y - z * z,
        2 * (y * z - w * x),
        2 * (x * z - w * y),
        2 * (y * z + w * x),
        w * w - x * x - y * y + z * z,
    ]
    scale = [2 * (w * w + x * x + y * y + z * z)] * 9
    ours = answer_or_refusal(rot.quat_sandwich_matrix, (frozen(q),), M, scale)
    if ours is not None:
        plain(ours)
        assert_exactly_close(ours, M, scale)


@fewer_examples
@given(nonzero(quats), vecs)
def test_rotating_a_vector_is_right_or_refused(q, v):
    m = np.abs(v).max()
    e = math.frexp(m)[1] if m > 0 else 0
    expected = scipy_from_wxyz(rescaled(q)).as_matrix() @ rescaled(v)  # R v = 2^e R (v / 2^e)
    scaled = [Fraction(float(c)) * Fraction(2) ** e for c in expected]
    ours = answer_or_refusal(rot.quat_rotate, (frozen(q), frozen(v)), scaled, [2 * Fraction(float(m))] * 3)
    if ours is not None:
        plain(ours)
        # in units of 2^e, where a subnormal result has an error of a few 2^-1074
        np.testing.assert_allclose(np.ldexp(ours, -e), expected, rtol=0, atol=1e-14 + math.ldexp(4 * TINY, -e))


# ---------------------------------------------------------------------------
# Rotation vectors and axis-angle at every magnitude
# ---------------------------------------------------------------------------


@fewer_examples
@given(vecs)
def test_exp_of_any_rotation_vector(v):
    t = math.hypot(*v)
    if math.isinf(t):  # the angle |v| is not a double
        with pytest.raises(ValueError, match=r"(?i)exceeds|overflow"):
            rot.rotvec_to_matrix(frozen(v))
        return
    try:
        R = rot.rotvec_to_matrix(frozen(v))
    except ValueError:
        assert t > DBL_MAX * (1 - 4 * EPS)  # within rounding of the largest double
        return
    plain(R)
    assert_rotation_matrices(R, atol=1e-14)
    if t == 0:
        np.testing.assert_array_equal(R, np.eye(3))
        return
    u = unit(v)
    np.testing.assert_allclose(R @ u, u, rtol=0, atol=1e-14)  # the axis is fixed
    if t < 1e6:  # beyond, one ulp of |v| is more than a radian: only the axis is defined
        np.testing.assert_allclose(R, rodrigues(u, math.cos(t), math.sin(t)), rtol=0, atol=1e-9)
    if t < 1e-8:  # I + [v]x: back to v to the last digit of |v|, even for subnormal v
        np.testing.assert_allclose(rot.matrix_to_rotvec(R), v, rtol=0, atol=1e-12 * t + 4 * TINY)


@fewer_examples
@given(st.integers(0, 2), signs, magnitudes)
def test_exp_of_an_axis_vector_turns_by_exactly_its_length(k, sign, t):
    v = np.zeros(3)
    v[k] = sign * t
    u = np.sign(v)
    R = rot.rotvec_to_matrix(frozen(v))
    np.testing.assert_allclose(R, rodrigues(u, math.cos(t), math.sin(t)), rtol=0, atol=1e-14)


@fewer_examples
@given(nonzero(vecs), signed_magnitudes)
def test_axis_angle_at_any_magnitude(axis, angle):
    u = unit(axis)
    R = rot.axis_angle_to_matrix(frozen(axis), angle)
    plain(R)
    assert_rotation_matrices(R, atol=1e-14)
    np.testing.assert_allclose(R, rodrigues(u, math.cos(angle), math.sin(angle)), rtol=0, atol=1e-13)
    q = rot.axis_angle_to_quat(frozen(axis), angle)
    half = angle / 2
    np.testing.assert_allclose(q, np.r_[math.cos(half), u * math.sin(half)], rtol=0, atol=1e-15)


@fewer_examples
@given(directions(3), st.integers(-323, -1))
def test_log_of_a_tiny_rotation_keeps_its_digits(direction, k):
    u = normalize(direction)
    v = u * float(f"1e{k}")
    a = math.hypot(*v)
    R = rot.rotvec_to_matrix(frozen(v))
    np.testing.assert_allclose(rot.matrix_to_rotvec(R), v, rtol=1e-12, atol=4 * TINY)
    axis, angle = rot.matrix_to_axis_angle(R)
    np.testing.assert_allclose(angle, a, rtol=1e-12, atol=4 * TINY)
    np.testing.assert_allclose(rot.geodesic_angle(np.eye(3), R), a, rtol=1e-12, atol=4 * TINY)
    q = np.r_[math.cos(a / 2), u * math.sin(a / 2)]
    np.testing.assert_allclose(rot.matrix_to_quat(R), q, rtol=1e-12, atol=4 * TINY)


# ---------------------------------------------------------------------------
# Interpolation at every magnitude of the inputs and of t
# ---------------------------------------------------------------------------


def in_span(q, a, b):
    """q lies in the plane of the unit quaternions a and b (which a = +-b only roughly defines)."""
    sin_angle = np.linalg.norm(b - a) * np.linalg.norm(b + a) / 2
    atol = min(2.0, 1e-12 + 1e-15 / max(sin_angle, 1e-300))
    basis = np.stack([a, b], axis=1)
    coefficients, *_ = np.linalg.lstsq(basis, q, rcond=None)
    np.testing.assert_allclose(basis @ coefficients, q, rtol=0, atol=atol)


@fewer_examples
@given(nonzero(quats), nonzero(quats), times, st.booleans())
def test_quat_slerp_and_nlerp_any_t(q0, q1, t, shortest):
    u0, u1 = unit(q0), unit(q1)
    if np.dot(u0, u1) < 0 and shortest:
        u1 = -u1
    try:
        q = rot.quat_slerp(frozen(q0), frozen(q1), t, shortest=shortest)
    except ValueError as exc:
        # only where t W overflows, or for the long arc between exactly antipodal ends
        assert abs(t) > 1e307 or (not shortest and "antipodal" in str(exc)), exc
        return
    plain(q)
    np.testing.assert_allclose(np.linalg.norm(q), 1.0, rtol=0, atol=1e-15)
    in_span(q, u0, u1)
    if t == 0:
        np.testing.assert_allclose(q, u0, rtol=0, atol=1e-15)
    if t == 1:
        np.testing.assert_allclose(q, u1, rtol=0, atol=1e-12)
    n = rot.nlerp(frozen(q0), frozen(q1), t)
    np.testing.assert_allclose(np.linalg.norm(n), 1.0, rtol=0, atol=1e-15)
    in_span(n, u0, unit(q1))


@fewer_examples
@given(nonzero(quats), times)
def test_slerp_from_a_quaternion_to_itself_stays_put(q, t):
    if abs(t) > 1e307:
        return
    for function in (rot.quat_slerp, rot.nlerp):
        np.testing.assert_allclose(function(frozen(q), frozen(q), t), unit(q), rtol=0, atol=1e-15)


@fewer_examples
@given(rotation_matrices, rotation_matrices, times)
def test_matrix_slerp_any_t(R0, R1, t):
    theta = float(rot.geodesic_angle(R0, R1))
    try:
        R = rot.slerp(frozen(R0), frozen(R1), t)
    except ValueError:
        assert abs(Fraction(t) * Fraction(theta)) > Fraction(DBL_MAX) * (1 - Fraction(1, 10**12))
        return
    plain(R)
    assert_rotation_matrices(R, atol=1e-12)
    if theta > 1e-6:
        axis = rot.matrix_to_rotvec(R0.T @ R1) / theta
        np.testing.assert_allclose(R0.T @ R @ axis, axis, rtol=0, atol=1e-9)  # the turn is about that axis
    if abs(t) < 1e3:
        np.testing.assert_allclose(rot.geodesic_angle(R0, R), abs(math.remainder(t * theta, 2 * PI)), atol=1e-9)


def exact_lerp(x0, x1, t):
    T = Fraction(t)
    values = [(1 - T) * a + T * b for a, b in zip(exact(x0), exact(x1))]
    scale = [abs(a) + 2 * abs(T) * (abs(a) + abs(b)) for a, b in zip(exact(x0), exact(x1))]
    return values, scale


LERPS = {
    "lerp_euler": (rot.lerp_euler, (3,)),
    "lerp_rotvec": (rot.lerp_rotvec, (3,)),
    "lerp_matrix": (rot.lerp_matrix, (3, 3)),
}


@pytest.mark.parametrize("name", sorted(LERPS))
@fewer_examples
@given(data=st.data())
def test_lerps_are_exact_or_refused(name, data):
    function, shape = LERPS[name]
    n = math.prod(shape)
    x0, x1 = (data.draw(extreme_vectors(n)).reshape(shape) for _ in range(2))
    t = data.draw(times)
    values, scale = exact_lerp(x0, x1, t)
    ours = answer_or_refusal(function, (frozen(x0), frozen(x1), t), values, scale)
    if ours is None:
        return
    plain(ours)
    assert_exactly_close(ours, values, scale)
    if t == 0:
        np.testing.assert_array_equal(ours, x0)
    if t == 1:
        np.testing.assert_array_equal(ours, x1)


@fewer_examples
@given(nonzero(quats), nonzero(quats), times)
def test_lerp_quat_is_exact_or_refused(q0, q1, t):
    u0 = rot.quat_normalize(q0)
    u1 = rot.quat_normalize(q1)
    u1 = -u1 if np.dot(u0, u1) < 0 else u1
    values, scale = exact_lerp(u0, u1, t)
    ours = answer_or_refusal(rot.lerp_quat, (frozen(q0), frozen(q1), t), values, scale)
    if ours is not None:
        assert_exactly_close(ours, values, scale)


# ---------------------------------------------------------------------------
# Angles and matrices at every magnitude
# ---------------------------------------------------------------------------


@fewer_examples
@given(signed_magnitudes, st.sampled_from("XYZ"))
def test_elementary_rotations_of_any_angle(angle, axis):
    c, s = math.cos(angle), math.sin(angle)
    R = rot.rot_about(axis, angle)
    np.testing.assert_allclose(R, rodrigues(np.eye(3)["XYZ".index(axis)], c, s), rtol=0, atol=1e-15)
    np.testing.assert_array_equal({"X": rot.rot_x, "Y": rot.rot_y, "Z": rot.rot_z}[axis](angle), R)


@fewer_examples
@given(
    st.lists(st.one_of(signed_magnitudes, floats(-PI, PI)), min_size=3, max_size=3).map(np.array),
    st.sampled_from(["ZYX", "XYZ", "ZXZ", "YXY"]),
    st.booleans(),
)
def test_euler_functions_accept_any_angles(angles, order, intrinsic):
    R = rot.euler_to_matrix(frozen(angles), order, intrinsic=intrinsic)
    assert_rotation_matrices(R, atol=1e-14)
    np.testing.assert_allclose(R, reference_euler_matrix(angles, order, intrinsic), rtol=0, atol=1e-14)
    back = rot.matrix_to_euler(R, order, intrinsic=intrinsic)
    np.testing.assert_allclose(rot.euler_to_matrix(back, order, intrinsic=intrinsic), R, rtol=0, atol=1e-12)
    J = rot.euler_rate_matrix(frozen(angles), order, intrinsic=intrinsic)
    np.testing.assert_allclose(np.linalg.norm(J, axis=0), 1.0, rtol=0, atol=1e-14)
    assert rot.is_gimbal_locked(frozen(angles), order).dtype == bool
    plain(R, back, J)


def exact_det(M):
    (a, b, c), (d, e, f), (g, h, i) = (exact(row) for row in M)
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)


@fewer_examples
@given(rotation_matrices, magnitudes.filter(lambda s: s > 1e-290))  # below, s R loses R's digits
def test_scaled_rotation_matrices(R, s):
    with np.errstate(over="ignore"):
        M = s * R
    assume(np.all(np.isfinite(M)))
    rotation = abs(s - 1) < 1e-7
    assert rot.is_rotation_matrix(frozen(M)) == rotation
    np.testing.assert_allclose(rot.orthonormalize(frozen(M)), R, rtol=0, atol=1e-12)
    square, det = Fraction(s) ** 2, exact_det(M)  # R R^T = I: the defects are about s^2 - 1 and s^3
    error, d = rot.rotation_defects(frozen(M))  # inf where they overflow, never NaN
    plain(error, d)
    limit = Fraction(DBL_MAX) * (1 - Fraction(1, 10**6))
    np.testing.assert_allclose(error, float(abs(square - 1)) if square < limit else np.inf, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(d, float(det) if abs(det) < limit else np.sign(det) * np.inf, rtol=1e-9, atol=1e-300)
    if not rotation:
        for function in (
            rot.check_rotation_matrix,
            rot.matrix_to_quat,
            rot.matrix_to_rotvec,
            rot.matrix_to_axis_angle,
            rot.matrix_to_euler,
        ):
            with pytest.raises(ValueError, match="not a rotation matrix"):
                function(frozen(M))
        with pytest.raises(ValueError, match="not a rotation matrix"):
            rot.geodesic_angle(R, frozen(M))


@fewer_examples
@given(st.lists(components, min_size=9, max_size=9).map(lambda c: np.array(c).reshape(3, 3)))
def test_any_matrix_orthonormalises_to_a_rotation(M):
    R = rot.orthonormalize(frozen(M))
    assert_rotation_matrices(R, atol=1e-12)
    assert rot.is_rotation_matrix(frozen(M)) in (True, False)
    plain(R)


# ---------------------------------------------------------------------------
# Every public function at extreme scales: an answer or a ValueError, plain outputs, inputs untouched
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("name", sorted(CALLS))
@pytest.mark.parametrize("scale", [TINY, 1e-300, 1e300, H, DBL_MAX])
def test_every_public_function_at_extreme_scales(name, scale):
    args, variants = CALLS[name]
    for kwargs in variants:
        frozen_args = tuple(frozen(a / np.abs(a).max() * scale) if isinstance(a, np.ndarray) else a for a in args)
        before = [a.copy() for a in frozen_args if isinstance(a, np.ndarray)]
        try:
            result = getattr(rot, name)(*frozen_args, **kwargs)
        except ValueError:
            continue
        for out in result if isinstance(result, tuple) else (result,):
            out = np.asarray(out)
            assert out.flags.c_contiguous
            if out.dtype.kind == "f":
                assert out.dtype == np.float64 and not np.any(np.isnan(out)), (name, scale)
                # only a defect may be infinite: the distance of a huge matrix from a rotation
                assert name == "rotation_defects" or np.all(np.isfinite(out)), (name, scale)
        after = [a for a in frozen_args if isinstance(a, np.ndarray)]
        assert all(np.array_equal(x, y) for x, y in zip(before, after))


@pytest.mark.parametrize("name", sorted(CALLS))
def test_every_public_function_says_what_it_does_at_extreme_magnitudes(name):
    assert "Magnitudes:" in getattr(rot, name).__doc__


# ---------------------------------------------------------------------------
# Only real numbers: complex, strings, booleans and other objects are refused
# ---------------------------------------------------------------------------


def first_leaf_replaced(a, value):
    """a as nested lists with its first number replaced by ``value`` (np.asarray would hide a bool there)."""
    nested = a.tolist()
    inner = nested
    while isinstance(inner[0], list):
        inner = inner[0]
    inner[0] = value
    return nested


def with_object(a, value):
    o = a.astype(object)
    o.flat[0] = value
    return o


NOT_REAL = {
    "complex array": lambda a: a + 0j,
    "bool array": lambda a: a > 0,
    "str array": lambda a: a.astype(str),
    "bytes array": lambda a: a.astype("S8"),
    "datetime array": lambda a: np.zeros(a.shape, dtype="datetime64[s]"),
    "list of str": lambda a: a.astype(str).tolist(),
    "list with a bool": lambda a: first_leaf_replaced(a, True),
    "list with a numpy bool": lambda a: first_leaf_replaced(a, np.True_),
    "list with a complex": lambda a: first_leaf_replaced(a, 1j),
    "list with None": lambda a: first_leaf_replaced(a, None),
    "object array with a str": lambda a: with_object(a, "1"),
    "object array with a bool": lambda a: with_object(a, True),
    "object array with None": lambda a: with_object(a, None),
}


def array_positions():
    for name, (args, _variants) in sorted(CALLS.items()):
        for position, a in enumerate(args):
            if isinstance(a, np.ndarray):
                yield pytest.param(name, position, id=f"{name}-arg{position}")


@pytest.mark.parametrize("name, position", list(array_positions()))
def test_only_real_numbers_are_accepted(name, position):
    args, variants = CALLS[name]
    for label, make in NOT_REAL.items():
        bad = list(args)
        bad[position] = make(args[position])
        try:
            getattr(rot, name)(*bad, **variants[0])
        except TypeError as exc:
            assert "must be real numbers" in str(exc), (label, exc)
        else:
            pytest.fail(f"{name} accepted a {label} as argument {position}")
    good = list(args)
    good[position] = args[position].astype(object)  # an object array of floats is fine
    expected = getattr(rot, name)(*args, **variants[0])
    result = getattr(rot, name)(*good, **variants[0])
    for x, y in zip(
        result if isinstance(result, tuple) else (result,), expected if isinstance(expected, tuple) else (expected,)
    ):
        np.testing.assert_array_equal(x, y)


@pytest.mark.parametrize("function", [rot.rot_x, rot.rot_y, rot.rot_z])
def test_scalars_that_are_not_real_numbers(function):
    for bad in (True, np.False_, 1j, "0.5", b"0.5", np.complex128(1)):
        with pytest.raises(TypeError, match=r"real numbers"):
            function(bad)
    with pytest.raises(ValueError, match=r"range of a double"):
        function(10**400)
    np.testing.assert_array_equal(function(Fraction(1, 2)), function(0.5))
    np.testing.assert_array_equal(function(np.array([Fraction(1, 2), 3], dtype=object)), function([0.5, 3.0]))
    np.testing.assert_array_equal(function(np.float32(0.5)), function(float(np.float32(0.5))))
    np.testing.assert_array_equal(function(np.int8(3)), function(3.0))


def test_named_argument_and_kind_in_the_message():
    with pytest.raises(TypeError, match=r"^q must be real numbers.*complex"):
        rot.quat_to_matrix(np.array([1, 0, 0, 0], dtype=complex))
    with pytest.raises(TypeError, match=r"^rotvec must be real numbers.*bool"):
        rot.rotvec_to_matrix([True, False, False])
    with pytest.raises(TypeError, match=r"^t must be real numbers.*bool"):
        rot.slerp(np.eye(3), RX90, True)
    with pytest.raises(TypeError, match=r"^b must be real numbers.*str"):
        rot.quat_multiply([1, 0, 0, 0], ["1", "0", "0", "0"])


def test_big_batches_are_checked_too():
    """A batch large enough to be split into blocks still has its elements looked at."""
    batch = [[1.0, 0.0, 0.0, 0.0]] * 10_000
    batch[-1] = [1.0, True, 0.0, 0.0]
    with pytest.raises(TypeError, match=r"^q must be real numbers"):
        rot.quat_to_matrix(batch)
    with pytest.raises(TypeError, match=r"^q must be real numbers"):
        rot.quat_to_matrix(np.ones((10_000, 4), dtype=bool))


def test_long_double_beyond_the_double_range():
    if np.finfo(np.longdouble).max <= DBL_MAX:
        pytest.skip("long double is double here")
    with pytest.raises(ValueError, match=r"range of a double"):
        rot.quat_to_matrix(np.array([1, 0, 0, 0], dtype=np.longdouble) * np.longdouble("1e400"))


def test_rot_about_takes_only_a_letter():
    for bad in (["X"], ("X",), {"X": 1}, 0, None, "x", b"X"):
        with pytest.raises(ValueError, match=r"'X', 'Y' or 'Z'"):
            rot.rot_about(bad, 1.0)
