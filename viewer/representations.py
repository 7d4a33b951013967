"""One orientation, written every way the lecture teaches, and kept in sync.

The panels edit one representation at a time; :func:`readout` turns the one
orientation (a rotation matrix) back into all of them.  Pure numpy: no
imgui, no OpenGL, so the sync rules are unit-tested on their own.

Euler angles are read in their canonical ranges, as a textbook prints them
(:func:`canonical_euler`): for the six Tait-Bryan orders the middle angle in
[-90, 90] and the outer ones in (-180, 180]; for the six proper Euler orders
the middle angle in [0, 180].  So crossing gimbal lock shows as what it is:
the middle angle turns back and the outer two race or flip.  A readout also
carries the continuous triple (:func:`euler_near`, unwrapped: an animation
past 180 reads 181), which motions compute with and which the panels show
when the user asks for "unwrapped" angles.

Continuity (the lecture's "many-to-one correspondence" problem): a matrix has
two quaternions and an axis-angle for each sign of the axis.  When the
orientation changes a little, the readout picks the sign closest to the one
shown before, so the numbers on screen do not flip sign.
All angles here are in degrees, as in the UI.
"""

from dataclasses import dataclass

import numpy as np

from . import rotations as rot


@dataclass(frozen=True)
class Readout:
    """Every representation of one orientation (angles in degrees)."""

    matrix: np.ndarray  # (3, 3)
    euler_deg: np.ndarray  # (3,) in the order and convention of the Euler panel, as the panel shows them
    order: str
    intrinsic: bool
    axis: np.ndarray  # (3,) unit
    angle_deg: float  # in [0, 360)
    rotvec_deg: np.ndarray  # (3,) angle * axis with the angle in [0, 180]
    quat: np.ndarray  # (4,) (w, x, y, z), sign chosen for continuity
    gimbal_locked: bool
    euler_continuous_deg: np.ndarray | None = None  # (3,) unwrapped, continuous with the previous readout


def euler_ranges(order):
    """The canonical range (low, high) in degrees of each Euler angle of ``order``.

    Tait-Bryan (three different axes): (-180, 180], [-90, 90], (-180, 180];
    proper Euler (first axis = last axis): (-180, 180], [0, 180], (-180, 180].
    """
    middle = (0.0, 180.0) if order[0] == order[2] else (-90.0, 90.0)
    return ((-180.0, 180.0), middle, (-180.0, 180.0))


def is_canonical(angles_deg, order, atol=1e-9):
    """True when the Euler angles (degrees) lie in :func:`euler_ranges`, give or take ``atol``
    (an outer angle of -180 is taken too: it is the same as 180)."""
    a, b, c = (float(x) for x in angles_deg)
    (low, high) = euler_ranges(order)[1]
    outer_ok = all(-180.0 - atol <= x <= 180.0 + atol for x in (a, c))
    return outer_ok and low - atol <= b <= high + atol


def wrap180(x):
    """Angles in degrees mapped to (-180, 180], the range of the Euler angles' outer angles, exactly.

    The one angle-wrap of the project (the Euler readout, the animation, the
    camera's azimuth and the command line's angles use it).  No rounding:
    ``fmod(x, 360)`` is exact, and so is the one step of 360 after it (the
    two numbers are within a factor 2 of each other), so 1e10 degrees is
    exactly -80 and 1e300 degrees exactly what it is modulo 360; an angle
    already in range comes back unchanged, bit for bit.
    """
    r = np.fmod(np.asarray(x, dtype=float), 360.0)  # exact, in (-360, 360), the sign of x
    r = np.where(r > 180.0, r - 360.0, r)
    return np.where(r <= -180.0, r + 360.0, r)


def _unwrap_near(angles, reference):
    """``angles`` plus multiples of 360 so that each is as close as possible to ``reference``."""
    return reference + wrap180(np.asarray(angles) - reference)


def euler_alternatives(angles_deg, order):
    """The two Euler triples of one matrix (away from gimbal lock), in degrees.

    Tait-Bryan: (a, b, c) and (a + 180, 180 - b, c + 180);
    proper Euler: (a, b, c) and (a + 180, -b, c + 180).
    """
    a, b, c = angles_deg
    other_b = 180.0 - b if order[0] != order[2] else -b
    return [np.array([a, b, c]), np.array([a + 180.0, other_b, c + 180.0])]


def euler_near(R, previous_deg, order, intrinsic):
    """Euler angles (degrees) of R, the ones closest to ``previous_deg``.

    Away from gimbal lock, both triples are unwrapped (+-360) towards the
    previous angles and the nearer one wins.  At gimbal lock only the sum or
    difference of the outer angles is defined, so the angle of the rightmost
    factor (the third when intrinsic, the first when extrinsic) keeps its
    previous value and the other outer angle takes up the rest.
    """
    return _euler_near(rot.check_rotation_matrix(R), previous_deg, order, intrinsic)


def _euler_near(R, previous_deg, order, intrinsic, base=None):
    """:func:`euler_near` of a matrix already checked to be a rotation (``base``: its matrix_to_euler
    angles in degrees, when the caller has them)."""
    if base is None:
        base = np.degrees(rot.matrix_to_euler(R, order, intrinsic=intrinsic))
    if previous_deg is None:
        return base
    previous = np.asarray(previous_deg, dtype=float)
    if rot.is_gimbal_locked(np.radians(base), order, atol=1e-9):
        # Split off the kept factor; what is left has a first and a third angle
        # that turn about (almost) the same axis, so their sum or difference
        # goes to the free angle: the sign is the one that reproduces R.
        if intrinsic:  # R = R1(a) R2(b) R3(c): keep c, R R3(c)^T = R1(a') R2(b) R3(c')
            kept = rot.euler_to_matrix(np.radians([0.0, 0.0, previous[2]]), order)
            a, b, rest = np.degrees(rot.matrix_to_euler(R @ kept.T, order))
            candidates = [np.array([a + sign * rest, b, previous[2]]) for sign in (1, -1)]
        else:  # R = R3(c) R2(b) R1(a): keep a, R R1(a)^T = R3(c') R2(b) R1(a')
            kept = rot.euler_to_matrix(np.radians([previous[0], 0.0, 0.0]), order, intrinsic=False)
            rest, b, c = np.degrees(rot.matrix_to_euler(R @ kept.T, order, intrinsic=False))
            candidates = [np.array([previous[0], b, c + sign * rest]) for sign in (1, -1)]
        error = [np.abs(rot.euler_to_matrix(np.radians(c), order, intrinsic=intrinsic) - R).max() for c in candidates]
        return _unwrap_near(candidates[int(np.argmin(error))], previous)
    candidates = [_unwrap_near(c, previous) for c in euler_alternatives(base, order)]
    return min(candidates, key=lambda c: float(np.abs(c - previous).sum()))


def canonical_euler(R, previous_deg, order, intrinsic):
    """Euler angles (degrees) of R in their canonical ranges (:func:`euler_ranges`).

    Away from gimbal lock the canonical triple is unique: ``matrix_to_euler``'s.
    At the lock only the sum or difference of the outer angles is defined; the
    angle of the rightmost factor then keeps its ``previous_deg`` value
    (wrapped to (-180, 180]) and the other takes up the rest, so a lock typed
    as (40, 90, 25) keeps reading (40, 90, 25), not (15, 90, 0).
    """
    return _canonical_euler(rot.check_rotation_matrix(R), previous_deg, order, intrinsic)


def _canonical_euler(R, previous_deg, order, intrinsic, base=None):
    if base is None:
        base = np.degrees(rot.matrix_to_euler(R, order, intrinsic=intrinsic))
    if previous_deg is None or not rot.is_gimbal_locked(np.radians(base), order, atol=1e-9):
        return base
    kept = np.array(previous_deg, dtype=float)
    kept[[0, 2]] = wrap180(kept[[0, 2]])
    locked = _euler_near(R, kept, order, intrinsic)  # the kept angle stays; the other solves R
    return np.array([float(wrap180(locked[0])), base[1], float(wrap180(locked[2]))])


def readout(R, order="ZYX", intrinsic=True, previous=None, unwrapped=False):
    """All representations of R; continuous with ``previous`` (a Readout) when given.

    ``euler_deg`` is canonical (:func:`canonical_euler`) unless ``unwrapped``,
    which shows the continuous triple (:func:`euler_near`) instead.
    """
    R = np.array(rot.check_rotation_matrix(R), dtype=float)  # checked once here, for all that follows
    same_convention = previous is not None and previous.order == order and previous.intrinsic == intrinsic
    base = np.degrees(rot.matrix_to_euler(R, order, intrinsic=intrinsic))  # once, for both triples
    continuous = _euler_near(R, _previous_continuous(previous) if same_convention else None, order, intrinsic, base)
    euler = (
        continuous
        if unwrapped
        else _canonical_euler(R, previous.euler_deg if same_convention else None, order, intrinsic, base)
    )

    quat = rot.matrix_to_quat(R)
    axis, angle = rot.quat_to_axis_angle(quat)  # from the quaternion: the matrix is not checked again
    angle_deg = float(np.degrees(angle))
    rotvec = axis * angle_deg
    if previous is not None and angle_deg > 1e-9 and np.dot(axis, previous.axis) < 0:
        axis, angle_deg = -axis, 360.0 - angle_deg  # the same rotation, axis kept continuous
    if angle_deg <= 1e-9 and previous is not None:
        axis = previous.axis  # angle 0: every axis is right; keep the one shown

    if previous is not None and np.dot(quat, previous.quat) < 0:
        quat = -quat
    euler = euler + 0.0  # no "-0.0" on screen
    locked = bool(rot.is_gimbal_locked(np.radians(euler), order))
    return Readout(
        matrix=R,
        euler_deg=euler,
        order=order,
        intrinsic=intrinsic,
        axis=axis,
        angle_deg=angle_deg,
        rotvec_deg=rotvec,
        quat=quat,
        gimbal_locked=locked,
        euler_continuous_deg=continuous + 0.0,
    )


def _previous_continuous(previous):
    return previous.euler_deg if previous.euler_continuous_deg is None else previous.euler_continuous_deg


# --------------------------------------------------------------------------
# Turning what a panel typed into a rotation, or into a reason why not
# --------------------------------------------------------------------------


class InvalidInput(ValueError):
    """What the user typed is not a rotation; the message says why, for the panel."""


def _length(v):
    """|v|, safe for huge and tiny entries (scaled by the largest one)."""
    m = float(np.max(np.abs(v)))
    return 0.0 if m == 0 else m * float(np.linalg.norm(v / m))


def _finite(values, what):
    values = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(values)):
        raise InvalidInput(f"{what} must be finite numbers (no NaN or infinity)")
    return values


def matrix_from_euler(angles_deg, order, intrinsic):
    angles = _finite(angles_deg, "Euler angles")
    return rot.euler_to_matrix(np.radians(angles), order, intrinsic=intrinsic)


def matrix_from_axis_angle(axis, angle_deg):
    """(R, unit axis, note): the note says when the axis was normalised."""
    axis = _finite(axis, "the axis")
    angle = float(_finite(angle_deg, "the angle"))
    length = _length(axis)
    if length == 0:
        raise InvalidInput("the axis is the zero vector, which has no direction; give a non-zero axis")
    note = "" if abs(length - 1.0) < 1e-9 else f"axis normalised (its length was {length:.4g})"
    return rot.axis_angle_to_matrix(axis, np.radians(angle)), axis / length, note


def matrix_from_rotvec(rotvec_deg):
    v = _finite(rotvec_deg, "the rotation vector")
    return rot.rotvec_to_matrix(np.radians(v))


def matrix_from_quaternion(q):
    """(R, note): the note says when q was renormalised."""
    q = _finite(q, "the quaternion")
    length = _length(q)
    if length == 0:
        raise InvalidInput("the zero quaternion (0, 0, 0, 0) is no rotation; give a non-zero quaternion")
    note = "" if abs(length - 1.0) < 1e-9 else f"renormalised (|q| was {length:.4g})"
    return rot.quat_to_matrix(q), note


def matrix_check(M, atol=1e-6):
    """What is wrong with M as a rotation matrix: a list of short reasons (empty = fine)."""
    orthogonality, det = (float(v) for v in rot.rotation_defects(_finite(M, "the matrix entries")))
    reasons = []
    if orthogonality > atol:
        reasons.append(f"R R^T != I (off by up to {orthogonality:.3g})")
    if abs(det - 1.0) > atol:
        reasons.append(f"det R = {det:.4g}, not +1" + (" (a reflection)" if det < 0 else ""))
    return reasons


def step_rotation(R, axis_index, step_deg, frame):
    """Turn R by ``step_deg`` about axis 0/1/2 of the ``"global"`` or ``"local"`` frame.

    Global: R <- R_step R (about the fixed world axis).  Local: R <- R R_step
    (about the object's own axis: the lecture's R (+) R_step).
    """
    step = (rot.rot_x, rot.rot_y, rot.rot_z)[axis_index](np.radians(step_deg))
    if frame == "global":
        return step @ R
    if frame == "local":
        return R @ step
    raise ValueError(f"frame must be 'global' or 'local', got {frame!r}")
