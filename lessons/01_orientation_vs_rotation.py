r"""Lesson 1: orientation versus rotation, degrees of freedom, and the notation of these lessons.

An orientation is a state (which way a body faces); a rotation is a change
(how to turn from one state to another).  Run it:

    python lessons/01_orientation_vs_rotation.py              the window; space for the next step
    python lessons/01_orientation_vs_rotation.py --handout out   PNGs and a handout page

Orientation minus orientation: for orientations R_A and R_B (rotations from
the reference), R_A^T R_B is the turn from A to B written in A's own frame
(R_B = R_A (R_A^T R_B), the lecture's R_a (+) R_b and slerp's R_0 (R_0^T R_1)^t);
R_B R_A^T is the same turn written in world coordinates (R_B = (R_B R_A^T) R_A).
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import BLACK, GRAY, ORANGE, PURPLE, TEAL, Lesson, ease

lesson = Lesson(
    "Orientation versus rotation",
    intro="An orientation says which way a body faces; a rotation says how it turns. "
    "Orientation minus orientation is a rotation.",
)

# Orientations of the lecture's cubes, as rotation matrices from the reference (the world axes).
# A is not the identity: with A = I the two ways of writing the turn from A to B would agree.
A = rot.euler_to_matrix(np.radians([0.0, -30.0, 60.0]), "ZYX")
B = rot.euler_to_matrix(np.radians([60.0, 25.0, 0.0]), "ZYX")
C = rot.euler_to_matrix(np.radians([-70.0, 0.0, 30.0]), "ZYX")

R_IN_A = A.T @ B  # the turn from A to B in A's own frame: B = A R_IN_A
R_IN_WORLD = B @ A.T  # the same turn in world coordinates: B = R_IN_WORLD A


def vec(v):
    return "(" + ", ".join(f"{x:+.2f}" for x in v) + ")"


@lesson.step
def reference(s):
    r"""An orientation needs a reference

    Here the cubes line up with the world axes (x red, y green, z blue): the
    reference orientation, $R = I$. Every other orientation is the rotation $R$
    that turns the reference to it."""
    s.orientation = np.eye(3)


@lesson.step
def two_orientations(s):
    r"""Two orientations

    See-through: orientation $R_A$; solid: orientation $R_B$. Which way a body faces
    is its orientation: a state, like a point is a position. Two states cannot be
    added, as two points cannot."""
    s.orientation = B
    s.ghost(A)


@lesson.step(seconds=3)
def the_rotation_between(s, t):
    r"""Orientation minus orientation is a rotation

    From $R_A$ (see-through) to $R_B$ the cubes turn once about one axis (Euler's
    theorem). In A's own frame this turn is $R = R_A^\mathsf{T} R_B$, so that
    $R_B = R_A R$: the lecture's $R_A \oplus R$, and slerp's
    $R_0\,(R_0^\mathsf{T} R_1)^t$."""
    u, angle = rot.matrix_to_axis_angle(R_IN_A)
    fraction = ease(t, 0.0, 3.0)
    s.orientation = A @ rot.axis_angle_to_matrix(u, angle * fraction)
    s.ghost(A)
    axis_in_world = A @ u  # u is written in A's frame; the line is drawn in the world
    s.axis(axis_in_world, label="axis")
    s.arc(axis_in_world, np.degrees(angle) * fraction, start=A[:, 0], radius=0.9, color=ORANGE)
    s.say(rf"$R_A^\mathsf{{T}} R_B$: {np.degrees(angle):.1f}$^\circ$ about $u = {vec(u)}$ in A's frame")


@lesson.step
def the_same_turn_in_the_world(s):
    r"""$R_A^\mathsf{T} R_B$ or $R_B R_A^\mathsf{T}$?

    $R_B R_A^\mathsf{T}$ is the same turn written in world coordinates:
    $R_B = (R_B R_A^\mathsf{T})\,R_A$, the same angle, its axis $R_A u$. Each
    belongs on its own side: left, $R_A\,(R_A^\mathsf{T} R_B)$ reaches $R_B$
    (see-through); right, $R_A\,(R_B R_A^\mathsf{T})$ does not."""
    s.show(cubes=False, local_axes=False)
    right = A @ R_IN_A
    wrong = A @ R_IN_WORLD
    s.side_by_side(2)
    with s.view(0):
        s.body(B, size=0.8, color=GRAY, alpha=0.3)
        s.body(right, size=0.8, color=TEAL, label=r"$R_A\,(R_A^\mathsf{T} R_B)$")
    with s.view(1):
        s.body(B, size=0.8, color=GRAY, alpha=0.3)
        s.body(wrong, size=0.8, color=ORANGE, label=r"$R_A\,(R_B R_A^\mathsf{T})$")
    u_a, angle_a = rot.matrix_to_axis_angle(R_IN_A)
    u_w, angle_w = rot.matrix_to_axis_angle(R_IN_WORLD)
    s.say(
        rf"$R_A^\mathsf{{T}} R_B$: {np.degrees(angle_a):.1f}$^\circ$ about {vec(u_a)};  "
        rf"$R_B R_A^\mathsf{{T}}$: {np.degrees(angle_w):.1f}$^\circ$ about {vec(u_w)} $= R_A u$"
    )
    s.say(
        f"left: {np.degrees(rot.geodesic_angle(right, B)):.1f}$^\\circ$ from $R_B$;  "
        f"right: {np.degrees(rot.geodesic_angle(wrong, B)):.1f}$^\\circ$ from $R_B$"
    )


@lesson.step
def same_rotation_elsewhere(s):
    r"""The same rotation, from another start

    A rotation is a change, not a state: added to another orientation $R_C$ in its
    own frame, $R = R_A^\mathsf{T} R_B$ gives $R_C R$, a different orientation.
    See-through: $R_C$. Solid: $R_C R$."""
    s.orientation = C @ R_IN_A
    s.ghost(C)
    s.say(
        f"$R_C R$ is {np.degrees(rot.geodesic_angle(C @ R_IN_A, C)):.1f}$^\\circ$ from $R_C$, "
        f"as $R_B$ is from $R_A$: {np.degrees(rot.geodesic_angle(B, A)):.1f}$^\\circ$"
    )


# -- degrees of freedom: the number of independent parameters that fix a configuration ---------------
# Each example maps its parameters p (world units, or radians) to a pose: the body's position and
# orientation.  Its degrees of freedom are len(p); tests/test_lesson_claims_01_07.py checks that the
# parameters are independent (the map's Jacobian has rank len(p)).

X, Y, Z = np.eye(3)


def slide(p):
    """Translation along one direction (x)."""
    return p[0] * X, np.eye(3)


def on_the_floor(p):
    """Translation on a plane (the x-z floor)."""
    return p[0] * X + p[1] * Z, np.eye(3)


def in_space(p):
    """Translation in 3D space."""
    return np.asarray(p, dtype=float), np.eye(3)


def about_one_axis(p):
    """Rotation about one axis (y, up)."""
    return np.zeros(3), rot.rot_y(p[0])


def about_two_axes(p):
    """Rotation about two axes: y, then the body's x."""
    return np.zeros(3), rot.rot_y(p[0]) @ rot.rot_x(p[1])


def turned_in_space(p):
    """Rotation in 3D space: ZYX Euler angles (any three independent numbers would do)."""
    return np.zeros(3), rot.euler_to_matrix(p, "ZYX")


def rigid_body(p):
    """A rigid body in 3D space: where it is (3) and which way it faces (3)."""
    return np.asarray(p[:3], dtype=float), rot.euler_to_matrix(p[3:], "ZYX")


TRANSLATIONS = [(slide, 1, "along a line"), (on_the_floor, 2, "on a plane"), (in_space, 3, "in 3D space")]
ROTATIONS = [
    (about_one_axis, 1, "about one axis"),
    (about_two_axes, 2, "about two axes"),
    (turned_in_space, 3, "in 3D space"),
    (rigid_body, 6, "move and turn"),
]


def pose_at(pose, n, t):
    """The example's pose at time t: its n parameters swinging at different rates."""
    translation = pose in (slide, on_the_floor, in_space)
    p = (0.8 if translation else 0.9) * np.sin(t * (0.9 + 0.37 * np.arange(n)) + 1.3 * np.arange(n))
    if pose is rigid_body:
        p[:3] *= 0.6
    return pose(p)


def show_examples(s, examples, t):
    """One view per example: the body at time t and its trail over the last 8 seconds (its centre
    for a translation, the tip of its x axis for a turn): a line, a patch, a cloud."""
    s.show(cubes=False, local_axes=False)
    s.camera(azimuth=30, elevation=25, distance=3.2 + 0.4 * (4 - len(examples)))
    s.side_by_side(len(examples))
    for view, (pose, n, _what) in enumerate(examples):
        at, R = pose_at(pose, n, t)
        trail = [pose_at(pose, n, tau) for tau in np.linspace(max(0.0, t - 8.0), t, 160)]
        tips = [c if pose in (slide, on_the_floor, in_space) else c + 0.7 * Rt[:, 0] for c, Rt in trail]
        with s.view(view):
            if pose is about_one_axis:
                s.axis(Y, color=BLACK, length=1.0)
            elif pose is about_two_axes:
                s.axis(Y, color=BLACK, length=1.0)
                s.axis(R[:, 0], color=PURPLE, length=1.0)  # the body's x axis: the second turn's
            s.line(tips, GRAY, 2.0)
            s.body(R, at=at, size=0.4, color=TEAL if pose in (slide, on_the_floor, in_space) else ORANGE)
            s.label(f"{n} DOF", [0.0, -1.0, 0.0], align="center")


@lesson.step(snapshot=8.0)
def degrees_of_freedom_moving(s, t):
    r"""Degrees of freedom: how many numbers fix a configuration

    The degrees of freedom are the number of independent parameters. Moving a
    body along a line takes 1 number, on a plane 2, in 3D space 3 (the numbers:
    distances, in world units). Gray: each body's path."""
    show_examples(s, TRANSLATIONS, t)
    s.say("left to right: " + ";  ".join(f"{what}: {n} DOF" for _, n, what in TRANSLATIONS))


@lesson.step(snapshot=8.0)
def degrees_of_freedom_turning(s, t):
    r"""Turning: 1, 2, 3 degrees of freedom; a rigid body has 6

    Turning about one axis takes 1 angle, about two axes 2, in 3D space 3: an
    orientation needs three numbers. A rigid body in 3D also moves: 3 + 3 = 6.
    (In 2D one angle says everything.)"""
    show_examples(s, ROTATIONS, t)
    s.say("left to right: " + ";  ".join(f"{what}: {n} DOF" for _, n, what in ROTATIONS))


@lesson.step
def notation(s):
    r"""How these lessons write it

    $v' = R\,v$ turns a column vector $v$; $R_{ij}$ is the entry in row $i$,
    column $j$, counted from 1 as in the lecture ($R_{32}$: row 3, column 2).
    $[u]_\times$ is the cross-product matrix, $[u]_\times v = u \times v$ (the
    lecture's $[\omega]$). Angles on screen are in degrees ($30^\circ$); a rotation
    vector's length and the angles viewer.rotations takes are in radians; quaternions are
    $(w, x, y, z)$. The arrows: $u$, $v$ (the body's $x$ axis) and $u \times v$.

    $$[u]_\times = \begin{bmatrix} 0 & -u_z & u_y \\ u_z & 0 & -u_x \\ -u_y & u_x & 0 \end{bmatrix}$$"""
    s.euler("ZYX", 30, 30, 0)
    u = np.array([1.0, 2.0, 2.0]) / 3.0
    v = s.orientation[:, 0]
    s.show(cubes=False, local_axes=False)
    s.arrow(u, color=PURPLE, label="$u$", xray=True)
    s.arrow(v, color=TEAL, label="$v$", xray=True)
    s.arrow(rot.skew(u) @ v, color=ORANGE, label=r"$[u]_\times v$", xray=True)
    s.say(
        rf"check, $u = {vec(u)}$, $v = {vec(v)}$:  $[u]_\times v = {vec(rot.skew(u) @ v)}$,  "
        rf"$u \times v = {vec(np.cross(u, v))}$"
    )


if __name__ == "__main__":
    lesson.main()
