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

    Entries are 1-based as in the lecture: r13 is R[0, 2] in numpy.
    (i)   tr R = 3 (R = I): theta = 0, any omega: return (0, 0, 0).
    (ii)  tr R close to -1: theta = pi; omega is a non-zero column of R + I, normalised,
          e.g. omega = (r13, r23, 1 + r33) / sqrt(2 (1 + r33)); take the column whose
          1 + r_jj is largest (one of them may be 0).
          Floating point: tr R of a half-turn is -1 only up to rounding (e.g.
          -0.9999999999999998), so test abs(tr R + 1) < 1e-12, never tr R == -1, and
          clip (tr R - 1) / 2 to [-1, 1] before acos (a trace a hair below -1 gives NaN).
    (iii) otherwise: theta = acos((tr R - 1) / 2), [omega]_x = (R - R^T) / (2 sin theta).
    """
    R = np.asarray(R, dtype=float)
    raise NotImplementedError("write the log here (then save the file)")


lesson = Lesson(
    "Exercise: the matrix log", intro="Write matrix_log(R) and compare your rotation vector with the reference."
)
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
    r"""Case (iii): a general turn

    $R = R_z(30^\circ)\,R_y(30^\circ)\,R_x(40^\circ)$. Left: the cube turned by
    $\exp$(your log R), right: by R. The arrows are the rotation vectors, yours orange."""
    R = rot.euler_to_matrix(np.radians([30, 30, 40]), "ZYX")
    s.show(cubes=False, local_axes=False)
    s.camera(azimuth=-50, elevation=15)  # the rotation vector across the screen, not at the camera
    attempt.show(s, R)
    arrows(s, R)


@lesson.step
def identity(s):
    r"""Case (i): the identity

    No turn: the log must be the zero vector (and not NaN: $\sin 0 = 0$)."""
    s.show(cubes=False, local_axes=False)
    attempt.show(s, np.eye(3))


HALF_TURN_AXIS = np.array([0.0, 0.6, 0.8])


@lesson.step
def half_turn(s):
    r"""Case (ii): a half-turn about (0, 0.6, 0.8)

    $R = 2\,u\,u^\mathsf{T} - I$, as you would build it. $\sin\theta = 0$: the general
    formula divides 0 by 0. And $\operatorname{tr} R$ is $-1$ only up to rounding
    (below): test it with a tolerance, e.g. abs(tr R + 1) < 1e-12, not with ==."""
    u = HALF_TURN_AXIS
    R = 2.0 * np.outer(u, u) - np.eye(3)
    s.show(cubes=False, local_axes=False)
    s.camera(azimuth=45, elevation=10, distance=7.5)  # the rotation vector is pi long
    attempt.show(s, R)
    arrows(s, R)
    s.say(f"tr R = {float(np.trace(R))!r}:  tr R == -1 is {bool(np.trace(R) == -1)}")


if __name__ == "__main__":
    lesson.main()
