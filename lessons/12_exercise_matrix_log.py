"""Exercise 2: the log of a rotation matrix (the lecture's three cases).

Copy this file, fill in matrix_log() below, and run the copy:

    cp lessons/12_exercise_matrix_log.py my_log.py
    python my_log.py                        your rotation vector next to the reference
    python -m viewer check my_log.py        which cases pass, with hints
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import ORANGE, PURPLE, Lesson


def matrix_log(R):
    """The rotation vector theta * omega of the rotation matrix R, with theta in [0, pi].

    (i)   tr R = 3 (R = I): theta = 0, any omega: return (0, 0, 0).
    (ii)  tr R = -1: theta = pi; omega from a column of (R + I) / 2, e.g.
          omega = (r13, r23, 1 + r33) / sqrt(2 (1 + r33)) when 1 + r33 is not 0.
    (iii) otherwise: theta = acos((tr R - 1) / 2), [omega] = (R - R^T) / (2 sin theta).
    """
    R = np.asarray(R, dtype=float)
    raise NotImplementedError("write the log here (then save the file)")


lesson = Lesson("Exercise: the matrix log",
                intro="Write matrix_log(R) and compare your rotation vector with the reference.")
attempt = lesson.exercise("matrix_log", matrix_log)


def arrows(s, R):
    """Your rotation vector (orange, the left view) and the reference (purple, the right view), drawn
    to scale from the cube's centre and seen through the cube (xray)."""
    with s.view(1):
        s.arrow(rot.matrix_to_rotvec(R), color=PURPLE, radius=0.03, xray=True)
    try:
        yours = np.asarray(matrix_log(R), dtype=float).reshape(3)
    except Exception:
        return  # attempt.show says what went wrong
    with s.view(0):
        s.arrow(yours, color=ORANGE, radius=0.03, xray=True)


@lesson.step
def general_case(s):
    """Case (iii): a general turn

    R = ZYX (30, 30, 40). Left: the cube turned by exp(your log R), right: by R.
    The arrows are the rotation vectors, yours orange."""
    R = rot.euler_to_matrix(np.radians([30, 30, 40]), "ZYX")
    s.show(cubes=False, local_axes=False)
    s.camera(azimuth=-50, elevation=15)  # the rotation vector across the screen, not at the camera
    attempt.show(s, R)
    arrows(s, R)


@lesson.step
def identity(s):
    """Case (i): the identity

    No turn: the log must be the zero vector (and not NaN: sin(0) = 0)."""
    s.show(cubes=False, local_axes=False)
    attempt.show(s, np.eye(3))


@lesson.step
def half_turn(s):
    """Case (ii): a half-turn about (0, 0.6, 0.8)

    tr R = -1 and sin(theta) = 0: the general formula divides 0 by 0."""
    R = rot.axis_angle_to_matrix([0.0, 0.6, 0.8], np.pi)
    s.show(cubes=False, local_axes=False)
    s.camera(azimuth=45, elevation=10, distance=7.5)  # the rotation vector is pi long
    attempt.show(s, R)
    arrows(s, R)


if __name__ == "__main__":
    lesson.main()
