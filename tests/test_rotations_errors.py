"""Bad input raises ValueError with a message that says what was wrong and what is accepted.

Nothing may come back silently as NaN.
"""

import numpy as np
import pytest

from rotation_helpers import ALL_ORDERS, PI, gimbal_lock_middle_angles, reference_euler_matrix
from viewer import rotations as rot

R_A = np.eye(3)
R_B = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # quarter turn about x
Q_A = np.array([1.0, 0.0, 0.0, 0.0])
Q_B = np.array([0.5, 0.5, 0.5, 0.5])
V_A = np.array([0.1, 0.2, 0.3])
V_B = np.array([-0.3, 0.2, 0.5])

# Every public function with valid arguments, and the kind of each argument:
# "matrix" (..., 3, 3), "quat" (..., 4), "vec" (..., 3), "euler" (..., 3), "scalar" (any shape).
VALID_CALLS = {
    "rot_x": (rot.rot_x, [(0.3, "scalar")]),
    "rot_y": (rot.rot_y, [(0.3, "scalar")]),
    "rot_z": (rot.rot_z, [(0.3, "scalar")]),
    "euler_to_matrix": (rot.euler_to_matrix, [(V_A, "euler")]),
    "matrix_to_euler": (rot.matrix_to_euler, [(R_B, "matrix")]),
    "is_gimbal_locked": (rot.is_gimbal_locked, [(V_A, "euler")]),
    "axis_angle_to_matrix": (rot.axis_angle_to_matrix, [(V_A, "vec"), (0.5, "scalar")]),
    "matrix_to_axis_angle": (rot.matrix_to_axis_angle, [(R_B, "matrix")]),
    "rotvec_to_matrix": (rot.rotvec_to_matrix, [(V_A, "vec")]),
    "matrix_to_rotvec": (rot.matrix_to_rotvec, [(R_B, "matrix")]),
    "quat_to_matrix": (rot.quat_to_matrix, [(Q_B, "quat")]),
    "quat_sandwich_matrix": (rot.quat_sandwich_matrix, [(Q_B, "quat")]),
    "matrix_to_quat": (rot.matrix_to_quat, [(R_B, "matrix")]),
    "quat_multiply": (rot.quat_multiply, [(Q_A, "quat"), (Q_B, "quat")]),
    "quat_conjugate": (rot.quat_conjugate, [(Q_B, "quat")]),
    "quat_inverse": (rot.quat_inverse, [(Q_B, "quat")]),
    "quat_normalize": (rot.quat_normalize, [(Q_B, "quat")]),
    "quat_rotate": (rot.quat_rotate, [(Q_B, "quat"), (V_A, "vec")]),
    "axis_angle_to_quat": (rot.axis_angle_to_quat, [(V_A, "vec"), (0.5, "scalar")]),
    "quat_to_axis_angle": (rot.quat_to_axis_angle, [(Q_B, "quat")]),
    "quat_to_xyzw": (rot.quat_to_xyzw, [(Q_B, "quat")]),
    "quat_from_xyzw": (rot.quat_from_xyzw, [(Q_B, "quat")]),
    "is_rotation_matrix": (rot.is_rotation_matrix, [(R_B, "matrix")]),
    "orthonormalize": (rot.orthonormalize, [(R_B, "matrix")]),
    "geodesic_angle": (rot.geodesic_angle, [(R_A, "matrix"), (R_B, "matrix")]),
    "slerp": (rot.slerp, [(R_A, "matrix"), (R_B, "matrix"), (0.5, "scalar")]),
    "quat_slerp": (rot.quat_slerp, [(Q_A, "quat"), (Q_B, "quat"), (0.5, "scalar")]),
    "nlerp": (rot.nlerp, [(Q_A, "quat"), (Q_B, "quat"), (0.5, "scalar")]),
    "lerp_matrix": (rot.lerp_matrix, [(R_A, "matrix"), (R_B, "matrix"), (0.5, "scalar")]),
    "lerp_euler": (rot.lerp_euler, [(V_A, "euler"), (V_B, "euler"), (0.5, "scalar")]),
    "lerp_rotvec": (rot.lerp_rotvec, [(V_A, "vec"), (V_B, "vec"), (0.5, "scalar")]),
}

# Shapes with the wrong trailing dimensions for each kind of argument, and what the message must mention.
WRONG_SHAPES = {
    "matrix": [(4, 4), (3,), (4,), (3, 4), (4, 3), (5, 2, 3), (5, 4)],
    "quat": [(3,), (5,), (3, 3), (2, 3)],
    "vec": [(4,), (2,), (5, 4), (1,)],
    "euler": [(2,), (4,), (5, 2)],
}
EXPECTED_SHAPE_PATTERN = {
    "matrix": r"3\s*,\s*3|3\s*[x×]\s*3",
    "quat": r"4",
    "vec": r"3",
    "euler": r"3",
}
NON_FINITE_MESSAGE = r"(?i)nan|inf|finite"


def call(name, args):
    function, _ = VALID_CALLS[name]
    return function(*args)


def valid_args(name):
    return [np.array(value, dtype=float) for value, _ in VALID_CALLS[name][1]]


def test_public_api_is_complete():
    assert set(VALID_CALLS) | {"EULER_ORDERS"} <= set(dir(rot))


@pytest.mark.parametrize("name", VALID_CALLS)
def test_valid_calls_work(name):
    """The baseline for the tests below: these exact arguments are accepted."""
    result = call(name, valid_args(name))
    for part in result if isinstance(result, tuple) else (result,):
        assert np.all(np.isfinite(part))


def non_finite_cases():
    for name, (_, kinds) in VALID_CALLS.items():
        for position in range(len(kinds)):
            for bad in (np.nan, np.inf, -np.inf):
                yield pytest.param(name, position, bad, id=f"{name}-arg{position}-{bad}")


@pytest.mark.parametrize("name, position, bad", list(non_finite_cases()))
def test_nan_and_inf_are_rejected(name, position, bad):
    args = valid_args(name)
    broken = args[position].copy()
    broken.flat[-1] = bad
    args[position] = broken
    with pytest.raises(ValueError, match=NON_FINITE_MESSAGE):
        call(name, args)


def test_nan_hidden_in_a_batch_is_rejected():
    R = np.broadcast_to(np.eye(3), (5, 3, 3)).copy()
    R[3, 1, 2] = np.nan
    with pytest.raises(ValueError, match=NON_FINITE_MESSAGE):
        rot.matrix_to_quat(R)
    with pytest.raises(ValueError, match=NON_FINITE_MESSAGE):
        rot.slerp(np.eye(3), np.eye(3), np.array([0.0, 0.5, np.nan]))


def wrong_shape_cases():
    for name, (_, kinds) in VALID_CALLS.items():
        for position, (_, kind) in enumerate(kinds):
            for shape in WRONG_SHAPES.get(kind, []):
                yield pytest.param(name, position, kind, shape, id=f"{name}-arg{position}-{shape}")


@pytest.mark.parametrize("name, position, kind, shape", list(wrong_shape_cases()))
def test_wrong_trailing_shape_is_rejected(name, position, kind, shape):
    args = valid_args(name)
    args[position] = np.full(shape, 0.5)
    with pytest.raises(ValueError, match=r"(?i)shape") as excinfo:
        call(name, args)
    assert excinfo.match(EXPECTED_SHAPE_PATTERN[kind])


def test_quaternion_where_a_matrix_is_expected():
    with pytest.raises(ValueError, match=r"3\s*,\s*3|3\s*[x×]\s*3"):
        rot.matrix_to_quat(np.ones((2, 4)))


def test_batches_that_do_not_broadcast_are_rejected():
    with pytest.raises(ValueError, match=r"(?i)shape|broadcast"):
        rot.quat_multiply(np.tile(Q_A, (2, 1)), np.tile(Q_B, (3, 1)))
    with pytest.raises(ValueError, match=r"(?i)shape|broadcast"):
        rot.slerp(np.broadcast_to(R_A, (2, 3, 3)), np.broadcast_to(R_B, (3, 3, 3)), 0.5)


# ---------------------------------------------------------------------------
# Euler orders
# ---------------------------------------------------------------------------

BAD_ORDERS = ["XXY", "zyx", "xyz", "Zyx", "ABC", "", "XY", "XYZX", "ZYX ", "XXX", "XYW"]


def order_calls():
    for bad in BAD_ORDERS:
        for intrinsic in (True, False):
            yield pytest.param(rot.euler_to_matrix, V_A, bad, intrinsic, id=f"euler_to_matrix-{bad!r}-{intrinsic}")
            yield pytest.param(rot.matrix_to_euler, R_B, bad, intrinsic, id=f"matrix_to_euler-{bad!r}-{intrinsic}")
        yield pytest.param(rot.is_gimbal_locked, V_A, bad, None, id=f"is_gimbal_locked-{bad!r}")


@pytest.mark.parametrize("function, first_arg, order, intrinsic", list(order_calls()))
def test_invalid_order_is_rejected_and_the_message_lists_the_valid_orders(function, first_arg, order, intrinsic):
    """Lower case is an error too: letter case never selects intrinsic/extrinsic (use intrinsic=False)."""
    kwargs = {} if intrinsic is None else {"intrinsic": intrinsic}
    with pytest.raises(ValueError) as excinfo:
        function(first_arg, order, **kwargs)
    message = str(excinfo.value)
    missing = [valid for valid in ALL_ORDERS if valid not in message]
    assert not missing, f"message {message!r} does not list the valid orders {missing}"


@pytest.mark.parametrize("order", ALL_ORDERS)
def test_every_valid_order_is_accepted(order):
    """Each order goes through every order-taking function and means what it says."""
    for intrinsic in (True, False):
        R = rot.euler_to_matrix(V_A, order, intrinsic=intrinsic)
        np.testing.assert_allclose(R, reference_euler_matrix(V_A, order, intrinsic), atol=1e-12)
        back = rot.matrix_to_euler(R, order, intrinsic=intrinsic)
        np.testing.assert_allclose(rot.euler_to_matrix(back, order, intrinsic=intrinsic), R, atol=1e-12)
    locked = np.array(V_A, dtype=float)
    locked[1] = gimbal_lock_middle_angles(order)[0]
    assert not rot.is_gimbal_locked(V_A, order)
    assert rot.is_gimbal_locked(locked, order)


# ---------------------------------------------------------------------------
# Zero quaternions and zero axes
# ---------------------------------------------------------------------------

ZERO_Q = np.zeros(4)
BATCH_WITH_ZERO_Q = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]])
ZERO_QUATERNION_CALLS = {
    "quat_to_matrix": lambda q: rot.quat_to_matrix(q),
    "quat_normalize": lambda q: rot.quat_normalize(q),
    "quat_inverse": lambda q: rot.quat_inverse(q),
    "quat_rotate": lambda q: rot.quat_rotate(q, V_A),
    "quat_to_axis_angle": lambda q: rot.quat_to_axis_angle(q),
    "quat_slerp-q0": lambda q: rot.quat_slerp(q, Q_B, 0.5),
    "quat_slerp-q1": lambda q: rot.quat_slerp(Q_B, q, 0.5),
    "nlerp-q0": lambda q: rot.nlerp(q, Q_B, 0.5),
    "nlerp-q1": lambda q: rot.nlerp(Q_B, q, 0.5),
}


@pytest.mark.parametrize("q", [ZERO_Q, BATCH_WITH_ZERO_Q], ids=["zero", "batch-with-a-zero"])
@pytest.mark.parametrize("name", ZERO_QUATERNION_CALLS)
def test_zero_quaternion_is_rejected(name, q):
    with pytest.raises(ValueError, match=r"(?i)zero|norm"):
        ZERO_QUATERNION_CALLS[name](q)


@pytest.mark.parametrize("function", [rot.axis_angle_to_matrix, rot.axis_angle_to_quat])
def test_zero_axis_with_nonzero_angle_is_rejected(function):
    with pytest.raises(ValueError, match=r"(?i)axis"):
        function(np.zeros(3), 0.5)
    with pytest.raises(ValueError, match=r"(?i)axis"):
        function(np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 0.0]]), np.array([0.5, PI]))
