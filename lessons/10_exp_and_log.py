"""Lesson 10: exp and log: rotation vector to matrix and back, with the log's three cases.

    python lessons/10_exp_and_log.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import ORANGE, PURPLE, Lesson

lesson = Lesson("Exp and log",
                intro="exp turns a rotation vector into a matrix (Rodrigues' formula); log turns a "
                      "matrix back into a rotation vector. The log has three cases.")

V_RADIUS = 0.035  # the rotation vectors' arrows: thick, and seen through the cubes (xray)


def fmt(values):
    return "(" + ", ".join(f"{v:+.3f}" for v in np.ravel(values)) + ")"


@lesson.step
def exp(s):
    """exp: rotation vector -> matrix

    R = exp([v]) = I + sin(theta) [u] + (1 - cos(theta)) [u]^2, with theta = |v| and
    u = v / theta. Here v = (0.6, 0.8, 0.4) (the arrow, drawn to scale)."""
    v = np.array([0.6, 0.8, 0.4])
    s.orientation = rot.rotvec_to_matrix(v)
    s.camera(azimuth=-50, elevation=15)  # v across the screen, not at the camera
    s.arrow(v, color=PURPLE, label="v", radius=V_RADIUS, xray=True)
    s.say(f"theta = |v| = {np.linalg.norm(v):.4f} rad = {np.degrees(np.linalg.norm(v)):.2f} deg")


@lesson.step
def log_case_identity(s):
    """log, case (i): R = I

    tr R = 3, so theta = 0: no turn, and every axis is as good as any other.
    The log is the zero vector."""
    s.orientation = np.eye(3)
    s.say(f"log(I) = {fmt(rot.matrix_to_rotvec(np.eye(3)))}")


@lesson.step
def log_case_half_turn(s):
    """log, case (ii): tr R = -1, a half-turn

    theta = pi and sin(theta) = 0, so (R - R^T) / (2 sin theta) is 0/0. Instead
    take omega as a normalised column of (R + I) / 2. Both omega pi and -omega pi
    are right."""
    u = np.array([0.0, 0.6, 0.8])
    R = rot.axis_angle_to_matrix(u, np.pi)
    s.orientation = R
    s.camera(azimuth=-60, elevation=10, distance=8.0)  # omega pi and -omega pi are pi long each
    v = rot.matrix_to_rotvec(R)
    s.arrow(v, color=PURPLE, label="omega pi", radius=V_RADIUS, xray=True)
    s.arrow(-v, color=ORANGE, label="-omega pi", radius=V_RADIUS, xray=True)
    s.say(f"tr R = {np.trace(R):+.3f};  log R = {fmt(v)}")


@lesson.step
def log_general_case(s):
    """log, case (iii): everything else

    theta = acos((tr R - 1) / 2) in (0, pi), and [omega] = (R - R^T) / (2 sin theta):
    omega = (R32 - R23, R13 - R31, R21 - R12) / (2 sin theta)."""
    R = rot.euler_to_matrix(np.radians([30, 30, 40]), "ZYX")
    s.orientation = R
    s.camera(azimuth=-50, elevation=15)  # theta omega across the screen, not at the camera
    theta = np.arccos((np.trace(R) - 1) / 2)
    omega = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * np.sin(theta))
    s.arrow(theta * omega, color=PURPLE, label="theta omega", radius=V_RADIUS, xray=True)
    s.say(f"theta = {np.degrees(theta):.2f} deg,  omega = {fmt(omega)}")
    s.say(f"by hand - rotations.matrix_to_rotvec: {np.abs(theta * omega - rot.matrix_to_rotvec(R)).max():.1e}")


@lesson.step(seconds=4, snapshot=2.0)
def exp_log_make_slerp(s, t):
    """exp and log make slerp

    R(t) = R0 exp(t log(R0^T R1)): take the rotation between the two ends, scale
    its angle by t, apply. See-through: R0 and R1."""
    R0 = rot.euler_to_matrix(np.radians([-30, 0, 0]), "ZYX")
    R1 = rot.euler_to_matrix(np.radians([60, 40, 20]), "ZYX")
    f = t / 4.0
    s.orientation = R0 @ rot.rotvec_to_matrix(f * rot.matrix_to_rotvec(R0.T @ R1))
    s.ghost(R0, alpha=0.2)
    s.ghost(R1, alpha=0.2)
    s.say(f"t = {f:.2f}")


if __name__ == "__main__":
    lesson.main()
