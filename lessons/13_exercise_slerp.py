"""Exercise 3: slerp of unit quaternions.

Copy this file, fill in slerp() below, and run the copy:

    cp lessons/13_exercise_slerp.py my_slerp.py
    python my_slerp.py                      your slerp next to the reference, as t runs
    python -m viewer check my_slerp.py      which cases pass, with hints
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import Lesson


def slerp(q0, q1, t):
    """The unit quaternion at ``t`` in [0, 1] on the shorter arc from q0 to q1, both (w, x, y, z).

    slerp(q0, q1, t) = sin((1 - t) W) / sin(W) q0 + sin(t W) / sin(W) q1, with
    cos(W) = q0 . q1. If q0 . q1 < 0, use -q1 (the same orientation) to go the
    short way; if W is about 0, sin(W) is too: use (normalised) lerp there.
    """
    q0, q1 = np.asarray(q0, dtype=float), np.asarray(q1, dtype=float)
    raise NotImplementedError("write slerp here (then save the file)")


lesson = Lesson("Exercise: slerp",
                intro="Write slerp(q0, q1, t) and compare it with the reference as t runs.")
attempt = lesson.exercise("slerp", slerp)

Q0 = np.array([1.0, 0.0, 0.0, 0.0])
Q1 = rot.axis_angle_to_quat([1.0, 1.0, 0.0], np.radians(160.0))


@lesson.step(seconds=4, snapshot=1.0)
def along_the_arc(s, t):
    """Your slerp as t runs from 0 to 1

    From the identity to 160 deg about (1, 1, 0). A right answer keeps in step
    with the reference at every t (nlerp would fall behind and then catch up)."""
    s.show(cubes=False, local_axes=False)
    attempt.show(s, Q0, Q1, t / 4.0)
    s.say(f"t = {t / 4.0:.2f}")


@lesson.step(seconds=4, snapshot=1.0)
def the_short_way(s, t):
    """q0 . q1 < 0: the short way

    The same two orientations, with q1 written as -q1. slerp must still take the
    short way round."""
    s.show(cubes=False, local_axes=False)
    attempt.show(s, Q0, -Q1, t / 4.0)
    s.say(f"t = {t / 4.0:.2f},  q0 . q1 = {Q0 @ -Q1:+.3f}")


if __name__ == "__main__":
    lesson.main()
