"""Interpolating between two orientations: slerp against every naive lerp (pure numpy).

``interpolate(method, R0, R1, t)`` is the matrix the viewer draws at each t
for one of :data:`METHODS`; only slerp is a rotation turning at constant
speed.  The lecture's last section, method by method:

* ``slerp``       R0 (R0^T R1)^t, the geodesic; ``shortest=False`` goes the
                  long way round (2 pi minus the angle, the other way about the same axis);
* ``nlerp``       normalize((1 - t) q0 + t q1): the same path as slerp, uneven speed;
* ``quat_lerp``   (1 - t) q0 + t q1 unnormalised, drawn honestly as the map
                  p -> q p q*: |q|^2 times a rotation, so the cube shrinks where |q| < 1;
* ``matrix_lerp`` (1 - t) R0 + t R1 element by element: shears and shrinks, never re-orthonormalised;
* ``euler_lerp``  lerp of ``matrix_to_euler``'s angles as they come (no wrapping), then back;
* ``rotvec_lerp`` lerp of ``matrix_to_rotvec``'s vectors, then ``rotvec_to_matrix``.

For the three quaternion methods ``shortest=True`` flips q1 when q0 . q1 < 0
(q0, q1 from ``matrix_to_quat``).  Quaternions are (w, x, y, z).
"""

import numpy as np

from . import rotations as rot

METHODS = ("slerp", "nlerp", "quat_lerp", "matrix_lerp", "euler_lerp", "rotvec_lerp")


def _quaternions(R0, R1, shortest):
    q0, q1 = rot.matrix_to_quat(R0), rot.matrix_to_quat(R1)
    if not shortest:
        return q0, q1
    return q0, np.where(np.sum(q0 * q1, axis=-1, keepdims=True) < 0, -q1, q1)


def _slerp(R0, R1, t, shortest):
    """R0 Rot(u, t theta), or the long way R0 Rot(u, t (theta - 2 pi)).

    u and theta come from the relative quaternion r = q0* q1 (q1 flipped so
    that q0 . q1 >= 0, as for the other quaternion methods, so that at an
    exact half-turn slerp and nlerp turn the same way).  Equal ends have no
    relative axis: the long way is then a full turn about x.
    """
    q0, q1 = _quaternions(R0, R1, shortest=True)
    r = rot.quat_multiply(rot.quat_conjugate(q0), q1)
    sin_half = np.linalg.norm(r[..., 1:], axis=-1)
    theta = 2.0 * np.arctan2(sin_half, r[..., 0])
    axis = np.where(sin_half[..., None] > 0, r[..., 1:] / np.where(sin_half > 0, sin_half, 1.0)[..., None],
                    np.array([1.0, 0.0, 0.0]))
    angle = t * (theta if shortest else theta - 2.0 * np.pi)
    axis = np.broadcast_to(axis, np.shape(angle) + (3,))
    return R0 @ rot.axis_angle_to_matrix(axis, angle)


def interpolate(method, R0, R1, t, *, order="ZYX", intrinsic=True, shortest=True):
    """The (..., 3, 3) matrix of ``method`` between rotations R0 and R1 at ``t`` (broadcast over t).

    ``t`` = 0 gives R0 and ``t`` = 1 gives R1 for every method.  ``order`` and
    ``intrinsic`` are the Euler convention of ``euler_lerp``.
    """
    if method not in METHODS:
        raise ValueError(f"unknown interpolation method {method!r}; use one of {', '.join(METHODS)}")
    R0, R1 = rot.check_rotation_matrix(R0, "R0"), rot.check_rotation_matrix(R1, "R1")
    t = np.asarray(t, dtype=np.float64)
    if not np.all(np.isfinite(t)):
        raise ValueError("t must be finite numbers (no NaN or infinity)")
    if method == "slerp":
        return _slerp(R0, R1, t, shortest)
    if method == "nlerp":
        q0, q1 = _quaternions(R0, R1, shortest)
        return rot.quat_to_matrix(rot.quat_normalize(rot.lerp_quat(q0, q1, t, shortest=False)))
    if method == "quat_lerp":
        q0, q1 = _quaternions(R0, R1, shortest)
        return rot.quat_to_matrix(rot.lerp_quat(q0, q1, t, shortest=False), normalize=False)
    if method == "matrix_lerp":
        return rot.lerp_matrix(R0, R1, t)
    if method == "euler_lerp":
        a0 = rot.matrix_to_euler(R0, order, intrinsic=intrinsic)
        a1 = rot.matrix_to_euler(R1, order, intrinsic=intrinsic)
        return rot.euler_to_matrix(rot.lerp_euler(a0, a1, t), order, intrinsic=intrinsic)
    v0, v1 = rot.matrix_to_rotvec(R0), rot.matrix_to_rotvec(R1)
    return rot.rotvec_to_matrix(rot.lerp_rotvec(v0, v1, t))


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
