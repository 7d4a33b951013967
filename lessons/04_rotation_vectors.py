r"""Lesson 4: rotation vectors (axis-angle) and their many-to-one problem.

python lessons/04_rotation_vectors.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import BLACK, ORANGE, PURPLE, TEAL, Lesson

lesson = Lesson(
    "Rotation vectors",
    intro=r"A rotation vector $v = \theta\,\hat{u}$ packs the axis $\hat{u}$ and the angle $\theta$ into three "
    "numbers. Like Euler angles, three numbers cannot describe every orientation "
    "once and smoothly.",
)

V_RADIUS = 0.035  # the rotation vector's arrow: thick, and seen through the cubes (xray)


@lesson.step
def axis_times_angle(s):
    r"""A rotation vector is axis times angle

    Turn $100^\circ$ about the axis $\hat{u} = (1, 1, 0)/\sqrt{2}$. The rotation vector
    $v = \theta\,\hat{u}$ points along $\hat{u}$ and is $\theta = 1.75$ long, in radians
    (the arrow: 1.75 world units)."""
    u = np.array([1.0, 1.0, 0.0]) / np.sqrt(2.0)
    theta = np.radians(100.0)
    s.orientation = rot.axis_angle_to_matrix(u, theta)
    s.show(cubes=True)
    s.camera(azimuth=-40, elevation=20)  # u across the screen, not at the camera
    s.arrow(theta * u, color=PURPLE, label=r"$v = \theta\,\hat{u}$", radius=V_RADIUS, xray=True)
    s.say(
        f"$v$ = ({theta * u[0]:.3f}, {theta * u[1]:.3f}, {theta * u[2]:.3f}),  "
        f"$\\lVert v \\rVert = \\theta$ = {np.linalg.norm(theta * u):.3f} rad"
    )


@lesson.step(seconds=6, snapshot=3.5)
def one_angle_in_2d(s, t):
    r"""In 2D, one angle: many numbers for one orientation

    A turn in the x-y plane is one angle $\theta$. Turning on, $\theta$ grows without end
    (the spiral), but $\theta$ and $\theta + 360^\circ$ are the same orientation: many
    numbers, one pose. Keep $\theta$ in $(-180^\circ, 180^\circ]$ and it jumps instead
    (next step)."""
    s.show(cubes=False, local_axes=False, grid=False)
    s.camera(azimuth=0, elevation=0, distance=5.0)
    theta = 120.0 * t  # degrees
    s.body(rot.rot_z(np.radians(theta)), size=0.45, color=TEAL)
    turns = np.radians(np.linspace(0.0, theta, 200))
    radius = 0.7 + 0.12 * turns / (2 * np.pi)
    s.line(np.column_stack([radius * np.cos(turns), radius * np.sin(turns), np.zeros_like(turns)]), ORANGE)
    s.say(
        f"$\\theta$ = {theta:.0f}$^\\circ$;  the same as {wrapped(theta):.0f}$^\\circ$ in $(-180^\\circ, 180^\\circ]$"
    )


def wrapped(theta_deg):
    """The angle in (-180, 180] with the same orientation as ``theta_deg`` (degrees)."""
    angle = (theta_deg + 180.0) % 360.0 - 180.0
    return 180.0 if angle == -180.0 else angle


JUMP = (179.0, 181.0)  # the two moments of the jump step: just before and just after a half-turn


@lesson.step
def the_jump_at_180(s):
    r"""In 2D, the angle jumps at $180^\circ$

    Turn on past the half-turn, from $179^\circ$ (left) to $181^\circ$ (right): the body
    moves by $2^\circ$, but the angle kept in $(-180^\circ, 180^\circ]$ (the orange arc,
    measured from $x$) jumps from $179^\circ$ to $-179^\circ$. Nearby orientations,
    far-apart numbers: the discontinuity."""
    s.show(cubes=False, local_axes=False, grid=False)
    s.camera(azimuth=0, elevation=0, distance=5.0)
    s.side_by_side(2)
    for view, theta in enumerate(JUMP):
        readout = wrapped(theta)
        with s.view(view):
            s.body(rot.rot_z(np.radians(theta)), size=0.45, color=TEAL)
            s.line([[0.0, 0.0, 0.0], [1.3, 0.0, 0.0]], BLACK, 2.0)  # where the angle is measured from
            s.arc((0, 0, 1), readout, start=(1, 0, 0), radius=0.8, color=ORANGE, width=5.0)
            s.label(f"$\\theta = {readout:.0f}^\\circ$", [0.0, -1.1, 0.0], align="center")
    R0, R1 = (rot.rot_z(np.radians(theta)) for theta in JUMP)
    s.say(
        f"the bodies are {np.degrees(rot.geodesic_angle(R0, R1)):.0f}$^\\circ$ apart;  the readouts "
        f"{wrapped(JUMP[0]):.0f}$^\\circ$ and {wrapped(JUMP[1]):.0f}$^\\circ$, "
        f"{abs(wrapped(JUMP[0]) - wrapped(JUMP[1])):.0f}$^\\circ$ apart"
    )


@lesson.step(seconds=4, snapshot=2.4)
def the_flip_at_pi(s, t):
    r"""The flip at $\pi$

    Turn steadily about $x$ from $150^\circ$ to $210^\circ$. The rotation vector (the log,
    with its angle in $[0, \pi]$) grows to length $\pi$, then jumps to the opposite side:
    $210^\circ$ about $x$ is $150^\circ$ about $-x$."""
    angle = np.radians(150.0 + 15.0 * t)
    R = rot.rot_x(angle)
    s.orientation = R
    s.camera(azimuth=25, elevation=20, distance=6.5)  # x across the screen: v (pi long) flips sides
    v = rot.matrix_to_rotvec(R)
    s.arrow(v, color=PURPLE, label="v", radius=V_RADIUS, xray=True)
    s.axis((1, 0, 0), color=BLACK, length=2.0)
    s.say(
        f"turned {np.degrees(angle):.0f}$^\\circ$ about $x$;  $v$ = ({v[0]:+.3f}, 0, 0),  "
        f"$\\lVert v \\rVert$ = {np.linalg.norm(v):.3f} rad"
    )


@lesson.step
def many_vectors_one_rotation(s):
    r"""Many vectors, one rotation

    $v$ (left) and $v - 2\pi\hat{u}$ (right, the same axis the other way, $2\pi - \theta$
    long) turn the body to the same orientation. Adding any multiple of $2\pi\hat{u}$
    changes the vector, never the rotation."""
    s.show(cubes=False, local_axes=False)
    u = np.array([0.0, 0.0, 1.0])
    theta = np.radians(120.0)
    v1, v2 = theta * u, (theta - 2 * np.pi) * u
    R1, R2 = rot.rotvec_to_matrix(v1), rot.rotvec_to_matrix(v2)
    s.camera(azimuth=30, elevation=25, distance=6.5)  # the 4.19 long v - 2 pi u in the frame too
    s.side_by_side(2)  # two views of one camera: the two bodies seen the same way
    for view, v, R, color in ((0, v1, R1, TEAL), (1, v2, R2, ORANGE)):
        with s.view(view):
            s.body(R, size=0.8, color=color, label=f"$v$ = (0, 0, {v[2]:.2f}) rad")
            s.arrow(v, color=PURPLE, radius=V_RADIUS, xray=True)
    s.say(f"angle between the two rotations: {np.degrees(rot.geodesic_angle(R1, R2)):.1e}$^\\circ$")


#: The flip in the ball: a steady turn about a fixed axis through the half-turn (degrees, over its seconds).
BALL_AXIS = np.array([1.0, 2.0, -2.0]) / 3.0  # a unit axis, nearly in the screen at the default camera
BALL_TURN = (90.0, 270.0)  # from 90 to 270 degrees about BALL_AXIS, 22.5 degrees a second
BALL_SECONDS = 8.0
BALL_MARKS = (179.0, 181.0)  # the two moments marked: just before and just after the half-turn


def ball_angle(t):
    """The turn's angle (degrees) t seconds into the step: steady, from BALL_TURN[0] to BALL_TURN[1]."""
    start, end = BALL_TURN
    return start + (end - start) * min(t, BALL_SECONDS) / BALL_SECONDS


@lesson.step(seconds=BALL_SECONDS)  # the picture: the end, the whole path
def the_flip_in_the_ball(s, t):
    r"""The flip in the ball of all rotations

    Every rotation is a point $v = \theta\,\hat{u}$ of the ball $\lVert v \rVert \le \pi$ (left). Turn
    steadily about one axis $\hat{u}$ from $90^\circ$ to $270^\circ$: the point runs out to the surface
    at $+\pi\hat{u}$, leaves there and comes back at the opposite side, $-\pi\hat{u}$, and runs inwards.
    The two points of the surface are one half-turn: the black path so far is cut there, the
    rotation is not. The teal dots: the turn just before and just after the half-turn. The
    quaternion (right) does not jump: $q$ runs out to the surface, $w = 0$, and on with $w < 0$."""
    s.mode("space", paths="turn", turn_speed_deg_per_s=0.0, box=False)  # the step's own turn: no loop drawn
    s.camera(distance=5.6)  # a little farther than the default: the labels at the surface stay in the views
    angle = ball_angle(t)
    s.quaternion(*rot.axis_angle_to_quat(BALL_AXIS, np.radians(angle)))  # q continuous: w < 0 past 180
    so_far = np.linspace(BALL_TURN[0], max(angle, BALL_TURN[0] + 0.5), 121)
    s.space_path([turned(a) for a in so_far], color=BLACK)
    for a in BALL_MARKS:  # unlabelled: beside the surface their labels would cover the orientation's
        if angle >= a:
            s.space_point(turned(a), color=TEAL)
    R_before, R_after = (turned(a) for a in BALL_MARKS)
    before, after = rot.matrix_to_rotvec(R_before), rot.matrix_to_rotvec(R_after)
    s.say(
        f"turned {angle:.0f}$^\\circ$ about $\\hat{{u}}$ = {vector(BALL_AXIS)};  "
        f"$v$ = {vector(rot.matrix_to_rotvec(s.orientation))} rad"
    )
    s.say(
        f"teal, at {BALL_MARKS[0]:.0f}$^\\circ$: $v$ = {vector(before)};  at {BALL_MARKS[1]:.0f}$^\\circ$: "
        f"$v$ = {vector(after)};  $\\lVert v \\rVert$ = {np.linalg.norm(before):.3f} and "
        f"{np.linalg.norm(after):.3f} rad, yet the rotations are "
        f"{np.degrees(rot.geodesic_angle(R_before, R_after)):.0f}$^\\circ$ apart"
    )


def turned(angle_deg):
    """The rotation of ``angle_deg`` degrees about BALL_AXIS."""
    return rot.axis_angle_to_matrix(BALL_AXIS, np.radians(angle_deg))


def vector(v):
    """'(+2.085, +1.043, -2.085)': a rotation vector as the notes print it (radians)."""
    return "(" + ", ".join(f"{x:+.3f}" for x in v) + ")"


if __name__ == "__main__":
    lesson.main()
