"""Interpolating between two orientations: slerp against every naive lerp (pure numpy).

``interpolate(method, R0, R1, t)`` is the matrix the viewer draws at each t
for one of :data:`METHODS`; only slerp is a rotation turning at constant
speed.  The lecture's last section, method by method:

* ``slerp``       R0 (R0^T R1)^t, the geodesic (:func:`viewer.rotations.slerp`, the one slerp of the
                  math, the lab and the lessons); ``shortest=False`` goes the long way round
                  (2 pi minus the angle, the other way about the same axis);
* ``nlerp``       normalize((1 - t) q0 + t q1): the same path as slerp, uneven speed;
* ``quat_lerp``   (1 - t) q0 + t q1 unnormalised, drawn honestly as the map
                  p -> q p q*: |q|^2 times a rotation, so the cube shrinks where |q| < 1;
* ``matrix_lerp`` (1 - t) R0 + t R1 element by element: shears and shrinks, never re-orthonormalised;
* ``euler_lerp``  lerp of ``matrix_to_euler``'s angles as they come (no wrapping), then back;
* ``rotvec_lerp`` lerp of ``matrix_to_rotvec``'s vectors, then ``rotvec_to_matrix``.

For the three quaternion methods ``shortest=True`` flips q1 when q0 . q1 < 0
(q0, q1 from ``matrix_to_quat``).  Quaternions are (w, x, y, z).

What a class sees of a path is measured by :func:`angular_speed`,
:func:`path_length` (the angle turned through in all; the direct turn for
slerp, more for a detour), :func:`speed_ratio` (fastest over slowest) and
:func:`measure` (all of them for one method between two ends).
"""

from typing import NamedTuple

import numpy as np

from . import rotations as rot

METHODS = ("slerp", "nlerp", "quat_lerp", "matrix_lerp", "euler_lerp", "rotvec_lerp")


def interpolate(method, R0, R1, t, *, order="ZYX", intrinsic=True, shortest=True):
    """The (..., 3, 3) matrix of ``method`` between rotations R0 and R1 at ``t`` (broadcast over t).

    ``t`` = 0 gives R0 and ``t`` = 1 gives R1 for every method.  ``order`` and
    ``intrinsic`` are the Euler convention of ``euler_lerp``.
    """
    return Interpolation(R0, R1, order=order, intrinsic=intrinsic, shortest=shortest).at(method, t)


class Interpolation:
    """Two ends made ready once, for every method at any t (:meth:`at`).

    What each method needs of R0 and R1 alone (their quaternions, Euler
    angles and rotation vectors) is computed here, once; a frame of the
    interpolation lab then pays only for the part that depends on t.
    ``slerp`` is :class:`viewer.rotations.SlerpPath`; ``slerp_axis`` and
    ``relative_angle`` are the axis (in R0's frame: the arrow the lab draws
    is R0 times it) and angle of the turn it makes.
    """

    def __init__(self, R0, R1, *, order="ZYX", intrinsic=True, shortest=True):
        self.R0, self.R1 = rot.check_rotation_matrix(R0, "R0"), rot.check_rotation_matrix(R1, "R1")
        self.order, self.intrinsic, self.shortest = order, intrinsic, shortest
        q0, q1 = rot.matrix_to_quat(self.R0), rot.matrix_to_quat(self.R1)
        flipped = np.where(np.sum(q0 * q1, axis=-1, keepdims=True) < 0, -q1, q1)
        self.q0, self.q1 = q0, (flipped if shortest else q1)  # nlerp's and quat_lerp's ends
        self.slerp = rot.SlerpPath(self.R0, self.R1, shortest=shortest)  # the one slerp, its ends made ready
        self.slerp_axis, self.relative_angle = self.slerp.axis, self.slerp.angle  # the way it turns
        self._euler = self._rotvecs = None  # made when first asked for

    def at(self, method, t):
        """The (..., 3, 3) matrix of ``method`` at ``t`` (broadcast over t)."""
        if method not in METHODS:
            raise ValueError(f"unknown interpolation method {method!r}; use one of {', '.join(METHODS)}")
        t = np.asarray(t, dtype=np.float64)
        if not np.all(np.isfinite(t)):
            raise ValueError("t must be finite numbers (no NaN or infinity)")
        if method == "slerp":
            return self.slerp(t)
        if method == "nlerp":
            return rot.quat_to_matrix(rot.quat_normalize(rot.lerp_quat(self.q0, self.q1, t, shortest=False)))
        if method == "quat_lerp":
            return rot.quat_sandwich_matrix(rot.lerp_quat(self.q0, self.q1, t, shortest=False))
        if method == "matrix_lerp":
            return rot.lerp_matrix(self.R0, self.R1, t)
        if method == "euler_lerp":
            if self._euler is None:
                self._euler = tuple(
                    rot.matrix_to_euler(R, self.order, intrinsic=self.intrinsic) for R in (self.R0, self.R1)
                )
            return rot.euler_to_matrix(rot.lerp_euler(*self._euler, t), self.order, intrinsic=self.intrinsic)
        if self._rotvecs is None:
            self._rotvecs = rot.matrix_to_rotvec(self.R0), rot.matrix_to_rotvec(self.R1)
        return rot.rotvec_to_matrix(rot.lerp_rotvec(*self._rotvecs, t))


def angular_speed(matrices, t):
    """Angular speed (radians per unit t) along a path of rotations sampled at increasing ``t``.

    The geodesic angle between neighbouring samples over their t step, at
    the midpoints; for paths that leave the rotations (matrix_lerp,
    quat_lerp) the samples are first projected to the nearest rotation.
    Returns (t_mid, speed).
    """
    R = rot.orthonormalize(np.asarray(matrices, dtype=np.float64))
    t = np.asarray(t, dtype=np.float64)
    steps = rot.geodesic_angle(R[:-1], R[1:])
    return (t[:-1] + t[1:]) / 2.0, steps / np.diff(t)


def path_length(matrices):
    """The angle (radians) a sampled path of rotations turns through in all.

    The sum of the geodesic angles between neighbouring samples (of the
    nearest rotations, as in :func:`angular_speed`): the integral of the
    angular speed over t.  Never less than the direct turn, the geodesic
    angle between the path's two ends; slerp's path is exactly that turn.
    """
    R = rot.orthonormalize(np.asarray(matrices, dtype=np.float64))
    return float(np.sum(rot.geodesic_angle(R[:-1], R[1:])))


def speed_ratio(matrices, t):
    """How unevenly a path turns: its fastest angular speed over its slowest (1 for slerp; inf if it stops)."""
    _, speed = angular_speed(matrices, t)
    slowest = speed.min()
    return float(speed.max() / slowest) if slowest > 0 else np.inf


class Measured(NamedTuple):
    """What a class sees of one method between two ends (see :func:`measure`); angles in radians."""

    turn: float  # the direct turn: the geodesic angle between R0 and R1
    path: float  # the angle the method's path turns through (path_length)
    ratio: float  # path / turn: 1 is no detour, 2 is twice as far as it needs to go
    speed_ratio: float  # fastest over slowest angular speed: 1 is even


def measure(method, R0, R1, *, samples=201, **convention):
    """``method``'s path from R0 to R1 measured at ``samples`` values of t in [0, 1] (a :class:`Measured`).

    ``convention``: ``order``, ``intrinsic`` and ``shortest``, as for :func:`interpolate`.
    """
    t = np.linspace(0.0, 1.0, samples)
    path = interpolate(method, R0, R1, t, **convention)
    turn, length = float(rot.geodesic_angle(R0, R1)), path_length(path)
    return Measured(turn, length, length / turn if turn > 0 else np.inf, speed_ratio(path, t))
