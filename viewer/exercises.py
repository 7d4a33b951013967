"""Exercises: functions a student writes in a copy of a lesson file, checked case by case.

An exercise knows its cases, the reference answer (``viewer.rotations``)
and the typical wrong answers, each with a hint.  ``python -m viewer check
PATH`` runs every exercise a lesson file declares (``lesson.exercise(name,
function)``) and prints one line per case.  Answers are compared as
rotations, never digit by digit:

* matrices by the geodesic angle between them, angle(R_yours^T R_expected);
* rotation vectors by the rotations they give (at a half-turn v and -v are
  the same rotation) and the rule that the log's angle is in [0, pi];
* quaternions up to sign (q and -q are one orientation), and they must be unit;
* Euler angles by the matrix they make: at gimbal lock many triples make
  one matrix, and each of them is right.

A case passes when that angle is below :data:`TOLERANCE_RAD`.
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from . import rotations as rot
from .messages import one_line, shorten

TOLERANCE_RAD = 1e-6  # the geodesic angle between an answer and the expected rotation that still passes
MATCH_ATOL = 1e-6  # an answer "is" a typical mistake when it equals that mistake's answer this closely


@dataclass(frozen=True)
class Case:
    name: str
    args: tuple
    hint: str = ""  # what a NaN, or a wrong answer that is no typical mistake, usually means here


@dataclass(frozen=True)
class Exercise:
    name: str
    title: str
    signature: str  # what the student writes, e.g. "rodrigues(axis, angle) -> 3x3 matrix"
    kind: str  # "matrix", "rotvec" or "quaternion": how answers are compared
    reference: Callable
    cases: tuple
    mistakes: tuple = ()  # (hint, function of the case's args giving that wrong answer)


@dataclass(frozen=True)
class Result:
    case: Case
    passed: bool
    message: str  # "" when passed; else what is off and a hint


# --------------------------------------------------------------------------
# Comparing answers as rotations
# --------------------------------------------------------------------------

SHAPES = {"matrix": (3, 3), "rotvec": (3,), "quaternion": (4,), "euler_zyx": (3,)}
_NOUNS = {
    "matrix": "a 3x3 matrix",
    "rotvec": "a rotation vector of 3 numbers",
    "quaternion": "a quaternion of 4 numbers (w, x, y, z)",
    "euler_zyx": "3 angles (yaw, pitch, roll) in radians",
}


def as_matrix(kind, answer):
    """The 3x3 matrix an answer stands for (not checked: a wrong answer may be no rotation)."""
    answer = np.asarray(answer, dtype=float)
    if kind == "matrix":
        return answer
    if kind == "rotvec":
        return rot.rotvec_to_matrix(answer)
    if kind == "euler_zyx":
        return rot.euler_to_matrix(answer, "ZYX")  # intrinsic: Rz(yaw) Ry(pitch) Rx(roll)
    return rot.quat_sandwich_matrix(answer)  # a non-unit q scales: q v q* = |q|^2 R v


MAX_ENTRIES = 64  # an answer with more entries is described by its shape only (a rotation has at most 9)


def _short_repr(value, limit=60):
    """``repr(value)`` cut to ``limit`` characters; a repr that raises is named, not raised."""
    try:
        text = repr(value)
    except Exception as exc:
        text = f"<{type(value).__name__} whose repr raised {type(exc).__name__}>"
    text = " ".join(text[: 4 * limit].split())
    return text if len(text) <= limit else text[: limit - 3] + "..."


def printable(text, limit=300):
    """``text`` as one printable line of at most ``limit`` characters: no control characters, no lone
    surrogates (they cannot be printed as UTF-8 nor written in XML)."""
    text = str(text)[: 4 * limit].encode("utf-8", "replace").decode("utf-8")
    text = "".join("?" if ch in "\ufffe\uffff" else ch for ch in text)
    return shorten(one_line(text), limit)


def exception_text(exc, limit=300):
    """``"TypeName: message"`` on one line of at most ``limit`` characters (a ``__str__`` that raises is named)."""
    try:
        message = str(exc)
    except Exception:
        message = "(its message could not be read)"
    return shorten(one_line(f"{type(exc).__name__}: {message}" if message else type(exc).__name__), limit)


def _shape_text(shape):
    """(3, 3) -> "3x3", (3,) -> "3 numbers", () -> "a single number"."""
    if not shape:
        return "a single number"
    if len(shape) == 1:
        return f"{shape[0]} numbers"
    return "x".join(str(n) for n in shape)


_LARGEST_FLOAT = int(np.finfo(np.float64).max)  # 1.797...e308, as an exact int


def _object_problem(array):
    """What is wrong with an array of Python objects (dtype object): a huge int, complex entries, or
    entries that are no numbers; else that it holds objects, not numbers (return a float array)."""
    for item in array.flat:
        if isinstance(item, int) and not isinstance(item, bool) and abs(item) > _LARGEST_FLOAT:
            size = round(abs(item).bit_length() * 0.30103)  # log10(2): its digits, without printing it
            return {"problem": "huge", "detail": f"an integer of about 10**{size}"}
        if isinstance(item, (complex, np.complexfloating)):
            return {"problem": "complex", "detail": "complex numbers among Python objects"}
        if isinstance(item, (bool, np.bool_)) or not isinstance(item, (int, float, np.integer, np.floating)):
            return {"problem": "not_numbers"}
    return {"problem": "objects", "detail": "dtype object"}


def plain_answer(answer, shape):
    """The answer as plain data a parent process can judge without trusting the student's objects.

    ``{"shape": [3, 3], "values": nested lists of floats}`` for a finite real
    array of ``shape``; else ``{"problem": code, "detail": text}``, the code one
    of "raised" (turning it into an array raised), "not_numbers", "complex",
    "huge" (an int beyond the largest float, 1.8e308), "objects" (an array of
    dtype object, even of numbers), "shape" (with the
    answer's "shape") and "not_finite" (NaN or inf).  Complex entries are refused
    even with a zero imaginary part: a rotation is real, and ``R + 1e-3j`` must not
    pass by losing its imaginary part.
    """
    try:
        array = np.asarray(answer)
    except ValueError as exc:  # nested sequences of different lengths: a tuple (vector, angle), say
        if hasattr(answer, "__array__"):
            return {"problem": "raised", "detail": exception_text(exc)}
        return {"problem": "not_numbers", "detail": f"{type(answer).__name__} {_short_repr(answer)}"}
    except Exception as exc:
        return {"problem": "raised", "detail": exception_text(exc)}
    if array.size > MAX_ENTRIES:
        return {"problem": "shape", "detail": _shape_text(array.shape), "shape": [int(n) for n in array.shape]}
    kind = array.dtype.kind
    objects = _object_problem(array) if kind == "O" else None
    if kind not in "iufcO" or (objects and objects["problem"] == "not_numbers"):
        what = {"b": "True/False entries: "}.get(kind, "")
        return {"problem": "not_numbers", "detail": f"{what}{type(answer).__name__} {_short_repr(answer)}"}
    if tuple(np.shape(array)) != tuple(shape):
        return {"problem": "shape", "detail": _shape_text(np.shape(array)), "shape": [int(n) for n in np.shape(array)]}
    if kind == "c":
        return {"problem": "complex", "detail": f"dtype {array.dtype}"}
    if objects:
        return objects
    with np.errstate(over="ignore"):
        floats = array.astype(np.float64)  # a float128 beyond 1.8e308 becomes inf: not finite
    if not np.all(np.isfinite(floats)):
        return {"problem": "not_finite", "detail": ""}
    return {"shape": [int(n) for n in floats.shape], "values": floats.tolist()}


def _floats_only(value, depth):
    """True when ``value`` is a nested list ``depth`` deep of plain (non-bool) ints and floats."""
    if depth == 0:
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    return isinstance(value, list) and all(_floats_only(v, depth - 1) for v in value)


def array_from_plain(kind, report):
    """(the float array of a plain answer, "") or (None, what is wrong with it, as a sentence).

    The parent's own check of what the worker sent: a finite real array of
    the exercise's shape, whatever the worker claimed."""
    shape = SHAPES[kind]
    noun = _NOUNS[kind]
    problem = report.get("problem") if isinstance(report, dict) else "unreadable"
    detail = printable(report.get("detail", "")) if isinstance(report, dict) else ""
    if problem is None:
        values = report.get("values")
        if _floats_only(values, len(shape)):
            array = np.array(values, dtype=float)
            if array.shape == shape and np.all(np.isfinite(array)):
                return array, ""
        problem, detail = "unreadable", ""
    if problem == "not_finite":
        return None, "your answer has NaN or inf in it"
    messages = {
        "raised": f"turning your answer into an array raised {detail}",
        "not_numbers": f"expected {noun}, got {detail}",
        "complex": f"the answer has complex entries ({detail}): expected {noun}, real numbers",
        "huge": f"the answer holds {detail}, too large for a float: expected {noun}",
        "shape": f"the answer is {detail}, expected {noun} (shape {shape})",
        "objects": f"the answer is an array of Python objects ({detail}), not of numbers: expected {noun}, "
        "e.g. np.array(..., dtype=float)",
    }
    return None, messages.get(problem, f"the answer could not be read: expected {noun}")


def rotation_error(kind, answer, expected):
    """The angle (radians) between the rotations of two well-formed answers, or None if ``answer`` is none."""
    if kind == "quaternion":
        if abs(np.linalg.norm(answer) - 1.0) > 1e-6:
            return None
        a, b = answer / np.linalg.norm(answer), expected / np.linalg.norm(expected)
        # Half the rotation angle between them: atan2(|vec(a* b)|, |w(a* b)|), the same for b and -b.
        d = rot.quat_multiply(rot.quat_conjugate(a), b)
        return float(2.0 * np.arctan2(np.linalg.norm(d[1:]), abs(d[0])))
    R = as_matrix(kind, answer)
    if not rot.is_rotation_matrix(R, atol=1e-6):
        return None
    return float(rot.geodesic_angle(rot.orthonormalize(R), as_matrix(kind, expected)))


def _same(kind, a, b):
    """True when two answers are the same to MATCH_ATOL (quaternions up to sign)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape or not np.all(np.isfinite(b)):
        return False
    if kind == "quaternion":
        return min(np.abs(a - b).max(), np.abs(a + b).max()) < MATCH_ATOL
    return np.abs(a - b).max() < MATCH_ATOL


def _general_hint(kind, answer, expected):
    """What is off, for a wrong answer that matches none of the exercise's typical mistakes."""
    if kind == "matrix":
        orthogonality, det = (float(d) for d in rot.rotation_defects(answer))
        if orthogonality > 1e-6 or abs(det - 1.0) > 1e-6:
            return (
                f"your matrix is not a rotation: the largest entry of R R^T - I is "
                f"{orthogonality:.3g} and det R = {det:.4g} (a rotation has 0 and 1)"
            )
        if _same(kind, answer, np.asarray(expected).T):
            return "your matrix is the transpose of the expected one: it turns the other way"
    if kind == "quaternion":
        norm = float(np.linalg.norm(answer))
        if abs(norm - 1.0) > 1e-6:
            return f"your quaternion is not unit: |q| = {norm:.6g}; a rotation is a unit quaternion"
        if _same(kind, answer, rot.quat_conjugate(expected)):
            return "your quaternion is the conjugate of the expected one: the inverse rotation"
        if _same(kind, answer, np.roll(expected, -1)):
            return "your quaternion is in (x, y, z, w) order; here it is (w, x, y, z), scalar first"
    if kind == "rotvec":
        length = float(np.linalg.norm(answer))
        if length > np.pi + 1e-9:
            return f"your rotation vector is {length:.4g} long: the log's angle is in [0, pi]"
        if _same(kind, answer, -np.asarray(expected)):
            return "your rotation vector points the wrong way: the inverse rotation"
    return ""


def judge(exercise, case, answer):
    """The Result of ``answer`` to ``case`` (any object: it is made plain first)."""
    return judge_plain(exercise, case, plain_answer(answer, SHAPES[exercise.kind]))


def judge_plain(exercise, case, report):
    """The Result of an answer in its plain form (:func:`plain_answer`, as a worker process sends it)."""
    kind = exercise.kind
    expected = np.asarray(exercise.reference(*case.args), dtype=float)
    array, problem = array_from_plain(kind, report)
    if array is None:
        if problem.startswith("your answer has NaN") and case.hint:
            problem += f": {case.hint}"
        return Result(case, False, problem)
    error = rotation_error(kind, array, expected)
    principal = kind != "rotvec" or np.linalg.norm(array) <= np.pi + 1e-9  # the log's angle is in [0, pi]
    if error is not None and error < TOLERANCE_RAD and principal:
        return Result(case, True, "")
    off = f"{np.degrees(error):.4g} deg from the expected rotation" if error is not None else "not a rotation"
    for hint, mistake in exercise.mistakes:
        wrong = np.asarray(mistake(*case.args), dtype=float)
        wrong_error = rotation_error(kind, wrong, expected)
        if _same(kind, wrong, expected) or (wrong_error is not None and wrong_error < TOLERANCE_RAD):
            continue  # this mistake gives the right answer here: it cannot be told apart
        if _same(kind, array, wrong):
            return Result(case, False, f"{off}. Hint: {hint}")
    hint = _general_hint(kind, array, expected) or case.hint
    return Result(case, False, f"{off}. Hint: {hint}" if hint else off)


# --------------------------------------------------------------------------
# The exercises
# --------------------------------------------------------------------------


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def _half_turn(axis):
    """The half-turn about ``axis`` as a student builds it, R = 2 u u^T - I: exactly symmetric (R - R^T = 0)."""
    u = _unit(axis)
    return 2.0 * np.outer(u, u) - np.eye(3)


def _log_testing_the_trace_exactly(R):
    """The log of a student who writes ``if np.trace(R) == -1`` for case ii (and no clip before acos).

    A half-turn's trace is -1 only up to rounding: the test misses it, and the general formula then
    gives (R - R^T) / (2 sin theta) = 0 for a symmetric R: the zero vector (or NaN below -1)."""
    R = np.asarray(R, dtype=float)
    trace = np.trace(R)
    if np.allclose(R, np.eye(3)):
        return np.zeros(3)
    if trace == -1:
        return rot.matrix_to_rotvec(R)  # case ii, done right
    with np.errstate(invalid="ignore", divide="ignore"):
        theta = np.arccos((trace - 1) / 2)
        return theta * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * np.sin(theta))


#: The traces of the half-turns of the matrix-log cases, as a student's float64 arithmetic gives them.
_TRACE_110, _TRACE_068 = (float(np.trace(_half_turn(axis))) for axis in ([1, 1, 0], [0.0, 0.6, 0.8]))
_TRACE_TOLERANCE = "test abs(tr R + 1) < 1e-12, not tr R == -1, and clip (tr R - 1) / 2 to [-1, 1] before acos"


def _rodrigues_without_one_minus_cos(axis, angle):
    u = _unit(axis)
    return np.cos(angle) * np.eye(3) + np.sin(angle) * rot.skew(u) + np.outer(u, u)


def _rodrigues_without_outer(axis, angle):
    return np.cos(angle) * np.eye(3) + np.sin(angle) * rot.skew(_unit(axis))


def _exact_lock(yaw_deg, pitch_deg, roll_deg):
    """Rz(yaw) Ry(+-90) Rx(roll) with the exact zeros a hand-built matrix has (cos 90 is 0 here, not 6e-17)."""
    s = np.sign(pitch_deg)
    Ry = np.array([[0.0, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, 0.0]])
    return rot.rot_z(np.radians(yaw_deg)) @ Ry @ rot.rot_x(np.radians(roll_deg))


def _euler_degrees(R):
    return np.degrees(rot.matrix_to_euler(R, "ZYX"))


def _euler_reversed(R):
    return rot.matrix_to_euler(R, "ZYX")[::-1]


def _euler_transposed(R):
    return rot.matrix_to_euler(np.asarray(R).T, "ZYX")


def _slerp_with(weights):
    def slerp(q0, q1, t):
        q0, q1 = _unit(q0), _unit(q1)
        if q0 @ q1 < 0:
            q1 = -q1
        return weights(q0, q1, t)

    return slerp


def _slerp_rotation_angle(q0, q1, t):
    """The mistake of using the rotation angle 2 acos(q0 . q1) for Omega in slerp's weights."""
    omega = 2.0 * np.arccos(np.clip(q0 @ q1, -1.0, 1.0))
    if abs(np.sin(omega)) < 1e-12:
        return q0
    return (np.sin((1 - t) * omega) * q0 + np.sin(t * omega) * q1) / np.sin(omega)


EXERCISES = {
    exercise.name: exercise
    for exercise in (
        Exercise(
            "rodrigues",
            "Rodrigues' formula",
            "rodrigues(axis, angle) -> 3x3 matrix (axis a unit vector, angle in radians)",
            "matrix",
            lambda axis, angle: rot.axis_angle_to_matrix(axis, angle),
            cases=(
                Case("a quarter turn about z", ((0.0, 0.0, 1.0), np.pi / 2)),
                Case("30 deg about (1, 2, 2)/3", (_unit([1, 2, 2]), np.radians(30.0))),
                Case("120 deg about (1, 1, 1)/sqrt(3): x -> y -> z -> x", (_unit([1, 1, 1]), np.radians(120.0))),
                Case("-50 deg about x", ((1.0, 0.0, 0.0), np.radians(-50.0))),
                Case("no turn at all", ((0.0, 1.0, 0.0), 0.0)),
                Case("a tiny turn, 1e-9 rad about y", ((0.0, 1.0, 0.0), 1e-9)),
                Case("a half-turn about (0, 0.6, 0.8)", ((0.0, 0.6, 0.8), np.pi)),
                Case("179.9 deg about (1, -2, 2)/3", (_unit([1, -2, 2]), np.radians(179.9))),
            ),
            mistakes=(
                (
                    "your matrix is the transpose of the expected one: it turns by -theta. Check the sign of the "
                    "sin(theta) [u]_x term ([u]_x has -u_z in row 1, column 2)",
                    lambda axis, angle: rot.axis_angle_to_matrix(axis, -angle),
                ),
                (
                    "your angle is treated as degrees: the angle comes in radians (no np.radians here)",
                    lambda axis, angle: rot.axis_angle_to_matrix(axis, np.radians(angle)),
                ),
                (
                    "your angle was converted to degrees: np.cos and np.sin take radians, as the angle already is",
                    lambda axis, angle: rot.axis_angle_to_matrix(axis, np.degrees(angle)),
                ),
                (
                    "your angle is halved: theta/2 belongs to the quaternion; the matrix turns by theta",
                    lambda axis, angle: rot.axis_angle_to_matrix(axis, angle / 2),
                ),
                (
                    "the u u^T term needs its factor (1 - cos theta): R = cos(theta) I + sin(theta) [u]_x + "
                    "(1 - cos(theta)) u u^T",
                    _rodrigues_without_one_minus_cos,
                ),
                (
                    "the (1 - cos theta) u u^T term is missing: without it the axis itself shrinks by cos(theta)",
                    _rodrigues_without_outer,
                ),
            ),
        ),
        Exercise(
            "matrix_log",
            "The log of a rotation matrix",
            "matrix_log(R) -> rotation vector theta * omega (3 numbers)",
            "rotvec",
            rot.matrix_to_rotvec,
            cases=(
                Case("a quarter turn about z", (rot.rot_z(np.pi / 2),)),
                Case("60 deg about (1, 1, 1)/sqrt(3)", (rot.axis_angle_to_matrix(_unit([1, 1, 1]), np.radians(60.0)),)),
                Case("150 deg about (-1, 2, 2)/3", (rot.axis_angle_to_matrix(_unit([-1, 2, 2]), np.radians(150.0)),)),
                Case(
                    "the identity (case i: theta = 0)",
                    (np.eye(3),),
                    "at R = I, theta = 0 and sin(theta) = 0: return the zero vector (the lecture's case i)",
                ),
                Case(
                    "a small turn, 1e-4 rad about x",
                    (rot.rot_x(1e-4),),
                    "for a small theta, sin(theta) is small but not 0: only R = I exactly is case i",
                ),
                Case(
                    "a half-turn about x (case ii)",
                    (_half_turn([1, 0, 0]),),
                    "at theta = pi, sin(theta) = 0 and (R - R^T) / (2 sin theta) is 0 / 0: use the lecture's "
                    "case ii, omega = column j of R + I normalised, for the j whose 1 + r_jj is largest "
                    "(1 + r_33 is 0 here)",
                ),
                Case(
                    "a half-turn about (1, 1, 0)/sqrt(2) (case ii)",
                    (_half_turn([1, 1, 0]),),
                    f"tr R is {_TRACE_110!r} here, a hair below -1: tr R == -1 is False and acos((tr R - 1) / 2) "
                    f"is NaN; {_TRACE_TOLERANCE}, then use case ii with the column whose 1 + r_jj is largest "
                    "(1 + r_33 is 0 here)",
                ),
                Case(
                    "a half-turn about (0, 0.6, 0.8) (case ii)",
                    (_half_turn([0.0, 0.6, 0.8]),),
                    f"tr R is {_TRACE_068!r} here, -1 only up to rounding: tr R == -1 is False; "
                    f"{_TRACE_TOLERANCE}, then use case ii with the column whose 1 + r_jj is largest "
                    "(1 + r_11 is 0 here)",
                ),
                Case(
                    "179.99 deg about (2, -1, 2)/3", (rot.axis_angle_to_matrix(_unit([2, -1, 2]), np.radians(179.99)),)
                ),
            ),
            mistakes=(
                (
                    "your angle is in degrees: the log's theta is in radians",
                    lambda R: np.degrees(rot.matrix_to_rotvec(R)),
                ),
                (
                    "you return the unit axis omega; the rotation vector is theta * omega",
                    lambda R: (
                        _unit(rot.matrix_to_rotvec(R)) if np.linalg.norm(rot.matrix_to_rotvec(R)) > 0 else np.zeros(3)
                    ),
                ),
                (
                    "your vector points the wrong way: [omega]_x = (R - R^T) / (2 sin theta), not (R^T - R)",
                    lambda R: -rot.matrix_to_rotvec(R),
                ),
                (
                    "you return the zero vector for a half-turn: there R - R^T = 0, so the general formula gives 0. "
                    "This is case ii, and tr R is -1 only up to rounding (here not exactly -1), so a test tr R == -1 "
                    f"misses it: {_TRACE_TOLERANCE}",
                    _log_testing_the_trace_exactly,
                ),
            ),
        ),
        Exercise(
            "slerp",
            "Slerp of unit quaternions",
            "slerp(q0, q1, t) -> unit quaternion (w, x, y, z)",
            "quaternion",
            lambda q0, q1, t: rot.quat_slerp(q0, q1, t),
            cases=(
                Case(
                    "identity to a quarter turn about x, t = 0.25",
                    ((1.0, 0.0, 0.0, 0.0), rot.matrix_to_quat(rot.rot_x(np.pi / 2)), 0.25),
                ),
                Case("t = 0 gives q0", ((0.8, 0.0, 0.6, 0.0), (0.6, 0.0, 0.0, 0.8), 0.0)),
                Case("t = 1 gives q1", ((0.8, 0.0, 0.6, 0.0), (0.6, 0.0, 0.0, 0.8), 1.0)),
                Case(
                    "a big turn, 160 deg about z, t = 0.3",
                    ((1.0, 0.0, 0.0, 0.0), rot.axis_angle_to_quat((0, 0, 1), np.radians(160.0)), 0.3),
                ),
                Case(
                    "q0 . q1 < 0: the short way, t = 0.3",
                    ((0.8, 0.0, 0.0, 0.6), np.array([0.3, 0.0, 0.3, -0.9]) / np.linalg.norm([0.3, 0.3, 0.9]), 0.3),
                ),
                Case(
                    "almost equal ends (1e-9 rad apart), t = 0.5",
                    ((1.0, 0.0, 0.0, 0.0), rot.axis_angle_to_quat((0, 1, 0), 1e-9), 0.5),
                    "q0 and q1 are almost equal, so sin(Omega) is almost 0: fall back to (normalised) lerp there",
                ),
            ),
            mistakes=(
                (
                    "your result is on the right arc but at the wrong place: that is nlerp, which does not turn at "
                    "a constant speed; slerp weights q0 and q1 by sin((1-t) Omega)/sin(Omega) and sin(t Omega)/sin(Omega)",
                    lambda q0, q1, t: rot.nlerp(q0, q1, t),
                ),
                (
                    "your quaternion is plain lerp: (1-t) q0 + t q1 is not unit; slerp's sin weights keep it on the sphere",
                    lambda q0, q1, t: rot.lerp_quat(q0, q1, t),
                ),
                (
                    "your slerp takes the long way round: when q0 . q1 < 0, use -q1 (the same orientation) instead",
                    lambda q0, q1, t: rot.quat_slerp(q0, q1, t, shortest=False),
                ),
                (
                    "t runs backwards: t = 0 must give q0 and t = 1 must give q1",
                    lambda q0, q1, t: rot.quat_slerp(q0, q1, 1.0 - t),
                ),
                (
                    "Omega is the angle between the quaternions, acos(q0 . q1), not the rotation angle 2 acos(q0 . q1)",
                    _slerp_with(_slerp_rotation_angle),
                ),
            ),
        ),
    )
}


EXERCISES["euler_zyx"] = Exercise(
    "euler_zyx",
    "ZYX Euler angles of a matrix",
    "euler_zyx(R) -> (yaw, pitch, roll) in radians, R = Rz Ry Rx",
    "euler_zyx",
    lambda R: rot.matrix_to_euler(R, "ZYX"),
    cases=(
        Case("the lecture's practice angles (30, 30, 0) deg", (rot.euler_to_matrix(np.radians([30, 30, 0]), "ZYX"),)),
        Case("(40, -20, 75) deg", (rot.euler_to_matrix(np.radians([40, -20, 75]), "ZYX"),)),
        Case("(-150, 60, -100) deg: yaw beyond 90", (rot.euler_to_matrix(np.radians([-150, 60, -100]), "ZYX"),)),
        Case("the identity", (np.eye(3),)),
        Case(
            "gimbal lock: pitch 90 (any yaw and roll with the same yaw - roll)",
            (_exact_lock(40, 90, 25),),
            "at pitch = +-90 deg cos(pitch) = 0 and atan2 of two zeros gives nothing: choose roll = 0 and find "
            "yaw from the other entries (only yaw - roll, or yaw + roll at -90, is fixed)",
        ),
        Case(
            "gimbal lock: pitch -90",
            (_exact_lock(10, -90, 30),),
            "at pitch = +-90 deg cos(pitch) = 0: choose roll = 0 and find yaw from the other entries",
        ),
    ),
    mistakes=(
        ("your angles are in degrees: return radians", _euler_degrees),
        (
            "your angles are in the order (roll, pitch, yaw); return (yaw, pitch, roll) for R = Rz(yaw) Ry(pitch) Rx(roll)",
            _euler_reversed,
        ),
        (
            "your angles are those of R^T (the inverse rotation): check which entries you read, e.g. "
            "pitch = -asin(r31), not -asin(r13)",
            _euler_transposed,
        ),
    ),
)


def get(name):
    try:
        return EXERCISES[name]
    except KeyError:
        raise ValueError(f"unknown exercise {name!r}; the exercises are {', '.join(EXERCISES)}") from None


# --------------------------------------------------------------------------
# A student's attempt: checked by `check`, shown by a lesson step
# --------------------------------------------------------------------------


class Attempt:
    """A student's function for the exercise ``name`` (made by ``Lesson.exercise``)."""

    def __init__(self, name, function):
        self.exercise = get(name)
        if not callable(function):
            raise TypeError(f"lesson.exercise({name!r}, ...) takes the student's function, got {function!r}")
        self.function = function

    def call(self, args):
        """The student's function on copies of ``args`` (an answer may change its inputs in place)."""
        return self.function(
            *(np.array(a, dtype=float) if isinstance(a, (np.ndarray, list, tuple)) else a for a in args)
        )

    def run(self, case):
        """The Result of the student's function on ``case`` (an exception is a failed case)."""
        try:
            answer = self.call(case.args)
        except Exception as exc:
            return Result(case, False, f"your {self.function.__name__}() raised {exception_text(exc)}")
        return judge(self.exercise, case, answer)

    def show(self, s, *args):
        """Draw the student's answer for ``args`` (the left view) next to the reference (the right
        view), and say how it went: two views side by side (``s.side_by_side``), so a right
        answer gives the very same picture as the reference.  The step's other drawings show in both."""
        exercise = self.exercise
        expected = exercise.reference(*args)
        s.side_by_side(2)
        with s.view(1):
            s.body(as_matrix(exercise.kind, expected), size=0.7, label="reference")
        result = self.run(Case("this step's input", args))
        try:
            array, _ = array_from_plain(exercise.kind, plain_answer(self.call(args), SHAPES[exercise.kind]))
            drawn = as_matrix(exercise.kind, array) if array is not None else None
            if drawn is not None and not np.all(np.isfinite(drawn)):
                raise ValueError("not finite")
        except Exception:
            drawn = None
        with s.view(0):
            if drawn is not None:
                s.body(drawn, size=0.7, label="yours", color=(0.85, 0.55, 0.2))
            else:
                s.label("yours: nothing to draw", (0.0, 0.0, 0.0), align="center")
        s.say(f"yours: {'right' if result.passed else result.message}")
