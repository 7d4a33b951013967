"""Exercise 4: the ZYX Euler angles of a rotation matrix (matrix -> yaw, pitch, roll).

Copy this file, fill in euler_zyx() below, and run the copy:

    cp lessons/14_exercise_euler_angles.py my_euler.py
    python my_euler.py                      your angles' matrix next to the reference
    python -m viewer check my_euler.py      which cases pass, with hints
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import Lesson


def euler_zyx(R):
    """The angles (yaw, pitch, roll) in radians with R = Rz(yaw) Ry(pitch) Rx(roll).

    The first column of R is (cy cp, sy cp, -sp) and its last row (-sp, cp sr, cp cr), with
    c = cos, s = sin and 1-based entries as in the lecture (r31 is R[2, 0] in numpy):
    pitch = -asin(r31), yaw = atan2(r21, r11), roll = atan2(r32, r33).
    At pitch = +-90 deg (cos(pitch) = 0) those atan2s get two zeros: then choose
    roll = 0 and take yaw from the entries that remain (r12 = -sy and r22 = cy).
    """
    R = np.asarray(R, dtype=float)
    raise NotImplementedError("write the conversion here (then save the file)")


lesson = Lesson(
    "Exercise: Euler angles from a matrix", intro="Write euler_zyx(R) and compare the matrix of your angles with R."
)
attempt = lesson.exercise("euler_zyx", euler_zyx)


def say_angles(s, R):
    try:
        yours = np.degrees(np.asarray(euler_zyx(R), dtype=float).reshape(3))
        s.say("your angles (yaw, pitch, roll) in deg: (" + ", ".join(f"{a:.1f}" for a in yours) + ")")
    except Exception:
        pass  # attempt.show says what went wrong


@lesson.step
def general_case(s):
    r"""Yaw, pitch and roll of a matrix

    $R = R_z(40^\circ)\,R_y(-20^\circ)\,R_x(75^\circ)$. Left: the cube turned by
    $R_z R_y R_x$ of your angles, right: by R itself. They must look the same."""
    R = rot.euler_to_matrix(np.radians([40, -20, 75]), "ZYX")
    s.show(cubes=False, local_axes=False)
    attempt.show(s, R)
    say_angles(s, R)


@lesson.step
def at_the_lock(s):
    r"""At gimbal lock many answers are right

    $R = R_z(40^\circ)\,R_y(90^\circ)\,R_x(25^\circ)$: only yaw $-$ roll $= 15^\circ$ is
    fixed, so (15, 90, 0) and (40, 90, 25) deg are both right. The checker
    compares the matrices, not the angles."""
    s.show(cubes=False, local_axes=False)
    Ry = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])  # Ry(90) with an exact 0 for cos 90
    R = rot.rot_z(np.radians(40)) @ Ry @ rot.rot_x(np.radians(25))
    attempt.show(s, R)
    say_angles(s, R)
    other = rot.euler_to_matrix(np.radians([15, 90, 0]), "ZYX")
    s.say(f"Rz Ry Rx of (15, 90, 0) - R: {np.abs(other - R).max():.1e}")


if __name__ == "__main__":
    lesson.main()
