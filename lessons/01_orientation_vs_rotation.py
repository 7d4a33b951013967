"""Lesson 1: orientation versus rotation.

An orientation is a state (which way a body faces); a rotation is a change
(how to turn from one state to another).  Run it:

    python lessons/01_orientation_vs_rotation.py              the window; space for the next step
    python lessons/01_orientation_vs_rotation.py --handout out   PNGs and a handout page
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import ORANGE, Lesson, ease

lesson = Lesson("Orientation versus rotation",
                intro="An orientation says which way a body faces; a rotation says how it turns. "
                      "Orientation minus orientation is a rotation.")

# Two orientations of the lecture's cubes, as rotation matrices from the reference (the world axes).
A = np.eye(3)
B = rot.euler_to_matrix(np.radians([60.0, 25.0, 0.0]), "ZYX")
C = rot.euler_to_matrix(np.radians([-70.0, 0.0, 30.0]), "ZYX")


@lesson.step
def reference(s):
    """An orientation needs a reference

    Here the cubes line up with the world axes (x red, y green, z blue): this is
    the reference orientation, the identity. Every other orientation is told
    relative to it."""
    s.orientation = A


@lesson.step
def another_orientation(s):
    """A second orientation

    The see-through cubes stay at the reference; the solid ones face another way.
    Which way they face is their orientation: a state, like a position."""
    s.orientation = B
    s.ghost(A)


@lesson.step(seconds=3)
def the_rotation_between(s, t):
    """Orientation minus orientation is a rotation

    The rotation that takes the reference to the new orientation is R = R_B R_A^T.
    By Euler's rotation theorem it is one turn about one axis (black line)."""
    R = B @ A.T
    axis, angle = rot.matrix_to_axis_angle(R)
    s.orientation = rot.axis_angle_to_matrix(axis, angle * ease(t, 0.0, 3.0)) @ A
    s.ghost(A)
    s.axis(axis, label="axis")
    s.arc(axis, np.degrees(angle) * ease(t, 0.0, 3.0), start=[1.0, 0.0, 0.0], radius=0.9, color=ORANGE)
    s.say(f"R = R_B R_A^T: {np.degrees(angle):.1f} deg about ({axis[0]:.2f}, {axis[1]:.2f}, {axis[2]:.2f})")


@lesson.step
def same_rotation_elsewhere(s):
    """The same rotation, from another start

    A rotation is a change, not a state: applied to another orientation C it gives
    R C, a different orientation. Ghost: C. Solid: R C."""
    s.orientation = (B @ A.T) @ C
    s.ghost(C)


@lesson.step
def degrees_of_freedom(s):
    """Three degrees of freedom

    In 2D one angle says everything; in 3D it takes three numbers. A rigid body
    also moves (3 more), 6 in all. Drag with the mouse, or type in the panels:
    the panels show this one orientation in every representation."""
    s.euler("ZYX", 30, 30, 0)


if __name__ == "__main__":
    lesson.main()
