"""What the captions of lessons 08-14 and the exercises' hints claim, measured on the objects the steps draw.

Each test names the step whose caption (docstring) or note (s.say) it checks.  The notes are
computed by the lessons; these tests check the words around them and the numbers the captions
state, so that neither can drift from the picture.  The goldens of the steps added by issue 22 are in
tests/scene_states.py LESSON_GOLDENS, rendered by tests/test_lessons.py.
"""

import re
import textwrap

import numpy as np
import pytest

from lesson_files import lesson_file as path_of
from lesson_files import lesson_module as module
from lesson_files import on_step
from viewer import exercises, interpolation
from viewer import rotations as rot
from viewer import scene as sd
from viewer.commands.check import check_file
from viewer.modes.interpolate import InterpolateSettings

shown = on_step  # (session, player, step) on the step called ``name`` at ``t`` seconds


def numbers(text):
    return [float(x) for x in re.findall(r"[-+]?\d+\.\d+(?:e[-+]?\d+)?", text)]


# --------------------------------------------------------------------------
# Lesson 08: conversions and the comparison of representations
# --------------------------------------------------------------------------


def test_five_ways_shows_the_panels_orientation_with_the_rotation_vector_in_radians():
    session, player, step = shown("08", "five_ways")
    sync = session.sync
    euler, axis, angle, v, q = module("08").five_numbers(session.state.orientation)
    np.testing.assert_allclose(euler, sync.euler_deg, atol=1e-9)  # degrees, as the Euler panel
    np.testing.assert_allclose(np.degrees(v), sync.rotvec_deg, atol=1e-9)  # its panel: degrees
    assert "radians" in step.text and "(rad)" in player.notes[2]
    said_rad, said_deg = numbers(player.notes[2])[:3], numbers(player.notes[2])[3:6]
    np.testing.assert_allclose(said_rad, v, atol=1e-3)
    np.testing.assert_allclose(said_deg, sync.rotvec_deg, atol=1e-2)
    np.testing.assert_allclose(np.linalg.norm(v), np.radians(angle), atol=1e-12)  # |v| is the angle


def test_round_trips_come_back_to_a_few_times_1e16():
    lesson = module("08")
    rng = np.random.default_rng(22)
    errors = [lesson.round_trip_error(rot.quat_to_matrix(rng.normal(size=4))) for _ in range(300)]
    assert max(errors) < 1.5e-15, max(errors)  # the caption: "within a few times 1e-16"
    _, player, _ = shown("08", "round_trip")
    assert numbers(player.notes[0])[-1] < 1.5e-15


def test_at_the_lock_only_yaw_minus_roll_comes_back():
    session, player, step = shown("08", "round_trip_at_the_lock")
    back = np.degrees(rot.matrix_to_euler(session.state.orientation, "ZYX"))
    np.testing.assert_allclose(back, [15.0, 90.0, 0.0], atol=1e-6)  # "here roll = 0"
    assert "roll = 0" in step.text and "15.0 deg in, 15.0 deg out" in player.notes[1]


def test_the_half_turn_comes_back_about_minus_u_by_the_sign_rule():
    lesson = module("08")
    u = lesson.HALF_TURN_AXIS
    axis, angle = rot.matrix_to_axis_angle(rot.axis_angle_to_matrix(u, np.pi))
    np.testing.assert_allclose(axis, -u, atol=1e-12)
    assert axis[np.argmax(np.abs(axis))] > 0  # the rule the caption states: the largest component positive
    _, player, _ = shown("08", "round_trip_at_half_turn")
    assert "= -u" in player.notes[0]


def constraints_rank(constraints, x):
    """The number of independent equations among ``constraints`` at x (the rank of their Jacobian)."""
    x = np.asarray(x, dtype=float)
    h = 1e-6
    J = np.array([(constraints(x + h * e) - constraints(x - h * e)) / (2 * h) for e in np.eye(len(x))]).T
    return int(np.linalg.matrix_rank(J, tol=1e-6))


def test_nine_and_four_numbers_leave_three_degrees_of_freedom():
    _, player, step = shown("08", "how_many_numbers")
    R = rot.euler_to_matrix(np.radians([30, 30, 0]), "ZYX")
    upper = np.triu_indices(3)

    def orthogonality(r):
        M = r.reshape(3, 3)
        return (M.T @ M - np.eye(3))[upper]

    def unit(q):
        return np.array([q @ q - 1.0])

    assert constraints_rank(orthogonality, R.ravel()) == 6  # "the 6 equations of R^T R = I"
    assert constraints_rank(unit, rot.matrix_to_quat(R)) == 1
    assert 9 - 6 == 4 - 1 == 3
    counts = [int(re.search(r": (\d) numbers", note).group(1)) for note in player.notes]
    assert counts == [3, 3, 4, 9]


def test_float32_products_drift_and_the_renormalised_quaternion_does_not():
    lesson = module("08")
    assert lesson.PRODUCTS == 10**5 and lesson.SMALL_TURN[1] == 1e-3  # the caption's "10^5 turns of 0.001 rad"
    d = lesson.drift()
    assert d["orthogonality"][-1] > 1e-4 and d["det"][-1] > 1e-4 and d["q_norm"][-1] > 1e-5  # visible drift
    assert d["q_norm"][-1] > 10 * d["q_norm"][0]  # it grows with the products
    assert d["q_fixed_norm"].max() < 1e-6  # renormalised: float32 rounding, 6e-8
    assert rot.rotation_defects(rot.orthonormalize(d["R"]))[0] < 1e-14
    # The product turned by the right amount: the drift is in the shape, not the angle.
    expected = rot.axis_angle_to_matrix(lesson.SMALL_TURN[0], lesson.PRODUCTS * lesson.SMALL_TURN[1])
    assert rot.geodesic_angle(rot.orthonormalize(d["R"]), expected) < 1e-2


def test_q_and_minus_q_draw_the_same_cube_in_both_views():
    session, _, _ = shown("08", "one_to_one_or_two_to_one")
    views = session.scene().views
    assert len(views) == 2
    cubes = [
        [item.model for item in view.items if isinstance(item, sd.MeshItem) and item.mesh == "cube"] for view in views
    ]
    assert cubes[0] and len(cubes[0]) == len(cubes[1])
    for a, b in zip(*cubes):
        np.testing.assert_allclose(a, b, atol=1e-15)


def test_a_4x4_matrix_turns_moves_and_chains():
    lesson = module("08")
    R1, R2 = rot.rot_z(0.3), rot.rot_x(-1.1)
    t1, t2 = np.array([1.0, 2.0, 3.0]), np.array([-0.5, 0.2, 0.0])
    M = lesson.homogeneous(R1, t1) @ lesson.homogeneous(R2, t2)
    np.testing.assert_allclose(M, lesson.homogeneous(R1 @ R2, R1 @ t2 + t1), atol=1e-15)
    p = np.array([0.3, -0.2, 0.7])
    np.testing.assert_allclose(lesson.homogeneous(R1, t1) @ np.append(p, 1), np.append(R1 @ p + t1, 1), atol=1e-15)


def test_which_to_use_shows_the_joint_as_a_gimbal():
    session, _, _ = shown("08", "which_to_use")
    assert session.state.mode == "gimbal"


# --------------------------------------------------------------------------
# Lesson 09: the 1D table and the lerps of orientations
# --------------------------------------------------------------------------


def test_the_polynomial_goes_through_the_table_and_bends_away_outside_it():
    from scipy.interpolate import CubicSpline

    lesson = module("09")
    np.testing.assert_allclose(lesson.polynomial_through(lesson.X, lesson.F, lesson.X), lesson.F, atol=1e-9)
    inside = np.linspace(0, 6, 61)
    assert np.abs(lesson.polynomial_through(lesson.X, lesson.F, inside) - np.sin(inside)).max() < 0.05
    assert abs(lesson.polynomial_through(lesson.X, lesson.F, 6.6) - np.sin(6.6)) > 0.2  # "bends away outside"
    guesses = lesson.guesses(2.5)
    assert guesses["nearest"] in (lesson.F[2], lesson.F[3])
    assert guesses["linear"] == pytest.approx((lesson.F[2] + lesson.F[3]) / 2)
    assert guesses["spline"] == pytest.approx(float(CubicSpline(lesson.X, lesson.F, bc_type="natural")(2.5)))
    _, player, _ = shown("09", "polynomial_and_spline")
    assert f"polynomial {guesses['polynomial']:.4f}" in player.notes[0]


def test_matrix_lerp_and_quaternion_lerp_leave_the_rotations_at_the_snapshot():
    session, player, step = shown("09", "lerp_every_representation")
    assert session.state.settings(InterpolateSettings).t == pytest.approx(0.5)
    det, norm = numbers(player.notes[0])[:2]
    assert det == pytest.approx(0.5) and norm < 1.0


def test_rotation_vector_lerp_spaces_the_vectors_evenly_but_not_the_turn():
    lesson = module("09")
    v0, v1 = lesson.ROTVEC_ENDS
    assert np.linalg.norm(v0) == pytest.approx(np.linalg.norm(v1)) == pytest.approx(np.radians(170))  # same length
    steps = np.diff([lesson.rotvec_lerp(t) for t in np.linspace(0, 1, 11)], axis=0)
    np.testing.assert_allclose(np.linalg.norm(steps, axis=1), 0.1 * np.linalg.norm(v1 - v0), atol=1e-12)
    R0, R1 = rot.rotvec_to_matrix(v0), rot.rotvec_to_matrix(v1)
    measured = interpolation.measure("rotvec_lerp", R0, R1)
    assert measured.ratio > 3.0  # far from the direct turn
    _, player, step = shown("09", "rotation_vector_lerp")
    assert step.snapshot / 4.0 == 0.5 and player.notes[0].startswith("t = 0.50")
    middle = interpolation.interpolate("rotvec_lerp", R0, R1, 0.5)
    assert np.degrees(rot.geodesic_angle(middle, rot.slerp(R0, R1, 0.5))) > 170  # the picture: opposite slerp's
    assert np.linalg.norm(lesson.rotvec_lerp(0.5)) < 0.5 * np.linalg.norm(v0)  # "v(t) shortens"


def test_the_rotation_vector_steps_ends_are_the_labs_equal_rotvecs_preset():
    from viewer.modes import interpolate

    preset = interpolate.PRESETS["equal-rotvecs"]
    ends = [rot.rotvec_to_matrix(v) for v in module("09").ROTVEC_ENDS]
    np.testing.assert_allclose(ends[0], preset.R0, atol=1e-12)
    np.testing.assert_allclose(ends[1], preset.R1, atol=1e-12)


def test_the_long_way_is_longer_than_a_half_turn():
    lesson = module("09")
    q0, q1 = lesson.LONG_WAY_ENDS
    assert q0 @ q1 < 0
    R0, R1 = rot.quat_to_matrix(q0), rot.quat_to_matrix(q1)
    long_way = interpolation.measure("nlerp", R0, R1, shortest=False)
    assert long_way.path == pytest.approx(2 * np.pi - long_way.turn, abs=1e-3)


def test_nlerp_lags_at_the_constant_speed_snapshot():
    lesson = module("09")
    R0, R1 = np.eye(3), rot.axis_angle_to_matrix([1, 1, 0], np.radians(170))
    angle = {
        m: rot.geodesic_angle(R0, interpolation.interpolate(m, R0, R1, lesson.NLERP_MOMENT)) for m in ("slerp", "nlerp")
    }
    assert np.degrees(angle["slerp"] - angle["nlerp"]) > 5  # "it lags behind slerp's faint cube"
    at_half = [interpolation.interpolate(m, R0, R1, 0.5) for m in ("slerp", "nlerp")]
    assert rot.geodesic_angle(*at_half) < 1e-9  # "catches up at t = 0.5"


def test_slerps_arc_stays_on_the_unit_sphere_and_the_lerps_chord_goes_inside():
    from viewer.modes import interpolate, space

    lesson = module("09")
    session, player, step = shown("09", "slerps_arc_against_the_chord")  # t = 0.5
    assert session.state.mode == "space" and session.state.settings(space.SpaceSettings).paths == "lab"
    lab = session.state.settings(InterpolateSettings)
    assert lab.t == 0.5 and lab.methods() == ("slerp", "quat_lerp")
    R0, R1 = lesson.CHORD_ENDS
    np.testing.assert_allclose(lab.ends(), (R0, R1), atol=1e-12)
    assert "150^\\circ$ about x and $150^\\circ$ about y" in step.text
    np.testing.assert_allclose(R1, rot.axis_angle_to_matrix([0, 1, 0], np.radians(150.0)), atol=1e-12)
    sphere = session.scene().views[1].items  # the unit quaternions' view

    def drawn(method, kind):
        color = interpolate.COLORS[method]
        return [item for item in sphere if isinstance(item, kind) and np.allclose(item.color[:3], color)]

    (arc,), (chord,) = drawn("slerp", sd.Polyline), drawn("quat_lerp", sd.Polyline)
    q0, q1 = rot.matrix_to_quat(R0), rot.matrix_to_quat(R1)
    np.testing.assert_allclose(arc.points[[0, -1]], [q0[1:], q1[1:]], atol=1e-12)  # the lab's ends, both curves
    np.testing.assert_allclose(chord.points[[0, -1]], [q0[1:], q1[1:]], atol=1e-12)
    # the sphere draws (x, y, z); with w from the lab's quaternions the arc is on |q| = 1, the chord inside
    paths = space.lab_paths(lab.start_wxyz, lab.end_wxyz, "ZYX", True, True, lab.methods())
    arc_q, chord_q = paths["slerp"].q, paths["quat_lerp"].q
    np.testing.assert_allclose(arc_q[:, 1:], arc.points, atol=1e-12)
    np.testing.assert_allclose(chord_q[:, 1:], chord.points, atol=1e-12)
    assert np.abs(np.linalg.norm(arc_q, axis=1) - 1.0).max() < 1e-12
    deepest = np.linalg.norm(chord_q, axis=1)
    assert deepest.argmin() == (len(deepest) - 1) // 2 and deepest.min() < 0.75  # at t = 0.5, well inside
    (arc_now,), (chord_now,) = (
        [item.model[:3, 3] for item in drawn(m, sd.MeshItem) if item.mesh == "dot"] for m in ("slerp", "quat_lerp")
    )
    assert np.linalg.norm(chord_now - arc_now) > 0.1  # the two points apart in the sphere ...
    cosine = arc_now @ chord_now / (np.linalg.norm(arc_now) * np.linalg.norm(chord_now))
    assert cosine == pytest.approx(1.0)  # ... on one line from the middle: the chord's q normalised is slerp's
    t, arc_norm, chord_norm, apart, dot, t_deepest, depth = numbers(player.notes[0]) + numbers(player.notes[1])
    assert (t, arc_norm, apart, t_deepest) == (0.5, 1.0, 0.0, 0.5)
    assert chord_norm == pytest.approx(deepest.min(), abs=5e-4) and depth == pytest.approx(deepest.min(), abs=5e-4)
    assert dot == pytest.approx(q0 @ q1, abs=5e-4)
    # in the ball the two points meet at t = 0.5 and part on the way (the first note's distance)
    for moment, meet in ((0.5, True), (0.25, False)):
        session, player, _ = shown("09", "slerps_arc_against_the_chord", moment * lesson.CHORD_SECONDS)
        ball = session.scene().views[0].items
        points = [
            item.model[:3, 3]
            for m in ("slerp", "quat_lerp")
            for item in ball
            if isinstance(item, sd.MeshItem)
            and item.mesh == "dot"
            and np.allclose(item.color[:3], interpolate.COLORS[m])
        ]
        R_arc, R_chord = (rot.rotvec_to_matrix(v) for v in points)
        measured = np.degrees(rot.geodesic_angle(R_arc, R_chord))
        assert measured == pytest.approx(numbers(player.notes[0])[3], abs=0.05)
        assert measured < 1e-6 if meet else measured > 3.0


# --------------------------------------------------------------------------
# Lesson 10: exp, the log's cases, R^t
# --------------------------------------------------------------------------


def test_rodrigues_written_out_is_the_exp():
    lesson = module("10")
    theta = np.linalg.norm(lesson.V)
    np.testing.assert_allclose(
        lesson.rodrigues_matrix(lesson.V / theta, theta), rot.rotvec_to_matrix(lesson.V), atol=1e-15
    )
    session, _, _ = shown("10", "exp")
    np.testing.assert_allclose(rot.matrix_to_rotvec(session.state.orientation), lesson.V, atol=1e-12)


def test_the_half_turns_first_column_is_zero_and_the_longest_gives_omega():
    lesson = module("10")
    u = lesson.HALF_TURN_AXIS
    R = rot.axis_angle_to_matrix(u, np.pi)
    assert abs(np.trace(R) + 1) < 1e-12
    lengths = np.linalg.norm(R + np.eye(3), axis=0)
    assert lengths[0] < 1e-12  # "here column 1 is zero"
    np.testing.assert_allclose(lengths, 2 * np.abs(u), atol=1e-12)  # column j is 2 omega_j omega
    _, player, _ = shown("10", "log_case_half_turn")
    assert player.notes[1].startswith(r"column 3 normalised: $\omega$ = (+0.000, +0.600, +0.800)")


def test_t_equal_2_turns_twice():
    lesson = module("10")
    session, _, step = shown("10", "beyond_zero_and_one")
    R2 = rot.slerp(lesson.R0_OUT, lesson.R1_OUT, 2.0)
    np.testing.assert_allclose(session.state.orientation, R2, atol=1e-12)  # the picture is at t = 2
    assert np.degrees(rot.geodesic_angle(lesson.R0_OUT, R2)) == pytest.approx(2 * lesson.TURN_DEG)
    np.testing.assert_allclose(R2, lesson.R1_OUT @ lesson.R0_OUT.T @ lesson.R1_OUT, atol=1e-12)
    assert 2 * lesson.TURN_DEG < 180  # so the geodesic angle is not folded back


# --------------------------------------------------------------------------
# Exercises 11-14: their pictures and hints
# --------------------------------------------------------------------------


def test_the_rodrigues_sweep_is_pictured_at_the_half_turn():
    _, player, _ = shown("11", "all_the_way_round")
    assert "angle = 180 deg" in player.notes


def test_the_matrix_log_step_half_turn_has_a_trace_that_is_not_exactly_minus_one():
    _, player, step = shown("12", "half_turn")
    assert "tr R == -1 is False" in player.notes[-1] and "tolerance" in step.text


STUDENT_TESTING_THE_TRACE_EXACTLY = """
    tr = np.trace(R)
    if np.allclose(R, np.eye(3)):
        return np.zeros(3)
    if tr == -1:
        i = int(np.argmax(np.diag(R)))
        return np.pi * (R[:, i] + np.eye(3)[:, i]) / np.sqrt(2 * (1 + R[i, i]))
    theta = np.arccos((tr - 1) / 2)
    return theta * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * np.sin(theta))
"""


def test_a_student_who_tests_the_trace_exactly_is_told_so(tmp_path):
    text = path_of("12").read_text(encoding="utf-8")
    body = textwrap.indent(textwrap.dedent(STUDENT_TESTING_THE_TRACE_EXACTLY).strip("\n"), "    ") + "\n"
    solved, count = re.subn(r"    raise NotImplementedError\(.*\)\n", lambda m: body, text)
    assert count == 1
    path = tmp_path / "my_log.py"
    path.write_text(solved, encoding="utf-8")
    lines = []
    with np.errstate(invalid="ignore"):
        check_file(path, out=lines.append)
    failed = {line.split(":")[0].strip()[6:]: line for line in lines if line.startswith("  FAIL")}
    assert set(failed) == {"a half-turn about (1, 1, 0)/sqrt(2) (case ii)", "a half-turn about (0, 0.6, 0.8) (case ii)"}
    nan, zero = failed.values()
    assert "NaN" in nan and "tr R == -1 is False" in nan and "abs(tr R + 1) < 1e-12" in nan
    assert "zero vector" in zero and "tr R == -1 misses it" in zero
    # The traces the hints print are what float64 gives: one a hair below -1, one above.
    traces = [np.trace(exercises._half_turn(axis)) for axis in ([1, 1, 0], [0.0, 0.6, 0.8])]
    assert traces[0] < -1 < traces[1] and repr(float(traces[0])) in nan


def test_slerp_exercise_says_where_nlerp_would_lag():
    _, player, step = shown("13", "along_the_arc")
    slerp_deg, nlerp_deg = numbers(player.notes[-1])[1:3]
    assert nlerp_deg < slerp_deg and "lag behind" in step.text


def test_at_the_lock_15_90_0_is_the_same_matrix():
    _, player, _ = shown("14", "at_the_lock")
    assert numbers(player.notes[-1])[-1] < 1e-15
