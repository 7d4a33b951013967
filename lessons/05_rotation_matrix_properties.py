"""Lesson 5: the properties of rotation matrices, checked on screen (the lecture's practice checks).

    python lessons/05_rotation_matrix_properties.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import ORANGE, PURPLE, TEAL, Lesson

lesson = Lesson("Properties of rotation matrices",
                intro="A 3x3 matrix R is a rotation when R^T R = I and det R = 1. "
                      "Everything else follows: R^T is the inverse, lengths and angles are kept.")


def rows(M):
    return "   ".join("(" + ", ".join(f"{v:+.3f}" for v in row) + ")" for row in M)


@lesson.step
def columns_are_axes(s):
    """The columns of R are the body's axes

    R = Rz(30) Ry(30) Rx(0), the lecture's practice angles. Its first column is
    where the body's x axis points, the second its y, the third its z."""
    s.euler("ZYX", 30, 30, 0)
    R = s.orientation
    for i, name in enumerate("xyz"):
        s.label(f"R[:, {i}]: {name}", R[:, i] * 1.05)
    s.say("R = " + rows(R))


@lesson.step
def transpose_is_inverse(s):
    """R^T undoes R

    The see-through cubes are turned by R = Rz(30) Ry(30) Rx(40); the solid ones by
    R^T R: back at the reference. Turning by R, then by R^T, undoes the turn."""
    R = rot.euler_to_matrix(np.radians([30, 30, 40]), "ZYX")
    s.orientation = R.T @ R
    s.ghost(R)
    s.say("R^T R = " + rows(R.T @ R))


@lesson.step(snapshot=0.0)
def orthonormal_live(s, t):
    """R R^T = I: unit columns at right angles

    Turn the cubes with the panels or the keys 1-6: whatever you do, R R^T stays
    the identity to the last digit, and det R stays 1."""
    if t == 0:
        s.euler("ZYX", 30, 30, 0)
    R = s.orientation
    orthogonality, det = rot.rotation_defects(R)
    s.say("R R^T = " + rows(R @ R.T))
    s.say(f"largest |R R^T - I| = {orthogonality:.1e},   det R = {det:.15f}")


@lesson.step
def determinant_one(s):
    """det R = 1: a rotation never mirrors

    Left: a rotation, det = +1. Right: the same matrix with its z column flipped,
    det = -1. That is a mirror image (a left hand from a right hand), which no
    turning can reach."""
    s.show(cubes=False, local_axes=False)
    R = rot.euler_to_matrix(np.radians([30, 30, 0]), "ZYX")
    M = R @ np.diag([1.0, 1.0, -1.0])
    s.side_by_side(2)  # two views of one camera: each body seen the same way
    with s.view(0):
        s.body(R, size=0.8, color=TEAL, label=f"det R = {np.linalg.det(R):+.0f}")
    with s.view(1):
        s.body(M, size=0.8, color=ORANGE, label=f"det M = {np.linalg.det(M):+.0f}")


@lesson.step
def order_matters(s):
    """Order matters: R_a R_b is not R_b R_a

    Left: Rz(90) Ry(90). Right: Ry(90) Rz(90). Same two turns, other order,
    another orientation. R_a R_b applies R_b first in the world frame, or adds
    R_b in the body frame of R_a."""
    s.show(cubes=False, local_axes=False)
    Rz, Ry = rot.rot_z(np.pi / 2), rot.rot_y(np.pi / 2)
    s.side_by_side(2)
    with s.view(0):
        s.body(Rz @ Ry, size=0.8, color=TEAL, label="Rz(90) Ry(90)")
    with s.view(1):
        s.body(Ry @ Rz, size=0.8, color=ORANGE, label="Ry(90) Rz(90)")


@lesson.step(seconds=4)
def lengths_kept(s, t):
    """Lengths and angles are kept

    Two vectors a and b (purple) turned by R (orange): |R a| = |a|, and the angle
    between them stays the same. A rotation moves a body without bending it."""
    s.show(cubes=False, local_axes=False)
    R = rot.axis_angle_to_matrix([0.3, 1.0, 0.2], np.radians(120.0 * t / 4.0))
    a, b = np.array([1.2, 0.2, 0.0]), np.array([0.3, 0.9, 0.5])
    for v in (a, b):
        s.arrow(v, color=PURPLE)
        s.arrow(R @ v, color=ORANGE)
    angle = lambda p, q: np.degrees(np.arccos(p @ q / np.linalg.norm(p) / np.linalg.norm(q)))
    s.say(f"|a| = {np.linalg.norm(a):.6f}, |R a| = {np.linalg.norm(R @ a):.6f};  "
          f"angle(a, b) = {angle(a, b):.6f} deg, angle(R a, R b) = {angle(R @ a, R @ b):.6f} deg")


if __name__ == "__main__":
    lesson.main()
