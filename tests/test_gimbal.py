"""The gimbal mode: the Euler rate matrix, the rig, the meter, the motions and their pictures.

Oracles: scipy's Euler matrices, differentiated numerically, for J; the
textbook product of elementary rotations (rotation_helpers) for the rings'
frames; the camera math for where the rings must appear on screen.
"""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from rotation_helpers import (
    CONVENTION_IDS,
    CONVENTIONS,
    elementary,
    gimbal_lock_middle_angles,
    reference_euler_matrix,
    scipy_sequence,
)
from scene_states import gimbal_state
from viewer import camera as cam
from viewer import representations as rep
from viewer import rotations as rot
from viewer import scene as sd
from viewer.modes import gimbal, parts
from viewer.modes.gimbal import GimbalSettings
from viewer.modes.parts import world_cube_centers
from viewer.session import Session, session_at
from viewer.state import StateError
from viewer.state_file import state_from_dict, state_to_dict

angles_strategy = st.tuples(*[st.floats(-3.0, 3.0)] * 3).map(np.array)


def vee(W):
    return np.array([W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1]]) / 2.0


def scipy_matrix(angles, order, intrinsic):
    return Rotation.from_euler(scipy_sequence(order, intrinsic), angles).as_matrix()


# --------------------------------------------------------------------------
# euler_rate_matrix
# --------------------------------------------------------------------------


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
@given(angles=angles_strategy, rates=st.tuples(*[st.floats(-2.0, 2.0)] * 3).map(np.array))
def test_rate_matrix_matches_finite_differences_of_scipys_matrices(order, intrinsic, angles, rates):
    """omega from dR/dt R^T = [omega]x, by central differences of an independent R(angles)."""
    h = 1e-6
    dR = (scipy_matrix(angles + h * rates, order, intrinsic) - scipy_matrix(angles - h * rates, order, intrinsic)) / (
        2 * h
    )
    omega = vee(dR @ scipy_matrix(angles, order, intrinsic).T)
    J = rot.euler_rate_matrix(angles, order, intrinsic=intrinsic)
    np.testing.assert_allclose(J @ rates, omega, atol=1e-6)


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_rate_matrix_has_rank_two_at_the_lock_and_three_away(order, intrinsic):
    for middle in gimbal_lock_middle_angles(order):
        for a, c in ((0.3, -1.1), (0.0, 0.0), (2.5, 3.0)):
            J = rot.euler_rate_matrix([a, middle, c], order, intrinsic=intrinsic)
            sigma = np.linalg.svd(J, compute_uv=False)
            assert sigma.min() < 1e-12 and sigma[1] > 0.5, sigma  # rank 2
            assert np.linalg.matrix_rank(J, tol=1e-9) == 2
            assert abs(abs(np.dot(J[:, 0], J[:, 2])) - 1.0) < 1e-12  # the first and third axes line up
            for off in (1e-3, 0.3):  # near the lock: rank 3, sigma ~ |cos| or |sin|
                J = rot.euler_rate_matrix([a, middle + off, c], order, intrinsic=intrinsic)
                assert np.linalg.matrix_rank(J, tol=1e-9) == 3
                assert np.linalg.svd(J, compute_uv=False).min() == pytest.approx(np.sin(off) / np.sqrt(2), rel=0.6)


def test_rate_matrix_columns_are_the_carried_axes_and_it_broadcasts():
    a, b, c = 0.4, -0.7, 1.3
    J = rot.euler_rate_matrix([a, b, c], "ZYX")
    np.testing.assert_allclose(J[:, 0], [0, 0, 1], atol=1e-15)
    np.testing.assert_allclose(J[:, 1], elementary("Z", a) @ [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(J[:, 2], elementary("Z", a) @ elementary("Y", b) @ [1, 0, 0], atol=1e-15)
    Jx = rot.euler_rate_matrix([a, b, c], "ZYX", intrinsic=False)  # R = Rx(c) Ry(b) Rz(a)
    np.testing.assert_allclose(Jx[:, 2], [1, 0, 0], atol=1e-15)
    np.testing.assert_allclose(Jx[:, 0], elementary("X", c) @ elementary("Y", b) @ [0, 0, 1], atol=1e-15)
    batch = np.random.default_rng(5).uniform(-3, 3, size=(4, 2, 3))
    out = rot.euler_rate_matrix(batch, "XZX")
    assert out.shape == (4, 2, 3, 3) and out.dtype == np.float64
    np.testing.assert_allclose(out[3, 1], rot.euler_rate_matrix(batch[3, 1], "XZX"))


@pytest.mark.parametrize(
    "angles, order, match",
    [
        ([0.0, 0.0, np.nan], "ZYX", "NaN"),
        ([0.0, 0.0], "ZYX", "3"),
        ([0.0, 0.0, 0.0], "ZZY", "XYZ"),
        ([0.0, 0.0, 0.0], "zyx", "ZYX"),
        ("abc", "ZYX", "angles"),
    ],
)
def test_rate_matrix_refuses_bad_input(angles, order, match):
    with pytest.raises((TypeError, ValueError), match=match):  # a string is a TypeError (not numbers at all)
        rot.euler_rate_matrix(angles, order)


# --------------------------------------------------------------------------
# The rig and the meter
# --------------------------------------------------------------------------


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_the_rings_compose_to_the_euler_matrix(order, intrinsic):
    for angles in ((35.0, 62.0, -110.0), (0.0, 0.0, 0.0), (170.0, -90.0, 45.0), (-20.0, 180.0, 5.0)):
        rings = gimbal.rig(angles, order, intrinsic)
        radians = np.radians(angles)
        np.testing.assert_allclose(rings[2].frame, reference_euler_matrix(radians, order, intrinsic), atol=1e-12)
        sequence = (0, 1, 2) if intrinsic else (2, 1, 0)
        frame = np.eye(3)
        for ring, n in zip(rings, sequence):  # each ring: its parent's frame times its own turn
            frame = frame @ elementary(order[n], radians[n])
            np.testing.assert_allclose(ring.frame, frame, atol=1e-12)
            assert ring.axis_letter == order[n] and ring.angle_index == n
            assert abs(np.dot(ring.axis, ring.normal)) < 1e-12  # the hinge lies in the ring's plane
        for outer, inner in zip(rings, rings[1:]):  # the child's hinge lies in the parent's plane
            assert abs(np.dot(inner.axis, outer.normal)) < 1e-12
            assert inner.radius < outer.radius


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_at_the_lock_outer_and_inner_axes_coincide_and_the_lost_direction_is_perpendicular(order, intrinsic):
    for middle in gimbal_lock_middle_angles(order):
        angles = np.array([23.0, np.degrees(middle), -71.0])
        rings = gimbal.rig(angles, order, intrinsic)
        assert abs(abs(np.dot(rings[0].axis, rings[2].axis)) - 1.0) < 1e-12
        assert abs(abs(np.dot(rings[0].normal, rings[1].normal)) - 1.0) < 1e-12  # outer and middle: one plane
        gauge = gimbal.meter(angles, order, intrinsic)
        assert gauge.locked and gauge.warning and gauge.sigma_min < 1e-12
        J = rot.euler_rate_matrix(np.radians(angles), order, intrinsic=intrinsic)
        np.testing.assert_allclose(gauge.lost_direction @ J, 0.0, atol=1e-12)
        assert np.linalg.norm(gauge.lost_direction) == pytest.approx(1.0)


@pytest.mark.parametrize("order", ["ZYX", "ZXZ", "XYZ", "YXY"])
def test_the_meter_warns_within_ten_degrees_and_locks_at_the_lock(order):
    lock = np.degrees(gimbal_lock_middle_angles(order)[0])
    for off, warning, locked in (
        (30.0, False, False),
        (10.5, False, False),
        (9.5, True, False),
        (1e-3, True, False),
        (0.0, True, True),
        (-4.0, True, False),
    ):
        gauge = gimbal.meter(np.array([10.0, lock + off, 20.0]), order, True)
        assert (gauge.warning, gauge.locked) == (warning, locked), off
        assert gauge.distance_deg == pytest.approx(abs(off), abs=1e-9)
        assert np.all(np.isfinite(gauge.lost_direction)) and np.isfinite(gauge.sigma_min)


def test_the_rig_follows_angles_that_come_from_another_panel():
    session = Session()
    session.set_mode("gimbal")
    q = Rotation.from_euler("ZYX", [50, 90, 10], degrees=True).as_quat()  # xyzw, at the lock
    session.sync.set_quaternion([q[3], q[0], q[1], q[2]])
    angles = gimbal.shown_angles(session.state)
    assert np.all(np.isfinite(angles))
    rings = gimbal.rig(angles, "ZYX", True)
    np.testing.assert_allclose(rings[2].frame, session.state.orientation, atol=1e-9)
    assert gimbal.meter(angles, "ZYX", True).warning
    session.sync.set_convention(order="ZXZ")  # re-expressed, the same orientation
    angles = gimbal.shown_angles(session.state)
    np.testing.assert_allclose(gimbal.rig(angles, "ZXZ", True)[2].frame, session.state.orientation, atol=1e-9)


# --------------------------------------------------------------------------
# The exercise: lock, sweep, turn about the lost direction, build up
# --------------------------------------------------------------------------


def _session(order="ZYX", intrinsic=True, angles=(30.0, 40.0, 20.0)):
    session = Session()
    session.set_mode("gimbal")
    session.sync.set_convention(order=order, intrinsic=intrinsic)
    session.sync.set_euler(list(angles))
    return session


@pytest.mark.parametrize("order, intrinsic", CONVENTIONS, ids=CONVENTION_IDS)
def test_lock_sets_the_middle_angle_to_its_singular_value_and_keeps_the_others(order, intrinsic):
    session = _session(order, intrinsic, (30.0, 60.0 if order[0] != order[2] else 20.0, -40.0))
    gimbal.lock(session)
    angles = np.array(session.sync.euler_deg)
    assert angles[0] == 30.0 and angles[2] == -40.0
    assert gimbal.meter(angles, order, intrinsic).locked
    np.testing.assert_allclose(
        rot.euler_to_matrix(np.radians(angles), order, intrinsic=intrinsic), session.state.orientation, atol=1e-12
    )
    # ... and the camera shows all four cubes apart.
    V, P = cam.view_projection(session.state.camera, 4 / 3)
    pixels = cam.project_to_pixels(
        np.array(list(world_cube_centers(session.state.orientation).values())), V, P, 640, 480
    )
    gaps = [np.linalg.norm(pixels[i] - pixels[j]) for i in range(4) for j in range(i + 1, 4)]
    assert min(gaps) > 45, gaps


@pytest.mark.parametrize("order, intrinsic", [("ZYX", True), ("XYZ", False), ("ZXZ", True), ("YXY", False)])
def test_the_sweep_passes_by_the_lock_and_the_outer_angles_race_while_the_middle_one_stays_in_range(order, intrinsic):
    """What the class must see (W): the middle angle comes within pass_distance_deg of the lock and turns
    back inside its canonical range, while the outer two swing through about 180 deg, fastest at the pass."""
    session = _session(order, intrinsic, (30.0, 60.0 if order[0] != order[2] else 30.0, 20.0))
    gimbal.start(session, "sweep")
    settings = session.state.settings(GimbalSettings)
    dt = 1 / 60
    readouts, distances = [], []
    for _ in range(int(settings.sweep_period_s / dt)):  # one period: through the pass and back
        session.advance(dt)
        angles = np.array(session.sync.euler_deg)
        assert rep.is_canonical(angles, order), angles
        readouts.append(angles)
        distances.append(gimbal.meter(angles, order, intrinsic).distance_deg)
    assert min(distances) == pytest.approx(settings.pass_distance_deg, abs=0.05)
    readouts = np.array(readouts)
    for n in (0, 2):
        path = np.unwrap(readouts[:, n], period=360.0)
        rate = np.abs(np.diff(path)) / dt
        assert np.ptp(path) > 120.0, f"angle {n} swung only {np.ptp(path):.0f} deg"
        assert rate.max() > 100.0, f"angle {n} raced at most {rate.max():.0f} deg/s"
        # ... fastest where the middle angle is nearest the lock
        assert distances[int(np.argmax(rate))] < settings.pass_distance_deg + 1.0
    assert len(session.history) == len(readouts)


def test_turning_about_the_lost_direction_makes_the_euler_angles_jump():
    """Constant angular speed about the lost direction: the outer angles race near the lock."""
    session = _session(angles=(30.0, 88.0, 20.0))
    gimbal.start(session, "lost")
    settings = session.state.settings(GimbalSettings)
    axis = np.array(settings.lost_axis)
    R0 = session.state.orientation.copy()
    steps = []
    previous = np.array(session.sync.euler_deg)
    for _ in range(120):
        session.advance(1 / 60)
        now = np.array(session.sync.euler_deg)
        steps.append(np.abs(now - previous).max())
        previous = now
        np.testing.assert_allclose(rot.euler_to_matrix(np.radians(now), "ZYX"), session.state.orientation, atol=1e-9)
    turned = rot.axis_angle_to_matrix(axis, np.radians(settings.lost_speed_deg_per_s * 2.0)) @ R0
    np.testing.assert_allclose(session.state.orientation, turned, atol=1e-9)
    per_step = settings.lost_speed_deg_per_s / 60
    assert max(steps) > 10 * per_step, f"the Euler angles moved at most {max(steps):.2f} deg a step"


def test_build_up_turns_the_three_factors_one_after_another():
    session = _session(angles=(60.0, 30.0, -45.0))
    gimbal.start(session, "build")
    settings = session.state.settings(GimbalSettings)
    step = settings.build_step_s
    for t, expected in (
        (0.5 * step, (30.0, 0.0, 0.0)),
        (1.5 * step, (60.0, 15.0, 0.0)),
        (2.5 * step, (60.0, 30.0, -22.5)),
        (3.2 * step, (60.0, 30.0, -45.0)),
    ):
        settings.motion_time = t
        np.testing.assert_allclose(gimbal.build_angles(gimbal.shown_angles(session.state), settings), expected)
    settings.motion_time = 0.0
    session.advance(3 * step + 1.1)
    assert settings.motion == "none" and not session.animating


def test_motions_are_saved_in_the_state_and_checked():
    state = _session().state
    gimbal.play(state.settings(gimbal.GimbalSettings))
    again = state_from_dict(state_to_dict(state))
    assert again.mode == "gimbal" and again.settings(GimbalSettings).motion == "sweep"
    with pytest.raises(StateError, match="'gimbal.motion'"):
        state_from_dict({"version": 1, "gimbal": {"motion": "spin"}})
    with pytest.raises(ValueError, match="motion must be"):
        gimbal.start(_session(), "spin")


# --------------------------------------------------------------------------
# Pictures: where the rings are, and golden images
# --------------------------------------------------------------------------

SIZE = (320, 240)


def _state(order, angles, intrinsic=True):
    return gimbal_state(order, angles, intrinsic, grid=False)


def _ring_only(state, k):
    """The scene with only ring k's torus (outer = 0), flat black on white."""
    scene = gimbal.build_scene(state, state.settings(gimbal.GimbalSettings), 0.0)
    radius = gimbal.RING_RADII[k]
    tori = [
        i
        for i in scene.views[0].items
        if isinstance(i, sd.MeshItem) and i.mesh == "torus" and abs(np.linalg.norm(i.model[:3, 0]) - radius) < 1e-9
    ]
    assert len(tori) == 1
    tori[0].color, tori[0].unlit = (0.0, 0.0, 0.0, 1.0), 1.0
    return sd.Scene([sd.View(scene.views[0].camera, tori)], background=(1.0, 1.0, 1.0))


def _circle_pixels(centre_frame_u, centre_frame_v, radius, state):
    theta = np.linspace(0, 2 * np.pi, 720)
    points = radius * (np.cos(theta)[:, None] * centre_frame_u + np.sin(theta)[:, None] * centre_frame_v)
    V, P = cam.view_projection(state.camera, SIZE[0] / SIZE[1])
    return cam.project_to_pixels(points, V, P, *SIZE)


@pytest.mark.parametrize(
    "order, angles",
    [("ZYX", (30.0, 40.0, 20.0)), ("ZYX", (40.0, 90.0, 25.0)), ("ZXZ", (30.0, 50.0, 20.0)), ("ZXZ", (40.0, 0.0, 25.0))],
)
def test_each_ring_is_drawn_where_its_circle_projects(draw, order, angles):
    state = _state(order, angles)
    rings = gimbal.rig(angles, order, True)
    for k, ring in enumerate(rings):
        image = draw(_ring_only(state, k), SIZE)
        ink = image.max(axis=-1) < 128
        ys, xs = np.nonzero(ink)
        assert len(xs) > 100
        u = ring.axis
        v = np.cross(ring.normal, ring.axis)
        curve = _circle_pixels(u, v, ring.radius, state)
        distance = np.min(np.hypot(xs[:, None] - curve[None, :, 0], ys[:, None] - curve[None, :, 1]), axis=1)
        assert distance.max() < 4.0, f"ring {k}: ink {distance.max():.1f} px from its projected circle"
        covered = np.min(np.hypot(curve[:, None, 0] - xs[None, :], curve[:, None, 1] - ys[None, :]), axis=1)
        assert np.mean(covered < 2.0) > 0.97, f"ring {k}: parts of its circle are not drawn"


@pytest.mark.parametrize("order, angles", [("ZYX", (40.0, 90.0, 25.0)), ("ZXZ", (40.0, 0.0, 25.0))])
def test_at_the_lock_the_middle_ring_lies_in_the_outer_rings_plane_on_screen(draw, order, angles):
    """The math says outer and middle rings are coplanar at the lock; the pixels must agree."""
    state = _state(order, angles)
    outer = gimbal.rig(angles, order, True)[0]
    image = draw(_ring_only(state, 1), SIZE)
    ys, xs = np.nonzero(image.max(axis=-1) < 128)
    curve = _circle_pixels(outer.axis, np.cross(outer.normal, outer.axis), gimbal.RING_RADII[1], state)
    distance = np.min(np.hypot(xs[:, None] - curve[None, :, 0], ys[:, None] - curve[None, :, 1]), axis=1)
    assert distance.max() < 4.0
    unlocked = _state(order, (angles[0], angles[1] + 35.0, angles[2]))
    image = draw(_ring_only(unlocked, 1), SIZE)
    ys, xs = np.nonzero(image.max(axis=-1) < 128)
    distance = np.min(np.hypot(xs[:, None] - curve[None, :, 0], ys[:, None] - curve[None, :, 1]), axis=1)
    assert distance.max() > 15.0, "away from the lock the middle ring must leave the outer ring's plane"


def test_the_weakest_direction_always_shows_and_the_highlight_only_near_the_lock():
    def magenta_and_orange(state):
        items = gimbal.build_scene(state, state.settings(gimbal.GimbalSettings), 0.0).views[0].items
        colours = [i.color[:3] for i in items if isinstance(i, sd.MeshItem)]
        return (sum(c == gimbal.LOST_COLOR for c in colours), sum(c == gimbal.HIGHLIGHT for c in colours))

    # the weakest direction always (arrow: shaft + head); the rails near the lock only (2 rails x 2 rings)
    assert magenta_and_orange(_state("ZYX", (40.0, 30.0, 25.0))) == (2, 0)
    assert magenta_and_orange(_state("ZYX", (40.0, 85.0, 25.0))) == (2, 4)
    locked = _state("ZYX", (40.0, 90.0, 25.0))
    labels = [
        i.text
        for i in gimbal.build_scene(locked, locked.settings(gimbal.GimbalSettings), 0.0).views[0].items
        if isinstance(i, sd.Label)
    ]
    assert "lost direction" in labels and "yaw 40.0\N{DEGREE SIGN}" in labels and "pitch 90.0\N{DEGREE SIGN}" in labels


def test_a_sweep_renders_differently_at_two_times_and_the_same_at_one(headless):
    state = _session().state
    gimbal.play(state.settings(gimbal.GimbalSettings))
    a, b = (headless.render(state, (160, 120), time=t) for t in (0.5, 1.5))
    assert a.tobytes() != b.tobytes()
    assert headless.render(state, (160, 120), time=1.5).tobytes() == b.tobytes()
    assert session_at(state, 1.5).state.settings(GimbalSettings).motion_time == pytest.approx(1.5)


# --------------------------------------------------------------------------
# What the class sees: the key arrows' visible pixels, the axes and their switches
# --------------------------------------------------------------------------


def _visible_pixels(draw, scene, drop, size=(640, 480)):
    """Pixels that change when the items ``drop(item)`` selects are left out: what of them the class sees."""
    view = scene.views[0]
    kept = sd.Scene([sd.View(view.camera, [i for i in view.items if not drop(i)])], background=scene.background)
    with_items, without = draw(scene, size), draw(kept, size)
    return int(np.count_nonzero(np.abs(with_items.astype(int) - without).max(axis=2) > 40))


def _colour_is(colour):
    return lambda item: isinstance(item, sd.MeshItem) and tuple(item.color[:3]) == tuple(colour)


def test_the_lost_direction_of_the_shipped_lock_state_reads_from_the_back_of_the_room(draw):
    """--state gimbal-lock: the magenta arrow reaches past the rig, seen broadside, with its label."""
    from viewer.state_file import load_state, resolve_state_path

    state = load_state(resolve_state_path("gimbal-lock"))
    scene = gimbal.build_scene(state, state.settings(gimbal.GimbalSettings), 0.0)
    arrow = _visible_pixels(draw, scene, _colour_is(gimbal.LOST_COLOR))
    assert arrow > 800, f"the lost direction shows {arrow} pixels at 640x480"
    # its tip and label are inside the frame, beyond the outer ring
    V, P = cam.view_projection(state.camera, 4 / 3)
    tip, centre = cam.project_to_pixels(
        np.array([gimbal.LOST_LENGTH * gimbal.meter(state.euler.angles_deg, "ZYX", True).lost_direction, np.zeros(3)]),
        V,
        P,
        640,
        480,
    )
    assert 40 < tip[0] < 600 and 30 < tip[1] < 450, tip
    assert np.linalg.norm(tip - centre) > 1.5 * 480 * gimbal.RING_RADII[0] / (2 * state.camera.distance * 0.414)
    labels = [i for i in scene.views[0].items if isinstance(i, sd.Label) and i.text == "lost direction"]
    assert len(labels) == 1 and np.allclose(
        labels[0].position, gimbal.LOST_LENGTH * gimbal.meter(state.euler.angles_deg, "ZYX", True).lost_direction
    )


@pytest.mark.parametrize("angles", [(40.0, 90.0, 25.0), (30.0, 40.0, 20.0)])
def test_the_columns_of_j_show_past_the_cubes_when_asked_for(draw, angles):
    session = _session(angles=angles)
    gimbal.show_all_cubes(session)
    session.state.settings(GimbalSettings).show_rate_axes = True
    scene = gimbal.build_scene(session.state, session.state.settings(gimbal.GimbalSettings), 0.0)
    J = gimbal.meter(np.array(angles), "ZYX", True).J
    for n, letter in enumerate("ZYX"):
        colour = parts.AXIS_COLORS[gimbal.AXIS_INDEX[letter]]
        column = lambda item, n=n, colour=colour: (
            _colour_is(colour)(item)
            and item.xray
            and item.mesh in ("cylinder", "cone")
            and np.allclose(item.model[:3, 2] / np.linalg.norm(item.model[:3, 2]), J[:, n], atol=1e-9)
        )
        assert sum(map(column, scene.views[0].items)) == 2  # shaft and head
        seen = _visible_pixels(draw, scene, column)
        assert seen > 120, f"J's column {n + 1} shows {seen} pixels"


def test_the_gimbal_mode_draws_the_world_and_body_axes_with_their_labels_and_switches():
    state = _state("ZYX", (30.0, 40.0, 20.0))

    def labels(state):
        return {
            i.text
            for i in gimbal.build_scene(state, state.settings(gimbal.GimbalSettings), 0.0).views[0].items
            if isinstance(i, sd.Label)
        }

    assert {"x", "y", "z", "x'", "y'", "z'"} <= labels(state)
    state.display.show_global_axes = False
    assert not {"x", "y", "z"} & labels(state) and {"x'", "y'", "z'"} <= labels(state)
    state.display.show_local_axes = False
    assert not {"x", "y", "z", "x'", "y'", "z'"} & labels(state)


# --------------------------------------------------------------------------
# Lesson 03 says what it shows
# --------------------------------------------------------------------------

LESSON_03 = "lessons/03_gimbal_lock.py"


def _lesson_step(name, t=0.0):
    from lesson_files import shared_player
    from subprocess_env import REPO_ROOT

    player = shared_player(REPO_ROOT / LESSON_03)
    index = [step.name for step in player.steps].index(name)
    session = Session()
    session.lesson = player
    player.begin(session, index, camera="step")
    readouts = [np.array(session.sync.euler_deg)]
    for _ in range(int(round(t * 60))):
        session.advance(1 / 60)
        readouts.append(np.array(session.sync.euler_deg))
    assert player.error is None, player.error
    return session, player, np.array(readouts)


def test_lesson_03_pitch_ninety_the_roll_axis_lies_along_the_yaw_axis_and_two_rings_share_a_plane():
    session, _, _ = _lesson_step("pitch_ninety")
    rings = gimbal.rig(gimbal.shown_angles(session.state), "ZYX", True)
    assert np.dot(rings[2].axis, rings[0].axis) == pytest.approx(-1.0, abs=1e-12)  # "pointing the other way"
    assert abs(np.dot(rings[0].normal, rings[1].normal)) == pytest.approx(1.0, abs=1e-12)  # outer, middle: one plane
    assert gimbal.meter(gimbal.shown_angles(session.state), "ZYX", True).locked


def test_lesson_03_the_race_it_states_is_the_race_the_window_plays():
    """The step's line states the outer angles' top speed at the pass; the window's readout, frame by frame,
    shows the same race (and pitch stays short of 90)."""
    session, player, readouts = _lesson_step("the_lost_direction", t=2.5)
    settings = session.state.settings(GimbalSettings)
    line = player.notes[0]
    stated = float(line.split("up to ")[1].split(" deg/s")[0])
    outer = np.unwrap(readouts[1:, [0, 2]], period=360.0, axis=0)
    played = np.abs(np.diff(outer, axis=0)).max() * 60
    assert played == pytest.approx(stated, rel=0.02), (line, played)
    assert stated > 10 * settings.lost_speed_deg_per_s, "tens of times the body's own speed: the rings race"
    assert readouts[:, 1].max() <= 90.0 - settings.pass_distance_deg + 1e-6
    assert f"{settings.lost_speed_deg_per_s:.0f} deg/s" in line and "4.0 deg from the lock" in line


def test_lesson_03_the_sweep_swings_yaw_through_what_it_says_while_pitch_stays_below_90():
    session, player, readouts = _lesson_step("sweep_through", t=3.0)
    line = player.notes[0]
    swing = float(line.split("yaw through ")[1].split(" deg")[0])
    assert swing > 120.0
    assert np.ptp(np.unwrap(readouts[1:, 0], period=360.0)) == pytest.approx(swing, abs=1.5)
    assert readouts[:, 1].max() < 90.0 and f"to {readouts[1:, 1].max():.0f} deg" in line


def test_motion_path_is_what_the_session_plays():
    session = _session(angles=(40.0, 70.0, 25.0))
    gimbal.start(session, "lost")
    settings = session.state.settings(GimbalSettings)
    played = [np.array(session.sync.euler_deg)]
    for _ in range(150):
        session.advance(1 / 60)
        played.append(np.array(session.sync.euler_deg))
    expected = gimbal.motion_path((40.0, 70.0, 25.0), "ZYX", True, settings, np.arange(151) / 60)
    np.testing.assert_allclose(played, expected, atol=1e-6)


def test_the_readme_gimbal_recipe_state_then_t_shows_the_race_it_describes():
    """docs/teaching.md, "Gimbal lock in class", step 3, from --state gimbal-lock: T turns the body at a steady
    20 deg/s past the lock at 4 deg; pitch rises to 86 and turns back, never past 90; yaw and roll race
    through about 180 deg at hundreds of degrees a second."""
    from types import SimpleNamespace

    from viewer.state_file import load_state, resolve_state_path

    session = Session(load_state(resolve_state_path("gimbal-lock")))
    (binding,) = [k for k in gimbal.KEYS if "T" in k.keys]
    binding.action(SimpleNamespace(session=session, state=session.state), "T", False)
    settings = session.state.settings(GimbalSettings)
    assert settings.motion == "lost" and settings.lost_speed_deg_per_s == 20.0 and settings.pass_distance_deg == 4.0
    readouts, matrices = [], []
    for _ in range(int(2.5 * 60)):  # 25 deg before the pass to 25 deg after it
        session.advance(1 / 60)
        readouts.append(np.array(session.sync.euler_deg))
        matrices.append(session.state.orientation.copy())
    readouts = np.array(readouts)
    steps = [np.degrees(rot.geodesic_angle(a, b)) * 60 for a, b in zip(matrices[:-1], matrices[1:])]
    np.testing.assert_allclose(steps, 20.0, rtol=1e-6)  # steady
    assert readouts[:, 1].max() == pytest.approx(86.0, abs=0.01) and np.all(np.abs(readouts[:, 1]) <= 90.0)
    for n in (0, 2):
        path = np.unwrap(readouts[:, n], period=360.0)
        assert 150.0 < np.ptp(path) < 210.0, np.ptp(path)
        assert np.abs(np.diff(path)).max() * 60 > 200.0
