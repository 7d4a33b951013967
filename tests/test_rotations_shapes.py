"""Shapes and dtypes: every function broadcasts over leading dimensions and returns float64.

A single input gives a single output (scalar angles give shape ()), a (2, 5, ...) batch
gives a (2, 5, ...) result whose entries equal the one-at-a-time results, and integer
or float32 input still gives float64 output.
"""

import numpy as np
import pytest

from rotation_helpers import random_rotations, scipy_quat_wxyz
from viewer import rotations as rot

BATCH = (2, 5)
N = int(np.prod(BATCH))


def make_inputs(seed):
    """Valid batched inputs of every kind, shape BATCH + trailing."""
    rng = np.random.default_rng(seed)
    return {
        "angle": rng.uniform(-3, 3, size=BATCH),
        "t": rng.uniform(0, 1, size=BATCH),
        "euler": rng.uniform(-3, 3, size=BATCH + (3,)),
        "vec": rng.normal(size=BATCH + (3,)),
        "matrix": random_rotations(N, seed).as_matrix().reshape(BATCH + (3, 3)),
        "matrix2": random_rotations(N, seed + 1).as_matrix().reshape(BATCH + (3, 3)),
        "quat": scipy_quat_wxyz(random_rotations(N, seed + 2)).reshape(BATCH + (4,)),
        "quat2": scipy_quat_wxyz(random_rotations(N, seed + 3)).reshape(BATCH + (4,)),
    }


# name -> (function, argument kinds, trailing shape of each output)
# A trailing shape of () is a per-rotation scalar (angle or bool).
CASES = {
    "rot_x": (rot.rot_x, ["angle"], [(3, 3)]),
    "rot_y": (rot.rot_y, ["angle"], [(3, 3)]),
    "rot_z": (rot.rot_z, ["angle"], [(3, 3)]),
    "euler_to_matrix": (rot.euler_to_matrix, ["euler"], [(3, 3)]),
    "matrix_to_euler": (rot.matrix_to_euler, ["matrix"], [(3,)]),
    "is_gimbal_locked": (rot.is_gimbal_locked, ["euler"], [()]),
    "axis_angle_to_matrix": (rot.axis_angle_to_matrix, ["vec", "angle"], [(3, 3)]),
    "matrix_to_axis_angle": (rot.matrix_to_axis_angle, ["matrix"], [(3,), ()]),
    "rotvec_to_matrix": (rot.rotvec_to_matrix, ["vec"], [(3, 3)]),
    "matrix_to_rotvec": (rot.matrix_to_rotvec, ["matrix"], [(3,)]),
    "quat_to_matrix": (rot.quat_to_matrix, ["quat"], [(3, 3)]),
    "quat_sandwich_matrix": (rot.quat_sandwich_matrix, ["quat"], [(3, 3)]),
    "matrix_to_quat": (rot.matrix_to_quat, ["matrix"], [(4,)]),
    "quat_multiply": (rot.quat_multiply, ["quat", "quat2"], [(4,)]),
    "quat_conjugate": (rot.quat_conjugate, ["quat"], [(4,)]),
    "quat_inverse": (rot.quat_inverse, ["quat"], [(4,)]),
    "quat_normalize": (rot.quat_normalize, ["quat"], [(4,)]),
    "quat_rotate": (rot.quat_rotate, ["quat", "vec"], [(3,)]),
    "axis_angle_to_quat": (rot.axis_angle_to_quat, ["vec", "angle"], [(4,)]),
    "quat_to_axis_angle": (rot.quat_to_axis_angle, ["quat"], [(3,), ()]),
    "quat_to_xyzw": (rot.quat_to_xyzw, ["quat"], [(4,)]),
    "quat_from_xyzw": (rot.quat_from_xyzw, ["quat"], [(4,)]),
    "is_rotation_matrix": (rot.is_rotation_matrix, ["matrix"], [()]),
    "orthonormalize": (rot.orthonormalize, ["matrix"], [(3, 3)]),
    "geodesic_angle": (rot.geodesic_angle, ["matrix", "matrix2"], [()]),
    "slerp": (rot.slerp, ["matrix", "matrix2", "t"], [(3, 3)]),
    "quat_slerp": (rot.quat_slerp, ["quat", "quat2", "t"], [(4,)]),
    "nlerp": (rot.nlerp, ["quat", "quat2", "t"], [(4,)]),
    "lerp_matrix": (rot.lerp_matrix, ["matrix", "matrix2", "t"], [(3, 3)]),
    "lerp_euler": (rot.lerp_euler, ["euler", "vec", "t"], [(3,)]),
    "lerp_rotvec": (rot.lerp_rotvec, ["vec", "euler", "t"], [(3,)]),
}
PREDICATES = {"is_gimbal_locked", "is_rotation_matrix"}


def as_tuple(result):
    return result if isinstance(result, tuple) else (result,)


def check_dtype(name, output):
    expected = np.bool_ if name in PREDICATES else np.float64
    assert np.asarray(output).dtype == expected, f"{name} returned {np.asarray(output).dtype}, expected {expected}"


@pytest.mark.parametrize("name", CASES)
def test_single_input_gives_single_output(name):
    function, kinds, trailing_shapes = CASES[name]
    inputs = make_inputs(110)
    args = [inputs[kind][0, 0] for kind in kinds]  # one rotation, scalar angle / t
    outputs = as_tuple(function(*args))
    assert len(outputs) == len(trailing_shapes)
    for output, trailing in zip(outputs, trailing_shapes):
        assert np.shape(output) == trailing, f"{name}: shape {np.shape(output)}, expected {trailing}"
        check_dtype(name, output)


@pytest.mark.parametrize("name", CASES)
def test_batch_shape_is_preserved_and_matches_one_at_a_time(name):
    function, kinds, trailing_shapes = CASES[name]
    inputs = make_inputs(111)
    args = [inputs[kind] for kind in kinds]
    outputs = as_tuple(function(*args))
    for output, trailing in zip(outputs, trailing_shapes):
        assert np.shape(output) == BATCH + trailing, f"{name}: shape {np.shape(output)}, expected {BATCH + trailing}"
        check_dtype(name, output)
    for index in np.ndindex(*BATCH):
        single = as_tuple(function(*[arg[index] for arg in args]))
        for batched_output, single_output in zip(outputs, single):
            message = f"{name}: batch entry {index} differs from the single call"
            if name in PREDICATES:
                np.testing.assert_array_equal(np.asarray(batched_output)[index], single_output, err_msg=message)
            else:
                np.testing.assert_allclose(
                    np.asarray(batched_output)[index], single_output, rtol=0, atol=1e-13, err_msg=message
                )


# Integer-valued inputs for every function (all valid rotations / quaternions).
INTEGER_CALLS = {
    "rot_x": (rot.rot_x, [1]),
    "rot_y": (rot.rot_y, [1]),
    "rot_z": (rot.rot_z, [0]),
    "euler_to_matrix": (rot.euler_to_matrix, [[0, 1, 0]]),
    "matrix_to_euler": (rot.matrix_to_euler, [np.eye(3, dtype=int)]),
    "axis_angle_to_matrix": (rot.axis_angle_to_matrix, [[0, 0, 2], 1]),
    "matrix_to_axis_angle": (rot.matrix_to_axis_angle, [[[1, 0, 0], [0, 0, -1], [0, 1, 0]]]),
    "rotvec_to_matrix": (rot.rotvec_to_matrix, [[0, 0, 1]]),
    "matrix_to_rotvec": (rot.matrix_to_rotvec, [[[1, 0, 0], [0, -1, 0], [0, 0, -1]]]),
    "quat_to_matrix": (rot.quat_to_matrix, [[1, 2, 3, 4]]),
    "quat_sandwich_matrix": (rot.quat_sandwich_matrix, [[1, 2, 3, 4]]),
    "matrix_to_quat": (rot.matrix_to_quat, [np.eye(3, dtype=int)]),
    "quat_multiply": (rot.quat_multiply, [[1, 2, 3, 4], [0, 1, 0, 0]]),
    "quat_conjugate": (rot.quat_conjugate, [[1, 2, 3, 4]]),
    "quat_inverse": (rot.quat_inverse, [[1, 2, 3, 4]]),
    "quat_normalize": (rot.quat_normalize, [[1, 2, 3, 4]]),
    "quat_rotate": (rot.quat_rotate, [[1, 2, 3, 4], [1, 0, 0]]),
    "axis_angle_to_quat": (rot.axis_angle_to_quat, [[0, 0, 1], 2]),
    "quat_to_axis_angle": (rot.quat_to_axis_angle, [[1, 2, 3, 4]]),
    "quat_to_xyzw": (rot.quat_to_xyzw, [[1, 2, 3, 4]]),
    "quat_from_xyzw": (rot.quat_from_xyzw, [[1, 2, 3, 4]]),
    "orthonormalize": (rot.orthonormalize, [[[2, 0, 0], [0, 3, 0], [0, 0, 1]]]),
    "geodesic_angle": (rot.geodesic_angle, [np.eye(3, dtype=int), [[1, 0, 0], [0, -1, 0], [0, 0, -1]]]),
    "slerp": (rot.slerp, [np.eye(3, dtype=int), [[1, 0, 0], [0, -1, 0], [0, 0, -1]], 1]),
    "quat_slerp": (rot.quat_slerp, [[1, 0, 0, 0], [0, 1, 0, 0], 1]),
    "nlerp": (rot.nlerp, [[1, 0, 0, 0], [0, 1, 0, 0], 1]),
    "lerp_matrix": (rot.lerp_matrix, [np.eye(3, dtype=int), [[1, 0, 0], [0, 0, -1], [0, 1, 0]], 0]),
    "lerp_euler": (rot.lerp_euler, [[0, 1, 2], [3, 4, 5], 1]),
    "lerp_rotvec": (rot.lerp_rotvec, [[0, 1, 2], [3, 4, 5], 0]),
}


@pytest.mark.parametrize(
    "convert",
    [
        pytest.param(lambda a: a, id="python-int"),
        pytest.param(lambda a: np.asarray(a, dtype=np.int64), id="int64"),
        pytest.param(lambda a: np.asarray(a, dtype=np.float32), id="float32"),
    ],
)
@pytest.mark.parametrize("name", INTEGER_CALLS)
def test_results_are_float64_for_integer_and_float32_input(name, convert):
    function, args = INTEGER_CALLS[name]
    for output in as_tuple(function(*[convert(arg) for arg in args])):
        assert np.asarray(output).dtype == np.float64, f"{name} returned {np.asarray(output).dtype}"


def test_integer_input_gives_the_same_values_as_float_input():
    for name, (function, args) in INTEGER_CALLS.items():
        int_outputs = as_tuple(function(*args))
        float_outputs = as_tuple(function(*[np.asarray(arg, dtype=float) for arg in args]))
        for a, b in zip(int_outputs, float_outputs):
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-15, err_msg=name)


def test_predicates_on_integer_input_are_bool():
    assert np.asarray(rot.is_rotation_matrix(np.eye(3, dtype=int))).dtype == np.bool_
    assert np.asarray(rot.is_gimbal_locked(np.array([0, 0, 0]), "ZXZ")).dtype == np.bool_
    assert rot.is_gimbal_locked(np.array([0, 0, 0]), "ZXZ")
