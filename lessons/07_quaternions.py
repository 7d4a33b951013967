"""Lesson 7: unit quaternions: q p q*, q and -q, composition as a product.

Quaternions are written (w, x, y, z), scalar first, as in the lecture.

    python lessons/07_quaternions.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import ORANGE, PURPLE, TEAL, Lesson, ease

lesson = Lesson("Unit quaternions",
                intro="A unit quaternion q = (cos(theta/2), sin(theta/2) u) is a turn of theta about u. "
                      "Four numbers, no gimbal lock, and composing turns is multiplying.")


def fmt(q):
    return "(" + ", ".join(f"{v:+.3f}" for v in q) + ")"


@lesson.step
def half_angles(s):
    """q = (cos(theta/2), sin(theta/2) u)

    A turn of 90 deg about z is q = (cos 45, 0, 0, sin 45). The half angle is no
    typo: it is what makes q p q* turn by the whole theta."""
    q = rot.axis_angle_to_quat([0, 0, 1], np.radians(90))
    s.quaternion(*q)
    s.say(f"q = {fmt(q)},  |q| = {np.linalg.norm(q):.6f}")


@lesson.step(seconds=3)
def turning_a_vector(s, t):
    """Turning a vector: p' = q p q*

    Write the point p = (1, 0.3, 0) as the quaternion (0, p). Then q p q*, with q*
    the conjugate (w, -x, -y, -z), is (0, p'): p turned by theta about u."""
    s.show(cubes=False)
    s.camera(elevation=40)
    u, theta = np.array([0.0, 1.0, 0.0]), np.radians(120.0) * ease(t, 0, 3)
    q = rot.axis_angle_to_quat(u, theta)
    p = np.array([1.0, 0.3, 0.0])
    p_quat = np.concatenate([[0.0], p])
    turned = rot.quat_multiply(rot.quat_multiply(q, p_quat), rot.quat_conjugate(q))
    s.quaternion(*q)
    s.arrow(p, color=PURPLE, label="p")
    s.arrow(turned[1:], color=ORANGE, label="q p q*")
    s.axis(u, label="u")
    s.arc(u, np.degrees(theta), start=p, center=(0.0, 0.3, 0.0), color=ORANGE)
    s.say(f"q = {fmt(q)};  q p q* = {fmt(turned)}")


@lesson.step(seconds=8, snapshot=4.0)
def q_and_minus_q(s, t):
    """q and -q: one orientation

    Turn about z through 720 deg. At 360 deg the cubes are back where they
    began, but q = (-1, 0, 0, 0): q and -q give the same q p q*. Only after
    720 deg is q itself back at (1, 0, 0, 0)."""
    theta = np.radians(90.0 * t)
    q = np.concatenate([[np.cos(theta / 2)], np.sin(theta / 2) * np.array([0.0, 0.0, 1.0])])
    s.quaternion(*q)
    s.say(f"theta = {np.degrees(theta):.0f} deg,  q = {fmt(q)}")


@lesson.step
def composition(s):
    """Composition is a product

    q1 (left) is 90 deg about z, q2 (middle) 90 deg about x. The product q1 q2
    (right) is the turn q2 first, then q1 in the world: the same as R1 R2."""
    s.show(cubes=False, local_axes=False)
    q1 = rot.axis_angle_to_quat([0, 0, 1], np.pi / 2)
    q2 = rot.axis_angle_to_quat([1, 0, 0], np.pi / 2)
    q12 = rot.quat_multiply(q1, q2)
    s.side_by_side(3)  # three views of one camera: each body seen the same way
    for view, (q, label, color) in enumerate(((q1, "q1", TEAL), (q2, "q2", TEAL), (q12, "q1 q2", ORANGE))):
        with s.view(view):
            s.body(rot.quat_to_matrix(q), size=0.8, color=color, label=label)
    difference = np.abs(rot.quat_to_matrix(q12) - rot.quat_to_matrix(q1) @ rot.quat_to_matrix(q2)).max()
    s.say(f"q1 q2 = {fmt(q12)};  largest |R(q1 q2) - R(q1) R(q2)| = {difference:.1e}")


@lesson.step
def order_still_matters(s):
    """The order still matters: q1 q2 is not q2 q1

    Quaternion products do not commute, just like matrix products. Left: q1 q2.
    Right: q2 q1."""
    s.show(cubes=False, local_axes=False)
    q1 = rot.axis_angle_to_quat([0, 0, 1], np.pi / 2)
    q2 = rot.axis_angle_to_quat([1, 0, 0], np.pi / 2)
    s.side_by_side(2)
    with s.view(0):
        s.body(rot.quat_to_matrix(rot.quat_multiply(q1, q2)), size=0.8, color=ORANGE, label="q1 q2")
    with s.view(1):
        s.body(rot.quat_to_matrix(rot.quat_multiply(q2, q1)), size=0.8, color=PURPLE, label="q2 q1")
    s.say(f"q1 q2 = {fmt(rot.quat_multiply(q1, q2))},  q2 q1 = {fmt(rot.quat_multiply(q2, q1))}")


if __name__ == "__main__":
    lesson.main()
