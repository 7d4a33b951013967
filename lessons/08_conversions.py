"""Lesson 8: conversions between all the representations, and where round trips surprise.

    python lessons/08_conversions.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import Lesson


def fmt(values, digits=3):
    return "(" + ", ".join(f"{v:+.{digits}f}" for v in np.ravel(values)) + ")"


lesson = Lesson("Conversions",
                intro="Euler angles, axis-angle, the rotation vector, the unit quaternion and the matrix "
                      "are five ways to write one orientation. viewer.rotations converts between all of them.")


@lesson.step(snapshot=0.0)
def five_ways(s, t):
    """One orientation, five ways

    The panels on the left show them all, kept in sync: edit any one and the
    others follow. The same numbers, computed with viewer.rotations:"""
    if t == 0:
        s.euler("ZYX", 30, 30, 0)
    R = s.orientation
    axis, angle = rot.matrix_to_axis_angle(R)
    s.say(f"Euler ZYX (deg)     {fmt(np.degrees(rot.matrix_to_euler(R, 'ZYX')), 2)}")
    s.say(f"axis, angle (deg)   {fmt(axis)}, {np.degrees(angle):.2f}")
    s.say(f"rotation vector     {fmt(rot.matrix_to_rotvec(R))}")
    s.say(f"quaternion (w,x,y,z) {fmt(rot.matrix_to_quat(R))}")


@lesson.step(snapshot=0.0)
def round_trip(s, t):
    """Round trips come back to the last digit

    matrix -> quaternion -> axis-angle -> rotation vector -> matrix -> Euler -> matrix.
    Turn the cubes with the panels: the round trip stays within 1e-15."""
    if t == 0:
        s.euler("ZYX", 30, 30, 0)
    R = s.orientation
    q = rot.matrix_to_quat(R)
    axis, angle = rot.quat_to_axis_angle(q)
    v = axis * angle
    R2 = rot.rotvec_to_matrix(v)
    R3 = rot.euler_to_matrix(rot.matrix_to_euler(R2, "ZYX"), "ZYX")
    s.say(f"largest |R_after - R_before| = {np.abs(R3 - R).max():.1e}")


@lesson.step
def round_trip_at_the_lock(s):
    """At gimbal lock the angles do not come back

    ZYX (40, 90, 25) gives a matrix; converting it back gives other angles with the
    same matrix. At the lock only yaw - roll is fixed: the rest is a choice."""
    angles = np.radians([40.0, 90.0, 25.0])
    R = rot.euler_to_matrix(angles, "ZYX")
    back = rot.matrix_to_euler(R, "ZYX")
    s.euler("ZYX", 40, 90, 25)
    s.say(f"in: {fmt(np.degrees(angles), 1)} deg  ->  out: {fmt(np.degrees(back), 1)} deg")
    s.say(f"matrices differ by {np.abs(rot.euler_to_matrix(back, 'ZYX') - R).max():.1e}")


@lesson.step
def round_trip_at_half_turn(s):
    """At a half-turn the axis may flip

    A turn of 180 deg about u is the same as 180 deg about -u. The log returns one
    of the two by a fixed sign rule, here -u; both are right."""
    u = np.array([-0.8, 0.6, 0.0])
    R = rot.axis_angle_to_matrix(u, np.pi)
    s.orientation = R
    axis, angle = rot.matrix_to_axis_angle(R)
    s.axis(u, label="u")
    s.say(f"in: u = {fmt(u)}, 180 deg  ->  out: {fmt(axis)}, {np.degrees(angle):.1f} deg")


@lesson.step
def other_libraries(s):
    """Other libraries, other orders

    The lecture writes quaternions (w, x, y, z); scipy and glTF write (x, y, z, w).
    viewer.rotations has quat_to_xyzw and quat_from_xyzw for the hand-over."""
    s.euler("ZYX", 30, 30, 0)
    q = rot.matrix_to_quat(s.orientation)
    s.say(f"(w, x, y, z) = {fmt(q)}    (x, y, z, w) = {fmt(rot.quat_to_xyzw(q))}")


if __name__ == "__main__":
    lesson.main()
