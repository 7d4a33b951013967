"""viewer.sync.OrientationSync: the model behind the side panels (no imgui, no GL).

Every edit of one panel must leave all the panels describing the one
orientation in the state.  The oracles are independent of viewer.rotations
where that is cheap: scipy.spatial.transform.Rotation for Euler angles,
rotation vectors and quaternions, and textbook matrices written out in numpy
(Rodrigues, the quaternion matrix, Rx/Ry/Rz).  euler_to_matrix is used as a
second check of the Euler readout, as the issue asks.

Euler continuity bound (used by the random-path test).  Write the Euler
triple (a, b, c) with middle angle b, and let g(b) = |cos b| for Tait-Bryan
orders (three different axes) and g(b) = |sin b| for proper Euler orders
(first axis = last axis); g = 0 is gimbal lock.  For intrinsic
R = R_i(a) R_j(b) R_k(c) with body angular velocity w, rotating w by R_k(c)
gives a vector w' (|w'| = |w|) with, Tait-Bryan:
    w'_i = a' cos b,   w'_j = b',   w'_k = c' +- a' sin b
so |a'| = |w'_i| / g,  |b'| <= |w|,  |c'| = |w'_k -+ w'_i tan b| <= |w| sqrt(1 + tan^2 b) = |w| / g;
proper Euler (k = i, m the third axis):
    w'_m = +- a' sin b,  w'_j = b',  w'_i = c' + a' cos b
so again |a'|, |c'| <= |w| / g and |b'| <= |w|.  Extrinsic R = R_k(c) R_j(b) R_i(a)
is intrinsic in the reversed order with the same middle angle: same bound.
A step of geodesic angle delta (radians) along the one-parameter path has
|w| = delta per unit time, and b moves by at most delta on the way, so
g >= g(b0) - delta (g is 1-Lipschitz).  Hence the continuous Euler solution
changes per step by at most
    max_n |Delta angle_n| <= delta / (g(b0) - delta)      (when g(b0) > delta).
We check it where g(b0) >= 3 delta: there the bound is <= 0.5 rad = 28.6 deg
per angle, while the other Euler branch (a + 180, 180 - b or -b, c + 180) and
every 360-degree jump are more than 150 degrees away in the outer angles, so
a readout that fits the bound *is* the continuous one.
"""

import math

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from rotation_helpers import ALL_ORDERS, CONVENTION_IDS, CONVENTIONS, elementary
from viewer import representations as rep
from viewer import rotations as rot
from viewer.state import ViewerState
from viewer.sync import PANELS, OrientationSync

ORDERS = ALL_ORDERS

ATOL = 1e-9


# ---------------------------------------------------------------------------
# Independent oracles (no viewer.rotations)
# ---------------------------------------------------------------------------


def rx(deg):
    return elementary("X", math.radians(deg))


def ry(deg):
    return elementary("Y", math.radians(deg))


def rz(deg):
    return elementary("Z", math.radians(deg))


ELEMENTARY = {"X": rx, "Y": ry, "Z": rz}
AXIS_ROT = (rx, ry, rz)


def euler_matrix(angles_deg, order, intrinsic):
    """scipy: upper case = intrinsic (R1 R2 R3), lower case = extrinsic (R3 R2 R1)."""
    seq = order if intrinsic else order.lower()
    return Rotation.from_euler(seq, np.asarray(angles_deg, dtype=float), degrees=True).as_matrix()


def euler_of(R, order, intrinsic):
    seq = order if intrinsic else order.lower()
    return Rotation.from_matrix(R).as_euler(seq, degrees=True)


def rodrigues(axis, angle_deg):
    u = np.asarray(axis, dtype=float)
    u = u / np.linalg.norm(u)
    K = np.array([[0.0, -u[2], u[1]], [u[2], 0.0, -u[0]], [-u[1], u[0], 0.0]])
    t = math.radians(angle_deg)
    return np.eye(3) + math.sin(t) * K + (1.0 - math.cos(t)) * K @ K


def quat_matrix(q):
    """The textbook matrix of the quaternion (w, x, y, z), normalised first."""
    w, x, y, z = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def wxyz_of(R):
    x, y, z, w = Rotation.from_matrix(R).as_quat()
    return np.array([w, x, y, z])


def rotvec_matrix(rotvec_deg):
    return Rotation.from_rotvec(np.radians(np.asarray(rotvec_deg, dtype=float))).as_matrix()


def geodesic_deg(A, B):
    return float(np.degrees(Rotation.from_matrix(A.T @ B).magnitude()))


def lock_distance(middle_deg, order):
    """g(b): |cos b| (Tait-Bryan) or |sin b| (proper Euler); 0 at gimbal lock."""
    b = math.radians(middle_deg)
    return abs(math.cos(b)) if order[0] != order[2] else abs(math.sin(b))


def close(a, b, atol=ATOL):
    """Element-wise |a - b| <= atol (np.allclose is 10x slower, and this runs thousands of times)."""
    return bool(np.max(np.abs(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))) <= atol)


# ---------------------------------------------------------------------------
# The invariant: every panel (and the readout behind it) is the state's rotation
# ---------------------------------------------------------------------------


def assert_consistent(sync, atol=ATOL):
    R = sync.state.orientation
    assert R.shape == (3, 3) and R.dtype == np.float64
    assert close(R @ R.T, np.eye(3), 1e-9) and abs(np.linalg.det(R) - 1.0) < 1e-9, "state is no rotation"
    ro = sync.readout
    order, intrinsic = sync.state.euler.order, sync.state.euler.intrinsic
    assert (ro.order, ro.intrinsic) == (order, intrinsic)
    assert close(ro.matrix, R, 1e-12)

    for name, euler in (("readout", ro.euler_deg), ("panel", sync.euler_deg)):
        assert np.shape(euler) == (3,) and np.all(np.isfinite(euler))
        got = rot.euler_to_matrix(np.radians(euler), order, intrinsic=intrinsic)
        assert close(got, R, atol), f"{name} Euler {euler} ({order}, intrinsic={intrinsic}) is not the state"
        assert close(euler_matrix(euler, order, intrinsic), R, atol), f"{name} Euler vs scipy"

    for name, (axis, angle) in (("readout", (ro.axis, ro.angle_deg)), ("panel", sync.axis_angle)):
        assert abs(np.linalg.norm(axis) - 1.0) < 1e-12, f"{name} axis {axis} is not unit"
        assert close(rodrigues(axis, angle), R, atol), f"{name} axis-angle {axis}, {angle} is not the state"
    assert 0.0 <= ro.angle_deg < 360.0

    for name, v in (("readout", ro.rotvec_deg), ("panel", sync.rotvec_deg)):
        assert close(rotvec_matrix(v), R, atol), f"{name} rotation vector {v} is not the state"
    assert np.linalg.norm(ro.rotvec_deg) <= 180.0 + 1e-9

    for name, q in (("readout", ro.quat), ("panel", sync.quat)):
        assert abs(np.linalg.norm(q) - 1.0) < 1e-12, f"{name} quaternion {q} is not unit"
        assert close(quat_matrix(q), R, atol), f"{name} quaternion {q} is not the state"
        assert close(rot.quat_to_matrix(q), R, atol)

    assert close(sync.matrix_draft, R, 1e-12), "the matrix panel does not show the state"
    assert sync.matrix_problems == []
    assert not sync.readout.gimbal_locked or lock_distance(ro.euler_deg[1], order) < 1e-5


def make_sync(order="ZYX", intrinsic=True, R=None, unwrapped=False):
    state = ViewerState()
    state.euler.order, state.euler.intrinsic, state.euler.unwrapped = order, intrinsic, unwrapped
    state.euler.angles_deg = None
    if R is not None:
        state.orientation = np.array(R, dtype=float)
    return OrientationSync(state)


def shown(sync):
    """A snapshot of what every panel shows (copies)."""
    axis, angle = sync.axis_angle
    return {
        "orientation": sync.state.orientation.tobytes(),
        "euler": np.array(sync.euler_deg, dtype=float),
        "axis": np.array(axis, dtype=float),
        "angle": float(angle),
        "rotvec": np.array(sync.rotvec_deg, dtype=float),
        "quat": np.array(sync.quat, dtype=float),
        "draft": sync.matrix_draft.copy(),
        "readout": sync.readout,
    }


# ---------------------------------------------------------------------------
# Hypothesis strategies
# ---------------------------------------------------------------------------

conventions = st.sampled_from(CONVENTIONS)
angle = st.floats(-720.0, 720.0, allow_nan=False)
triples = st.tuples(angle, angle, angle)
vectors = st.tuples(*[st.floats(-10.0, 10.0, allow_nan=False)] * 3).filter(lambda v: np.linalg.norm(v) > 1e-3)
quaternions = st.tuples(*[st.floats(-2.0, 2.0, allow_nan=False)] * 4).filter(lambda q: np.linalg.norm(q) > 1e-3)


@st.composite
def rotations(draw):
    return quat_matrix(draw(quaternions))


# ---------------------------------------------------------------------------
# Start-up
# ---------------------------------------------------------------------------


def test_a_new_sync_shows_the_lecture_orientation_everywhere():
    sync = OrientationSync(ViewerState())
    assert close(sync.euler_deg, [30.0, 30.0, 0.0], 1e-12)
    assert close(sync.state.orientation, rz(30) @ ry(30), 1e-12)
    assert all(v == "" for v in sync.errors.values()) and all(v == "" for v in sync.notes.values())
    assert_consistent(sync)


# ---------------------------------------------------------------------------
# Setting any representation updates all the others
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_set_euler_in_every_convention_updates_everything(order, intrinsic):
    for typed in ([47.0, -23.0 if order[0] != order[2] else 23.0, 131.0], [47.0, -123.0, 211.0]):
        sync = make_sync(order, intrinsic)
        assert sync.set_euler(typed) is True
        assert close(sync.state.orientation, euler_matrix(typed, order, intrinsic), 1e-12)
        if rep.is_canonical(typed, order):
            assert np.array_equal(sync.euler_deg, typed), "the Euler panel must keep a canonical triple as typed"
            assert sync.notes["euler"] == ""
        else:  # shown in the canonical ranges, as a textbook prints it, and the note says so
            assert close(sync.euler_deg, euler_of(sync.state.orientation, order, intrinsic), 1e-9)
            assert "canonical" in sync.notes["euler"] and "211.0" in sync.notes["euler"], sync.notes["euler"]
        assert np.array_equal(sync.euler_continuous_deg, typed), "motions compute with the angles as given"
        assert_consistent(sync)
    unwrapped = make_sync(order, intrinsic, unwrapped=True)
    assert unwrapped.set_euler([47.0, -123.0, 211.0])
    assert np.array_equal(unwrapped.euler_deg, [47.0, -123.0, 211.0]), "unwrapped: the panel keeps what was typed"


@given(conventions, triples)
def test_set_euler_updates_everything(convention, typed):
    order, intrinsic = convention
    for unwrapped in (False, True):
        sync = make_sync(order, intrinsic, unwrapped=unwrapped)
        assert sync.set_euler(list(typed))
        assert close(sync.state.orientation, euler_matrix(typed, order, intrinsic), 1e-12)
        if unwrapped or rep.is_canonical(typed, order):
            assert np.array_equal(sync.euler_deg, np.array(typed))
        else:
            assert rep.is_canonical(sync.euler_deg, order, atol=1e-9), sync.euler_deg
        assert_consistent(sync)


@given(vectors, angle)
def test_set_axis_angle_updates_everything(axis, typed_angle):
    sync = make_sync()
    assert sync.set_axis_angle(list(axis), typed_angle)
    assert close(sync.state.orientation, rodrigues(axis, typed_angle), 1e-12)
    shown_axis, shown_angle = sync.axis_angle
    assert close(shown_axis, np.array(axis) / np.linalg.norm(axis), 1e-15)
    assert shown_angle == typed_angle
    assert_consistent(sync)


@given(st.tuples(*[st.floats(-500.0, 500.0, allow_nan=False)] * 3))
def test_set_rotvec_updates_everything(typed):
    sync = make_sync()
    assert sync.set_rotvec(list(typed))
    assert close(sync.state.orientation, rotvec_matrix(typed), 1e-12)
    assert np.array_equal(sync.rotvec_deg, np.array(typed))
    assert_consistent(sync)


@given(quaternions)
def test_set_quaternion_updates_everything(typed):
    sync = make_sync()
    assert sync.set_quaternion(list(typed))
    assert close(sync.state.orientation, quat_matrix(typed), 1e-12)
    # the panel keeps the typed quaternion (normalised, sign and all)
    assert close(sync.quat, np.array(typed) / np.linalg.norm(typed), 1e-15)
    assert_consistent(sync)


@given(rotations())
def test_edit_matrix_with_a_rotation_updates_everything(R):
    sync = make_sync()
    assert sync.edit_matrix(R) is True
    assert np.array_equal(sync.state.orientation, R)
    assert np.array_equal(sync.matrix_draft, R)
    assert sync.errors["matrix"] == ""
    assert_consistent(sync)


@given(
    conventions,
    rotations(),
    st.integers(0, 2),
    st.floats(-400.0, 400.0, allow_nan=False),
    st.sampled_from(["global", "local"]),
)
def test_step_updates_everything(convention, R, axis_index, deg, frame):
    sync = make_sync(*convention, R=R)
    sync.step(axis_index, deg, frame)
    assert_consistent(sync)


def test_edits_also_work_from_a_quaternion_of_the_other_sign():
    sync = make_sync()
    q = wxyz_of(rz(30) @ rx(40))
    assert sync.set_quaternion(-2.0 * q)
    assert close(sync.quat, -q, 1e-15)
    assert "renormalised" in sync.notes["quaternion"]
    assert close(sync.state.orientation, rz(30) @ rx(40), 1e-12)
    assert_consistent(sync)


# ---------------------------------------------------------------------------
# The edited panel keeps what was typed
# ---------------------------------------------------------------------------


def test_axis_angle_of_200_degrees_stays_200_about_the_typed_axis():
    sync = make_sync()
    assert sync.set_axis_angle([0.0, 0.0, -2.0], 200.0)
    axis, angle = sync.axis_angle
    assert np.array_equal(axis, [0.0, 0.0, -1.0]) and angle == 200.0
    assert "normalised" in sync.notes["axis_angle"]
    assert close(sync.state.orientation, rz(-200.0), 1e-12)
    # the other panels are re-derived: the rotation vector is 160 deg about +z
    assert close(sync.rotvec_deg, [0.0, 0.0, 160.0], 1e-9)
    assert_consistent(sync)


def test_a_unit_axis_gets_no_normalisation_note():
    sync = make_sync()
    assert sync.set_axis_angle([0.0, 1.0, 0.0], 30.0)
    assert sync.notes["axis_angle"] == ""


def test_euler_triple_outside_the_canonical_range_reads_canonical_unless_unwrapped():
    typed = [200.0, 100.0, -190.0]  # yaw > 180, pitch > 90, roll < -180
    sync = make_sync("ZYX", True)
    assert sync.set_euler(typed)
    canonical = euler_of(sync.state.orientation, "ZYX", True)
    assert not close(canonical, typed, 1.0), "this test needs a non-canonical triple"
    # (200, 100, -190) is (20, 80, -10) + (180, 180 - 2*80, 180) apart: the other triple of one matrix
    assert close(sync.euler_deg, [20.0, 80.0, -10.0], 1e-9) and close(canonical, [20.0, 80.0, -10.0], 1e-9)
    assert sync.notes["euler"] == (
        "(200.0, 100.0, -190.0) reads (20.0, 80.0, -10.0) in the canonical ranges: the same orientation"
    )
    assert_consistent(sync)
    sync = make_sync("ZYX", True, unwrapped=True)
    assert sync.set_euler(typed)
    assert np.array_equal(sync.euler_deg, typed)
    assert_consistent(sync)


def test_rotation_vector_longer_than_180_stays_as_typed():
    sync = make_sync()
    assert sync.set_rotvec([0.0, 0.0, 270.0])
    assert np.array_equal(sync.rotvec_deg, [0.0, 0.0, 270.0])
    assert close(sync.state.orientation, rz(270.0), 1e-12)
    assert_consistent(sync)


def test_an_edit_clears_the_typed_values_of_the_other_panels():
    sync = make_sync()
    sync.set_axis_angle([0.0, 0.0, -1.0], 200.0)
    sync.set_euler([10.0, 20.0, 30.0])
    axis, angle = sync.axis_angle
    assert close(rodrigues(axis, angle), euler_matrix([10, 20, 30], "ZYX", True), 1e-9)
    assert_consistent(sync)


# ---------------------------------------------------------------------------
# Switching the order or the intrinsic flag: same matrix, Euler re-expressed
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("intrinsic", [True, False], ids=["intrinsic", "extrinsic"])
def test_switching_convention_keeps_the_matrix_and_re_expresses_euler(order, intrinsic):
    sync = make_sync("ZYX", True)
    sync.set_euler([37.0, -52.0, 118.0])
    before = sync.state.orientation.tobytes()
    draft = sync.matrix_draft.copy()
    sync.set_convention(order=order, intrinsic=intrinsic)
    assert sync.state.orientation.tobytes() == before, "the cubes moved"
    assert (sync.state.euler.order, sync.state.euler.intrinsic) == (order, intrinsic)
    assert np.array_equal(sync.euler_deg, sync.readout.euler_deg), "typed ZYX angles must not be shown"
    assert np.array_equal(sync.matrix_draft, draft)
    assert_consistent(sync)


@pytest.mark.parametrize("order", ORDERS)
def test_intrinsic_switch_alone_keeps_the_order_and_the_matrix(order):
    sync = make_sync(order, True, R=rz(25) @ rx(-70) @ ry(33))
    before = sync.state.orientation.tobytes()
    sync.set_convention(intrinsic=False)
    assert sync.state.euler.order == order and sync.state.euler.intrinsic is False
    assert sync.state.orientation.tobytes() == before
    assert_consistent(sync)
    sync.set_convention(intrinsic=True)
    assert sync.state.orientation.tobytes() == before
    assert_consistent(sync)


@given(
    rotations(),
    st.lists(st.tuples(st.sampled_from(ORDERS), st.sampled_from([None, True, False])), min_size=1, max_size=6),
)
def test_any_sequence_of_convention_switches_keeps_the_matrix(R, switches):
    sync = make_sync(R=R)
    before = sync.state.orientation.tobytes()
    for order, intrinsic in switches:
        sync.set_convention(order=order, intrinsic=intrinsic)
        assert sync.state.orientation.tobytes() == before
        assert sync.state.euler.order == order
        assert_consistent(sync)


def test_switching_convention_keeps_the_typed_values_of_other_panels():
    sync = make_sync()
    sync.set_axis_angle([0.0, 0.0, -1.0], 200.0)
    sync.set_convention(order="XZX", intrinsic=False)
    axis, angle = sync.axis_angle
    assert np.array_equal(axis, [0.0, 0.0, -1.0]) and angle == 200.0
    assert_consistent(sync)


def test_switching_to_a_convention_that_is_gimbal_locked_there():
    # Rz(30) Ry(90) is locked for ZYX; in XYZ it is not, and back in ZYX it is again.
    sync = make_sync("ZYX", True, R=rz(30) @ ry(90))
    before = sync.state.orientation.tobytes()
    assert sync.readout.gimbal_locked
    for order in ("XYZ", "ZYX", "ZXZ", "ZYX"):
        sync.set_convention(order=order)
        assert sync.state.orientation.tobytes() == before
        assert_consistent(sync)
    assert sync.readout.gimbal_locked


# ---------------------------------------------------------------------------
# Euler continuity: the unwrapped readout (state.euler.unwrapped), and the canonical one
# ---------------------------------------------------------------------------


def test_canonical_readout_through_the_lock_keeps_pitch_in_range_while_yaw_and_roll_race():
    """R(t) = Rz(30) Rx(eps) Ry(t) Rx(20), t = 80..100: the path passes eps = 3 deg from the ZYX lock.

    A textbook's (canonical) readout: pitch = asin(cos eps sin t) turns back at 90 - eps, never past it,
    while yaw and roll swing by about 150 deg each (unwrapped), fastest at the closest pass.
    """
    eps, dt = 3.0, 0.25
    ts = np.arange(80.0, 100.0 + dt / 2, dt)
    sync = make_sync("ZYX", True)
    shown_euler = []
    for t in ts:
        assert sync.edit_matrix(rz(30) @ rx(eps) @ ry(t) @ rx(20))
        shown_euler.append(np.array(sync.euler_deg))
        assert rep.is_canonical(sync.euler_deg, "ZYX"), sync.euler_deg
        assert close(sync.euler_deg, euler_of(sync.state.orientation, "ZYX", True), 1e-7)
        assert_consistent(sync)
    shown_euler = np.array(shown_euler)
    assert shown_euler[:, 1].max() <= 90.0 - eps + 1e-9 and shown_euler[:, 1].max() > 90.0 - eps - 0.01
    for n in (0, 2):  # yaw and roll: about 150 deg over the sweep (unwrapped to measure), fastest mid-way
        path = np.unwrap(shown_euler[:, n], period=360.0)
        assert 120.0 < abs(path[-1] - path[0]) < 210.0, path
        rate = np.abs(np.diff(path)) / dt  # deg per deg of t
        assert rate.max() > 10.0 and rate.argmax() in range(len(rate) // 2 - 2, len(rate) // 2 + 2), rate


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_canonical_readout_at_the_lock_keeps_the_typed_split(order, intrinsic):
    lock = 90.0 if order[0] != order[2] else 0.0
    sync = make_sync(order, intrinsic)
    assert sync.set_euler([40.0, lock, 25.0])
    assert np.array_equal(sync.euler_deg, [40.0, lock, 25.0])
    # a turn about the locked axis keeps the rightmost factor's angle and moves the other
    R = sync.state.orientation
    leftmost = order[0] if intrinsic else order[2]  # a turn of the leftmost factor: the other angle may change
    assert sync.edit_matrix(rot.rot_about(leftmost, np.radians(1e-3)) @ R)
    shown_now = np.array(sync.euler_deg)
    assert rep.is_canonical(shown_now, order)
    kept = 2 if intrinsic else 0
    assert close(shown_now[kept], 25.0 if intrinsic else 40.0, 1e-6), shown_now
    assert_consistent(sync, atol=1e-8)


def test_global_z_steps_across_yaw_180_are_unwrapped():
    sync = make_sync("ZYX", True, unwrapped=True)
    sync.set_euler([170.0, 20.0, 10.0])
    yaws = []
    for _ in range(8):
        sync.step(2, 5.0, "global")
        assert close(sync.euler_deg[1:], [20.0, 10.0], 1e-9), "pitch and roll must not change"
        yaws.append(sync.euler_deg[0])
        assert_consistent(sync)
    assert close(yaws, [175, 180, 185, 190, 195, 200, 205, 210], 1e-9)


def test_negative_global_z_steps_across_yaw_minus_180_are_unwrapped():
    sync = make_sync("ZYX", True, unwrapped=True)
    sync.set_euler([-170.0, -20.0, 10.0])
    yaws = []
    for _ in range(4):
        sync.step(2, -5.0, "global")
        yaws.append(sync.euler_deg[0])
    assert close(yaws, [-175, -180, -185, -190], 1e-9)


def test_yaw_stays_unwrapped_when_other_panels_turn_the_object():
    """The same yaw path, entered through each of the other panels in turn."""
    sync = make_sync("ZYX", True, unwrapped=True)
    sync.set_euler([170.0, 20.0, 10.0])
    R = sync.state.orientation.copy()
    for n in range(12):
        R = rz(5.0) @ R
        channel = n % 4
        if channel == 0:
            assert sync.set_quaternion(wxyz_of(R))
        elif channel == 1:
            v = Rotation.from_matrix(R).as_rotvec(degrees=True)
            assert sync.set_axis_angle(v, np.linalg.norm(v))
        elif channel == 2:
            assert sync.set_rotvec(Rotation.from_matrix(R).as_rotvec(degrees=True))
        else:
            assert sync.edit_matrix(R)
        assert close(sync.euler_deg, [175.0 + 5 * n, 20.0, 10.0], 1e-8), f"step {n}"
        assert_consistent(sync)


def test_pitch_through_90_by_local_y_steps_continues_past_90():
    """With roll 0 the local y axis is the pitch axis: (30, 80, 0) -> (30, 100, 0), through the lock."""
    sync = make_sync("ZYX", True, unwrapped=True)
    sync.set_euler([30.0, 80.0, 0.0])
    for n in range(1, 9):
        sync.step(1, 2.5, "local")
        assert close(sync.euler_deg, [30.0, 80.0 + 2.5 * n, 0.0], 1e-6), (n, sync.euler_deg)
        assert sync.readout.gimbal_locked == (n == 4)
        assert_consistent(sync, atol=1e-8)


def test_pitch_through_90_with_roll_continues_past_90():
    """R(t) = Rz(30) Ry(t) Rx(20), t = 80..100 by 2.5, typed into the matrix panel:
    the continuous triple is (30, t, 20); at t = 90 (exact lock) the roll 20 is kept."""
    sync = make_sync("ZYX", True, unwrapped=True)
    sync.set_euler([30.0, 80.0, 20.0])
    for n in range(1, 9):
        t = 80.0 + 2.5 * n
        assert sync.edit_matrix(rz(30) @ ry(t) @ rx(20))
        assert close(sync.euler_deg, [30.0, t, 20.0], 1e-6), (t, sync.euler_deg)
        assert_consistent(sync, atol=1e-8)


def test_path_near_but_not_through_gimbal_lock_is_continuous():
    """R(t) = Rz(30) Rx(eps) Ry(t) Rx(20), t = 80..100: the ZYX pitch is asin(cos eps sin t) <= 90 - eps.

    Away from lock the continuous Euler solution is unique: scipy's canonical
    triple (pitch always in range here) with yaw and roll unwrapped.  Near
    t = 90, yaw and roll swing by about 180 degrees while pitch turns back.
    """
    eps, dt = 3.0, 0.25
    ts = np.arange(80.0, 100.0 + dt / 2, dt)
    path = [rz(30) @ rx(eps) @ ry(t) @ rx(20) for t in ts]
    expected = np.array([euler_of(R, "ZYX", True) for R in path])
    expected[:, 0] = np.unwrap(expected[:, 0], period=360.0)
    expected[:, 2] = np.unwrap(expected[:, 2], period=360.0)
    assert close(expected[:, 1], np.degrees(np.arcsin(math.cos(math.radians(eps)) * np.sin(np.radians(ts)))), 1e-9)

    sync = make_sync("ZYX", True, unwrapped=True)
    sync.set_euler(expected[0])
    shown_euler = [np.array(sync.euler_deg)]
    for R in path[1:]:
        assert sync.edit_matrix(R)
        shown_euler.append(np.array(sync.euler_deg))
        assert_consistent(sync)
    shown_euler = np.array(shown_euler)
    assert close(shown_euler, expected, 1e-7)
    assert shown_euler[:, 1].max() <= 90.0 - eps + 1e-9, "a branch flip shows a pitch above 90 - eps"
    assert abs(shown_euler[-1, 0] - shown_euler[0, 0]) > 120.0, "the yaw went round the lock"
    for n in range(1, len(path)):
        delta = math.radians(geodesic_deg(path[n - 1], path[n]))
        g = lock_distance(shown_euler[n - 1, 1], "ZYX")
        bound = math.degrees(delta / (g - delta))
        assert np.abs(shown_euler[n] - shown_euler[n - 1]).max() <= bound * (1 + 1e-9) + 1e-9


def test_at_exact_gimbal_lock_roll_is_kept_and_yaw_absorbs_the_change():
    sync = make_sync("ZYX", True)
    sync.set_euler([10.0, 90.0, 20.0])
    sync.step(2, 5.0, "global")  # Rz(5) Rz(10) Ry(90) Rx(20) = Rz(15) Ry(90) Rx(20)
    assert close(sync.euler_deg, [15.0, 90.0, 20.0], 1e-9)
    assert sync.readout.gimbal_locked
    assert_consistent(sync)
    # At pitch 90, Ry(90) Rx(c) = Rz(-c) Ry(90): a local roll of +5 is a yaw of -5.
    sync.step(0, 5.0, "local")
    assert close(sync.euler_deg, [10.0, 90.0, 20.0], 1e-9)
    assert_consistent(sync)
    # from another panel too
    R = rz(-7.0) @ sync.state.orientation
    assert sync.set_quaternion(wxyz_of(R))
    assert close(sync.euler_deg, [3.0, 90.0, 20.0], 1e-9)
    assert_consistent(sync)


def test_at_exact_gimbal_lock_extrinsic_keeps_the_first_angle():
    # extrinsic ZYX: R = Rx(c) Ry(b) Rz(a); a (the rightmost factor) is kept, c absorbs
    sync = make_sync("ZYX", False)
    sync.set_euler([10.0, 90.0, 20.0])
    sync.step(0, 5.0, "global")  # Rx(5) Rx(20) Ry(90) Rz(10)
    assert close(sync.euler_deg, [10.0, 90.0, 25.0], 1e-9)
    assert sync.readout.gimbal_locked
    assert_consistent(sync)


@pytest.mark.parametrize("intrinsic, expected", [(True, [15.0, 0.0, 20.0]), (False, [10.0, 0.0, 25.0])])
def test_at_exact_gimbal_lock_of_a_proper_euler_order(intrinsic, expected):
    sync = make_sync("ZXZ", intrinsic)
    sync.set_euler([10.0, 0.0, 20.0])  # = Rz(30)
    sync.step(2, 5.0, "global")
    assert close(sync.euler_deg, expected, 1e-9)
    assert sync.readout.gimbal_locked
    assert_consistent(sync)


@pytest.mark.parametrize("off_deg", [1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 0.0])
@pytest.mark.parametrize("intrinsic", [True, False], ids=["intrinsic", "extrinsic"])
def test_euler_readout_next_to_gimbal_lock_composes_to_the_matrix(off_deg, intrinsic):
    """Pitch 90 - off: however close to the lock, the shown angles must give the matrix."""
    sync = make_sync("ZYX", intrinsic)
    R = euler_matrix([30.0, 90.0 - off_deg, 20.0], "ZYX", intrinsic)
    sync.set_matrix(R)  # the previous angles (30, 30, 0) are not a lock triple
    got = rot.euler_to_matrix(np.radians(sync.euler_deg), "ZYX", intrinsic=intrinsic)
    assert close(got, R, 1e-9), f"shown {sync.euler_deg} is {geodesic_deg(got, R):.3g} deg off"


MOVES = st.tuples(
    st.sampled_from(["step", "quaternion", "axis_angle", "rotvec", "matrix"]),
    st.tuples(*[st.floats(-1.0, 1.0, allow_nan=False)] * 3).filter(lambda v: np.linalg.norm(v) > 0.1),
    st.floats(0.05, 3.0) | st.floats(-3.0, -0.05),
    st.sampled_from(["global", "local"]),
    st.booleans(),  # type the other quaternion sign / the other axis-angle
)


def _move(sync, channel, axis, deg, frame, other_sign):
    R0 = sync.state.orientation.copy()
    if channel == "step":
        sync.step(int(np.argmax(np.abs(axis))), deg, frame)
        return
    S = Rotation.from_rotvec(np.radians(deg) * np.array(axis) / np.linalg.norm(axis)).as_matrix()
    R1 = S @ R0 if frame == "global" else R0 @ S
    if channel == "quaternion":
        q = wxyz_of(R1)
        assert sync.set_quaternion(-q if other_sign else q)
    elif channel in ("axis_angle", "rotvec"):
        v = Rotation.from_matrix(R1).as_rotvec(degrees=True)
        if channel == "rotvec":
            assert sync.set_rotvec(v)
            return
        theta = float(np.linalg.norm(v))
        u = v / theta if theta > 1e-12 else np.array([1.0, 0.0, 0.0])
        assert sync.set_axis_angle(-u, 360.0 - theta) if other_sign else sync.set_axis_angle(u, theta)
    else:
        assert sync.edit_matrix(R1)


@given(
    conventions,
    st.tuples(st.floats(-400, 400), st.floats(-200, 200), st.floats(-400, 400)),
    st.lists(MOVES, min_size=1, max_size=25),
)
@example(("ZYX", True), (30.0, 88.0, 20.0), [("step", (0.0, 1.0, 0.0), 1.0, "local", False)] * 6)
@example(("ZXZ", False), (30.0, 2.0, 20.0), [("matrix", (1.0, 0.3, 0.0), -1.5, "global", True)] * 5)
def test_random_small_step_paths_are_continuous(convention, start, moves):
    order, intrinsic = convention
    sync = make_sync(order, intrinsic, unwrapped=True)
    assert sync.set_euler(list(start))
    for channel, axis, deg, frame, other_sign in moves:
        before = shown(sync)
        R0 = sync.state.orientation.copy()
        _move(sync, channel, axis, deg, frame, other_sign)
        R1 = sync.state.orientation
        assert_consistent(sync)
        delta = math.radians(geodesic_deg(R0, R1))

        # Euler: never the source here, so always the readout
        g = lock_distance(before["euler"][1], order)
        if g >= 3.0 * delta:
            bound = math.degrees(delta / (g - delta))
            jump = np.abs(np.array(sync.euler_deg) - before["euler"]).max()
            assert jump <= bound * (1 + 1e-9) + 1e-7, (
                f"Euler {before['euler']} -> {sync.euler_deg} after a {math.degrees(delta):.3g} deg turn "
                f"(bound {bound:.3g})"
            )

        # quaternion sign: the one nearer the quaternion shown before
        if channel != "quaternion":
            assert np.dot(sync.quat, before["quat"]) >= math.cos(delta / 2) - 1e-9

        # axis-angle: the axis does not flip; away from angle 0 the angle moves by <= delta
        if channel != "axis_angle":
            axis_now, angle_now = sync.axis_angle
            if sync.readout.angle_deg > 1e-6:
                assert np.dot(axis_now, before["axis"]) >= 0.0
            if 10.0 <= before["angle"] <= 350.0:
                assert abs(angle_now - before["angle"]) <= math.degrees(delta) + 1e-7


# ---------------------------------------------------------------------------
# Quaternion sign and axis continuity
# ---------------------------------------------------------------------------


def test_quaternion_sign_is_continuous_through_w_equal_0():
    sync = make_sync(R=rz(170.0))
    previous = np.array(sync.quat)
    for _ in range(8):
        sync.step(2, 5.0, "global")
        assert np.dot(sync.quat, previous) >= math.cos(math.radians(2.5)) - 1e-12
        previous = np.array(sync.quat)
        assert_consistent(sync)
    # 210 deg about z: the canonical quaternion has w > 0, the continuous one w < 0
    assert sync.quat[0] < 0 and close(
        sync.quat, [math.cos(math.radians(105)), 0, 0, math.sin(math.radians(105))], 1e-12
    )


def test_negate_quaternion_shows_minus_q_and_nothing_else_changes():
    sync = make_sync(R=rz(30) @ rx(50))
    before = shown(sync)
    sync.negate_quaternion()
    assert np.array_equal(sync.quat, -before["quat"])
    assert "-q" in sync.notes["quaternion"]
    after = shown(sync)
    assert after["orientation"] == before["orientation"]
    for key in ("euler", "axis", "rotvec", "draft"):
        assert np.array_equal(after[key], before[key]), key
    assert after["angle"] == before["angle"]
    assert_consistent(sync)
    sync.negate_quaternion()
    assert np.array_equal(sync.quat, before["quat"])
    assert sync.state.orientation.tobytes() == before["orientation"]


def test_after_negate_quaternion_the_sign_stays_continuous_with_minus_q():
    sync = make_sync(R=rz(30) @ rx(50))
    sync.negate_quaternion()
    minus_q = np.array(sync.quat)
    sync.step(1, 2.0, "global")
    assert np.dot(sync.quat, minus_q) > 0.99, "the sign flipped back after a small step"
    assert_consistent(sync)


def test_axis_stays_put_when_the_angle_passes_180():
    sync = make_sync()
    sync.set_axis_angle([0.0, 0.0, 1.0], 170.0)
    for n in range(1, 5):
        sync.step(2, 5.0, "global")
        axis, angle = sync.axis_angle
        assert close(axis, [0.0, 0.0, 1.0], 1e-9) and abs(angle - (170.0 + 5 * n)) < 1e-9, (axis, angle)
        assert_consistent(sync)


def test_typed_axis_is_the_reference_for_the_next_readout():
    sync = make_sync()
    sync.set_axis_angle([0.0, 0.0, -1.0], 200.0)
    sync.step(2, 1.0, "global")  # Rz(1) Rz(-200) = 199 deg about -z
    axis, angle = sync.axis_angle
    assert close(axis, [0.0, 0.0, -1.0], 1e-12) and abs(angle - 199.0) < 1e-9
    assert_consistent(sync)


# ---------------------------------------------------------------------------
# Bad input never reaches the state
# ---------------------------------------------------------------------------

NAN, INF = float("nan"), float("inf")
BAD_EDITS = [
    ("euler", lambda s: s.set_euler([NAN, 0.0, 0.0]), "finite"),
    ("euler", lambda s: s.set_euler([0.0, INF, 0.0]), "finite"),
    ("euler", lambda s: s.set_euler([0.0, 0.0, -INF]), "finite"),
    ("euler", lambda s: s.set_euler([1.0, 2.0]), "shape"),
    ("axis_angle", lambda s: s.set_axis_angle([NAN, 0.0, 1.0], 30.0), "finite"),
    ("axis_angle", lambda s: s.set_axis_angle([0.0, 0.0, 1.0], INF), "finite"),
    ("axis_angle", lambda s: s.set_axis_angle([0.0, 0.0, 1.0], NAN), "finite"),
    ("axis_angle", lambda s: s.set_axis_angle([0.0, 0.0, 0.0], 30.0), "zero"),
    ("rotvec", lambda s: s.set_rotvec([0.0, NAN, 0.0]), "finite"),
    ("rotvec", lambda s: s.set_rotvec([INF, 0.0, 0.0]), "finite"),
    ("quaternion", lambda s: s.set_quaternion([NAN, 0.0, 0.0, 0.0]), "finite"),
    ("quaternion", lambda s: s.set_quaternion([1.0, 0.0, -INF, 0.0]), "finite"),
    ("quaternion", lambda s: s.set_quaternion([0.0, 0.0, 0.0, 0.0]), "zero"),
    ("matrix", lambda s: s.edit_matrix([[1, 0, 0], [0, NAN, 0], [0, 0, 1]]), "finite"),
    ("matrix", lambda s: s.edit_matrix([[1, 0, 0], [0, 1, 0], [0, 0, INF]]), "finite"),
]


@pytest.mark.parametrize("panel, edit, reason", BAD_EDITS, ids=[f"{p}-{n}" for n, (p, _, _) in enumerate(BAD_EDITS)])
def test_bad_input_is_refused_and_explained(panel, edit, reason):
    sync = make_sync()
    sync.set_euler([12.0, -34.0, 56.0])  # the last valid value
    before = shown(sync)
    assert edit(sync) is False
    assert reason in sync.errors[panel].lower(), sync.errors[panel]
    after = shown(sync)
    assert after["orientation"] == before["orientation"], "bad input reached the state"
    for key in ("euler", "axis", "rotvec", "quat", "draft"):
        assert np.array_equal(after[key], before[key]), key
    assert after["readout"] is before["readout"]
    assert np.all(np.isfinite(sync.matrix_draft))
    assert all(sync.errors[p] == "" for p in PANELS if p != panel)
    assert_consistent(sync)
    # the next valid edit clears the error
    assert sync.set_euler([1.0, 2.0, 3.0])
    assert sync.errors[panel] == ""


LECTURE_LERP = [[1.0, 0.0, 0.0], [0.0, 0.5, -0.5], [0.0, 0.5, 0.5]]
NOT_ROTATIONS = [
    ("lecture-lerp", LECTURE_LERP, ["R R^T", "det"]),
    ("reflection", np.diag([1.0, 1.0, -1.0]), ["det", "reflection"]),
    ("scaled", 2.0 * np.eye(3), ["R R^T", "det"]),
]


@pytest.mark.parametrize("name, M, words", NOT_ROTATIONS, ids=[n for n, _, _ in NOT_ROTATIONS])
def test_a_typed_non_rotation_is_kept_as_a_draft_and_explained(name, M, words):
    sync = make_sync()
    sync.set_euler([12.0, -34.0, 56.0])
    before = shown(sync)
    assert sync.edit_matrix(M) is False
    assert sync.state.orientation.tobytes() == before["orientation"], "a non-rotation reached the state"
    assert np.array_equal(sync.matrix_draft, np.asarray(M, dtype=float)), "the draft must keep what was typed"
    for word in words:
        assert word in sync.errors["matrix"], sync.errors["matrix"]
        assert any(word in p for p in sync.matrix_problems), sync.matrix_problems
    assert np.array_equal(sync.euler_deg, before["euler"])
    assert np.array_equal(sync.quat, before["quat"])

    sync.project_matrix()
    R = sync.state.orientation
    assert close(R, rot.orthonormalize(np.asarray(M, dtype=float)), 1e-12)
    assert close(R @ R.T, np.eye(3), 1e-12) and abs(np.linalg.det(R) - 1.0) < 1e-12
    assert sync.errors["matrix"] == "" and "nearest rotation" in sync.notes["matrix"]
    assert_consistent(sync)


def test_projecting_the_lecture_lerp_gives_rx_45():
    sync = make_sync()
    sync.edit_matrix(LECTURE_LERP)
    sync.project_matrix()
    assert close(sync.state.orientation, rx(45.0), 1e-12)
    assert_consistent(sync)


def test_projecting_2i_gives_the_identity():
    sync = make_sync()
    sync.edit_matrix(2.0 * np.eye(3))
    sync.project_matrix()
    assert close(sync.state.orientation, np.eye(3), 1e-12)


def test_editing_the_matrix_draft_entry_by_entry():
    """The matrix panel edits one entry at a time: the draft is a non-rotation until the last entry."""
    sync = make_sync(R=np.eye(3))
    target = rz(90.0)
    draft = np.eye(3)
    for i, j in [(0, 0), (0, 1), (1, 0), (1, 1)]:
        draft = draft.copy()
        draft[i, j] = target[i, j]
        ok = sync.edit_matrix(draft)
        assert np.array_equal(sync.matrix_draft, draft)
        assert ok is ((i, j) == (1, 1))
    assert ok and close(sync.state.orientation, target, 1e-15)
    assert_consistent(sync)


def test_wrong_shaped_matrix_is_refused():
    sync = make_sync()
    before = shown(sync)
    assert sync.edit_matrix([[1.0, 0.0], [0.0, 1.0]]) is False
    assert sync.errors["matrix"]
    assert sync.state.orientation.tobytes() == before["orientation"]


# ---------------------------------------------------------------------------
# Composition
# ---------------------------------------------------------------------------


@given(rotations(), st.integers(0, 2), st.floats(-360.0, 360.0, allow_nan=False))
def test_step_global_and_local_compose_on_the_correct_side(R, axis_index, deg):
    glo, loc = make_sync(R=R), make_sync(R=R)
    glo.step(axis_index, deg, "global")
    loc.step(axis_index, deg, "local")
    S = AXIS_ROT[axis_index](deg)
    assert close(glo.state.orientation, S @ R, 1e-12), "global: R <- S R"
    assert close(loc.state.orientation, R @ S, 1e-12), "local: R <- R S"
    assert np.array_equal(glo.state.orientation, (rot.rot_x, rot.rot_y, rot.rot_z)[axis_index](math.radians(deg)) @ R)


@given(rotations(), st.integers(0, 2), st.floats(-360.0, 360.0, allow_nan=False), st.sampled_from(["global", "local"]))
def test_a_step_and_its_inverse_cancel(R, axis_index, deg, frame):
    sync = make_sync(R=R)
    sync.step(axis_index, deg, frame)
    sync.step(axis_index, -deg, frame)
    assert close(sync.state.orientation, R, 1e-12)


def test_global_and_local_steps_differ_unless_they_commute():
    R = rz(30) @ ry(30)  # the lecture orientation
    glo, loc = make_sync(R=R), make_sync(R=R)
    glo.step(0, 90.0, "global")
    loc.step(0, 90.0, "local")
    assert geodesic_deg(glo.state.orientation, loc.state.orientation) > 30.0
    # about the local x axis = about the global axis R e_x
    assert close(loc.state.orientation, rodrigues(R[:, 0], 90.0) @ R, 1e-12)
    # R = Rx(40) commutes with Rx: global == local
    glo, loc = make_sync(R=rx(40)), make_sync(R=rx(40))
    glo.step(0, 25.0, "global")
    loc.step(0, 25.0, "local")
    assert close(glo.state.orientation, loc.state.orientation, 1e-12)
    assert close(glo.state.orientation, rx(65.0), 1e-12)


def test_a_step_in_an_unknown_frame_is_an_error_and_changes_nothing():
    sync = make_sync()
    before = sync.state.orientation.tobytes()
    with pytest.raises(ValueError, match="global"):
        sync.step(0, 10.0, "world")
    assert sync.state.orientation.tobytes() == before


def test_step_clears_typed_values_and_errors():
    sync = make_sync()
    sync.set_axis_angle([0.0, 0.0, 2.0], 30.0)
    sync.set_quaternion([0.0, 0.0, 0.0, 0.0])
    sync.step(1, 10.0, "local")
    assert all(v == "" for v in sync.errors.values()) and all(v == "" for v in sync.notes.values())
    assert_consistent(sync)


# ---------------------------------------------------------------------------
# euler_factors
# ---------------------------------------------------------------------------


def test_euler_factors_zyx_intrinsic_are_rz_ry_rx():
    sync = make_sync("ZYX", True)
    sync.set_euler([30.0, 20.0, 10.0])
    factors = sync.euler_factors()
    assert [name for name, _ in factors] == ["Rz(30.0)", "Ry(20.0)", "Rx(10.0)"]
    for (_, M), expected in zip(factors, (rz(30), ry(20), rx(10))):
        assert close(M, expected, 1e-15)
    product = factors[0][1] @ factors[1][1] @ factors[2][1]
    assert close(product, sync.state.orientation, 1e-12)


def test_euler_factors_zyx_extrinsic_are_listed_left_to_right():
    sync = make_sync("ZYX", False)
    sync.set_euler([30.0, 20.0, 10.0])  # R = Rx(10) Ry(20) Rz(30)
    factors = sync.euler_factors()
    assert [name for name, _ in factors] == ["Rx(10.0)", "Ry(20.0)", "Rz(30.0)"]
    product = factors[0][1] @ factors[1][1] @ factors[2][1]
    assert close(product, sync.state.orientation, 1e-12)
    assert close(product, rx(10) @ ry(20) @ rz(30), 1e-12)


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_euler_factors_multiply_to_the_orientation(order, intrinsic):
    sync = make_sync(order, intrinsic, R=rz(-40) @ rx(65) @ ry(12))
    sync.step(1, 7.0, "global")  # shown angles come from the readout here
    factors = sync.euler_factors()
    assert len(factors) == 3
    product = np.eye(3)
    for name, M in factors:
        assert name[0] == "R" and name[1].upper() in "XYZ"
        product = product @ M
        assert close(M, ELEMENTARY[name[1].upper()](float(name[3:-1])), 1e-2)  # name rounds to 0.1 deg
    assert close(product, sync.state.orientation, 1e-12)
    names = [name[1].upper() for name, _ in factors]
    assert names == (list(order) if intrinsic else list(order)[::-1])


# ---------------------------------------------------------------------------
# reload()
# ---------------------------------------------------------------------------


def test_reload_after_the_state_changed_outside():
    sync = make_sync()
    sync.set_axis_angle([0.0, 0.0, -2.0], 200.0)
    sync.set_rotvec([NAN, 0.0, 0.0])  # an error is showing
    R = rx(50) @ rz(10)
    sync.state.orientation = R.copy()  # a lesson or a loaded file
    sync.reload()
    assert all(v == "" for v in sync.errors.values()) and all(v == "" for v in sync.notes.values())
    assert np.array_equal(sync.state.orientation, R)
    axis, angle = sync.axis_angle
    assert close(rodrigues(axis, angle), R, 1e-9), "typed axis-angle of the old orientation still shown"
    assert close(sync.euler_deg, euler_of(R, "ZYX", True), 1e-9)
    assert_consistent(sync)


def test_reload_after_the_convention_changed_outside():
    sync = make_sync()
    sync.state.euler.order, sync.state.euler.intrinsic = "YXY", False
    sync.state.orientation = ry(20) @ rx(30)
    sync.reload()
    assert (sync.readout.order, sync.readout.intrinsic) == ("YXY", False)
    assert_consistent(sync)


def test_reload_shows_saved_euler_angles_that_give_the_matrix():
    """At gimbal lock (40, 90, 25) and (15, 90, 0) are one matrix: the state's angles decide."""
    state = ViewerState()
    state.orientation = euler_matrix([40.0, 90.0, 25.0], "ZYX", True)
    state.euler.angles_deg = (40.0, 90.0, 25.0)
    sync = OrientationSync(state)
    assert close(sync.euler_deg, [40.0, 90.0, 25.0], 1e-12)
    assert_consistent(sync)
    # stale angles (they do not give the matrix) lose to the matrix
    state.orientation = rz(-60.0)
    sync.reload()
    assert close(sync.euler_deg, [-60.0, 0.0, 0.0], 1e-9)
    assert_consistent(sync)
