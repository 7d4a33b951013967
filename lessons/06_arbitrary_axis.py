r"""Lesson 6: rotation about an arbitrary axis: the naive three-step method next to Rodrigues' formula.

python lessons/06_arbitrary_axis.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import BLACK, GRAY, ORANGE, TEAL, Lesson, ease

lesson = Lesson(
    "Rotation about an arbitrary axis",
    intro=r"Euler's theorem says every rotation is one turn about one axis. "
    r"How do we build the matrix for a turn of $\theta$ about a unit axis $u$?",
)

U = np.array([1.0, 2.0, 2.0]) / 3.0  # the axis (unit)
THETA = np.radians(120.0)  # the angle
LEFT, RIGHT = np.array([-1.0, 0.3, 0.0]), np.array([1.0, 0.3, 0.0])


def align_with_z(u):
    """A rotation A with A u = z: turn about u x z by the angle between u and z."""
    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(u, z)
    return rot.axis_angle_to_matrix(axis, np.arccos(np.clip(u @ z, -1.0, 1.0)))


def naive(t):
    """The three-step method at time t (3 steps of 2 s): align u with z, turn about z, align back."""
    A = align_with_z(U)
    step1, step2, step3 = ease(t, 0, 2), ease(t, 2, 2), ease(t, 4, 2)
    if t < 2:
        return rot.slerp(np.eye(3), A, step1)
    if t < 4:
        return rot.rot_z(THETA * step2) @ A
    return rot.slerp(np.eye(3), A.T, step3) @ rot.rot_z(THETA) @ A


def rodrigues(u, theta):
    """R = cos(theta) I + sin(theta) [u]_x + (1 - cos(theta)) u u^T, [u]_x the cross-product matrix (rot.skew)."""
    return np.cos(theta) * np.eye(3) + np.sin(theta) * rot.skew(u) + (1 - np.cos(theta)) * np.outer(u, u)


@lesson.step(seconds=3)
def one_turn_one_axis(s, t):
    r"""One turn about one axis

    The black line is the axis $u = (1, 2, 2)/3$. The cubes turn about it by $120^\circ$:
    every point moves on a circle around the axis; the axis itself stays put."""
    s.orientation = rot.axis_angle_to_matrix(U, THETA * ease(t, 0, 3))
    s.axis(U, label="u")
    s.ghost()


@lesson.step(seconds=6, snapshot=3.0)
def naive_against_rodrigues(s, t):
    r"""The naive way (left) against Rodrigues (right)

    Left, in three steps: (1) turn by $A$, which takes $u$ onto $z$ (gray), (2) turn
    $\theta$ about $z$, (3) turn by $A^\mathsf{T}$, $z$ back onto $u$:
    $R = A^\mathsf{T} R_z(\theta)\,A$. Right: one turn about $u$. Same start, same end;
    only Rodrigues goes straight."""
    s.show(cubes=False, local_axes=False)
    for centre in (LEFT, RIGHT):
        s.line([centre - 1.1 * U, centre + 1.1 * U], BLACK, 4.0)
    s.line([LEFT - [0, 0, 1.1], LEFT + [0, 0, 1.1]], GRAY, 2.0)  # the z axis the naive way turns about
    s.body(naive(t), at=LEFT, size=0.45, color=ORANGE, label="three steps")
    s.body(rot.axis_angle_to_matrix(U, THETA * ease(t, 0, 6)), at=RIGHT, size=0.45, color=TEAL, label="Rodrigues")
    phase = [
        "step 1: turn $u$ onto $z$",
        f"step 2: turn {np.degrees(THETA):.0f}$^\\circ$ about $z$",
        "step 3: turn $z$ back onto $u$",
    ][min(int(t // 2), 2)]
    s.say(f"t = {t:.1f} s   left: {phase}")


@lesson.step
def the_formula(s):
    r"""Rodrigues' formula

    $$R = \cos\theta\,I + \sin\theta\,[u]_\times + (1 - \cos\theta)\,u u^\mathsf{T}, \qquad [u]_\times = \begin{bmatrix} 0 & -u_z & u_y \\ u_z & 0 & -u_x \\ -u_y & u_x & 0 \end{bmatrix}$$

    $[u]_\times$ is the cross-product matrix of $u$ (the lecture's $[\omega]$). Written out
    entry by entry this is the lecture's matrix; it is the three-step product multiplied out,
    with no angles to find first."""
    R = rodrigues(U, THETA)
    s.orientation = R
    s.axis(U, label="u")
    A = align_with_z(U)
    difference = np.abs(R - A.T @ rot.rot_z(THETA) @ A).max()
    s.say(
        f"$u$ = (1, 2, 2)/3, $\\theta$ = {np.degrees(THETA):.0f}$^\\circ$:  largest "
        f"$|R - A^\\mathsf{{T}} R_z(\\theta)\\,A|$ = {difference:.1e}"
    )


if __name__ == "__main__":
    lesson.main()
