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


lesson = Lesson("Exercise: slerp", intro="Write slerp(q0, q1, t) and compare it with the reference as t runs.")
attempt = lesson.exercise("slerp", slerp)

Q0 = np.array([1.0, 0.0, 0.0, 0.0])
Q1 = rot.axis_angle_to_quat([1.0, 1.0, 0.0], np.radians(160.0))


@lesson.step(seconds=4, snapshot=1.0)
def along_the_arc(s, t):
    r"""Your slerp as t runs from 0 to 1

    $$\mathrm{slerp}(q_0, q_1, t) = \frac{\sin((1 - t)\,\Omega)}{\sin\Omega}\,q_0 + \frac{\sin(t\,\Omega)}{\sin\Omega}\,q_1, \qquad \cos\Omega = q_0 \cdot q_1$$

    From the identity to $160^\circ$ about (1, 1, 0). A right answer keeps in step
    with the reference at every t (nlerp would lag behind, catch up at t = 0.5
    and run ahead)."""
    s.show(cubes=False, local_axes=False)
    f = t / 4.0
    attempt.show(s, Q0, Q1, f)
    angle = (
        np.degrees(rot.geodesic_angle(np.eye(3), rot.quat_to_matrix(q)))
        for q in (rot.quat_slerp(Q0, Q1, f), rot.nlerp(Q0, Q1, f))
    )
    s.say("t = {:.2f}: slerp has turned {:.1f} deg, nlerp would have turned {:.1f} deg".format(f, *angle))


@lesson.step(seconds=4, snapshot=1.0)
def the_short_way(s, t):
    r"""q0 . q1 < 0: the short way

    The same two orientations, with $q_1$ written as $-q_1$ ($q_0 \cdot q_1 < 0$).
    slerp must still take the short way round: use $-q_1$, the same orientation."""
    s.show(cubes=False, local_axes=False)
    attempt.show(s, Q0, -Q1, t / 4.0)
    s.say(f"t = {t / 4.0:.2f},  q0 . q1 = {Q0 @ -Q1:+.3f}")


if __name__ == "__main__":
    lesson.main()
