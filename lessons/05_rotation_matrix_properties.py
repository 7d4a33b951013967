r"""Lesson 5: the properties of rotation matrices, checked on screen (the lecture's practice checks).

python lessons/05_rotation_matrix_properties.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import ORANGE, PURPLE, TEAL, Lesson

lesson = Lesson(
    "Properties of rotation matrices",
    intro=r"A 3x3 matrix $R$ is a rotation when $R^\mathsf{T} R = I$ and $\det R = 1$. "
    r"Everything else follows: $R^\mathsf{T}$ is the inverse, lengths and angles are kept.",
)


def rows(M):
    return "   ".join("(" + ", ".join(f"{v:+.3f}" for v in row) + ")" for row in M)


@lesson.step
def columns_are_axes(s):
    r"""The columns of $R$ are the body's axes

    $R = R_z(30^\circ)\,R_y(30^\circ)\,R_x(0^\circ)$, the lecture's practice angles. Its
    column 1 $(R_{11}, R_{21}, R_{31})$ is where the body's $x$ axis points, column 2 its
    $y$, column 3 its $z$. In numpy, 0-based: column 1 is R[:, 0]."""
    s.euler("ZYX", 30, 30, 0)
    R = s.orientation
    for i, name in enumerate("xyz"):
        s.label(f"column {i + 1}: ${name}'$", R[:, i] * 1.05)
    s.say("   ".join(f"column {i + 1} (${name}'$) = " + rows(R[:, i : i + 1].T) for i, name in enumerate("xyz")))


@lesson.step
def transpose_is_inverse(s):
    r"""$R^\mathsf{T}$ undoes $R$

    The see-through cubes are turned by $R = R_z(30^\circ)\,R_y(30^\circ)\,R_x(40^\circ)$;
    the solid ones by $R^\mathsf{T} R$: back at the reference. Turning by $R$, then by
    $R^\mathsf{T}$, undoes the turn: $R^{-1} = R^\mathsf{T}$."""
    R = rot.euler_to_matrix(np.radians([30, 30, 40]), "ZYX")
    s.orientation = R.T @ R
    s.ghost(R)
    s.say(r"$R^\mathsf{T} R$ = " + rows(R.T @ R))


@lesson.step(snapshot=0.0)
def orthonormal_live(s, t):
    r"""$R^\mathsf{T} R = R R^\mathsf{T} = I$: unit columns (and rows) at right angles

    $R^\mathsf{T} R = I$ says the columns are unit vectors at right angles, $R R^\mathsf{T} = I$
    the same of the rows. Turn the cubes with the panels or the keys 1-6: whatever you do,
    $R R^\mathsf{T}$ stays the identity up to rounding (about $10^{-16}$), and $\det R$ stays 1."""
    if t == 0:
        s.euler("ZYX", 30, 30, 0)
    R = s.orientation
    orthogonality, det = rot.rotation_defects(R)
    s.say(r"$R R^\mathsf{T}$ = " + rows(R @ R.T))
    s.say(rf"largest $|R R^\mathsf{{T}} - I|$ = {orthogonality:.1e},   $\det R$ = {det:.15f}")


@lesson.step
def determinant_one(s):
    r"""$\det R = 1$: a rotation never mirrors

    Left: a rotation, $\det R = +1$. Right: $M$, the same matrix with its column 3 (the
    body's $z$) flipped, $\det M = -1$. That is a mirror image (a left hand from a right
    hand), which no turning can reach."""
    s.show(cubes=False, local_axes=False)
    R = rot.euler_to_matrix(np.radians([30, 30, 0]), "ZYX")
    M = R @ np.diag([1.0, 1.0, -1.0])
    s.side_by_side(2)  # two views of one camera: each body seen the same way
    with s.view(0):
        s.body(R, size=0.8, color=TEAL, label=f"$\\det R$ = {np.linalg.det(R):+.0f}")
    with s.view(1):
        s.body(M, size=0.8, color=ORANGE, label=f"$\\det M$ = {np.linalg.det(M):+.0f}")


R1 = rot.euler_to_matrix(np.radians([30, 30, 0]), "ZYX")  # the rotations whose product is checked
R2 = rot.axis_angle_to_matrix([1.0, 2.0, 2.0], np.radians(120.0))


@lesson.step
def closed_under_products(s):
    r"""$SO(3)$: a product of rotations is a rotation

    The rotation matrices form the special orthogonal group $SO(3)$: orthogonal, $\det = 1$.
    The product of two is again one: $(R_1R_2)^\mathsf{T}(R_1R_2) = R_2^\mathsf{T}R_1^\mathsf{T}R_1R_2 = I$
    and $\det(R_1R_2) = \det R_1 \det R_2 = 1$. Left to right: $R_1$, $R_2$, $R_1R_2$."""
    s.show(cubes=False, local_axes=False)
    s.side_by_side(3)
    for view, (M, name, color) in enumerate(((R1, "R_1", TEAL), (R2, "R_2", TEAL), (R1 @ R2, "R_1R_2", ORANGE))):
        orthogonality, det = np.abs(M.T @ M - np.eye(3)).max(), np.linalg.det(M)
        with s.view(view):
            s.body(M, size=0.7, color=color, label=f"${name}$")
        s.say(rf"${name}$: largest $|M^\mathsf{{T}}M - I|$ = {orthogonality:.1e}, det = {det:.15f}")


@lesson.step
def order_matters(s):
    r"""Order matters: $R_a R_b$ is not $R_b R_a$

    Left: $R_z(90^\circ)\,R_y(90^\circ)$. Right: $R_y(90^\circ)\,R_z(90^\circ)$. Same two
    turns, other order, another orientation. $R_a R_b$ applies $R_b$ first in the world
    frame, or adds $R_b$ in the body frame of $R_a$."""
    s.show(cubes=False, local_axes=False)
    Rz, Ry = rot.rot_z(np.pi / 2), rot.rot_y(np.pi / 2)
    s.side_by_side(2)
    with s.view(0):
        s.body(Rz @ Ry, size=0.8, color=TEAL, label="$R_z(90^\\circ)\\,R_y(90^\\circ)$")
    with s.view(1):
        s.body(Ry @ Rz, size=0.8, color=ORANGE, label="$R_y(90^\\circ)\\,R_z(90^\\circ)$")


@lesson.step(seconds=4)
def lengths_kept(s, t):
    r"""Lengths and angles are kept

    Two vectors $a$ and $b$ (purple) turned by $R$ (orange): $\lVert Ra \rVert = \lVert a \rVert$,
    since $\lVert Ra \rVert^2 = a^\mathsf{T}R^\mathsf{T}Ra = a^\mathsf{T}a$, and the angle between
    them stays the same. A rotation moves a body without bending it."""
    s.show(cubes=False, local_axes=False)
    R = rot.axis_angle_to_matrix([0.3, 1.0, 0.2], np.radians(120.0 * t / 4.0))
    a, b = np.array([1.2, 0.2, 0.0]), np.array([0.3, 0.9, 0.5])
    for v in (a, b):
        s.arrow(v, color=PURPLE)
        s.arrow(R @ v, color=ORANGE)
    angle = lambda p, q: np.degrees(np.arccos(p @ q / np.linalg.norm(p) / np.linalg.norm(q)))
    s.say(
        f"$\\lVert a \\rVert$ = {np.linalg.norm(a):.6f}, $\\lVert Ra \\rVert$ = {np.linalg.norm(R @ a):.6f};  "
        f"angle$(a, b)$ = {angle(a, b):.6f}$^\\circ$, angle$(Ra, Rb)$ = {angle(R @ a, R @ b):.6f}$^\\circ$"
    )


if __name__ == "__main__":
    lesson.main()
