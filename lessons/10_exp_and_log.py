"""Lesson 10: exp and log: rotation vector to matrix and back, with the log's three cases.

python lessons/10_exp_and_log.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import ORANGE, PURPLE, Lesson

lesson = Lesson(
    "Exp and log",
    intro="exp turns a rotation vector into a matrix (Rodrigues' formula); log turns a "
    "matrix back into a rotation vector. The log has three cases.",
)

V_RADIUS = 0.035  # the rotation vectors' arrows: thick, and seen through the cubes (xray)


def fmt(values):
    return "(" + ", ".join(f"{v:+.3f}" for v in np.ravel(values)) + ")"


def rodrigues_matrix(u, theta):
    """Rodrigues' formula written out entry by entry, as on the lecture's slide (u a unit axis, theta in radians)."""
    (x, y, z), c, s = u, np.cos(theta), np.sin(theta)
    k = 1.0 - c
    return np.array(
        [
            [c + x * x * k, x * y * k - z * s, x * z * k + y * s],
            [y * x * k + z * s, c + y * y * k, y * z * k - x * s],
            [z * x * k - y * s, z * y * k + x * s, c + z * z * k],
        ]
    )


V = np.array([0.6, 0.8, 0.4])  # the exp step's rotation vector, in radians


@lesson.step
def exp(s):
    r"""exp: rotation vector -> matrix (Rodrigues' formula)

    $$R = \exp([v]_\times) = I + \sin\theta\,[u]_\times + (1 - \cos\theta)\,[u]_\times^2, \qquad \theta = \lVert v \rVert,\quad u = v / \theta$$

    $$R = \begin{bmatrix} \cos\theta + u_x^2 (1 - \cos\theta) & u_x u_y (1 - \cos\theta) - u_z \sin\theta & u_x u_z (1 - \cos\theta) + u_y \sin\theta \\ u_y u_x (1 - \cos\theta) + u_z \sin\theta & \cos\theta + u_y^2 (1 - \cos\theta) & u_y u_z (1 - \cos\theta) - u_x \sin\theta \\ u_z u_x (1 - \cos\theta) - u_y \sin\theta & u_z u_y (1 - \cos\theta) + u_x \sin\theta & \cos\theta + u_z^2 (1 - \cos\theta) \end{bmatrix}$$

    The arrow is $v$, drawn to scale (1 rad long is 1 unit)."""
    v = V
    theta = np.linalg.norm(v)
    R = rot.rotvec_to_matrix(v)
    s.orientation = R
    s.camera(azimuth=-50, elevation=15)  # v across the screen, not at the camera
    s.arrow(v, color=PURPLE, label="$v$", radius=V_RADIUS, xray=True)
    s.say(
        rf"$v$ = {fmt(v)} rad:  $\theta = \lVert v \rVert$ = {theta:.4f} rad = {np.degrees(theta):.2f} deg;  the matrix above "
        f"- rotations.rotvec_to_matrix: {np.abs(rodrigues_matrix(v / theta, theta) - R).max():.1e}"
    )


@lesson.step
def log_case_identity(s):
    r"""log, case (i): R = I

    $\operatorname{tr} R = 3$, so $\theta = 0$: no turn, and every axis is as good
    as any other. The log is the zero vector."""
    s.orientation = np.eye(3)
    s.say(f"log(I) = {fmt(rot.matrix_to_rotvec(np.eye(3)))} rad")


HALF_TURN_AXIS = np.array([0.0, 0.6, 0.8])


@lesson.step
def log_case_half_turn(s):
    r"""log, case (ii): tr R = -1 (up to rounding), a half-turn

    $\theta = \pi,\ \sin\theta = 0$: the general $(R - R^\mathsf{T}) / (2 \sin\theta)$ is 0/0. Instead:

    $$R + I = 2\,\omega\,\omega^\mathsf{T}, \qquad \omega = \frac{1}{\sqrt{2(1 + r_{33})}} \begin{bmatrix} r_{13} \\ r_{23} \\ 1 + r_{33} \end{bmatrix}$$

    Each column of $R + I$ lies along the axis: normalise one that is not zero
    (3.63 above uses column 3; 3.64 and 3.65 columns 2 and 1), best the longest.
    Here column 1 is zero. $\log R = \pm\pi\,\omega$: both are right."""
    R = rot.axis_angle_to_matrix(HALF_TURN_AXIS, np.pi)
    s.orientation = R
    s.camera(azimuth=-60, elevation=10, distance=8.0)  # omega pi and -omega pi are pi long each
    v = rot.matrix_to_rotvec(R)
    s.arrow(v, color=PURPLE, label=r"$\pi\,\omega$", radius=V_RADIUS, xray=True)
    s.arrow(-v, color=ORANGE, label=r"$-\pi\,\omega$", radius=V_RADIUS, xray=True)
    lengths = np.linalg.norm(R + np.eye(3), axis=0)
    longest = int(np.argmax(lengths))
    omega = (R + np.eye(3))[:, longest] / lengths[longest]
    s.say(
        rf"$\operatorname{{tr}} R$ = {np.trace(R):+.4f};  the columns of $R + I$ are {', '.join(f'{n:.3f}' for n in lengths)} long"
    )
    s.say(rf"column {longest + 1} normalised: $\omega$ = {fmt(omega)};  $\log R$ = {fmt(v)} rad")


@lesson.step
def log_general_case(s):
    r"""log, case (iii): everything else

    $\theta = \cos^{-1}((\operatorname{tr} R - 1)/2) \in (0, \pi)$ and
    $[\omega]_\times = (R - R^\mathsf{T}) / (2 \sin\theta)$, with the lecture's 1-based entries:

    $$\omega = \frac{1}{2\sin\theta} \begin{bmatrix} R_{32} - R_{23} \\ R_{13} - R_{31} \\ R_{21} - R_{12} \end{bmatrix}$$"""
    R = rot.euler_to_matrix(np.radians([30, 30, 40]), "ZYX")
    s.orientation = R
    s.camera(azimuth=-50, elevation=15)  # theta omega across the screen, not at the camera
    theta = np.arccos((np.trace(R) - 1) / 2)
    omega = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * np.sin(theta))
    s.arrow(theta * omega, color=PURPLE, label=r"$\theta\,\omega$", radius=V_RADIUS, xray=True)
    s.say(rf"$\theta$ = {np.degrees(theta):.2f} deg,  $\omega$ = {fmt(omega)}")
    s.say(f"by hand - rotations.matrix_to_rotvec: {np.abs(theta * omega - rot.matrix_to_rotvec(R)).max():.1e}")


@lesson.step(seconds=4, snapshot=2.0)
def exp_log_make_slerp(s, t):
    r"""exp and log make slerp

    $R(t) = R_0 \exp(t \log(R_0^\mathsf{T} R_1)) = R_0\,(R_0^\mathsf{T} R_1)^t$: take the
    rotation between the two ends, scale its angle by t, apply. See-through: $R_0$ and $R_1$."""
    R0 = rot.euler_to_matrix(np.radians([-30, 0, 0]), "ZYX")
    R1 = rot.euler_to_matrix(np.radians([60, 40, 20]), "ZYX")
    f = t / 4.0
    s.orientation = R0 @ rot.rotvec_to_matrix(f * rot.matrix_to_rotvec(R0.T @ R1))
    s.ghost(R0, alpha=0.2)
    s.ghost(R1, alpha=0.2)
    s.say(f"t = {f:.2f}")


#: The ends of the step beyond [0, 1]: a turn of TURN_DEG between them (twice it stays below 180 deg).
TURN_DEG = 50.0
R0_OUT = rot.euler_to_matrix(np.radians([-30, 0, 0]), "ZYX")
RELATIVE_AXIS = np.array([1.0, 1.0, 1.0]) / np.sqrt(3.0)
R1_OUT = R0_OUT @ rot.axis_angle_to_matrix(RELATIVE_AXIS, np.radians(TURN_DEG))
RED_CUBE = np.array([0.625, 0.0, 0.0])  # the red cube's centre in the body's frame (2.5 x the cubes' scale 0.25)


@lesson.step(seconds=4, snapshot=4.0)
def beyond_zero_and_one(s, t):
    r"""R^t for t outside [0, 1]: t = 2 turns twice

    $R^t$ scales the angle of a rotation: $R^0 = I$, $R^1 = R$, $R^2 = R\,R$. So slerp's
    $R_0\,(R_0^\mathsf{T} R_1)^t$ runs on past $R_1$ for $t > 1$ (extrapolation) and
    back past $R_0$ for $t < 0$. Here t runs from 0 to 2. See-through: $R_0$ and $R_1$."""
    f = min(t / 2.0, 2.0)
    R = rot.slerp(R0_OUT, R1_OUT, f)
    s.orientation = R
    s.ghost(R0_OUT, alpha=0.2)
    s.ghost(R1_OUT, alpha=0.2)
    # The path of the labels, 1.6 times the red cube's centre: an arc about the world axis of R0^T R1 (R0 u).
    axis = R0_OUT @ RELATIVE_AXIS
    red = R0_OUT @ RED_CUBE
    center = axis * (axis @ red)
    s.arc(axis, f * TURN_DEG, red - center, radius=1.6 * np.linalg.norm(red - center), center=1.6 * center, width=4.0)
    for name, M in (("$R_0$", R0_OUT), ("$R_1$", R1_OUT), ("$R(t)$", R)):
        s.label(name, 1.6 * M @ RED_CUBE, align="center")
    turn = np.degrees(rot.geodesic_angle(R0_OUT, R1_OUT))
    s.say(
        f"t = {f:.2f}: turned {np.degrees(rot.geodesic_angle(R0_OUT, R)):.1f} deg from $R_0$ "
        f"($R_0$ to $R_1$: {turn:.1f} deg, times t: {f * turn:.1f} deg)"
    )
    s.say(
        r"$R(2) - R_1\,(R_0^\mathsf{T} R_1)$, the turn applied twice: "
        f"{np.abs(rot.slerp(R0_OUT, R1_OUT, 2.0) - R1_OUT @ R0_OUT.T @ R1_OUT).max():.1e}"
    )


if __name__ == "__main__":
    lesson.main()
