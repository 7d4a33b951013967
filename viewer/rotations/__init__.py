"""The lecture's rotation math, in pure numpy.

Conventions (the same table is in docs/conventions.md):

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

The package, file by file as the lecture's representations (each imports only
the ones above it):

* ``core.py``          the numeric engine: input checking, the careful paths, blocks;
* ``matrices.py``      Rx, Ry, Rz, [v]x, what makes a rotation matrix, the nearest one, the distance;
* ``euler.py``         Euler angles in 12 orders, gimbal lock, angle rates;
* ``axis_angle.py``    axis-angle and rotation vectors: Rodrigues' formula (exp) and log;
* ``quaternions.py``   unit quaternions: product, sandwich, conversions;
* ``interpolation.py`` slerp (one, on quaternions; the matrix slerp wraps it) and the naive lerps.

``from viewer import rotations as rot`` gives every public name below.
This package imports numpy and the standard library only; it knows nothing of
OpenGL, windows or panels.
"""

from .axis_angle import axis_angle_to_matrix, matrix_to_axis_angle, matrix_to_rotvec, rotvec_to_matrix
from .core import ROTATION_ATOL
from .euler import EULER_ORDERS, euler_rate_matrix, euler_to_matrix, is_gimbal_locked, matrix_to_euler
from .interpolation import SlerpPath, lerp_euler, lerp_matrix, lerp_quat, lerp_rotvec, nlerp, quat_slerp, slerp
from .matrices import (
    check_rotation_matrix,
    geodesic_angle,
    is_rotation_matrix,
    orthonormalize,
    rot_about,
    rot_x,
    rot_y,
    rot_z,
    rotation_defects,
    skew,
)
from .quaternions import (
    axis_angle_to_quat,
    matrix_to_quat,
    quat_conjugate,
    quat_from_xyzw,
    quat_inverse,
    quat_multiply,
    quat_normalize,
    quat_rotate,
    quat_sandwich_matrix,
    quat_to_axis_angle,
    quat_to_matrix,
    quat_to_xyzw,
)

__all__ = [
    "EULER_ORDERS",
    "ROTATION_ATOL",
    "check_rotation_matrix",
    "rot_x",
    "rot_y",
    "rot_z",
    "rot_about",
    "skew",
    "euler_to_matrix",
    "matrix_to_euler",
    "is_gimbal_locked",
    "euler_rate_matrix",
    "axis_angle_to_matrix",
    "matrix_to_axis_angle",
    "rotvec_to_matrix",
    "matrix_to_rotvec",
    "quat_to_matrix",
    "matrix_to_quat",
    "quat_multiply",
    "quat_conjugate",
    "quat_inverse",
    "quat_normalize",
    "quat_rotate",
    "axis_angle_to_quat",
    "quat_to_axis_angle",
    "quat_to_xyzw",
    "quat_from_xyzw",
    "quat_sandwich_matrix",
    "is_rotation_matrix",
    "rotation_defects",
    "orthonormalize",
    "geodesic_angle",
    "slerp",
    "SlerpPath",
    "quat_slerp",
    "nlerp",
    "lerp_quat",
    "lerp_matrix",
    "lerp_euler",
    "lerp_rotvec",
]
