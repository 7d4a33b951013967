"""Exercise 1: Rodrigues' formula.

Copy this file, fill in rodrigues() below, and run the copy:

    cp lessons/11_exercise_rodrigues.py my_rodrigues.py
    python my_rodrigues.py                     your matrix next to the reference; save to reload
    python -m viewer check my_rodrigues.py     which cases pass, with a hint for each that fails
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import Lesson


def rodrigues(axis, angle):
    """The 3x3 matrix of a turn of ``angle`` radians about the unit vector ``axis``.

    R = cos(theta) I + sin(theta) [u]_x + (1 - cos(theta)) u u^T, where [u]_x is the
    cross-product matrix [[0, -u_z, u_y], [u_z, 0, -u_x], [-u_y, u_x, 0]] ([u]_x v = u x v).
    """
    u = np.asarray(axis, dtype=float)
    raise NotImplementedError("write Rodrigues' formula here (then save the file)")


lesson = Lesson(
    "Exercise: Rodrigues' formula", intro="Write rodrigues(axis, angle) and compare your matrix with the reference."
)
attempt = lesson.exercise("rodrigues", rodrigues)

AXIS = np.array([1.0, 2.0, 2.0]) / 3.0


@lesson.step
def thirty_degrees(s):
    r"""Your matrix next to the reference

    $$R = \cos\theta\,I + \sin\theta\,[u]_\times + (1 - \cos\theta)\,u\,u^\mathsf{T}, \qquad [u]_\times = \begin{bmatrix} 0 & -u_z & u_y \\ u_z & 0 & -u_x \\ -u_y & u_x & 0 \end{bmatrix}$$

    $\theta = 30^\circ$ about $u = (1, 2, 2)/3$. Left: the cube turned by your
    rodrigues(), right: by the reference. Edit the function and save the file:
    the viewer reloads."""
    s.show(cubes=False, local_axes=False)
    s.axis(AXIS, label="u")
    attempt.show(s, AXIS, np.radians(30.0))


@lesson.step(seconds=6, snapshot=3.0)  # the picture at the half-turn, 180 deg
def all_the_way_round(s, t):
    r"""All the way round

    The angle runs from 0 to $360^\circ$: a right answer turns in step with the
    reference the whole way, including the half-turn (the picture). Then run
    python -m viewer check on this file."""
    s.show(cubes=False, local_axes=False)
    s.axis(AXIS, label="u")
    attempt.show(s, AXIS, np.radians(60.0 * t))
    s.say(f"angle = {60.0 * t:.0f} deg")


if __name__ == "__main__":
    lesson.main()
