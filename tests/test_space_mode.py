"""The rotation spaces (viewer.modes.space): each picture's point, measured against the math.

The maps are checked against scipy (an oracle of its own), the scene's items
against the maps (where the point is drawn in each space, the jump to the
antipode across theta = pi, a path's ends, the lock plane's and the lock
line's position), and one headless picture against the camera (the point's
pixel has its colour).  No golden image is needed for any of it.
"""

import dataclasses

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from viewer import camera as cam
from viewer import rotations as rot
from viewer import scene as sd
from viewer.lesson import Stage
from viewer.modes import gimbal, interpolate, space
from viewer.session import Session
from viewer.state import ViewerState


def space_state(R=None, **settings):
    state = ViewerState()
    state.mode = "space"
    if R is not None:
        state.orientation = np.asarray(R, dtype=float)
    for name, value in settings.items():
        setattr(state.settings(space.SpaceSettings), name, value)
    return state


def views_by_space(scene, settings):
    return dict(zip(settings.spaces(), scene.views))


def spheres_at(view, point, tol=1e-9):
    """The sphere markers drawn at ``point`` in ``view``."""
    return [
        item
        for item in view.items
        if isinstance(item, sd.MeshItem)
        and item.mesh == "dot"
        and np.allclose(item.model[:3, 3], point, atol=tol)
        and item.color[3] == 1.0
    ]


def rings_at(view, point, tol=1e-9):
    """The ring markers (a quaternion with w < 0) drawn around ``point``."""
    return [
        item
        for item in view.items
        if isinstance(item, sd.Polyline)
        and len(item.points) == 25
        and np.allclose(item.points.mean(axis=0), point, atol=0.02)
    ]


# -- the maps, against scipy ------------------------------------------------------------------------


RANDOM = Rotation.random(40, random_state=11)


def test_ball_points_are_scipys_rotation_vectors():
    np.testing.assert_allclose(space.ball_points(RANDOM.as_matrix()), RANDOM.as_rotvec(), atol=1e-12)
    assert np.all(np.linalg.norm(space.ball_points(RANDOM.as_matrix()), axis=1) <= np.pi + 1e-12)


def test_quaternion_points_are_the_vector_part():
    q = RANDOM.as_quat()[:, [3, 0, 1, 2]]  # scipy is scalar last
    np.testing.assert_allclose(space.quaternion_points(q), q[:, 1:])


@pytest.mark.parametrize("order", ["ZYX", "XYZ", "ZXZ", "YXY"])
def test_box_points_are_the_canonical_angles_in_the_box(order):
    triples = space.path_triples(RANDOM.as_matrix(), order, True)
    np.testing.assert_allclose(
        rot.euler_to_matrix(np.radians(triples), order, intrinsic=True), RANDOM.as_matrix(), atol=1e-12
    )
    points = space.box_points(triples, order)
    assert np.all(np.abs(points) <= space.box_half_sizes(order) + 1e-12)


@pytest.mark.parametrize("order", ["ZYX", "XZY", "ZXZ", "XYX"])
@pytest.mark.parametrize("intrinsic", [True, False])
def test_every_triple_on_the_lock_line_is_one_orientation(order, intrinsic):
    for lock in space.lock_values(order):
        triple = (40.0, lock, 25.0)
        R = rot.euler_to_matrix(np.radians(triple), order, intrinsic=intrinsic)
        line = space.lock_line(triple, order, intrinsic)
        assert np.all(line[:, 1] == lock)
        np.testing.assert_allclose(
            rot.euler_to_matrix(np.radians(line), order, intrinsic=intrinsic),
            np.broadcast_to(R, (len(line), 3, 3)),
            atol=1e-12,
        )
        # it crosses the box's whole lock plane: its outer angles sweep their full ranges
        assert np.ptp(line[:, 0]) > 350 and np.ptp(line[:, 2]) > 350


def test_split_at_jumps_cuts_where_the_path_leaves_the_ball():
    v = space.ball_points(rot.axis_angle_to_matrix([0, 1, 0], np.radians(np.linspace(150, 210, 61))))
    first, second = space.split_at_jumps(v, np.pi)
    assert first[-1] @ [0, 1, 0] > 0.99 * np.pi and second[0] @ [0, 1, 0] < -0.99 * np.pi


# -- the scene: the orientation in each space -------------------------------------------------------


@pytest.mark.parametrize(
    "R",
    [
        rot.rot_x(np.pi / 2),
        rot.euler_to_matrix(np.radians([30, 30, 0]), "ZYX"),
        rot.axis_angle_to_matrix([1, 2, 2], 2.5),
    ],
)
def test_the_orientation_is_drawn_at_its_point_in_every_space(R):
    state = space_state(R)
    settings = state.settings(space.SpaceSettings)
    views = views_by_space(Session(state).scene(), settings)
    scipy_q = Rotation.from_matrix(R).as_quat()[[3, 0, 1, 2]]
    assert spheres_at(views["ball"], Rotation.from_matrix(R).as_rotvec(), tol=1e-9)
    q = scipy_q if scipy_q[0] >= 0 else -scipy_q
    assert spheres_at(views["sphere"], q[1:]), "q (w >= 0) is a solid point"
    assert rings_at(views["sphere"], -q[1:]), "-q (w < 0) is a ring at the antipode"
    yaw, pitch, roll = Rotation.from_matrix(R).as_euler("ZYX", degrees=True)  # scipy: intrinsic, canonical
    assert spheres_at(views["box"], np.radians([yaw, pitch, roll]), tol=1e-9)


def test_the_point_is_where_the_camera_sees_it(draw):
    """Rendered: the pixel where the ball's camera projects v has the orientation's colour."""
    R = rot.axis_angle_to_matrix([1, 1, 0], np.radians(120))
    state = space_state(R, sphere=False, box=False)
    state.display.show_grid = False
    scene = Session(state).scene()
    width, height = 300, 300
    image = draw(scene, (width, height), samples=0)
    view = scene.views[0]
    V, P = view.camera.view, view.camera.projection(width / height)
    x, y = cam.project_to_pixels(space.ball_points(R)[None], V, P, width, height)[0]
    patch = image[int(y) - 1 : int(y) + 2, int(x) - 1 : int(x) + 2].reshape(-1, 3).astype(int)
    r, g, b = patch.mean(axis=0)
    assert b > g + 40 and r > g + 20, f"purple expected at ({x:.0f}, {y:.0f}), got {(r, g, b)}"
    # and not at the antipode, where no point is
    x2, y2 = cam.project_to_pixels(-space.ball_points(R)[None], V, P, width, height)[0]
    r2, g2, b2 = image[int(y2), int(x2)].astype(int)
    assert not (b2 > g2 + 40 and r2 > g2 + 20)


def test_a_turn_through_pi_leaves_at_one_side_and_comes_back_at_the_other():
    """Turning steadily about n from the identity: just before pi the point is near +pi n; just after,
    near -pi n; the trail is cut in two there, one piece ending at each side of the ball."""
    state = space_state(np.eye(3), turn_axis=(0.0, 1.0, 0.0), turn_speed_deg_per_s=45.0, playing=True)
    session = Session(state)
    session.advance(3.9)  # 175.5 deg
    before = space.ball_points(state.orientation)
    session.advance(0.2)  # 184.5 deg
    after = space.ball_points(state.orientation)
    assert before[1] > 0.97 * np.pi and after[1] < -0.97 * np.pi
    settings = state.settings(space.SpaceSettings)
    trail = [t for t in space.tracks(state, settings) if t.color == space.TRAIL_COLOR][0]
    pieces = space.pieces(trail, "ball")
    assert len(pieces) == 2
    assert pieces[0][-1][1] > 0.99 * np.pi and pieces[1][0][1] < -0.99 * np.pi
    # near the half-turn the ball rings both of its surface points: one rotation
    ball = Session(state).scene().views[0]
    assert rings_at(ball, np.pi * np.array([0, -1.0, 0])) and rings_at(ball, np.pi * np.array([0, 1.0, 0]))


def test_a_full_turn_takes_q_to_minus_q():
    """The turn follows q continuously: after 360 degrees the matrix is back, q is -q (drawn as such)."""
    state = space_state(np.eye(3), turn_speed_deg_per_s=90.0, playing=True)
    session = Session(state)
    for _ in range(40):
        session.advance(0.1)  # 4 s: a full turn, in steps as the window takes them
    np.testing.assert_allclose(state.orientation, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(space.shown_quaternion(state), [-1, 0, 0, 0], atol=1e-12)
    np.testing.assert_allclose(session.sync.quat, [-1, 0, 0, 0], atol=1e-12)  # the panel shows it too


def test_showing_minus_q_keeps_both_points_and_swaps_their_labels():
    R = rot.rot_z(np.radians(60))
    state = space_state(R)
    session = Session(state)
    q = rot.matrix_to_quat(R)
    labels = [i.text for i in session.scene().views[1].items if isinstance(i, sd.Label)]
    assert f"q = {space.quaternion_text(q)}" in labels
    session.sync.negate_quaternion()
    sphere = session.scene().views[1]
    labels = [i.text for i in sphere.items if isinstance(i, sd.Label)]
    assert f"q = {space.quaternion_text(-q)}" in labels and f"-q = {space.quaternion_text(q)}" in labels
    assert spheres_at(sphere, q[1:]) and rings_at(sphere, -q[1:]), "both still drawn, the same two places"


# -- the Euler box: lock planes, the lock line -----------------------------------------------------------


@pytest.mark.parametrize(("order", "ys"), [("ZYX", (-np.pi / 2, np.pi / 2)), ("ZXZ", (-np.pi / 2, np.pi / 2))])
def test_the_lock_planes_sit_at_the_singular_middle_angles(order, ys):
    state = space_state(ball=False, sphere=False)
    state.euler.order = order
    box = Session(state).scene().views[0]
    planes = [i for i in box.items if isinstance(i, sd.MeshItem) and i.mesh == "cube"]
    assert sorted(p.model[1, 3] for p in planes) == pytest.approx(sorted(ys))
    singular = sorted(space.box_points([0.0, v, 0.0], order)[1] for v in gimbal.singular_middle_angles(order))
    assert singular == pytest.approx(sorted(ys))


def lock_lines(view):
    return [i for i in view.items if isinstance(i, sd.Polyline) and i.color[:3] == space.LOCK_LINE_COLOR]


def test_the_lock_line_shows_at_the_lock_through_the_point_and_not_far_from_it():
    state = space_state(ball=False, sphere=False)
    state.orientation = rot.euler_to_matrix(np.radians([40, 90, 25]), "ZYX")
    state.euler.angles_deg = (40.0, 90.0, 25.0)
    box = Session(state).scene().views[0]
    lines = lock_lines(box)
    assert lines
    point = space.box_points([40.0, 90.0, 25.0], "ZYX")
    assert min(np.linalg.norm(piece.points - point, axis=1).min() for piece in lines) < 0.03
    assert all(np.allclose(piece.points[:, 1], np.pi / 2) for piece in lines)
    assert any("one orientation" in i.text for i in box.items if isinstance(i, sd.Label))
    far = space_state(rot.euler_to_matrix(np.radians([40, 60, 25]), "ZYX"), ball=False, sphere=False)
    assert not lock_lines(Session(far).scene().views[0])


def test_the_gimbal_sweep_reaches_the_lock_and_the_lock_line_appears():
    """paths = gimbal, passing through the lock (distance 0): the lock distance falls to ~0 on the way,
    the lock line is drawn there, and not at the sweep's ends."""
    state = space_state(rot.euler_to_matrix(np.radians([40, 60, 25]), "ZYX"), paths="gimbal", playing=True)
    state.settings(gimbal.GimbalSettings).pass_distance_deg = 0.0
    session = Session(state)
    distances, with_line = [], []
    for _ in range(int(6.0 / 0.05)):  # one period of the sweep
        session.advance(0.05)
        status = space.status(state, state.settings(space.SpaceSettings))
        distances.append(status["lock_distance_deg"])
        with_line.append(bool(lock_lines(session.scene().views[2])))
    assert min(distances) < 0.5
    assert with_line[int(np.argmin(distances))]
    assert not with_line[int(np.argmax(distances))] and max(distances) > space.LOCK_LINE_DEG


# -- the lab's paths ---------------------------------------------------------------------------------


def lab_state(preset, t=0.5):
    state = space_state(paths="lab")
    lab = state.settings(interpolate.InterpolateSettings)
    interpolate.apply_preset(lab, preset)
    lab.t = t
    return state


def test_each_lab_path_runs_from_r0_to_r1_in_every_space():
    state = lab_state("dot-below-zero")
    lab = state.settings(interpolate.InterpolateSettings)
    R0, R1 = lab.ends()
    paths = space.lab_paths(tuple(lab.start_wxyz), tuple(lab.end_wxyz), "ZYX", True, True, lab.methods())
    for method, track in paths.items():
        np.testing.assert_allclose(track.R[0], R0, atol=1e-9, err_msg=method)
        np.testing.assert_allclose(track.R[-1], R1, atol=1e-9, err_msg=method)
        np.testing.assert_allclose(track.ball[[0, -1]], space.ball_points(np.array([R0, R1])), atol=1e-9)


def test_slerp_is_an_arc_on_the_sphere_and_quat_lerp_the_chord_under_it():
    state = lab_state("identity-to-x90")
    lab = state.settings(interpolate.InterpolateSettings)
    paths = space.lab_paths(tuple(lab.start_wxyz), tuple(lab.end_wxyz), "ZYX", True, True, lab.methods())
    slerp, chord = paths["slerp"].q, paths["quat_lerp"].q
    np.testing.assert_allclose(np.linalg.norm(slerp, axis=1), 1.0, atol=1e-12)
    assert np.linalg.norm(chord[50]) == pytest.approx(np.cos(np.radians(22.5)), abs=1e-12)  # |q| at t = 0.5
    # the chord is straight: every point on the segment from its first point to its last
    a, b = chord[0], chord[-1]
    s = (chord - a) @ (b - a) / ((b - a) @ (b - a))
    np.testing.assert_allclose(chord, a + s[:, None] * (b - a), atol=1e-12)
    # euler_lerp is straight in the box (its own space)
    box = paths["euler_lerp"].box
    np.testing.assert_allclose(np.cross(box - box[0], box[-1] - box[0]), 0.0, atol=1e-9)


def test_each_method_has_its_point_at_t_on_its_path():
    state = lab_state("near-gimbal-lock", t=0.3)
    settings = state.settings(space.SpaceSettings)
    tracks = space.tracks(state, settings)
    paths = {t.color: t for t in tracks if not t.point}
    points = [t for t in tracks if t.point and t.color in paths]
    assert len(points) == len(interpolate.InterpolateSettings().methods())
    for point in points:
        path = paths[point.color]
        assert np.linalg.norm(path.ball - point.ball[-1], axis=1).min() < 0.05
        assert np.linalg.norm(path.q - point.q[-1], axis=1).min() < 0.02


# -- the state, the keys, the lessons' marks ---------------------------------------------------------------


def test_marks_from_a_lesson_are_drawn_in_every_space_and_replace_the_last_frames():
    state = space_state()
    stage = Stage(state)
    stage.mode("space")
    A = rot.rot_x(1.0)
    stage.space_point(A, "A", (0.9, 0.1, 0.1))
    stage.space_path([rot.rot_z(a) for a in np.linspace(0.0, 2 * np.pi, 50)], "about z")
    scene = Session(state).scene()
    settings = state.settings(space.SpaceSettings)
    views = views_by_space(scene, settings)
    assert spheres_at(views["ball"], [1.0, 0.0, 0.0])
    assert spheres_at(views["sphere"], rot.matrix_to_quat(A)[1:])
    assert any(i.text == "about z" for i in views["ball"].items if isinstance(i, sd.Label))
    again = Stage(state)  # the next frame: its first mark replaces the last frame's
    again.space_point(A, "A")
    assert len(state.settings(space.SpaceSettings).marks) == 1


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda s: s.space_point(np.eye(3) * 2, "x"), "rotation"),
        (lambda s: s.space_path([np.eye(3)], "x"), "2 to"),
        (lambda s: s.space_point(np.eye(3), 3), "label"),
        (lambda s: s.space_point(np.eye(3), "x", (2, 0, 0)), "color"),
    ],
)
def test_bad_marks_are_one_line_errors(call, message):
    stage = Stage(space_state())
    with pytest.raises(ValueError, match=message) as info:
        call(stage)
    assert "\n" not in str(info.value)


def test_space_settings_round_trip_through_the_state_file(tmp_path):
    from viewer.state_file import load_state, save_state

    state = space_state(paths="gimbal", box=False)
    Stage(state).space_point(rot.rot_y(0.5), "B")
    save_state(state, tmp_path / "s.json")
    loaded = load_state(tmp_path / "s.json")
    assert loaded.settings(space.SpaceSettings) == state.settings(space.SpaceSettings)


@pytest.mark.parametrize(
    ("section", "message"),
    [
        ({"marks": [["a", [0, 0, 0], [[0, 0, 0, 0]]]]}, "zero quaternion"),
        ({"marks": "x"}, "list of marks"),
        ({"turn_axis": [0, 0, 0]}, "zero vector"),
        ({"turn_axis": [1e-300, 0, 0]}, "zero vector"),
        ({"paths": "sideways"}, "must be one of"),
    ],
)
def test_bad_space_sections_are_refused(tmp_path, section, message):
    import json

    from viewer.state import StateError
    from viewer.state_file import load_state

    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"format": "rotation-viewer-state", "version": 1, "mode": "space", "space": section}))
    with pytest.raises(StateError, match=message):
        load_state(path)


def test_the_scene_is_cached_while_paused_and_moves_while_playing():
    state = space_state(np.eye(3))
    session = Session(state)
    first = session.scene()
    session.advance(0.5)
    assert session.scene() is first
    state.settings(space.SpaceSettings).playing = True
    session.advance(0.5)
    assert session.scene() is not first
    assert dataclasses.asdict(state.settings(space.SpaceSettings))["turn_time"] == pytest.approx(0.5)


def test_the_sign_shown_stays_in_step_after_minus_q_and_another_edit():
    """N, then an Euler edit: the panel keeps showing the -q side (continuous), and so does the sphere."""
    state = space_state(rot.rot_z(np.radians(60)))
    session = Session(state)
    session.sync.negate_quaternion()
    session.sync.set_euler([70.0, 0.0, 0.0])
    shown = np.asarray(session.sync.quat)
    assert shown[0] < 0, "the panel followed -q continuously"
    np.testing.assert_allclose(space.shown_quaternion(state), shown, atol=1e-12)
    labels = [i.text for i in session.scene().views[1].items if isinstance(i, sd.Label)]
    assert f"q = {space.quaternion_text(shown)}" in labels


def test_a_quaternion_given_on_the_command_line_keeps_its_sign():
    import argparse

    from viewer.commands.options import state_from_args

    args = argparse.Namespace(quat=["-0.8660254", "0", "0", "0.5"], mode="space", state=None)
    state = state_from_args(args)
    np.testing.assert_allclose(space.shown_quaternion(state), [-0.8660254, 0, 0, 0.5], atol=1e-7)


def test_marks_are_a_frames_drawings_each_call_starts_without_them():
    state = space_state()
    Stage(state).space_point(rot.rot_x(1.0), "A")
    assert len(state.settings(space.SpaceSettings).marks) == 1
    Stage(state)  # the next call of the step draws no mark: none is left from the last one
    assert state.settings(space.SpaceSettings).marks == ()


def test_the_lock_line_shows_within_the_distance_the_teaching_page_states():
    """docs/teaching.md: 'Within 10 degrees of the lock the magenta line shows ...' (LOCK_LINE_DEG)."""
    from subprocess_env import REPO_ROOT

    page = (REPO_ROOT / "docs" / "teaching.md").read_text(encoding="utf-8")
    assert f"Within {space.LOCK_LINE_DEG:.0f} degrees of the lock" in " ".join(page.split())
    for pitch, shown in ((90.0 - space.LOCK_LINE_DEG + 0.5, True), (90.0 - space.LOCK_LINE_DEG - 0.5, False)):
        state = space_state(rot.euler_to_matrix(np.radians([40, pitch, 25]), "ZYX"), ball=False, sphere=False)
        assert bool(lock_lines(Session(state).scene().views[0])) == shown, pitch


@pytest.mark.parametrize("seed", range(4))
def test_a_full_turn_about_any_axis_from_anywhere_crosses_the_balls_surface(seed):
    """docs/teaching.md: 'a full turn about any axis crosses the surface': the turn's loop in the ball is cut
    (it leaves at one side and comes back at the other) for random starts and axes."""
    rng = np.random.default_rng(seed)
    start = Rotation.random(random_state=seed).as_quat()[[3, 0, 1, 2]]
    loop = space._turn_loop(tuple(start), tuple(rng.normal(size=3)), "ZYX", True)
    assert len(space.pieces(loop, "ball")) >= 2
