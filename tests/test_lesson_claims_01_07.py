r"""What the captions of lessons 01-07 claim, measured on the objects the steps draw (issue 22).

A number in a caption's text (the docstring) is checked here against what the
lesson computes; a number in a note (``s.say``) is computed by the lesson and
checked here against an independent computation.  The matrices a caption lays
out in LaTeX (``\begin{bmatrix} ... \end{bmatrix}``) are read back and compared
with ``viewer.rotations``, so a sign typed wrong in a caption fails a test.
"""

import re

import numpy as np
import pytest

from lesson_files import lesson_file, on_step
from lesson_files import lesson_module as module
from viewer import rotations as rot
from viewer import scene as sd
from viewer.lesson_player import load_lesson


def step(prefix, name):
    """(index, Step) of the step called ``name`` in lesson ``prefix``."""
    steps = load_lesson(lesson_file(prefix)).steps
    index = next(i for i, s in enumerate(steps) if s.name == name)
    return index, steps[index]


def on(prefix, name, t=None):
    """(session, player) at step ``name``, ``t`` seconds in (default: the step's snapshot moment)."""
    session, player, _ = on_step(prefix, name, t)
    return session, player


def items(session, kind, view=None):
    views = session.scene().views if view is None else [session.scene().views[view]]
    return [item for v in views for item in v.items if isinstance(item, kind)]


def cube_rotations(session, view):
    """The rotation of every cube body drawn in ``view`` (model = R scaled)."""
    out = []
    for item in items(session, sd.MeshItem, view):
        if item.mesh == "cube":
            M = item.model[:3, :3]
            out.append((M / np.linalg.norm(M[:, 0]), item.color[3]))
    return out


def numbers(text):
    return [float(x) for x in re.findall(r"[-+]?\d+\.\d+(?:e[-+]\d+)?", text)]


# -- LaTeX matrices read back ------------------------------------------------------------------------


def bmatrices(text):
    """Every \\begin{bmatrix}...\\end{bmatrix} in ``text`` as a list of rows of entry strings."""
    found = re.findall(r"\\begin\{bmatrix\}(.*?)\\end\{bmatrix\}", text)
    return [[[entry.strip() for entry in row.split("&")] for row in body.split(r"\\")] for body in found]


def evaluate(matrix, values):
    """A matrix of entries like ``-\\sin\\theta``, ``u_y``, ``0`` with ``values`` for the symbols."""

    def entry(e):
        sign = -1.0 if e.startswith("-") else 1.0
        e = e.lstrip("-").strip()
        return sign * (float(e) if re.fullmatch(r"\d+", e) else values[e])

    return np.array([[entry(e) for e in row] for row in matrix])


def trig(symbol, angle):
    return {rf"\cos\{symbol}": np.cos(angle), rf"\sin\{symbol}": np.sin(angle)}


# -- lesson 01 ---------------------------------------------------------------------------------------


def test_lesson_01_the_turn_from_a_to_b_is_written_in_as_frame_and_a_is_not_the_identity():
    L = module("01")
    assert rot.geodesic_angle(L.A, np.eye(3)) > np.radians(30)  # with A = I the two products agree
    assert np.abs(L.R_IN_A - L.R_IN_WORLD).max() > 0.3, "R_A^T R_B and R_B R_A^T must look different"
    np.testing.assert_allclose(L.A @ L.R_IN_A, L.B, atol=1e-12)  # B = A (A^T B)
    np.testing.assert_allclose(L.R_IN_WORLD @ L.A, L.B, atol=1e-12)  # B = (B A^T) A
    u_a, angle_a = rot.matrix_to_axis_angle(L.R_IN_A)
    u_w, angle_w = rot.matrix_to_axis_angle(L.R_IN_WORLD)
    assert angle_a == pytest.approx(angle_w, abs=1e-12)  # the same turn: the same angle
    np.testing.assert_allclose(u_w, L.A @ u_a, atol=1e-12)  # its axis, A's coordinates turned to the world's


def test_lesson_01_the_rotation_between_is_slerp_and_its_note_is_the_turn_in_as_frame():
    L = module("01")
    middle, _ = on("01", "the_rotation_between", 1.5)  # ease(1.5, 0, 3) = 0.5
    np.testing.assert_allclose(middle.state.orientation, rot.slerp(L.A, L.B, 0.5), atol=1e-12)
    end, player = on("01", "the_rotation_between")
    np.testing.assert_allclose(end.state.orientation, L.B, atol=1e-12)  # the snapshot: the whole turn
    u, angle = rot.matrix_to_axis_angle(L.A.T @ L.B)
    stated = numbers(player.notes[0])
    assert stated[0] == pytest.approx(np.degrees(angle), abs=0.05)
    np.testing.assert_allclose(stated[1:4], u, atol=0.005)
    # the black axis line is drawn in the world: along A u
    line = max((p for p in items(end, sd.Polyline) if p.color[:3] == (0.1, 0.1, 0.12)), key=lambda p: len(p.points))
    direction = line.points[-1] - line.points[0]
    assert abs(direction @ (L.A @ u)) / np.linalg.norm(direction) == pytest.approx(1.0, abs=1e-9)


def test_lesson_01_only_r_a_times_r_a_t_r_b_reaches_r_b_in_the_picture():
    L = module("01")
    session, player = on("01", "the_same_turn_in_the_world")
    (ghost_left, a0), (left, a1) = cube_rotations(session, 0)
    (ghost_right, _), (right, _) = cube_rotations(session, 1)
    assert a0 < 1 and a1 == 1
    np.testing.assert_allclose(ghost_left, L.B, atol=1e-9)
    np.testing.assert_allclose(ghost_right, L.B, atol=1e-9)
    assert np.degrees(rot.geodesic_angle(left, L.B)) < 1e-6
    wrong = np.degrees(rot.geodesic_angle(right, L.B))
    assert wrong > 30.0  # far from B: the class sees the orange body miss the see-through one
    stated = numbers(player.notes[1])
    assert stated == pytest.approx([0.0, round(wrong, 1)], abs=0.05)
    first = numbers(player.notes[0])
    assert first[0] == first[4]  # the same angle twice
    np.testing.assert_allclose(first[5:8], L.A @ np.array(first[1:4]), atol=0.02)  # = R_A u


def test_lesson_01_the_same_rotation_elsewhere_turns_as_far_as_from_a_to_b():
    _, player = on("01", "same_rotation_elsewhere")
    a, b = numbers(player.notes[0])
    assert a == b


DOF_EXAMPLES = [
    ("degrees_of_freedom_moving", "TRANSLATIONS", [1, 2, 3]),
    ("degrees_of_freedom_turning", "ROTATIONS", [1, 2, 3, 6]),
]


def pose_vector(pose, p):
    at, R = pose(np.asarray(p, dtype=float))
    return np.concatenate([at, R.ravel()])


@pytest.mark.parametrize("name, examples, counts", DOF_EXAMPLES)
def test_lesson_01_each_examples_parameters_are_independent(name, examples, counts):
    """A degree of freedom is an independent parameter: the pose's Jacobian has full rank, the count shown."""
    L = module("01")
    shown = getattr(L, examples)
    assert [n for _, n, _ in shown] == counts
    rng = np.random.default_rng(7)
    for pose, n, _ in shown:
        p = rng.uniform(-0.6, 0.6, n)
        h = 1e-6
        jacobian = np.column_stack(
            [(pose_vector(pose, p + h * e) - pose_vector(pose, p - h * e)) / (2 * h) for e in np.eye(n)]
        )
        assert np.linalg.matrix_rank(jacobian, tol=1e-6) == n, pose.__name__
    session, player = on("01", name)
    labels = [item.text for item in items(session, sd.Label) if "DOF" in item.text]
    assert labels == [f"{n} DOF" for _, n, _ in shown]
    assert player.notes[0] == "left to right: " + ";  ".join(f"{what}: {n} DOF" for _, n, what in shown)


def test_lesson_01_the_trails_are_a_line_a_patch_and_a_cloud():
    """The picture's point: the gray trail of a 1-DOF slide spans 1 dimension, on a plane 2, in space 3."""
    session, _ = on("01", "degrees_of_freedom_moving")
    for view, dimension in enumerate([1, 2, 3]):
        trail = max((p for p in items(session, sd.Polyline, view) if len(p.points) > 100), key=lambda p: len(p.points))
        spread = np.linalg.svd(trail.points - trail.points.mean(axis=0), compute_uv=False)
        assert int(np.sum(spread > 0.05 * spread[0])) == dimension, (view, spread)


def test_lesson_01_notation_the_cross_product_matrix_as_typeset():
    _, the_step = step("01", "notation")
    (matrix,) = bmatrices(the_step.text)
    u = np.array([0.3, -0.5, 0.8])
    typed = evaluate(matrix, {"u_x": u[0], "u_y": u[1], "u_z": u[2]})
    np.testing.assert_array_equal(typed, rot.skew(u))
    v = np.array([0.2, 0.7, -0.4])
    np.testing.assert_allclose(typed @ v, np.cross(u, v), atol=1e-15)
    assert "R_{32}" in the_step.text and "row 3, column 2" in the_step.text
    _, player = on("01", "notation")
    stated = numbers(player.notes[0])
    np.testing.assert_allclose(stated[6:9], stated[9:12], atol=0.006)  # [u]_x v and u x v, as shown


# -- lesson 02 ---------------------------------------------------------------------------------------


def test_lesson_02_the_typeset_rx_ry_rz_are_the_viewers():
    _, the_step = step("02", "basic_rotations")
    typed = bmatrices(the_step.text)
    assert len(typed) == 3
    theta = 0.7
    for matrix, basic in zip(typed, (rot.rot_x, rot.rot_y, rot.rot_z)):
        np.testing.assert_allclose(evaluate(matrix, trig("theta", theta)), basic(theta), atol=1e-15)


def test_lesson_02_each_basic_rotation_carries_the_next_axis_in_cyclic_order():
    L = module("02")
    theta = np.radians(30.0)
    for axis, (_, basic, _) in enumerate(L.BASIC):
        moved, towards = L.carried(axis)
        turned = basic(theta) @ np.eye(3)[moved]
        assert turned[towards] == pytest.approx(np.sin(theta))  # towards the next axis: +sin there
    assert L.carried(1) == (2, 0)  # R_y: z to x, so +sin in row 1, column 3, above the diagonal
    assert rot.rot_y(theta)[0, 2] > 0 > rot.rot_y(theta)[2, 0]
    assert rot.rot_x(theta)[2, 1] > 0 and rot.rot_z(theta)[1, 0] > 0  # below the diagonal
    session, player = on("02", "basic_rotations")
    assert numbers(player.notes[0]) == [0.5, 0.5, 0.5]
    assert re.findall(r"_\{(\d\d)\}", player.notes[0]) == ["32", "13", "21"]


def test_lesson_02_the_typeset_zxz_product_is_the_euler_matrix():
    _, the_step = step("02", "zxz")
    first, second, third = bmatrices(the_step.text)
    a, b, c = np.radians([40.0, 60.0, 30.0])
    product = evaluate(first, trig("alpha", a)) @ evaluate(second, trig("beta", b)) @ evaluate(third, trig("gamma", c))
    np.testing.assert_allclose(product, rot.euler_to_matrix([a, b, c], "ZXZ"), atol=1e-15)
    session, _ = on("02", "zxz")
    np.testing.assert_allclose(session.state.orientation, product, atol=1e-12)


def test_lesson_02_twelve_orders_no_axis_twice_in_a_row():
    L = module("02")
    orders = L.allowed_orders()
    assert len(orders) == 3 * 2 * 2 == 12
    assert set(orders) == set(rot.EULER_ORDERS)
    assert sum(len(set(o)) == 3 for o in orders) == 6 and sum(o[0] == o[2] for o in orders) == 6
    _, the_step = step("02", "twelve_orders")
    assert r"3 \cdot 2 \cdot 2 = 12" in the_step.text and "Six use" in the_step.text
    session, player = on("02", "twelve_orders")
    ((left, _),) = cube_rotations(session, 0)
    ((right, _),) = cube_rotations(session, 1)
    assert rot.geodesic_angle(left, right) < 1e-9  # XXY has two numbers only
    assert numbers(player.notes[1])[0] < 1e-9
    assert player.notes[0].startswith("12 orders: 6 Tait-Bryan") and "6 proper" in player.notes[0]


def test_lesson_02_extrinsic_zyx_is_rx_ry_rz_and_intrinsic_xyz_reversed():
    a, b, c = np.radians([30.0, 30.0, 40.0])
    extrinsic = rot.euler_to_matrix([a, b, c], "ZYX", intrinsic=False)
    np.testing.assert_allclose(extrinsic, rot.rot_x(c) @ rot.rot_y(b) @ rot.rot_z(a), atol=1e-12)
    session, player = on("02", "intrinsic_or_extrinsic")
    ((left, _),) = cube_rotations(session, 0)
    ((right, _),) = cube_rotations(session, 1)
    np.testing.assert_allclose(left, rot.rot_z(a) @ rot.rot_y(b) @ rot.rot_x(c), atol=1e-9)
    np.testing.assert_allclose(right, extrinsic, atol=1e-9)
    assert numbers(player.notes[0])[0] < 1e-9


def test_lesson_02_the_practice_note_is_row_1_of_m():
    session, player = on("02", "the_practice_scene")  # snapshot t = 1 s: xang = 1 rad
    stated = numbers(player.notes[0])
    assert stated[:2] == [1.0, pytest.approx(np.degrees(1.0), abs=0.05)]
    M = rot.rot_z(np.radians(30)) @ rot.rot_y(np.radians(30)) @ rot.rot_x(1.0)
    np.testing.assert_allclose(stated[2:], M[0], atol=5e-4)


def distance_to_polyline(p, points):
    """The distance from the point p to the polyline through ``points`` (n, 3)."""
    a, b = points[:-1], points[1:]
    d = b - a
    s = np.clip(np.einsum("ij,ij->i", p - a, d) / np.maximum(np.einsum("ij,ij->i", d, d), 1e-30), 0.0, 1.0)
    return float(np.linalg.norm(a + s[:, None] * d - p, axis=1).min())


def test_lesson_03_at_the_lock_the_box_draws_the_line_of_one_orientation_through_the_sweeps_jump():
    from viewer.modes import space

    L = module("03")
    session, player = on("03", "the_lock_line")  # at the lock
    assert session.state.mode == "space"
    R = session.state.orientation
    assert np.degrees(rot.matrix_to_euler(R, "ZYX"))[1] == pytest.approx(90.0, abs=1e-6)
    line = lines_of(session, 2, space.LOCK_LINE_COLOR)
    assert line and all(piece.xray for piece in line)
    assert "locked: this whole line is one orientation" in {item.text for item in items(session, sd.Label, 2)}
    for piece in line:  # every triple drawn on it is the orientation shown
        triples = np.degrees(piece.points + [0.0, space.box_offset("ZYX"), 0.0])
        np.testing.assert_allclose(
            rot.euler_to_matrix(np.radians(triples), "ZYX"), np.broadcast_to(R, (len(triples), 3, 3)), atol=1e-9
        )
    triples = re.findall(r"\((-?\d+), (-?\d+), (-?\d+)\)", player.notes[0])
    arrives, at_lock, leaves = np.array(triples, dtype=float)
    assert arrives[1] == at_lock[1] == leaves[1] == 90.0
    assert np.abs(arrives - leaves).max() > 90.0  # the angles jump ...
    for triple in (arrives, at_lock, leaves):  # ... along the line drawn
        p = space.box_points(triple, "ZYX")
        assert min(distance_to_polyline(p, piece.points) for piece in line) < np.radians(0.6)
    near = [on("03", "the_lock_line", L.LINE_AT_LOCK_S + dt)[0] for dt in (-0.05, 0.05)]  # either side of it
    turned = np.degrees(rot.geodesic_angle(*(session.state.orientation for session in near)))
    boxed = [space.status(session.state, session.state.settings(space.SpaceSettings))["euler_box"] for session in near]
    assert turned < 7.0 and np.degrees(np.abs(np.subtract(*boxed)).max()) > 170.0  # ... the body barely moves
    away, _ = on("03", "the_lock_line", 0.0)  # the sweep's start: 80 deg from the lock, no line
    assert np.degrees(rot.matrix_to_euler(away.state.orientation, "ZYX"))[1] == pytest.approx(10.0, abs=1e-6)
    assert not lines_of(away, 2, space.LOCK_LINE_COLOR)


# -- lesson 04 ---------------------------------------------------------------------------------------


def test_lesson_04_the_rotation_vectors_length_is_the_angle_in_radians():
    _, the_step = step("04", "axis_times_angle")
    assert f"theta = {np.radians(100.0):.2f}$" in the_step.text.replace("\\", "")
    assert "1.75 world units" in the_step.text and f"{np.radians(100.0):.2f}" == "1.75"
    session, player = on("04", "axis_times_angle")
    assert numbers(player.notes[0])[-1] == pytest.approx(np.radians(100.0), abs=5e-4)


def test_lesson_04_the_2d_angle_jumps_from_179_to_minus_179_in_the_picture():
    L = module("04")
    assert [L.wrapped(a) for a in (179.0, 180.0, 181.0, 540.0, -180.0)] == [179.0, 180.0, -179.0, 180.0, 180.0]
    session, player = on("04", "the_jump_at_180")
    ends = []
    for view in (0, 1):
        arc = next(p for p in items(session, sd.Polyline, view) if p.width == 5.0)
        start = arc.points[0]
        assert np.degrees(np.arctan2(start[1], start[0])) == pytest.approx(0.0, abs=1e-9)  # measured from x
        swept = np.unwrap(np.arctan2(arc.points[:, 1], arc.points[:, 0]))
        ends.append(np.degrees(swept[-1]))
        ((body, _),) = cube_rotations(session, view)
        ends.append(np.degrees(np.arctan2(body[1, 0], body[0, 0])))
    (left_arc, left_body, right_arc, right_body) = ends
    assert left_arc == pytest.approx(179.0) and right_arc == pytest.approx(-179.0)  # the readouts jump 358
    assert np.radians(abs(left_body - (right_body + 360.0))) == pytest.approx(np.radians(2.0))  # the bodies: 2
    labels = [item.text for item in items(session, sd.Label) if "theta" in item.text]
    assert labels == [r"$\theta = 179^\circ$", r"$\theta = -179^\circ$"]
    assert numbers(player.notes[0].replace("$^\\circ$", ".0")) == [2.0, 179.0, -179.0, 358.0]


def test_lesson_04_the_flip_snapshot_is_after_the_flip():
    session, player = on("04", "the_flip_at_pi")
    v = rot.matrix_to_rotvec(session.state.orientation)
    assert np.degrees(rot.geodesic_angle(session.state.orientation, np.eye(3))) < 180.0
    assert v[0] < -2.9  # the snapshot shows v on the -x side: past the jump


def spheres_of(session, view, color):
    """The centres of the marker spheres of ``color`` drawn in ``view`` (model = translate, scale)."""
    return [
        item.model[:3, 3]
        for item in items(session, sd.MeshItem, view)
        if item.mesh == "dot" and np.allclose(item.color[:3], color[:3])
    ]


def lines_of(session, view, color):
    return [item for item in items(session, sd.Polyline, view) if np.allclose(item.color[:3], color[:3])]


def test_lesson_04_in_the_ball_the_point_leaves_at_one_side_and_comes_back_at_the_other():
    from viewer.lesson import BLACK, TEAL
    from viewer.modes import space

    L = module("04")
    _, the_step = step("04", "the_flip_in_the_ball")
    start, end = L.BALL_TURN
    assert f"from ${start:.0f}^\\circ$" in the_step.text and f"to ${end:.0f}^\\circ$" in the_step.text
    assert start < 180.0 < end and np.linalg.norm(L.BALL_AXIS) == pytest.approx(1.0)
    session, player = on("04", "the_flip_in_the_ball")  # the end: the whole path drawn
    before, after = spheres_of(session, 0, TEAL)  # the turns at 179 and 181 deg, in the ball
    assert before @ after < 0 and before @ after / (np.linalg.norm(before) * np.linalg.norm(after)) < -0.999
    assert min(np.linalg.norm(before), np.linalg.norm(after)) > np.pi - np.radians(1.01)  # both at the surface
    (q_path,) = lines_of(session, 1, BLACK)  # the quaternion does not jump: one piece, ending at q now (w < 0)
    q = space.shown_quaternion(session.state)
    assert q[0] < 0 and np.linalg.norm(q_path.points[-1] - q[1:]) < 1e-9
    assert np.abs(np.diff(q_path.points, axis=0)).max() < 0.05
    pieces = lines_of(session, 0, BLACK)  # the path so far, cut where it leaves the ball
    assert len(pieces) == 2
    assert np.linalg.norm(pieces[0].points[-1]) > np.pi - 0.03 and np.linalg.norm(pieces[1].points[0]) > np.pi - 0.03
    assert pieces[0].points[-1] @ pieces[1].points[0] < 0  # out at one side, back at the other
    stated = numbers(player.notes[1])
    np.testing.assert_allclose(stated[:3], before, atol=5e-4)
    np.testing.assert_allclose(stated[3:6], after, atol=5e-4)
    # the orientation's own point jumps across the half-turn, in two frames 0.2 s apart
    v0, v1 = (
        rot.matrix_to_rotvec(on("04", "the_flip_in_the_ball", t)[0].state.orientation)
        for t in (L.BALL_SECONDS / 2 - 0.1, L.BALL_SECONDS / 2 + 0.1)
    )
    assert v0 @ L.BALL_AXIS > 3.0 and v1 @ L.BALL_AXIS < -3.0


# -- lesson 05 ---------------------------------------------------------------------------------------


def test_lesson_05_column_labels_are_one_based_at_the_columns():
    session, _ = on("05", "columns_are_axes")
    R = session.state.orientation
    labels = {item.text: item.position for item in items(session, sd.Label) if item.text.startswith("column")}
    assert sorted(labels) == ["column 1: $x'$", "column 2: $y'$", "column 3: $z'$"]
    for j, name in enumerate(sorted(labels)):
        np.testing.assert_allclose(labels[name], 1.05 * R[:, j], atol=1e-12)
    # the note prints the columns, each named for the axis it is (x' first), not the rows
    _, player = on("05", "columns_are_axes")
    for j, axis in enumerate("xyz"):
        printed = player.notes[0].split(f"column {j + 1} (${axis}'$) = ")[1].split(")")[0].strip("(")
        np.testing.assert_allclose([float(v) for v in printed.split(",")], R[:, j], atol=6e-4)


def test_lesson_05_rr_t_is_the_identity_to_about_1e_16():
    session, player = on("05", "orthonormal_live")
    orthogonality, det = numbers(player.notes[1])
    assert orthogonality < 1e-15 and det == pytest.approx(1.0, abs=1e-14)


def test_lesson_05_a_product_of_the_drawn_rotations_is_a_rotation():
    L = module("05")
    session, player = on("05", "closed_under_products")
    drawn = [cube_rotations(session, view)[0][0] for view in range(3)]
    np.testing.assert_allclose(drawn[0] @ drawn[1], drawn[2], atol=1e-9)  # the third is the product
    assert rot.geodesic_angle(drawn[2], drawn[0]) > 0.5 and rot.geodesic_angle(drawn[2], drawn[1]) > 0.5
    product = L.R1 @ L.R2
    assert np.abs(product.T @ product - np.eye(3)).max() < 1e-15
    assert np.linalg.det(product) == pytest.approx(1.0, abs=1e-15)
    for note in player.notes:
        orthogonality, det = numbers(note)[-2:]
        assert orthogonality < 1e-15 and det == pytest.approx(1.0, abs=1e-14)


# -- lesson 06 ---------------------------------------------------------------------------------------


def test_lesson_06_the_caption_names_its_axis_and_angle():
    L = module("06")
    np.testing.assert_allclose(3 * L.U, [1, 2, 2], atol=1e-15)
    assert np.degrees(L.THETA) == pytest.approx(120.0)
    _, the_step = step("06", "the_formula")
    (matrix,) = bmatrices(the_step.text)
    np.testing.assert_array_equal(evaluate(matrix, {"u_x": L.U[0], "u_y": L.U[1], "u_z": L.U[2]}), rot.skew(L.U))


# -- lesson 07 ---------------------------------------------------------------------------------------


def quaternion_term(term):
    """A product of the units in text (``-ijk``, ``i^2``, ``-1``) as a quaternion."""
    units = {"1": np.eye(4)[0], "i": np.eye(4)[1], "j": np.eye(4)[2], "k": np.eye(4)[3]}
    term = term.strip()
    sign = -1.0 if term.startswith("-") else 1.0
    term = re.sub(r"(\w)\^2", r"\1\1", term.lstrip("-"))
    q = units["1"]
    for letter in term:
        q = rot.quat_multiply(q, units[letter])
    return sign * q


def test_lesson_07_the_typeset_rules_of_i_j_k_hold():
    _, the_step = step("07", "i_j_k")
    display = re.search(r"\$\$(.*?)\$\$", the_step.text).group(1)
    chains = [c for c in re.split(r",|\\qquad", display.replace(r"\;", "")) if c.strip()]
    assert len(chains) == 7
    for chain in chains:
        values = [quaternion_term(term) for term in chain.split("=")]
        for value in values[1:]:
            np.testing.assert_array_equal(value, values[0], err_msg=chain)
    session, player = on("07", "i_j_k")
    assert all(v == [-1.0, 0.0, 0.0, 0.0] for v in np.reshape(numbers(player.notes[0]), (4, 4)).tolist())
    ij, ji = np.reshape(numbers(player.notes[1]), (2, 4))
    assert ij.tolist() == [0, 0, 0, 1] and ji.tolist() == [0, 0, 0, -1]


def test_lesson_07_ij_against_ji_the_orders_differ_only_in_the_k_part():
    L = module("07")
    c = s = np.sin(np.pi / 4)
    xy, yx = L.times(L.QX, L.QY), L.times(L.QY, L.QX)
    np.testing.assert_allclose(xy, [c * c, c * s, c * s, s * s], atol=1e-15)  # c^2 + cs (i + j) + s^2 ij
    np.testing.assert_allclose(xy - yx, [0, 0, 0, 2 * s * s], atol=1e-15)  # s^2 (ij - ji) = 2 s^2 k
    session, player = on("07", "ij_against_ji")
    ((left, _),) = cube_rotations(session, 0)
    ((right, _),) = cube_rotations(session, 1)
    apart = np.degrees(rot.geodesic_angle(left, right))
    assert apart > 90.0  # two orientations, plainly different
    assert numbers(player.notes[1])[0] == pytest.approx(apart, abs=0.05)


def test_lesson_07_q_p_q_inverse_is_q_p_q_conjugate_for_a_unit_q():
    session, player = on("07", "turning_a_vector")  # the end: 120 deg about y
    q = rot.axis_angle_to_quat([0, 1, 0], np.radians(120.0))
    np.testing.assert_allclose(rot.quat_inverse(q), rot.quat_conjugate(q), atol=1e-15)
    stated = numbers(player.notes[0])
    p = np.array([1.0, 0.3, 0.0])
    np.testing.assert_allclose(stated[4:8], np.concatenate([[0.0], rot.rot_y(np.radians(120.0)) @ p]), atol=5e-4)
    assert stated[8] < 1e-15


def test_lesson_07_the_complex_number_analogy_turns_by_a_quarter():
    session, player = on("07", "complex_numbers")
    arrows = {item.text: item.position for item in items(session, sd.Label)}
    z, iz, minus_z = (arrows[name][:2] for name in ("$z$", "$iz$", "$i^2 z = -z$"))
    assert np.degrees(np.arctan2(z[0] * iz[1] - z[1] * iz[0], z @ iz)) == pytest.approx(90.0)
    np.testing.assert_allclose(minus_z, -z, atol=1e-12)
    assert player.notes[0].endswith("$i^2$ = -1")


def test_lesson_07_half_angles_a_quarter_turn_about_z():
    _, player = on("07", "half_angles")
    stated = numbers(player.notes[0])
    np.testing.assert_allclose(stated[:4], [np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)], atol=5e-4)
    assert stated[4] == pytest.approx(1.0, abs=1e-6)


def test_lesson_07_q_and_minus_q_both_drawn_and_a_full_turn_takes_q_to_minus_q():
    from viewer.lesson import BLACK
    from viewer.modes import space

    L = module("07")
    q = rot.axis_angle_to_quat(L.COVER_AXIS, L.COVER_ANGLE)
    np.testing.assert_allclose(q, [0.5, 0.5, 0.5, 0.5], atol=1e-15)  # the caption's (1/2, 1/2, 1/2, 1/2)
    shown = {}
    for sign, t in ((1.0, 1.0), (-1.0, 4.5)):  # q first, then -q after half the step
        session, player = on("07", "q_and_minus_q_among_all_rotations", t)
        np.testing.assert_allclose(space.shown_quaternion(session.state), sign * q, atol=1e-12)
        labels = {item.text for item in items(session, sd.Label, 1)}
        assert (
            f"q = {space.quaternion_text(sign * q)}" in labels and f"-q = {space.quaternion_text(-sign * q)}" in labels
        )
        shown[sign] = session.state.orientation, spheres_of(session, 0, space.NOW_COLOR)
        solid = spheres_of(session, 1, space.NOW_COLOR)  # w >= 0: the solid one, at q's place either way
        np.testing.assert_allclose(solid, [q[1:]], atol=1e-12)
        rings = [p for p in lines_of(session, 1, space.NOW_COLOR) if len(p.points) == 25]  # w < 0: a ring at -q
        assert len(rings) == 1 and np.allclose(rings[0].points.mean(axis=0), -q[1:], atol=0.02)
        (path,) = lines_of(session, 1, BLACK)  # the full turn on from q: it ends at -q
        np.testing.assert_allclose(path.points[0], q[1:], atol=1e-9)
        np.testing.assert_allclose(path.points[-1], -q[1:], atol=1e-9)
        assert numbers(player.notes[1])[4:8] == pytest.approx(list(-q), abs=5e-4)
    np.testing.assert_allclose(shown[1.0][0], shown[-1.0][0], atol=1e-12)  # one rotation
    np.testing.assert_allclose(shown[1.0][1], shown[-1.0][1], atol=1e-12)  # one point in the ball


def test_lesson_05_the_flipped_axis_of_the_mirror_shows_through_its_cube(headless):
    """det R = 1 step: the one difference between the two bodies, the mirrored z column, can be pointed at
    (it points away from the camera, behind the orange cube: drawn see-through there)."""
    from key_vectors import visible_mask
    from viewer.modes import parts

    session, _ = on("05", "determinant_one")
    scene = session.scene()
    size = (800, 500)
    shared = {id(item) for item in scene.views[0].items}  # the right view's own drawings: the mirror's
    blue = lambda item: (
        isinstance(item, sd.MeshItem) and id(item) not in shared and np.allclose(item.color[:3], parts.AXIS_COLORS[2])
    )
    right = visible_mask(headless, scene, blue, size)[:, size[0] // 2 :]
    assert right.sum() > 250, f"the mirror's flipped z arrow shows {right.sum()} pixels"
