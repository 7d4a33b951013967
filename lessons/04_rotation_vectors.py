"""Lesson 4: rotation vectors (axis-angle) and their many-to-one problem.

    python lessons/04_rotation_vectors.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import BLACK, ORANGE, PURPLE, TEAL, Lesson

lesson = Lesson("Rotation vectors",
                intro="A rotation vector v = theta u packs the axis u and the angle theta into three "
                      "numbers. Like Euler angles, three numbers cannot describe every orientation "
                      "once and smoothly.")

V_RADIUS = 0.035  # the rotation vector's arrow: thick, and seen through the cubes (xray)


@lesson.step
def axis_times_angle(s):
    """A rotation vector is axis times angle

    Turn 100 deg about the axis u = (1, 1, 0)/sqrt(2). The rotation vector points
    along u and is theta = 1.75 rad long (the arrow: 1.75 world units)."""
    u = np.array([1.0, 1.0, 0.0]) / np.sqrt(2.0)
    theta = np.radians(100.0)
    s.orientation = rot.axis_angle_to_matrix(u, theta)
    s.show(cubes=True)
    s.camera(azimuth=-40, elevation=20)  # u across the screen, not at the camera
    s.arrow(theta * u, color=PURPLE, label="v = theta u", radius=V_RADIUS, xray=True)
    s.say(f"v = ({theta * u[0]:.3f}, {theta * u[1]:.3f}, {theta * u[2]:.3f}),  |v| = theta = {theta:.3f} rad")


@lesson.step(seconds=6, snapshot=3.5)
def one_angle_in_2d(s, t):
    """In 2D, one angle: many numbers for one orientation

    A turn in the x-y plane is one angle theta. Turning on, theta grows without end
    (the spiral), but theta and theta + 360 deg are the same orientation: many
    numbers, one pose. Keep theta in (-180, 180] and it jumps instead."""
    s.show(cubes=False, local_axes=False, grid=False)
    s.camera(azimuth=0, elevation=0, distance=5.0)
    theta = 120.0 * t  # degrees
    s.body(rot.rot_z(np.radians(theta)), size=0.45, color=TEAL)
    turns = np.radians(np.linspace(0.0, theta, 200))
    radius = 0.7 + 0.12 * turns / (2 * np.pi)
    s.line(np.column_stack([radius * np.cos(turns), radius * np.sin(turns), np.zeros_like(turns)]), ORANGE)
    wrapped = (theta + 180.0) % 360.0 - 180.0
    if wrapped == -180.0:
        wrapped = 180.0
    s.say(f"theta = {theta:.0f} deg;  the same as {wrapped:.0f} deg in (-180, 180]")


@lesson.step(seconds=4, snapshot=2.4)
def the_flip_at_pi(s, t):
    """The flip at pi

    Turn steadily about x from 150 to 210 deg. The rotation vector (the log, with
    its angle in [0, pi]) grows to length pi, then jumps to the opposite side:
    210 deg about x is 150 deg about -x."""
    angle = np.radians(150.0 + 15.0 * t)
    R = rot.rot_x(angle)
    s.orientation = R
    s.camera(azimuth=25, elevation=20, distance=6.5)  # x across the screen: v (pi long) flips sides
    v = rot.matrix_to_rotvec(R)
    s.arrow(v, color=PURPLE, label="v", radius=V_RADIUS, xray=True)
    s.axis((1, 0, 0), color=BLACK, length=2.0)
    s.say(f"turned {np.degrees(angle):.0f} deg about x;  v = ({v[0]:+.3f}, 0, 0),  |v| = {np.linalg.norm(v):.3f}")


@lesson.step
def many_vectors_one_rotation(s):
    """Many vectors, one rotation

    v (left) and v - 2 pi u (right, the same axis the other way, 2 pi - theta long)
    turn the body to the same orientation. Adding any multiple of 2 pi u changes
    the vector, never the rotation."""
    s.show(cubes=False, local_axes=False)
    u = np.array([0.0, 0.0, 1.0])
    theta = np.radians(120.0)
    v1, v2 = theta * u, (theta - 2 * np.pi) * u
    R1, R2 = rot.rotvec_to_matrix(v1), rot.rotvec_to_matrix(v2)
    s.camera(azimuth=30, elevation=25, distance=6.5)  # the 4.19 long v - 2 pi u in the frame too
    s.side_by_side(2)  # two views of one camera: the two bodies seen the same way
    for view, v, R, color in ((0, v1, R1, TEAL), (1, v2, R2, ORANGE)):
        with s.view(view):
            s.body(R, size=0.8, color=color, label=f"v = (0, 0, {v[2]:.2f})")
            s.arrow(v, color=PURPLE, radius=V_RADIUS, xray=True)
    s.say(f"angle between the two rotations: {np.degrees(rot.geodesic_angle(R1, R2)):.1e} deg")


if __name__ == "__main__":
    lesson.main()
