"""Lesson 2: Euler angles, built up one factor at a time.

ZYX (yaw, pitch, roll) and ZXZ, intrinsic against extrinsic on the same
angles, and the lecture's practice scene with its glRotate reading.

    python lessons/02_euler_angles.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import ORANGE, TEAL, Lesson, ease

lesson = Lesson("Euler angles",
                intro="Three angles, three turns about coordinate axes, one after the other. "
                      "The order of the axes and whether they move with the body both matter.")


@lesson.step(seconds=2)
def yaw(s, t):
    """ZYX, first factor: yaw about z

    R = Rz(yaw) Ry(pitch) Rx(roll). Read intrinsically, left to right: first turn
    30 deg about z."""
    s.euler("ZYX", 30 * ease(t, 0, 2), 0, 0)
    s.ghost()


@lesson.step(seconds=2)
def pitch(s, t):
    """Second factor: pitch about the new y

    Intrinsic angles turn about the body's own, already turned axes: 30 deg about
    its y axis (the thin dark green arrow), not the world's."""
    s.euler("ZYX", 30, 30 * ease(t, 0, 2), 0)
    s.ghost(rot.rot_z(np.radians(30)))


@lesson.step(seconds=2)
def roll(s, t):
    """Third factor: roll about the newest x

    Last, 40 deg about the body's x axis. Three numbers (30, 30, 40) have given
    one orientation R = Rz(30) Ry(30) Rx(40)."""
    s.euler("ZYX", 30, 30, 40 * ease(t, 0, 2))
    s.ghost(rot.rot_z(np.radians(30)) @ rot.rot_y(np.radians(30)))


@lesson.step(seconds=6)
def zxz(s, t):
    """ZXZ: the classic order

    Proper Euler angles use the first axis twice: R = Rz(alpha) Rx(beta) Rz(gamma),
    here (40, 60, 30), one factor every two seconds. Any of the 12 orders works;
    the Euler panel switches between them."""
    s.euler("ZXZ", 40 * ease(t, 0, 2), 60 * ease(t, 2, 2), 30 * ease(t, 4, 2))
    s.ghost()


@lesson.step
def intrinsic_or_extrinsic(s):
    """Intrinsic or extrinsic: the same angles, two answers

    Left: intrinsic ZYX (30, 30, 40), each turn about the body's new axes.
    Right: extrinsic ZYX, about the fixed world axes in the order z, y, x:
    that is Rx Ry Rz, the factors in the other order."""
    s.show(cubes=False, local_axes=False)
    angles = np.radians([30, 30, 40])
    s.side_by_side(2)  # two views of one camera: each body seen the same way
    with s.view(0):
        s.body(rot.euler_to_matrix(angles, "ZYX", intrinsic=True), size=0.8, color=TEAL, label="intrinsic: Rz Ry Rx")
    with s.view(1):
        s.body(rot.euler_to_matrix(angles, "ZYX", intrinsic=False), size=0.8, color=ORANGE,
               label="extrinsic: Rx Ry Rz")
    s.say("Extrinsic ZYX with angles (a, b, c) = intrinsic XYZ with (c, b, a).")


@lesson.step(snapshot=1.0)
def the_practice_scene(s, t):
    """The lecture's practice: xang = t

    M = Rz @ Ry @ Rx with zang = yang = 30 deg and xang = t (a radian a second).
    In OpenGL: glRotate(30, 0,0,1); glRotate(30, 0,1,0); glRotate(degrees(xang), 1,0,0).
    Each glRotate multiplies on the right, so the last call turns the cubes first."""
    roll = (np.degrees(t) + 180.0) % 360.0 - 180.0  # xang in degrees, wrapped to [-180, 180)
    s.euler("ZYX", 30, 30, roll)
    R = s.orientation
    s.say(f"xang = {t:.2f} rad;  M[:3,:3] row 1 = ({R[0, 0]:.3f}, {R[0, 1]:.3f}, {R[0, 2]:.3f})")


if __name__ == "__main__":
    lesson.main()
