"""A short self-check of the math core, printed by ``python -m viewer check``.

Each check is one of the lecture's facts, computed with viewer.rotations.
"""

import numpy as np

from . import rotations as rot


def _checks():
    deg = np.radians
    R = rot.euler_to_matrix(deg([30, 30, 0]), "ZYX")
    yield ("ZYX Euler angles: R = Rz(30) Ry(30) Rx(0)", np.allclose(R, rot.rot_z(deg(30)) @ rot.rot_y(deg(30))))
    yield ("rotation matrix: R R^T = I and det R = 1", bool(rot.is_rotation_matrix(R, atol=1e-12)))
    yield (
        "matrix -> Euler -> matrix round trip",
        np.allclose(rot.euler_to_matrix(rot.matrix_to_euler(R, "ZXZ"), "ZXZ"), R, atol=1e-12),
    )
    locked = rot.euler_to_matrix(deg([40, 90, 25]), "ZYX")
    yield (
        "gimbal lock (pitch 90): angles still reproduce R",
        np.allclose(rot.euler_to_matrix(rot.matrix_to_euler(locked), "ZYX"), locked, atol=1e-12),
    )
    q = rot.matrix_to_quat(R)
    yield (
        "quaternion: q and -q give the same matrix",
        np.allclose(rot.quat_to_matrix(q), rot.quat_to_matrix(-q), atol=1e-15),
    )
    v = np.array([0.0, 0.0, np.pi])
    yield ("log(exp(v)) = v at angle pi", np.allclose(rot.matrix_to_rotvec(rot.rotvec_to_matrix(v)), v))
    half = rot.lerp_matrix(np.eye(3), rot.rot_x(deg(90)), 0.5)
    yield (
        "element-wise lerp of I and Rx(90) at t = 0.5 is not a rotation",
        np.allclose(half, [[1.0, 0.0, 0.0], [0.0, 0.5, -0.5], [0.0, 0.5, 0.5]]) and not rot.is_rotation_matrix(half),
    )
    middle = rot.slerp(np.eye(3), rot.rot_x(deg(90)), 0.5)
    yield ("slerp of I and Rx(90) at t = 0.5 is Rx(45)", np.allclose(middle, rot.rot_x(deg(45))))


def run_self_check(out=print):
    """Print one line per check; return True when all pass."""
    ok = True
    for name, passed in _checks():
        out(f"  [{'ok' if passed else 'FAIL'}] {name}")
        ok &= bool(passed)
    return ok
