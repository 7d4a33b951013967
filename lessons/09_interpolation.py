"""Lesson 9: interpolation: the lecture's table of sin values, then every naive lerp of orientations against slerp.

    python lessons/09_interpolation.py
"""

import numpy as np

from viewer import interpolation
from viewer import rotations as rot
from viewer.lesson import BLACK, BLUE, GRAY, ORANGE, RED, Lesson

lesson = Lesson("Interpolation",
                intro="Interpolation guesses f(x) between known points. For numbers a straight line "
                      "is fine; for orientations each naive lerp goes wrong in its own way, and slerp does not.")

# The lecture's table: f(x) = sin(x) known at x = 0, 1, ..., 6.
X = np.arange(7.0)
F = np.sin(X)


def to_world(x, f):
    """The graph's (x, f) in the world's x-y plane, facing the camera."""
    return np.column_stack([(np.asarray(x) - 3.0) * 0.5, np.asarray(f) * 0.8 + 0.35, np.zeros(np.size(x))])


def natural_cubic_spline(x, f, at):
    """The natural cubic spline through (x, f), evaluated at ``at`` (second derivative 0 at both ends)."""
    n = len(x) - 1
    h = np.diff(x)
    # Solve for the second derivatives m at the inner points (a tridiagonal system).
    A = np.zeros((n + 1, n + 1))
    b = np.zeros(n + 1)
    A[0, 0] = A[n, n] = 1.0
    for i in range(1, n):
        A[i, i - 1], A[i, i], A[i, i + 1] = h[i - 1], 2 * (h[i - 1] + h[i]), h[i]
        b[i] = 6 * ((f[i + 1] - f[i]) / h[i] - (f[i] - f[i - 1]) / h[i - 1])
    m = np.linalg.solve(A, b)
    i = np.clip(np.searchsorted(x, at) - 1, 0, n - 1)
    s = (at - x[i]) / h[i]
    return ((1 - s) * f[i] + s * f[i + 1]
            + h[i] ** 2 / 6 * (((1 - s) ** 3 - (1 - s)) * m[i] + (s ** 3 - s) * m[i + 1]))


def draw_table(s):
    s.show(cubes=False, local_axes=False, global_axes=False, grid=False)
    s.camera(azimuth=0, elevation=0, distance=4.6, target=(0.0, 0.35, 0.0))
    s.line(to_world([-0.3, 6.3], [0, 0]), GRAY, 2.0)  # the x axis of the graph
    for x, f in zip(X, F):
        s.point(to_world([x], [f])[0], BLACK, 0.045)
        s.label(f"{f:.4f}", to_world([x], [f])[0] + [0.0, 0.12 if f >= 0 else -0.12, 0.0], size=15, align="center")


@lesson.step
def known_points(s):
    """Known points: x and f(x) = sin(x)

    The lecture's table: f(0) = 0, f(1) = 0.8415, f(2) = 0.9093, ... f(6) = -0.2794.
    What is f(2.5)? Interpolation guesses it from the neighbours."""
    draw_table(s)


@lesson.step
def nearest_neighbour(s):
    """Nearest neighbour: copy the closest point

    f(2.5) is f(2) or f(3). The guess jumps half-way between the points."""
    draw_table(s)
    x = np.linspace(-0.3, 6.3, 600)
    s.line(to_world(x, F[np.clip(np.round(x), 0, 6).astype(int)]), RED, 3.0)


@lesson.step
def linear(s):
    """Linear: a straight line between neighbours

    f(x) = (1 - t) f(i) + t f(i + 1) with t = x - i. Continuous, but with corners
    at the known points. This is lerp, and for positions it is fine."""
    draw_table(s)
    s.line(to_world(X, F), ORANGE, 3.0)


@lesson.step
def spline(s):
    """Spline: smooth curves through every point

    A natural cubic spline (blue) bends smoothly through all seven points and
    lies close to the true sin(x) (gray)."""
    draw_table(s)
    x = np.linspace(0.0, 6.0, 300)
    s.line(to_world(x, np.sin(x)), GRAY, 2.0)
    s.line(to_world(x, natural_cubic_spline(X, F, x)), BLUE, 3.0)


def lab(s, R0, R1, **settings):
    """The interpolation lab between R0 and R1, every method shown, t playing from 0 (0.25 per second).

    ``focus=`` names the method drawn big; the others are drawn small beside it."""
    s.mode("interpolate", start_wxyz=rot.matrix_to_quat(R0), end_wxyz=rot.matrix_to_quat(R1),
           t=0.0, playing=True, speed_per_s=0.25, **settings)


def degrees(radians):
    return float(np.degrees(radians))


@lesson.step(snapshot=2.0)
def lerp_every_representation(s):
    """Orientations: lerp each representation, or slerp

    From the identity to 90 deg about x. Element-wise matrix lerp squashes the cube
    (at t = 0.5 it is no rotation); lerp of q leaves the unit sphere; Euler and
    rotation-vector lerps happen to be right here. Slerp turns evenly."""
    R0, R1 = np.eye(3), rot.rot_x(np.pi / 2)
    lab(s, R0, R1, focus="matrix_lerp")
    euler, rotvec = (interpolation.measure(m, R0, R1) for m in ("euler_lerp", "rotvec_lerp"))
    s.say(f"Measured: Euler lerp's path is {euler.ratio:.2f}x the turn, rotation-vector lerp's "
          f"{rotvec.ratio:.2f}x; both turn evenly (speed varies {euler.speed_ratio:.2f}x and "
          f"{rotvec.speed_ratio:.2f}x).")


@lesson.step(snapshot=2.0)
def near_gimbal_lock(s):
    """Past gimbal lock, Euler lerp takes a detour

    From the identity to a 100 deg turn about y: pitch 0 to 100, past the ZYX lock at
    pitch 90. The textbook ZYX angles of the end keep pitch within 90 deg, so yaw and
    roll jump (below): lerping the angles swings the cubes away from slerp's arc, and
    slows them down as pitch nears the lock."""
    R0, R1 = np.eye(3), rot.rot_y(np.radians(100))
    lab(s, R0, R1, focus="euler_lerp")
    yaw, pitch, roll = np.degrees(rot.matrix_to_euler(R1, "ZYX"))
    euler = interpolation.measure("euler_lerp", R0, R1)
    s.say(f"The end's ZYX angles: yaw {yaw:.0f}, pitch {pitch:.0f}, roll {roll:.0f} deg.")
    s.say(f"Measured: Euler lerp turns {degrees(euler.path):.0f} deg for the {degrees(euler.turn):.0f} deg "
          f"turn ({euler.ratio:.2f}x), and its speed varies {euler.speed_ratio:.1f}x.")


@lesson.step(snapshot=2.0)
def the_long_way(s):
    """q0 . q1 < 0: the long way round

    q and -q are one orientation, so there are two arcs between two orientations.
    With the shortest-path switch off, the quaternion methods take the long one."""
    q0, q1 = [0.8, 0.0, 0.0, 0.6], [0.3, 0.0, 0.3, -0.9]
    lab(s, rot.quat_to_matrix(q0), rot.quat_to_matrix(q1), shortest=False, focus="nlerp")


#: The moment of the constant-speed step's picture: the lab's t = 0.25, where nlerp is farthest from slerp
#: (at t = 0.5 the two meet).
NLERP_MOMENT = 0.25


@lesson.step(snapshot=NLERP_MOMENT / 0.25)  # the lab plays 0.25 of t per second
def constant_speed(s):
    """Slerp turns at a constant speed

    slerp and nlerp follow the same arc; nlerp runs slow at the ends and fast in
    the middle (see the speed chart in the panel), so it lags behind slerp's faint
    cube, catches up at t = 0.5 and runs ahead. Slerp: q(t) = q0 (q0^-1 q1)^t."""
    R0, R1 = np.eye(3), rot.axis_angle_to_matrix([1, 1, 0], np.radians(170))
    lab(s, R0, R1, quat_lerp=False, matrix_lerp=False, euler_lerp=False, rotvec_lerp=False)
    t = NLERP_MOMENT
    slerp, nlerp = (interpolation.interpolate(m, R0, R1, t) for m in ("slerp", "nlerp"))
    gone = degrees(rot.geodesic_angle(R0, nlerp)), degrees(rot.geodesic_angle(R0, slerp))
    s.say(f"Measured at t = {t}: slerp has turned {gone[1]:.1f} deg, nlerp {gone[0]:.1f} deg; nlerp's speed "
          f"varies {interpolation.measure('nlerp', R0, R1).speed_ratio:.2f}x, slerp's "
          f"{interpolation.measure('slerp', R0, R1).speed_ratio:.2f}x.")


if __name__ == "__main__":
    lesson.main()
