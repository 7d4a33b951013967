"""Property-based tests (hypothesis): round trips, composition, and "every output is a rotation".

The number of examples comes from the hypothesis profile in conftest.py
(reproducible "ci" profile by default; HYPOTHESIS_PROFILE=dev for more).
"""

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from rotation_helpers import (
    ALL_ORDERS,
    PI,
    angles,
    assert_angles_close,
    assert_euler_angles_in_range,
    assert_quats_equal_up_to_sign,
    assert_rotation_matrices,
    assert_unit_quaternions,
    canonical_euler_triples,
    euler_triples,
    floats,
    nonzero_axes,
    normalize,
    relative_angle,
    rotation_matrices,
    rotation_vectors,
    scaled_quaternions,
    scipy_from_wxyz,
    scipy_sequence,
    step_angles,
    times,
    unit_quaternions,
    vectors,
)
from viewer import rotations as rot

orders = st.sampled_from(ALL_ORDERS)
intrinsic_flags = st.booleans()


# ---------------------------------------------------------------------------
# Round trips
# ---------------------------------------------------------------------------


@given(order=orders, intrinsic=intrinsic_flags, angles_in=euler_triples)
def test_euler_matrix_euler_matrix_round_trip(order, intrinsic, angles_in):
    """Any angles -> R -> angles' -> R again. angles' may differ from angles (other branch, lock), R may not."""
    R = rot.euler_to_matrix(angles_in, order, intrinsic=intrinsic)
    angles_out = rot.matrix_to_euler(R, order, intrinsic=intrinsic)
    assert_euler_angles_in_range(angles_out, order)
    np.testing.assert_allclose(rot.euler_to_matrix(angles_out, order, intrinsic=intrinsic), R, rtol=0, atol=1e-9)


@given(order=orders, intrinsic=intrinsic_flags, data=st.data())
def test_canonical_euler_angles_come_back_unchanged(order, intrinsic, data):
    """Inside the returned range and away from gimbal lock the angles are unique, so they must come back."""
    angles_in = data.draw(canonical_euler_triples(order))
    R = rot.euler_to_matrix(angles_in, order, intrinsic=intrinsic)
    assert_angles_close(rot.matrix_to_euler(R, order, intrinsic=intrinsic), angles_in, atol=1e-9)


@given(order=orders, intrinsic=intrinsic_flags, R=rotation_matrices)
def test_matrix_to_euler_reproduces_any_rotation(order, intrinsic, R):
    angles_out = rot.matrix_to_euler(R, order, intrinsic=intrinsic)
    assert_euler_angles_in_range(angles_out, order)
    rebuilt = Rotation.from_euler(scipy_sequence(order, intrinsic), angles_out).as_matrix()
    np.testing.assert_allclose(rebuilt, R, rtol=0, atol=1e-9)


@given(q=scaled_quaternions)
def test_quat_matrix_quat_round_trip_up_to_sign(q):
    q_out = rot.matrix_to_quat(rot.quat_to_matrix(q))
    assert q_out[0] >= 0
    assert_quats_equal_up_to_sign(q_out, normalize(q), atol=1e-10)


@given(R=rotation_matrices)
def test_matrix_quat_matrix_round_trip(R):
    np.testing.assert_allclose(rot.quat_to_matrix(rot.matrix_to_quat(R)), R, rtol=0, atol=1e-12)


@given(v=rotation_vectors(max_norm=PI - 1e-3))
def test_rotvec_round_trip_below_pi(v):
    np.testing.assert_allclose(rot.matrix_to_rotvec(rot.rotvec_to_matrix(v)), v, rtol=0, atol=1e-9)


@given(v=rotation_vectors(max_norm=4 * PI))
def test_rotvec_exp_matches_scipy(v):
    np.testing.assert_allclose(rot.rotvec_to_matrix(v), Rotation.from_rotvec(v).as_matrix(), rtol=0, atol=1e-12)


@given(R=rotation_matrices)
def test_rotvec_log_matches_scipy(R):
    v = rot.matrix_to_rotvec(R)
    assert np.linalg.norm(v) <= PI + 1e-12
    np.testing.assert_allclose(rot.rotvec_to_matrix(v), R, rtol=0, atol=1e-9)


@given(axis=nonzero_axes, angle=st.one_of(floats(1e-3, PI - 1e-3), floats(-PI + 1e-3, -1e-3)))
def test_axis_angle_round_trip(axis, angle):
    """A negative angle comes back as the positive angle about the opposite axis."""
    axis_out, angle_out = rot.matrix_to_axis_angle(rot.axis_angle_to_matrix(axis, angle))
    np.testing.assert_allclose(angle_out, abs(angle), rtol=0, atol=1e-9)
    np.testing.assert_allclose(axis_out, np.sign(angle) * normalize(axis), rtol=0, atol=1e-9)


@given(R=rotation_matrices)
def test_matrix_axis_angle_matrix_round_trip(R):
    axis, angle = rot.matrix_to_axis_angle(R)
    np.testing.assert_allclose(np.linalg.norm(axis), 1.0, rtol=0, atol=1e-12)
    assert 0.0 <= angle <= PI
    np.testing.assert_allclose(rot.axis_angle_to_matrix(axis, angle), R, rtol=0, atol=1e-9)


@given(q=scaled_quaternions)
def test_quat_axis_angle_round_trip(q):
    axis, angle = rot.quat_to_axis_angle(q)
    assert 0.0 <= angle <= PI
    assert_quats_equal_up_to_sign(rot.axis_angle_to_quat(axis, angle), normalize(q), atol=1e-9)


# ---------------------------------------------------------------------------
# Composition and rotating vectors
# ---------------------------------------------------------------------------


@given(a=unit_quaternions, b=unit_quaternions)
def test_quaternion_product_is_matrix_product(a, b):
    """quat_multiply(a, b) is 'b first, then a', exactly like R_a @ R_b."""
    np.testing.assert_allclose(
        rot.quat_to_matrix(rot.quat_multiply(a, b)), rot.quat_to_matrix(a) @ rot.quat_to_matrix(b), rtol=0, atol=1e-12
    )


@given(a=unit_quaternions, b=unit_quaternions, c=unit_quaternions)
def test_quaternion_product_is_associative(a, b, c):
    np.testing.assert_allclose(
        rot.quat_multiply(rot.quat_multiply(a, b), c), rot.quat_multiply(a, rot.quat_multiply(b, c)), rtol=0, atol=1e-12
    )


@given(q=scaled_quaternions, v=vectors(-100, 100))
def test_quat_rotate_is_the_matrix_applied_to_v(q, v):
    np.testing.assert_allclose(rot.quat_rotate(q, v), rot.quat_to_matrix(q) @ v, rtol=0, atol=1e-10)
    np.testing.assert_allclose(rot.quat_rotate(q, v), scipy_from_wxyz(q).apply(v), rtol=0, atol=1e-10)


@given(order=orders, intrinsic=intrinsic_flags, a=euler_triples, b=euler_triples)
def test_euler_matrix_composition_matches_quaternions(order, intrinsic, a, b):
    Ra = rot.euler_to_matrix(a, order, intrinsic=intrinsic)
    Rb = rot.euler_to_matrix(b, order, intrinsic=intrinsic)
    qab = rot.quat_multiply(rot.matrix_to_quat(Ra), rot.matrix_to_quat(Rb))
    np.testing.assert_allclose(rot.quat_to_matrix(qab), Ra @ Rb, rtol=0, atol=1e-12)


# ---------------------------------------------------------------------------
# Every function that returns a rotation returns a rotation
# ---------------------------------------------------------------------------


@given(angle=floats(-100, 100))
def test_elementary_rotations_are_rotations(angle):
    for f in (rot.rot_x, rot.rot_y, rot.rot_z):
        assert_rotation_matrices(f(angle), atol=1e-12)


@given(order=orders, intrinsic=intrinsic_flags, angles_in=st.tuples(angles, angles, angles))
def test_euler_to_matrix_returns_rotations(order, intrinsic, angles_in):
    R = rot.euler_to_matrix(np.array(angles_in), order, intrinsic=intrinsic)
    assert_rotation_matrices(R, atol=1e-12)
    assert rot.is_rotation_matrix(R)


@given(axis=nonzero_axes, angle=floats(-100, 100))
def test_axis_angle_outputs_are_rotations(axis, angle):
    R = rot.axis_angle_to_matrix(axis, angle)
    assert_rotation_matrices(R, atol=1e-12)
    q = rot.axis_angle_to_quat(axis, angle)
    assert_unit_quaternions(q)
    np.testing.assert_allclose(rot.quat_to_matrix(q), R, rtol=0, atol=1e-12)


@given(v=vectors(-20, 20))
def test_rotvec_to_matrix_returns_rotations(v):
    assert_rotation_matrices(rot.rotvec_to_matrix(v), atol=1e-12)


@given(q=scaled_quaternions)
def test_quaternion_outputs_are_rotations(q):
    assert_rotation_matrices(rot.quat_to_matrix(q), atol=1e-12)
    assert_unit_quaternions(rot.quat_normalize(q))
    assert_unit_quaternions(rot.matrix_to_quat(rot.quat_to_matrix(q)))


@given(a=unit_quaternions, b=unit_quaternions)
def test_product_of_unit_quaternions_is_unit(a, b):
    assert_unit_quaternions(rot.quat_multiply(a, b))


@given(M=st.tuples(*[floats(-10, 10)] * 9).map(lambda m: np.array(m).reshape(3, 3)))
def test_orthonormalize_returns_rotations(M):
    R = rot.orthonormalize(M)
    assert_rotation_matrices(R, atol=1e-10)
    assert rot.is_rotation_matrix(R)


# ---------------------------------------------------------------------------
# Interpolation
# ---------------------------------------------------------------------------


@given(R0=rotation_matrices, R1=rotation_matrices, t=times)
def test_slerp_returns_rotations_and_hits_the_endpoints(R0, R1, t):
    assert_rotation_matrices(rot.slerp(R0, R1, t), atol=1e-12)
    np.testing.assert_allclose(rot.slerp(R0, R1, 0.0), R0, rtol=0, atol=1e-12)
    np.testing.assert_allclose(rot.slerp(R0, R1, 1.0), R1, rtol=0, atol=1e-9)


@given(R0=rotation_matrices, R1=rotation_matrices, n=st.integers(2, 12))
def test_slerp_has_constant_angular_speed(R0, R1, n):
    """Equal time steps turn by equal angles: total angle / n each."""
    path = rot.slerp(R0, R1, np.linspace(0.0, 1.0, n + 1))
    np.testing.assert_allclose(step_angles(path), relative_angle(R0, R1) / n, rtol=0, atol=1e-9)


@given(R0=rotation_matrices, R1=rotation_matrices, s=times, t=times)
def test_slerp_is_a_geodesic(R0, R1, s, t):
    """The angle between slerp(s) and slerp(t) is |s - t| times the whole angle."""
    angle = relative_angle(rot.slerp(R0, R1, s), rot.slerp(R0, R1, t))
    np.testing.assert_allclose(angle, abs(s - t) * relative_angle(R0, R1), rtol=0, atol=1e-9)


@given(q0=scaled_quaternions, q1=scaled_quaternions, n=st.integers(2, 12))
def test_quat_slerp_has_constant_angular_speed(q0, q1, n):
    path = rot.quat_slerp(q0, q1, np.linspace(0.0, 1.0, n + 1))
    assert_unit_quaternions(path)
    matrices = scipy_from_wxyz(path).as_matrix()
    total = relative_angle(scipy_from_wxyz(q0).as_matrix(), scipy_from_wxyz(q1).as_matrix())
    np.testing.assert_allclose(step_angles(matrices), total / n, rtol=0, atol=1e-9)
    assert_quats_equal_up_to_sign(path[0], normalize(q0), atol=1e-12)
    assert_quats_equal_up_to_sign(path[-1], normalize(q1), atol=1e-12)


@given(q0=scaled_quaternions, q1=scaled_quaternions, t=times)
def test_quat_slerp_agrees_with_matrix_slerp(q0, q1, t):
    """Shortest-arc quaternion slerp and matrix slerp are the same curve (unless q0, q1 are half a turn apart)."""
    R0, R1 = rot.quat_to_matrix(q0), rot.quat_to_matrix(q1)
    if relative_angle(R0, R1) > PI - 1e-3:
        return  # at a half-turn the two may legitimately turn opposite ways
    np.testing.assert_allclose(rot.quat_to_matrix(rot.quat_slerp(q0, q1, t)), rot.slerp(R0, R1, t), rtol=0, atol=1e-9)


@given(q0=unit_quaternions, q1=unit_quaternions, t=times)
def test_nlerp_returns_unit_quaternions(q0, q1, t):
    assert_unit_quaternions(rot.nlerp(q0, q1, t))


@given(R0=rotation_matrices, R1=rotation_matrices, R2=rotation_matrices)
def test_geodesic_angle_is_a_metric(R0, R1, R2):
    d01, d12, d02 = rot.geodesic_angle(R0, R1), rot.geodesic_angle(R1, R2), rot.geodesic_angle(R0, R2)
    assert 0.0 <= d01 <= PI
    np.testing.assert_allclose(d01, rot.geodesic_angle(R1, R0), rtol=0, atol=1e-9)
    assert d02 <= d01 + d12 + 1e-7
