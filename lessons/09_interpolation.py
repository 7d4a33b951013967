"""Lesson 9: interpolation: the lecture's table of sin values, then every naive lerp of orientations against slerp.

python lessons/09_interpolation.py
"""

import numpy as np

from viewer import interpolation
from viewer import rotations as rot
from viewer.lesson import BLACK, BLUE, GRAY, ORANGE, PURPLE, RED, Lesson

lesson = Lesson(
    "Interpolation",
    intro="Interpolation guesses f(x) between known points. For numbers a straight line "
    "is fine; for orientations each naive lerp goes wrong in its own way, and slerp does not.",
)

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
    return (1 - s) * f[i] + s * f[i + 1] + h[i] ** 2 / 6 * (((1 - s) ** 3 - (1 - s)) * m[i] + (s**3 - s) * m[i + 1])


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
    r"""Linear: a straight line between neighbours

    $f(x) = (1 - t)\,f(i) + t\,f(i + 1)$ with $t = x - i$. Continuous, but with
    corners at the known points. This is lerp, and for positions it is fine."""
    draw_table(s)
    s.line(to_world(X, F), ORANGE, 3.0)


def polynomial_through(x, f, at):
    """The polynomial of degree len(x) - 1 through every (x, f), evaluated at ``at`` (here degree 6)."""
    return np.polyval(np.polyfit(x, f, len(x) - 1), at)


def guesses(at):
    """name -> each interpolation's guess of f(at) from the table (nearest, linear, polynomial, spline)."""
    return {
        "nearest": F[int(np.clip(np.round(at), 0, 6))],
        "linear": float(np.interp(at, X, F)),
        "polynomial": float(polynomial_through(X, F, at)),
        "spline": float(natural_cubic_spline(X, F, at)),
    }


@lesson.step
def polynomial_and_spline(s):
    r"""Polynomial and spline: smooth curves through every point

    Purple: the one polynomial of degree 6 through all seven points; it bends
    away from $\sin x$ (gray) outside the table. Blue: a natural cubic spline, a
    cubic piece between each pair of neighbours, joined smoothly. Below: every
    method's guess of $f(2.5)$."""
    draw_table(s)
    x = np.linspace(-0.6, 6.6, 300)
    s.line(to_world(x, np.sin(x)), GRAY, 2.0)
    inside = x[(x >= 0.0) & (x <= 6.0)]
    s.line(to_world(inside, natural_cubic_spline(X, F, inside)), BLUE, 6.0)
    s.line(to_world(x, polynomial_through(X, F, x)), PURPLE, 2.5)
    s.say(
        "f(2.5): "
        + ",  ".join(f"{name} {value:.4f}" for name, value in guesses(2.5).items())
        + f";  sin(2.5) = {np.sin(2.5):.4f}"
    )


def lab(s, R0, R1, **settings):
    """The interpolation lab between R0 and R1, every method shown, t playing from 0 (0.25 per second).

    ``focus=`` names the method drawn big; the others are drawn small beside it."""
    s.mode(
        "interpolate",
        start_wxyz=rot.matrix_to_quat(R0),
        end_wxyz=rot.matrix_to_quat(R1),
        t=0.0,
        playing=True,
        speed_per_s=0.25,
        **settings,
    )


def degrees(radians):
    return float(np.degrees(radians))


@lesson.step(snapshot=2.0)
def lerp_every_representation(s):
    r"""Orientations: lerp each representation, or slerp

    From the identity to $90^\circ$ about x. Element-wise matrix lerp squashes the
    cube (at $t = 0.5$ it is no rotation: $\det M \ne 1$); lerp of $q$ leaves the
    unit sphere ($\lVert q \rVert < 1$); Euler and rotation-vector lerps happen to be
    right here. Slerp turns evenly."""
    R0, R1 = np.eye(3), rot.rot_x(np.pi / 2)
    lab(s, R0, R1, focus="matrix_lerp")
    M = interpolation.interpolate("matrix_lerp", R0, R1, 0.5)
    q = rot.lerp_quat(rot.matrix_to_quat(R0), rot.matrix_to_quat(R1), 0.5)
    euler, rotvec = (interpolation.measure(m, R0, R1) for m in ("euler_lerp", "rotvec_lerp"))
    s.say(rf"At t = 0.5: $\det M$ = {np.linalg.det(M):.2f}, $\lVert q \rVert$ = {np.linalg.norm(q):.3f}.")
    s.say(
        f"Measured: Euler lerp's path is {euler.ratio:.2f}x the turn, rotation-vector lerp's "
        f"{rotvec.ratio:.2f}x; both turn evenly (speed varies {euler.speed_ratio:.2f}x and "
        f"{rotvec.speed_ratio:.2f}x)."
    )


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
    s.say(
        f"Measured: Euler lerp turns {degrees(euler.path):.0f} deg for the {degrees(euler.turn):.0f} deg "
        f"turn ({euler.ratio:.2f}x), and its speed varies {euler.speed_ratio:.1f}x."
    )


#: The rotation-vector step's ends: two 170-degree rotation vectors whose axes are 135 degrees apart
#: (the interpolation lab's preset equal-rotvecs).
ROTVEC_ANGLE = np.radians(170.0)
ROTVEC_ENDS = (ROTVEC_ANGLE * np.array([1.0, 0.0, 0.0]), ROTVEC_ANGLE * np.array([-1.0, 1.0, 0.0]) / np.sqrt(2.0))
ROTVEC_SCALE = 0.5  # the vectors drawn at half their length (170 deg is 2.97 long)


def rotvec_lerp(t):
    """The lerped rotation vector (1 - t) v0 + t v1 between ROTVEC_ENDS."""
    v0, v1 = ROTVEC_ENDS
    return (1.0 - t) * v0 + t * v1


@lesson.step(seconds=4, snapshot=2.0)  # t = 0.5: the lerped vector is shortest and farthest from slerp
def rotation_vector_lerp(s, t):
    r"""Rotation vectors: even spacing of vectors, not of orientations

    $v(t) = (1 - t)\,v_0 + t\,v_1$ between two $170^\circ$ rotation vectors. Left:
    the vectors' tips are evenly spaced on a straight line (purple dots, every 0.1
    of t, drawn at half length), but $v(t)$ shortens on the way and its
    orientations leave the direct turn. Right: slerp's $\log R(t)$ for the same t
    (orange): near length $\pi$ they jump to the opposite side, as at a half-turn
    $v$ and $-v$ are one orientation."""
    f = min(t / 4.0, 1.0)
    v0, v1 = ROTVEC_ENDS
    R0, R1 = rot.rotvec_to_matrix(v0), rot.rotvec_to_matrix(v1)
    s.show(cubes=False, local_axes=False)
    s.camera(azimuth=20, elevation=35, distance=6.0)
    s.side_by_side(2)
    steps = np.linspace(0.0, 1.0, 11)
    with s.view(0):
        s.body(rot.rotvec_to_matrix(rotvec_lerp(f)), size=0.45, color=PURPLE, label="rotation-vector lerp")
        s.line([ROTVEC_SCALE * rotvec_lerp(u) for u in steps], PURPLE, 2.0)
        for u in steps:
            s.point(ROTVEC_SCALE * rotvec_lerp(u), PURPLE, 0.035)
        s.arrow(ROTVEC_SCALE * rotvec_lerp(f), color=PURPLE, radius=0.025, xray=True)
    with s.view(1):
        path = rot.slerp(R0, R1, steps)
        s.body(rot.slerp(R0, R1, f), size=0.45, color=ORANGE, label="slerp")
        for R in path:
            s.point(ROTVEC_SCALE * rot.matrix_to_rotvec(R), ORANGE, 0.035)
        s.arrow(ROTVEC_SCALE * rot.matrix_to_rotvec(rot.slerp(R0, R1, f)), color=ORANGE, radius=0.025, xray=True)
    rotvec = interpolation.measure("rotvec_lerp", R0, R1)
    lerped = interpolation.interpolate("rotvec_lerp", R0, R1, f)
    s.say(
        rf"t = {f:.2f}: $\lVert v(t) \rVert$ = {degrees(np.linalg.norm(rotvec_lerp(f))):.0f} deg; the lerp's cube is "
        f"{degrees(rot.geodesic_angle(lerped, rot.slerp(R0, R1, f))):.0f} deg from slerp's. Each 0.1 of t moves v "
        f"by {0.1 * np.linalg.norm(v1 - v0):.3f} rad."
    )
    s.say(
        f"Measured: the lerp's path turns {degrees(rotvec.path):.0f} deg for the {degrees(rotvec.turn):.0f} deg "
        f"turn ({rotvec.ratio:.2f}x)."
    )


LONG_WAY_ENDS = (np.array([0.8, 0.0, 0.0, 0.6]), np.array([0.3, 0.0, 0.3, -0.9]))


@lesson.step(snapshot=2.0)
def the_long_way(s):
    r"""q0 . q1 < 0: the long way round

    $q$ and $-q$ are one orientation, so there are two arcs between two orientations.
    With the shortest-path switch off, the quaternion methods take the long one."""
    q0, q1 = LONG_WAY_ENDS
    R0, R1 = rot.quat_to_matrix(q0), rot.quat_to_matrix(q1)
    lab(s, R0, R1, shortest=False, focus="nlerp")
    long_way = interpolation.measure("nlerp", R0, R1, shortest=False)
    s.say(
        f"q0 . q1 = {q0 @ (q1 / np.linalg.norm(q1)):+.2f}. Measured: nlerp without the switch turns "
        f"{degrees(long_way.path):.0f} deg for the {degrees(long_way.turn):.0f} deg turn."
    )


#: The moment of the constant-speed step's picture: the lab's t = 0.25, where nlerp is farthest from slerp
#: (at t = 0.5 the two meet).
NLERP_MOMENT = 0.25


@lesson.step(snapshot=NLERP_MOMENT / 0.25)  # the lab plays 0.25 of t per second
def constant_speed(s):
    r"""Slerp turns at a constant speed

    $$q(t) = q_0\,(q_0^{-1} q_1)^t = \frac{\sin((1 - t)\,\Omega)}{\sin\Omega}\,q_0 + \frac{\sin(t\,\Omega)}{\sin\Omega}\,q_1, \qquad \cos\Omega = q_0 \cdot q_1$$

    slerp and nlerp follow the same arc; nlerp runs slow at the ends and fast in
    the middle (see the speed chart in the panel), so it lags behind slerp's faint
    cube, catches up at $t = 0.5$ and runs ahead."""
    R0, R1 = np.eye(3), rot.axis_angle_to_matrix([1, 1, 0], np.radians(170))
    lab(s, R0, R1, quat_lerp=False, matrix_lerp=False, euler_lerp=False, rotvec_lerp=False)
    t = NLERP_MOMENT
    slerp, nlerp = (interpolation.interpolate(m, R0, R1, t) for m in ("slerp", "nlerp"))
    gone = degrees(rot.geodesic_angle(R0, nlerp)), degrees(rot.geodesic_angle(R0, slerp))
    s.say(
        f"Measured at t = {t}: slerp has turned {gone[1]:.1f} deg, nlerp {gone[0]:.1f} deg; nlerp's speed "
        f"varies {interpolation.measure('nlerp', R0, R1).speed_ratio:.2f}x, slerp's "
        f"{interpolation.measure('slerp', R0, R1).speed_ratio:.2f}x."
    )


#: The arc-and-chord step's ends: 150 degrees about x, then about y (q0 . q1 = cos^2 75 deg, near 0).
CHORD_ENDS = (rot.rot_x(np.radians(150.0)), rot.rot_y(np.radians(150.0)))
CHORD_SECONDS = 4.0  # the lab's t from 0 to 1


@lesson.step(seconds=CHORD_SECONDS, snapshot=CHORD_SECONDS / 2)  # t = 0.5: the chord deepest inside
def slerps_arc_against_the_chord(s, t):
    r"""Slerp's arc against the lerp's chord, among all rotations

    The rotation spaces (the ball of rotation vectors, the unit quaternions, the box of Euler
    angles) between $150^\circ$ about x and $150^\circ$ about y. Among the quaternions (middle)
    slerp (green) runs along the great arc of the unit sphere; the lerp of $q$ (purple) takes
    the straight chord inside it, so its $q$ is no unit quaternion (below). In the ball and the
    box the two paths are one: the chord's $q$, normalised, lies on the arc. Their points part
    on the way (the first note: how far) and meet at the ends and at $t = 0.5$."""
    R0, R1 = CHORD_ENDS
    lab_t = min(t / CHORD_SECONDS, 1.0)
    s.mode(
        "interpolate",
        start_wxyz=rot.matrix_to_quat(R0),
        end_wxyz=rot.matrix_to_quat(R1),
        t=lab_t,
        playing=False,
        **{method: method in ("slerp", "quat_lerp") for method in interpolation.METHODS},
    )
    s.mode("space", paths="lab", in_a_row=True)  # the lab's ends and methods (set above) in every space
    s.camera(distance=5.6)
    q0, q1 = rot.matrix_to_quat(R0), rot.matrix_to_quat(R1)
    arc, chord = rot.quat_slerp(q0, q1, lab_t), rot.lerp_quat(q0, q1, lab_t)
    s.say(
        f"t = {lab_t:.2f}:  slerp's $\\lVert q \\rVert$ = {np.linalg.norm(arc):.3f},  "
        f"the lerp's $\\lVert q \\rVert$ = {np.linalg.norm(chord):.3f};  the rotations are "
        f"{degrees(rot.geodesic_angle(rot.quat_to_matrix(arc), rot.quat_to_matrix(chord))):.1f} deg apart"
    )
    half = np.arccos(abs(q0 @ q1)) / 2  # half the angle between q0 and q1 on the sphere
    s.say(
        f"$\\cos\\Omega = q_0 \\cdot q_1$ = {q0 @ q1:.3f}: the chord is deepest at t = 0.5, "
        f"$\\lVert q \\rVert = \\cos(\\Omega / 2)$ = {np.cos(half):.3f}"
    )


if __name__ == "__main__":
    lesson.main()
