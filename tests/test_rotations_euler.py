"""Elementary rotations and the 24 Euler-angle conventions, checked against scipy.

scipy's ``Rotation.from_euler("ZYX", ...)`` (upper case) is intrinsic and
``from_euler("zyx", ...)`` (lower case) is extrinsic. The module never uses
letter case for this: it has the ``intrinsic=`` keyword instead.
"""

import warnings

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rotation_helpers import (
    ALL_ORDERS,
    CONVENTION_IDS,
    CONVENTIONS,
    PI,
    TAIT_BRYAN_ORDERS,
    assert_angles_close,
    assert_euler_angles_in_range,
    assert_rotation_matrices,
    elementary,
    first_applied_index,
    gimbal_lock_middle_angles,
    half_turn,
    is_tait_bryan,
    normalize,
    random_rotations,
    reference_euler_matrix,
    scipy_sequence,
)
from viewer import rotations as rot

ELEMENTARY = {"X": rot.rot_x, "Y": rot.rot_y, "Z": rot.rot_z}


def scipy_euler_matrix(angles, order, intrinsic):
    return Rotation.from_euler(scipy_sequence(order, intrinsic), angles).as_matrix()


def scipy_as_euler(R, order, intrinsic):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy warns near gimbal lock
        return Rotation.from_matrix(R).as_euler(scipy_sequence(order, intrinsic))


# ---------------------------------------------------------------------------
# rot_x, rot_y, rot_z
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("axis", ["X", "Y", "Z"])
def test_elementary_rotation_is_the_textbook_matrix(axis):
    angles = np.array([-PI, -2.0, -PI / 2, 0.0, 0.3, PI / 2, PI, 5.0])
    for angle in angles:
        np.testing.assert_allclose(ELEMENTARY[axis](angle), elementary(axis, angle), rtol=0, atol=1e-15)


@pytest.mark.parametrize("axis", ["X", "Y", "Z"])
def test_elementary_rotation_matches_scipy(axis):
    angles = np.random.default_rng(1).uniform(-2 * PI, 2 * PI, size=1000)
    expected = Rotation.from_euler(axis.lower(), angles[:, None]).as_matrix()
    np.testing.assert_allclose(ELEMENTARY[axis](angles), expected, rtol=0, atol=1e-12)


def test_quarter_turns_are_right_handed():
    """Right-hand rule: a quarter turn about x takes y to z, about y takes z to x, about z takes x to y."""
    x, y, z = np.eye(3)
    np.testing.assert_allclose(rot.rot_x(PI / 2) @ y, z, rtol=0, atol=1e-15)
    np.testing.assert_allclose(rot.rot_y(PI / 2) @ z, x, rtol=0, atol=1e-15)
    np.testing.assert_allclose(rot.rot_z(PI / 2) @ x, y, rtol=0, atol=1e-15)


@pytest.mark.parametrize("axis", ["X", "Y", "Z"])
def test_elementary_rotation_of_an_angle_array(axis):
    angles = np.linspace(-3, 3, 10).reshape(2, 5)
    matrices = ELEMENTARY[axis](angles)
    assert matrices.shape == (2, 5, 3, 3)
    assert matrices.dtype == np.float64
    for index in np.ndindex(2, 5):
        np.testing.assert_allclose(matrices[index], ELEMENTARY[axis](angles[index]), rtol=0, atol=1e-15)


# ---------------------------------------------------------------------------
# EULER_ORDERS
# ---------------------------------------------------------------------------


def test_euler_orders_lists_the_twelve_valid_orders():
    assert isinstance(rot.EULER_ORDERS, tuple)
    assert len(rot.EULER_ORDERS) == 12
    assert set(rot.EULER_ORDERS) == set(ALL_ORDERS)


# ---------------------------------------------------------------------------
# euler_to_matrix
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_euler_to_matrix_matches_scipy(order, intrinsic):
    angles = np.random.default_rng(2).uniform(-2 * PI, 2 * PI, size=(1000, 3))
    actual = rot.euler_to_matrix(angles, order, intrinsic=intrinsic)
    np.testing.assert_allclose(actual, scipy_euler_matrix(angles, order, intrinsic), rtol=0, atol=1e-12)


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_euler_to_matrix_is_the_product_of_elementary_rotations(order, intrinsic):
    """intrinsic: R = R_o1(a) R_o2(b) R_o3(c); extrinsic: R = R_o3(c) R_o2(b) R_o1(a)."""
    angles = np.random.default_rng(3).uniform(-PI, PI, size=(200, 3))
    first = ELEMENTARY[order[0]](angles[:, 0])
    second = ELEMENTARY[order[1]](angles[:, 1])
    third = ELEMENTARY[order[2]](angles[:, 2])
    expected = first @ second @ third if intrinsic else third @ second @ first
    np.testing.assert_allclose(rot.euler_to_matrix(angles, order, intrinsic=intrinsic), expected, rtol=0, atol=1e-12)


@pytest.mark.parametrize("order", ALL_ORDERS)
def test_extrinsic_is_intrinsic_with_the_order_reversed(order):
    angles = np.random.default_rng(4).uniform(-PI, PI, size=(100, 3))
    extrinsic = rot.euler_to_matrix(angles, order, intrinsic=False)
    intrinsic_reversed = rot.euler_to_matrix(angles[:, ::-1], order[::-1], intrinsic=True)
    np.testing.assert_allclose(extrinsic, intrinsic_reversed, rtol=0, atol=1e-12)


def test_default_convention_is_intrinsic_zyx():
    angles = np.array([0.4, -0.3, 1.2])
    expected = elementary("Z", 0.4) @ elementary("Y", -0.3) @ elementary("X", 1.2)
    np.testing.assert_allclose(rot.euler_to_matrix(angles), expected, rtol=0, atol=1e-14)
    np.testing.assert_allclose(rot.euler_to_matrix(angles, "ZYX", intrinsic=True), expected, rtol=0, atol=1e-14)


def test_lecture_zxz_definition():
    """Lecture: ZXZ Euler angles (phi, theta, psi) mean R = Rz(phi) Rx(theta) Rz(psi)."""
    phi, theta, psi = 0.4, 1.1, -0.7
    expected = rot.rot_z(phi) @ rot.rot_x(theta) @ rot.rot_z(psi)
    np.testing.assert_allclose(rot.euler_to_matrix([phi, theta, psi], "ZXZ"), expected, rtol=0, atol=1e-14)
    np.testing.assert_allclose(
        expected, elementary("Z", phi) @ elementary("X", theta) @ elementary("Z", psi), rtol=0, atol=1e-14
    )


def test_lecture_yaw_pitch_roll_definition():
    """Lecture: yaw-pitch-roll is intrinsic ZYX, R = Rz(yaw) Ry(pitch) Rx(roll)."""
    yaw, pitch, roll = 2.0, -0.6, 0.25
    expected = rot.rot_z(yaw) @ rot.rot_y(pitch) @ rot.rot_x(roll)
    np.testing.assert_allclose(rot.euler_to_matrix([yaw, pitch, roll], "ZYX"), expected, rtol=0, atol=1e-14)
    np.testing.assert_allclose(
        expected, elementary("Z", yaw) @ elementary("Y", pitch) @ elementary("X", roll), rtol=0, atol=1e-14
    )


def test_lecture_practice_angles_zyx_30_30_0():
    """Practice problem: ZYX with z = 30 deg, y = 30 deg, x = 0 gives Rz(30) Ry(30)."""
    angles = np.deg2rad([30.0, 30.0, 0.0])
    R = rot.euler_to_matrix(angles, "ZYX")
    c, s = np.sqrt(3) / 2, 0.5  # cos 30, sin 30
    by_hand = np.array(
        [
            [c * c, -s, c * s],
            [s * c, c, s * s],
            [-s, 0.0, c],
        ]
    )
    np.testing.assert_allclose(R, rot.rot_z(np.deg2rad(30)) @ rot.rot_y(np.deg2rad(30)), rtol=0, atol=1e-15)
    np.testing.assert_allclose(R, by_hand, rtol=0, atol=1e-15)


# ---------------------------------------------------------------------------
# matrix_to_euler away from gimbal lock
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_matrix_to_euler_matches_scipy_on_random_rotations(order, intrinsic):
    R = random_rotations(1000, seed=5).as_matrix()
    angles = rot.matrix_to_euler(R, order, intrinsic=intrinsic)
    assert angles.shape == (1000, 3)
    assert_euler_angles_in_range(angles, order)
    # Same matrix back (scipy rebuilds it, so euler_to_matrix is not involved) ...
    np.testing.assert_allclose(scipy_euler_matrix(angles, order, intrinsic), R, rtol=0, atol=1e-12)
    # ... and the same angles as scipy, where -pi and pi count as equal.
    assert_angles_close(angles, scipy_as_euler(R, order, intrinsic), atol=1e-9)


def hard_rotation_matrices():
    """Identities, half-turns and angles at or within 1e-12 of 0 and pi."""
    rng = np.random.default_rng(6)
    matrices = [
        np.eye(3),
        np.diag([1.0, -1.0, -1.0]),  # half-turn about x
        np.diag([-1.0, 1.0, -1.0]),  # about y
        np.diag([-1.0, -1.0, 1.0]),  # about z
        rot.rot_x(PI),
        rot.rot_y(PI),
        rot.rot_z(PI),
        *half_turn(rng.normal(size=(5, 3))),
        *Rotation.from_rotvec(PI * normalize(rng.normal(size=(5, 3)))).as_matrix(),  # pi up to rounding
    ]
    for delta in (0.0, 1e-12, -1e-12):
        for axis in ("X", "Y", "Z"):
            matrices.append(elementary(axis, PI - delta))
            matrices.append(elementary(axis, delta))
    return np.array(matrices)


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_matrix_to_euler_on_hard_matrices(order, intrinsic):
    """Several of these are at or next to gimbal lock, so only the matrix is compared (to 1e-9)."""
    R = hard_rotation_matrices()
    angles = rot.matrix_to_euler(R, order, intrinsic=intrinsic)
    assert np.all(np.isfinite(angles))
    assert_euler_angles_in_range(angles, order)
    np.testing.assert_allclose(scipy_euler_matrix(angles, order, intrinsic), R, rtol=0, atol=1e-9)


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_euler_angles_at_and_next_to_pi_and_zero_round_trip(order, intrinsic):
    """Outer angles exactly +-pi, 0, and within 1e-12 of them, middle angle well away from gimbal lock."""
    middle = 0.4 if is_tait_bryan(order) else 1.2
    near = [PI, -PI, PI - 1e-12, -PI + 1e-12, 0.0, 1e-12, -1e-12]
    angles = np.array([[a, middle, c] for a in near for c in near])
    R = scipy_euler_matrix(angles, order, intrinsic)
    result = rot.matrix_to_euler(R, order, intrinsic=intrinsic)
    assert_euler_angles_in_range(result, order)
    assert_angles_close(result, angles, atol=1e-9)
    np.testing.assert_allclose(scipy_euler_matrix(result, order, intrinsic), R, rtol=0, atol=1e-12)


@pytest.mark.parametrize(
    "R, expected",
    [
        (np.diag([-1.0, -1.0, 1.0]), [PI, 0.0, 0.0]),  # Rz(pi)
        (np.diag([1.0, -1.0, -1.0]), [0.0, 0.0, PI]),  # Rx(pi)
        (np.diag([-1.0, 1.0, -1.0]), [PI, 0.0, PI]),  # Ry(pi) = Rz(pi) Rx(pi): the pitch must stay in [-pi/2, pi/2]
    ],
)
def test_half_turns_in_yaw_pitch_roll_use_plus_pi(R, expected):
    """The outer angles live in (-pi, pi]: a half-turn is +pi, never -pi."""
    np.testing.assert_allclose(rot.matrix_to_euler(R, "ZYX"), expected, rtol=0, atol=1e-12)


# ---------------------------------------------------------------------------
# matrix_to_euler at and near gimbal lock
# ---------------------------------------------------------------------------


def lock_cases():
    for order, intrinsic in CONVENTIONS:
        for middle in gimbal_lock_middle_angles(order):
            name = f"{order}-{'intrinsic' if intrinsic else 'extrinsic'}-middle={middle:+.4f}"
            yield pytest.param(order, intrinsic, middle, id=name)


def check_locked_result(angles, R, order, intrinsic, middle):
    """At lock: middle angle at the lock value, first-applied angle exactly 0, R reproduced to 1e-12."""
    assert_euler_angles_in_range(angles, order)
    np.testing.assert_allclose(angles[:, 1], middle, rtol=0, atol=1e-12)
    zeroed = first_applied_index(intrinsic)
    np.testing.assert_array_equal(
        angles[:, zeroed], 0.0, err_msg=f"at gimbal lock angle {zeroed} (the factor applied first) must be exactly 0"
    )
    np.testing.assert_allclose(scipy_euler_matrix(angles, order, intrinsic), R, rtol=0, atol=1e-12)


@pytest.mark.parametrize("order, intrinsic, middle", list(lock_cases()))
def test_gimbal_lock_exact_matrix(order, intrinsic, middle):
    """Matrices built with exact cos/sin of the middle angle (0 and +-1), i.e. exactly locked."""
    outer = np.random.default_rng(7).uniform(-PI, PI, size=(20, 3))
    exact_cos_sin = (round(np.cos(middle)), round(np.sin(middle)))
    R = reference_euler_matrix(outer, order, intrinsic, middle_cos_sin=exact_cos_sin)
    angles = rot.matrix_to_euler(R, order, intrinsic=intrinsic)
    check_locked_result(angles, R, order, intrinsic, middle)


@pytest.mark.parametrize("order, intrinsic, middle", list(lock_cases()))
def test_gimbal_lock_from_float_angles(order, intrinsic, middle):
    """Matrices built by scipy from a middle angle of float pi/2, -pi/2, 0 or pi (cos(pi/2) is 6e-17, not 0)."""
    angles_in = np.random.default_rng(8).uniform(-PI, PI, size=(20, 3))
    angles_in[:, 1] = middle
    R = scipy_euler_matrix(angles_in, order, intrinsic)
    angles = rot.matrix_to_euler(R, order, intrinsic=intrinsic)
    check_locked_result(angles, R, order, intrinsic, middle)


@pytest.mark.parametrize("order, intrinsic, middle", list(lock_cases()))
def test_near_gimbal_lock_still_reproduces_the_matrix(order, intrinsic, middle):
    """Within 1e-12 of lock the split between the outer angles is arbitrary, but R must come back to 1e-9."""
    rng = np.random.default_rng(9)
    offsets = np.array([1e-12, -1e-12, 1e-13, -1e-13, 1e-14, -1e-14, 3e-16, 0.0])
    angles_in = rng.uniform(-PI, PI, size=(len(offsets) * 5, 3))
    angles_in[:, 1] = middle + np.repeat(offsets, 5)
    R = scipy_euler_matrix(angles_in, order, intrinsic)
    angles = rot.matrix_to_euler(R, order, intrinsic=intrinsic)
    assert np.all(np.isfinite(angles))
    assert_euler_angles_in_range(angles, order)
    np.testing.assert_allclose(scipy_euler_matrix(angles, order, intrinsic), R, rtol=0, atol=1e-9)


@pytest.mark.parametrize("order, intrinsic, middle", list(lock_cases()))
def test_locked_angles_are_reported_as_locked(order, intrinsic, middle):
    angles_in = np.array([[0.3, middle, -1.1]])
    R = scipy_euler_matrix(angles_in, order, intrinsic)
    angles = rot.matrix_to_euler(R, order, intrinsic=intrinsic)
    assert np.all(rot.is_gimbal_locked(angles, order))
    assert np.all(rot.is_gimbal_locked(angles_in, order))


# ---------------------------------------------------------------------------
# is_gimbal_locked
# ---------------------------------------------------------------------------


def test_is_gimbal_locked_tait_bryan():
    angles = np.array(
        [
            [0.0, PI / 2, 0.0],  # locked
            [0.3, -PI / 2, 1.0],  # locked
            [0.0, PI / 2 - 1e-7, 0.0],  # |cos| = 1e-7 <= 1e-6: locked
            [0.0, PI / 2 - 1e-5, 0.0],  # |cos| = 1e-5: not locked
            [0.0, 0.0, 0.0],
            [2.0, 1.0, -2.0],
        ]
    )
    np.testing.assert_array_equal(rot.is_gimbal_locked(angles, "ZYX"), [True, True, True, False, False, False])


def test_is_gimbal_locked_proper_euler():
    angles = np.array(
        [
            [0.5, 0.0, 0.2],  # locked
            [0.0, PI, 0.0],  # locked
            [0.0, 1e-7, 0.0],  # |sin| = 1e-7: locked
            [0.0, PI - 1e-5, 0.0],  # |sin| = 1e-5: not locked
            [0.0, PI / 2, 0.0],
        ]
    )
    np.testing.assert_array_equal(rot.is_gimbal_locked(angles, "ZXZ"), [True, True, True, False, False])


def test_is_gimbal_locked_atol():
    angles = np.array([0.0, PI / 2 - 1e-3, 0.0])
    assert rot.is_gimbal_locked(angles, "ZYX", atol=1e-2)
    assert not rot.is_gimbal_locked(angles, "ZYX", atol=1e-4)


@pytest.mark.parametrize("order", ALL_ORDERS)
def test_is_gimbal_locked_is_the_documented_formula(order):
    angles = np.random.default_rng(10).uniform(-PI, PI, size=(500, 3))
    middle = angles[:, 1]
    atol = 0.1  # large, so both answers occur
    expected = np.abs(np.cos(middle)) <= atol if order in TAIT_BRYAN_ORDERS else np.abs(np.sin(middle)) <= atol
    assert expected.any() and not expected.all()
    result = rot.is_gimbal_locked(angles, order, atol=atol)
    assert result.dtype == np.bool_
    assert result.shape == (500,)
    np.testing.assert_array_equal(result, expected)


@pytest.mark.parametrize("order", ALL_ORDERS)
def test_every_order_locks_at_both_singular_middle_angles(order):
    angles = np.array([[0.3, middle, -1.1] for middle in gimbal_lock_middle_angles(order)])
    np.testing.assert_array_equal(rot.is_gimbal_locked(angles, order), [True, True])
    free = 0.7
    assert not rot.is_gimbal_locked(np.array([0.3, free, -1.1]), order)


def test_euler_to_matrix_outputs_are_rotations():
    angles = np.random.default_rng(11).uniform(-10, 10, size=(300, 3))
    for order, intrinsic in CONVENTIONS:
        assert_rotation_matrices(rot.euler_to_matrix(angles, order, intrinsic=intrinsic), atol=1e-12)
