r"""Lesson 8: conversions between all the representations, where round trips surprise, and which one to use.

python lessons/08_conversions.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import BLACK, BLUE, GRAY, ORANGE, RED, Lesson


def fmt(values, digits=3):
    return "(" + ", ".join(f"{v:+.{digits}f}" for v in np.ravel(values)) + ")"


lesson = Lesson(
    "Conversions",
    intro="Euler angles, axis-angle, the rotation vector, the unit quaternion and the matrix "
    "are five ways to write one orientation. viewer.rotations converts between all of them. "
    "Then the lecture's comparison: how many numbers each takes, drift, one-to-one or "
    "two-to-one, 4x4 matrices, and which to use where.",
)


def five_numbers(R):
    """R's Euler ZYX angles (deg), axis and angle (deg), rotation vector (rad) and quaternion (w, x, y, z)."""
    axis, angle = rot.matrix_to_axis_angle(R)
    return (
        np.degrees(rot.matrix_to_euler(R, "ZYX")),
        axis,
        np.degrees(angle),
        rot.matrix_to_rotvec(R),
        rot.matrix_to_quat(R),
    )


@lesson.step(snapshot=0.0)
def five_ways(s, t):
    r"""One orientation, five ways

    The panels on the left show them all, kept in sync: edit any one and the
    others follow. Below, the same orientation computed with viewer.rotations.
    Angles are in degrees, as on the panels; the rotation vector $v = \theta\,\hat{u}$
    is in radians (its panel shows it in degrees)."""
    if t == 0:
        s.euler("ZYX", 30, 30, 0)
    euler, axis, angle, v, q = five_numbers(s.orientation)
    s.say(f"Euler ZYX (deg)        {fmt(euler, 2)}")
    s.say(f"axis, angle (deg)      {fmt(axis)}, {angle:.2f}")
    s.say(f"rotation vector (rad)  {fmt(v)}   = {fmt(np.degrees(v), 2)} deg")
    s.say(f"quaternion (w,x,y,z)   {fmt(q)}")


def round_trip_error(R):
    r"""The largest entry of |R_after - R_before| after matrix -> quaternion -> axis-angle -> rotation vector
    -> matrix -> Euler ZYX -> matrix."""
    axis, angle = rot.quat_to_axis_angle(rot.matrix_to_quat(R))
    R2 = rot.rotvec_to_matrix(axis * angle)
    R3 = rot.euler_to_matrix(rot.matrix_to_euler(R2, "ZYX"), "ZYX")
    return float(np.abs(R3 - R).max())


@lesson.step(snapshot=0.0)
def round_trip(s, t):
    r"""Round trips come back to rounding error

    matrix $\to$ quaternion $\to$ axis-angle $\to$ rotation vector $\to$ matrix
    $\to$ Euler $\to$ matrix. Turn the cubes with the panels: the matrix comes
    back to within a few times $10^{-16}$, the rounding of double precision."""
    if t == 0:
        s.euler("ZYX", 30, 30, 0)
    s.say(f"largest |R_after - R_before| = {round_trip_error(s.orientation):.1e}")


@lesson.step
def round_trip_at_the_lock(s):
    r"""At gimbal lock the angles do not come back

    ZYX (40, 90, 25) deg gives a matrix; converting it back gives other angles
    with the same matrix. At the lock (pitch $= 90^\circ$) only yaw $-$ roll
    is fixed: the rest is a choice (here roll = 0)."""
    angles = np.radians([40.0, 90.0, 25.0])
    R = rot.euler_to_matrix(angles, "ZYX")
    back = rot.matrix_to_euler(R, "ZYX")
    s.euler("ZYX", 40, 90, 25)
    s.say(f"in: {fmt(np.degrees(angles), 1)} deg  ->  out: {fmt(np.degrees(back), 1)} deg")
    s.say(
        f"yaw - roll: {np.degrees(angles[0] - angles[2]):.1f} deg in, {np.degrees(back[0] - back[2]):.1f} deg out;"
        f"  the matrices differ by {np.abs(rot.euler_to_matrix(back, 'ZYX') - R).max():.1e}"
    )


HALF_TURN_AXIS = np.array([-0.8, 0.6, 0.0])


@lesson.step
def round_trip_at_half_turn(s):
    r"""At a half-turn the axis may flip

    A turn of $180^\circ$ about $\hat{u}$ is the same as $180^\circ$ about $-\hat{u}$.
    The log returns one of the two by a fixed sign rule (the axis's largest
    component is made positive); both are right."""
    u = HALF_TURN_AXIS
    R = rot.axis_angle_to_matrix(u, np.pi)
    s.orientation = R
    axis, angle = rot.matrix_to_axis_angle(R)
    s.axis(u, label="u")
    which = "-u" if np.allclose(axis, -u) else "u"
    s.say(f"in: u = {fmt(u)}, 180 deg  ->  out: {fmt(axis)} = {which}, {np.degrees(angle):.1f} deg")


@lesson.step
def other_libraries(s):
    r"""Other libraries, other orders

    The lecture writes quaternions $(w, x, y, z)$; scipy and glTF write $(x, y, z, w)$.
    viewer.rotations has quat_to_xyzw and quat_from_xyzw for the hand-over."""
    s.euler("ZYX", 30, 30, 0)
    q = rot.matrix_to_quat(s.orientation)
    s.say(f"(w, x, y, z) = {fmt(q)}    (x, y, z, w) = {fmt(rot.quat_to_xyzw(q))}")


# --------------------------------------------------------------------------
# The lecture's comparison of the representations ("Which representation to use?")
# --------------------------------------------------------------------------


def numbers_of(R):
    """name -> the numbers each representation stores for R (Euler ZYX and rotation vector in radians)."""
    return {
        "Euler angles ZYX (rad)": rot.matrix_to_euler(R, "ZYX"),
        "rotation vector (rad)": rot.matrix_to_rotvec(R),
        "unit quaternion": rot.matrix_to_quat(R),
        "rotation matrix": np.asarray(R).ravel(),
    }


@lesson.step
def how_many_numbers(s):
    r"""9 numbers, 4 or 3 for 3 degrees of freedom

    An orientation has 3 degrees of freedom. Euler angles and the rotation vector
    use exactly 3 numbers, and pay with gimbal lock or jumps. A unit quaternion
    uses 4 (tied by $\lVert q \rVert = 1$), a matrix 9 (tied by the 6 equations of
    $R^\mathsf{T} R = I$): with more numbers than freedoms, neither jumps nor locks."""
    s.euler("ZYX", 30, 30, 0)
    s.show(rotation_axis=True)
    for name, values in numbers_of(s.orientation).items():
        s.say(f"{name}: {len(values)} numbers  {fmt(values, 2)}")


#: How many products the drift step multiplies, and every how many it samples the error.
PRODUCTS, EVERY = 100_000, 1_000
SMALL_TURN = (np.array([1.0, 2.0, 3.0]) / np.sqrt(14.0), 1e-3)  # 0.001 rad about (1, 2, 3)/sqrt(14)
_drift = {}


def quat_product32(a, b):
    """The Hamilton product a b of two float32 quaternions (w, x, y, z), in float32."""
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ],
        np.float32,
    )


def drift(products=PRODUCTS, every=EVERY):
    """Multiply ``products`` small turns one after the other in float32: R <- R S, q <- q s, and a
    second quaternion renormalised after each product (q <- q / |q|).

    Returns a dict of arrays sampled every ``every`` products: n, the matrix's orthogonality error
    max |R R^T - I|, its |det R - 1|, | |q| - 1 | unrenormalised and renormalised, and the final R and q.
    Computed once per run (about a second)."""
    key = (products, every)
    if key in _drift:
        return _drift[key]
    S = rot.axis_angle_to_matrix(*SMALL_TURN).astype(np.float32)
    step = rot.axis_angle_to_quat(*SMALL_TURN).astype(np.float32)
    R = np.eye(3, dtype=np.float32)
    q = np.array([1.0, 0.0, 0.0, 0.0], np.float32)
    q_fixed = q.copy()
    rows = []
    for n in range(1, products + 1):
        R = R @ S
        q = quat_product32(q, step)
        q_fixed = quat_product32(q_fixed, step)
        q_fixed = q_fixed / np.sqrt(q_fixed @ q_fixed)
        if n % every == 0:
            orthogonality, det = rot.rotation_defects(R.astype(np.float64))
            rows.append(
                (
                    n,
                    orthogonality,
                    abs(det - 1.0),
                    abs(np.linalg.norm(q.astype(np.float64)) - 1.0),
                    abs(np.linalg.norm(q_fixed.astype(np.float64)) - 1.0),
                )
            )
    n, orthogonality, det, q_norm, q_fixed_norm = (np.array(c, dtype=float) for c in zip(*rows))
    _drift[key] = dict(
        n=n,
        orthogonality=orthogonality,
        det=det,
        q_norm=q_norm,
        q_fixed_norm=q_fixed_norm,
        R=R.astype(np.float64),
        q=q.astype(np.float64),
    )
    return _drift[key]


LOG_LOW, LOG_HIGH = -9.0, -1.0  # the chart's error axis: 1e-9 to 1e-1, logarithmic


def chart_point(n, error, products=PRODUCTS):
    """The chart's (products, error) in the world's x-y plane: n from 0 to ``products`` left to right,
    log10(error) from LOG_LOW to LOG_HIGH bottom to top (an error of 0 sits on the bottom line)."""
    n, error = np.atleast_1d(n).astype(float), np.atleast_1d(error).astype(float)
    y = (np.log10(np.maximum(error, 10.0**LOG_LOW)) - LOG_LOW) / (LOG_HIGH - LOG_LOW)
    return np.column_stack([n / products * 2.8 - 1.9, y * 2.0 - 0.8, np.zeros(len(n))])


@lesson.step
def drift_after_many_products(s):
    r"""Many products drift; a quaternion is easy to fix

    $10^5$ turns of 0.001 rad multiplied one after the other in float32 (single
    precision): rounding makes the matrix drift away from $R^\mathsf{T} R = I$,
    $\det R = 1$ (orange) and the quaternion away from $\lVert q \rVert = 1$ (blue).
    Renormalising, $q \leftarrow q / \lVert q \rVert$ after each product, keeps it at
    rounding level (black). The matrix needs an orthonormalisation (an SVD)."""
    d = drift()
    s.show(cubes=False, local_axes=False, global_axes=False, grid=False)
    s.camera(azimuth=0, elevation=0, distance=4.6, target=(0.0, 0.2, 0.0))
    s.line(chart_point([0, PRODUCTS], [10.0**LOG_LOW] * 2), GRAY, 2.0)  # the axes of the chart
    s.line(chart_point([0, 0], [10.0**LOG_LOW, 10.0**LOG_HIGH]), GRAY, 2.0)
    for power in range(int(LOG_LOW), int(LOG_HIGH) + 1, 2):
        s.label(f"1e{power}", chart_point(0, 10.0**power)[0] - [0.3, 0.0, 0.0], size=14, color=GRAY)
    s.label(f"{PRODUCTS:,} products", chart_point(PRODUCTS, 10.0**LOG_LOW)[0] + [-0.5, -0.15, 0.0], size=14, color=GRAY)
    for key, color, name in (
        ("orthogonality", ORANGE, r"matrix: $\max|R R^\mathsf{T} - I|$"),
        ("q_norm", BLUE, r"quaternion: $|\lVert q \rVert - 1|$"),
        ("q_fixed_norm", BLACK, "renormalised q"),
    ):
        s.line(chart_point(d["n"], d[key]), color, 3.0)
        s.label(name, chart_point(d["n"][-1], d[key][-1])[0] + [0.08, 0.0, 0.0], color=color, size=15)
    fixed = rot.orthonormalize(d["R"])
    s.say(
        rf"after {PRODUCTS:,} products: $\max|R R^\mathsf{{T}} - I|$ = {d['orthogonality'][-1]:.1e}, "
        rf"$\det R$ = {np.linalg.det(d['R']):.5f};  $|\lVert q \rVert - 1|$ = {d['q_norm'][-1]:.1e} "
        f"(renormalised: {d['q_fixed_norm'][-1]:.0e});  R orthonormalised: {rot.rotation_defects(fixed)[0]:.0e}"
    )


@lesson.step
def one_to_one_or_two_to_one(s):
    r"""A matrix is one-to-one; quaternions are two-to-one

    $q$ and $-q$ give the same rotation, $p' = q\,p\,q^{-1} = (-q)\,p\,(-q)^{-1}$:
    two quaternions for each orientation. Each orientation has exactly one
    rotation matrix. Left: the cube turned by $q$, right: by $-q$."""
    q = rot.matrix_to_quat(rot.euler_to_matrix(np.radians([30, 30, 0]), "ZYX"))
    s.show(cubes=False, local_axes=False)
    s.side_by_side(2)
    for view, sign, name in ((0, 1.0, "q"), (1, -1.0, "-q")):
        with s.view(view):
            s.body(rot.quat_to_matrix(sign * q), size=0.7, label=name)
    s.say(f"q = {fmt(q)},  -q = {fmt(-q)}")
    s.say(f"largest entry of $R(q) - R(-q)$: {np.abs(rot.quat_to_matrix(q) - rot.quat_to_matrix(-q)).max():.1e}")


def homogeneous(R, translation):
    """The 4x4 matrix [[R, t], [0 0 0, 1]]: turn by R, then move by t (homogeneous coordinates)."""
    M = np.eye(4)
    M[:3, :3], M[:3, 3] = R, translation
    return M


TRANSLATION = np.array([1.2, 0.4, 0.0])


@lesson.step
def four_by_four(s):
    r"""Matrices carry translations too: 4x4 homogeneous matrices

    $$M = \begin{bmatrix} R & t \\ 0 & 1 \end{bmatrix}, \qquad M \begin{bmatrix} p \\ 1 \end{bmatrix} = \begin{bmatrix} R\,p + t \\ 1 \end{bmatrix}$$

    One matrix product turns and moves, and products of such matrices chain
    poses, as OpenGL's matrix stack does. A quaternion only turns: a pose
    needs it and $t$ side by side. Gray: the start; the cube: turned by R, moved by t."""
    R = rot.euler_to_matrix(np.radians([30, 30, 0]), "ZYX")
    M = homogeneous(R, TRANSLATION)
    s.show(cubes=False, local_axes=False)
    s.camera(target=TRANSLATION / 2)
    s.body(np.eye(3), size=0.5, alpha=0.35, label="start")
    s.body(R, at=TRANSLATION, size=0.5, color=RED, label="M")
    s.arrow(TRANSLATION, color=BLACK, label="t")
    p = np.array([0.25, 0.25, 0.25])  # a corner of the start cube
    s.say(
        rf"$M\,(p, 1) - (R\,p + t, 1)$ for a corner p: "
        f"{np.abs(M @ np.append(p, 1.0) - np.append(R @ p + TRANSLATION, 1.0)).max():.1e};  "
        rf"the rotation of $M\,M$ minus $R\,R$: {np.abs((M @ M)[:3, :3] - R @ R).max():.1e}"
    )


@lesson.step
def which_to_use(s):
    r"""Which representation to use?

    For computing with orientations: rotation matrices or unit quaternions (no
    gimbal lock, no jumps). For storing and interpolating: quaternions (4 numbers,
    renormalised in one line; slerp). With translations and the GPU: 4x4 matrices.
    For joints: Euler angles, because a real 3-DOF joint is built as three hinges
    in a row, like this gimbal: one motor angle per ring."""
    s.mode("gimbal")
    s.euler("ZYX", 30, 40, 20)


if __name__ == "__main__":
    lesson.main()
