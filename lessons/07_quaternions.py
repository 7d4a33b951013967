r"""Lesson 7: unit quaternions: the algebra, q p q^-1, q and -q, composition as a product.

Quaternions are written (w, x, y, z) = w + ix + jy + kz, scalar first, as in the lecture.
The lecture turns a point p by p' = q p q^-1; for a unit q the inverse is the conjugate
q* = (w, -x, -y, -z), so q p q* is the same.

    python lessons/07_quaternions.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import BLACK, ORANGE, PURPLE, TEAL, Lesson, ease

lesson = Lesson(
    "Unit quaternions",
    intro=r"A unit quaternion $q = (\cos\frac{\theta}{2}, \sin\frac{\theta}{2}\,\hat{v})$ is a turn of "
    r"$\theta$ about $\hat{v}$. Four numbers, no gimbal lock, and composing turns is multiplying.",
)

ONE, I, J, K = np.eye(4)  # the quaternions 1, i, j, k as (w, x, y, z)


def fmt(q):
    return "(" + ", ".join(f"{v:+.3f}" for v in q) + ")"


def times(*qs):
    """The product of the quaternions, left to right."""
    result = ONE
    for q in qs:
        result = rot.quat_multiply(result, q)
    return result


@lesson.step
def complex_numbers(s):
    r"""Complex numbers turn the plane

    A complex number $z = x + iy$ is a point of the plane. Multiplying by $i$ turns it by
    $90^\circ$, and $i^2 = -1$: two quarter-turns are a half-turn, $i^2 z = -z$. Multiplying
    by $\cos\theta + i\sin\theta$ turns by $\theta$. Quaternions extend this to 3D:
    $q = w + ix + jy + kz$, with three imaginary units."""
    s.show(cubes=False, local_axes=False, grid=False)
    s.camera(azimuth=0, elevation=0, distance=5.0)  # the x-y plane: real part right, imaginary part up
    z = 1.2 * np.exp(1j * np.radians(20.0))
    for value, color, label in ((z, PURPLE, "$z$"), (1j * z, ORANGE, "$iz$"), (1j * 1j * z, TEAL, "$i^2 z = -z$")):
        s.arrow([value.real, value.imag, 0.0], color=color, label=label, radius=0.025)
    s.arc((0, 0, 1), 90.0, start=[z.real, z.imag, 0.0], radius=0.6, color=ORANGE)
    s.arc((0, 0, 1), 90.0, start=[(1j * z).real, (1j * z).imag, 0.0], radius=0.6, color=TEAL)
    s.say(
        ",  ".join(
            f"{name} = {value.real:.3f} {value.imag:+.3f}$i$"
            for name, value in (("$z$", z), ("$iz$", 1j * z), ("$i^2 z$", 1j * 1j * z))
        )
        + f";  $i^2$ = {(1j * 1j).real:.0f}"
    )


@lesson.step
def i_j_k(s):
    r"""The rules of $i$, $j$, $k$

    $$i^2 = j^2 = k^2 = ijk = -1, \qquad ij = k,\; jk = i,\; ki = j, \qquad ji = -k,\; kj = -i,\; ik = -j$$

    The product does not commute: $ij = k$ but $ji = -k$. As turns, $i$, $j$, $k$ are the
    half-turns about $x$, $y$, $z$ (left to right): $q = (\cos 90^\circ, \sin 90^\circ\,\hat{v})$."""
    s.show(cubes=False, local_axes=False)
    s.side_by_side(3)
    for view, (q, name) in enumerate(((I, "i"), (J, "j"), (K, "k"))):
        with s.view(view):
            s.body(rot.quat_to_matrix(q), size=0.7, color=TEAL, label=f"${name}$")
    s.say(
        "computed:  "
        + ",  ".join(
            f"${name}$ = {fmt(value)}"
            for name, value in (
                ("i^2", times(I, I)),
                ("j^2", times(J, J)),
                ("k^2", times(K, K)),
                ("ijk", times(I, J, K)),
            )
        )
    )
    s.say(f"$ij$ = {fmt(times(I, J))},  $ji$ = {fmt(times(J, I))}")


@lesson.step
def half_angles(s):
    r"""$q = (\cos\frac{\theta}{2}, \sin\frac{\theta}{2}\,\hat{v})$

    A turn of $90^\circ$ about $z$ is $q = (\cos 45^\circ, 0, 0, \sin 45^\circ)$, and
    $w^2 + x^2 + y^2 + z^2 = 1$. The half angle is no typo: it is what makes
    $q\,p\,q^{-1}$ turn by the whole $\theta$."""
    q = rot.axis_angle_to_quat([0, 0, 1], np.radians(90))
    s.quaternion(*q)
    s.say(f"$q$ = {fmt(q)},  $\\lVert q \\rVert$ = {np.linalg.norm(q):.6f}")


@lesson.step(seconds=3)
def turning_a_vector(s, t):
    r"""Turning a vector: $p' = q\,p\,q^{-1}$

    Write the point $p = (1, 0.3, 0)$ as the quaternion $(0, p)$. Then $q\,p\,q^{-1}$ is
    $(0, p')$: $p$ turned by $\theta$ ($120^\circ$ here) about $\hat{v}$. For a unit $q$ the
    inverse is the conjugate, $q^{-1} = q^* = (w, -x, -y, -z)$: $q\,p\,q^*$ is the same."""
    s.show(cubes=False)
    s.camera(elevation=40)
    u, theta = np.array([0.0, 1.0, 0.0]), np.radians(120.0) * ease(t, 0, 3)
    q = rot.axis_angle_to_quat(u, theta)
    p = np.array([1.0, 0.3, 0.0])
    p_quat = np.concatenate([[0.0], p])
    turned = times(q, p_quat, rot.quat_inverse(q))
    s.quaternion(*q)
    s.arrow(p, color=PURPLE, label="p")
    s.arrow(turned[1:], color=ORANGE, label="$q\\,p\\,q^{-1}$")
    s.axis(u, label="$\\hat{v}$")
    s.arc(u, np.degrees(theta), start=p, center=(0.0, 0.3, 0.0), color=ORANGE)
    conjugate_gap = np.abs(rot.quat_inverse(q) - rot.quat_conjugate(q)).max()
    s.say(f"$q$ = {fmt(q)};  $q\\,p\\,q^{{-1}}$ = {fmt(turned)};  largest $|q^{{-1}} - q^*|$ = {conjugate_gap:.1e}")


@lesson.step(seconds=8, snapshot=4.0)
def q_and_minus_q(s, t):
    r"""$q$ and $-q$: one orientation

    Turn about $z$ through $720^\circ$. At $360^\circ$ the cubes are back where they began,
    but $q = (-1, 0, 0, 0)$: $q$ and $-q$ give the same $q\,p\,q^{-1}$ (the signs cancel).
    Only after $720^\circ$ is $q$ itself back at $(1, 0, 0, 0)$."""
    theta = np.radians(90.0 * t)
    q = np.concatenate([[np.cos(theta / 2)], np.sin(theta / 2) * np.array([0.0, 0.0, 1.0])])
    s.quaternion(*q)
    s.say(f"$\\theta$ = {np.degrees(theta):.0f}$^\\circ$,  $q$ = {fmt(q)}")


@lesson.step
def composition(s):
    r"""Composition is a product

    $q_1$ (left) is $90^\circ$ about $z$, $q_2$ (middle) $90^\circ$ about $x$. The product
    $q_1 q_2$ (right) is the turn $q_2$ first, then $q_1$ in the world: the same as $R_1 R_2$."""
    s.show(cubes=False, local_axes=False)
    q1 = rot.axis_angle_to_quat([0, 0, 1], np.pi / 2)
    q2 = rot.axis_angle_to_quat([1, 0, 0], np.pi / 2)
    q12 = rot.quat_multiply(q1, q2)
    s.side_by_side(3)  # three views of one camera: each body seen the same way
    for view, (q, label, color) in enumerate(((q1, "$q_1$", TEAL), (q2, "$q_2$", TEAL), (q12, "$q_1 q_2$", ORANGE))):
        with s.view(view):
            s.body(rot.quat_to_matrix(q), size=0.8, color=color, label=label)
    difference = np.abs(rot.quat_to_matrix(q12) - rot.quat_to_matrix(q1) @ rot.quat_to_matrix(q2)).max()
    s.say(f"$q_1 q_2$ = {fmt(q12)};  largest $|R(q_1 q_2) - R(q_1) R(q_2)|$ = {difference:.1e}")


QX = rot.axis_angle_to_quat([1, 0, 0], np.pi / 2)  # cos 45 + i sin 45: a quarter-turn about x
QY = rot.axis_angle_to_quat([0, 1, 0], np.pi / 2)  # cos 45 + j sin 45: a quarter-turn about y


@lesson.step
def ij_against_ji(s):
    r"""$ij = k$ but $ji = -k$: two quarter-turns in both orders

    With $c = \cos 45^\circ$, $s = \sin 45^\circ$: $q_x = c + i\,s$ and $q_y = c + j\,s$, a quarter-turn
    about $x$ and one about $y$. Multiplied out, $q_x q_y = c^2 + cs\,(i + j) + s^2\,ij$ and
    $q_y q_x = c^2 + cs\,(i + j) + s^2\,ji$: they differ only in $ij = k$ against $ji = -k$.
    Left: $q_x q_y$. Right: $q_y q_x$. Two orientations."""
    s.show(cubes=False, local_axes=False)
    xy, yx = times(QX, QY), times(QY, QX)
    s.side_by_side(2)
    with s.view(0):
        s.body(rot.quat_to_matrix(xy), size=0.8, color=ORANGE, label="$q_x q_y$")
    with s.view(1):
        s.body(rot.quat_to_matrix(yx), size=0.8, color=PURPLE, label="$q_y q_x$")
    s.say(f"$q_x q_y$ = {fmt(xy)},  $q_y q_x$ = {fmt(yx)}:  the $k$ parts {xy[3]:+.3f} and {yx[3]:+.3f}")
    s.say(
        f"the two orientations are {np.degrees(rot.geodesic_angle(rot.quat_to_matrix(xy), rot.quat_to_matrix(yx))):.1f}"
        f"$^\\circ$ apart"
    )


#: The double-cover step: 120 degrees about (1, 1, 1) / sqrt(3), q = (cos 60, sin 60 u) = (1/2, 1/2, 1/2, 1/2).
COVER_AXIS = np.array([1.0, 1.0, 1.0]) / np.sqrt(3.0)
COVER_ANGLE = np.radians(120.0)
COVER_SECONDS = 6.0  # q for the first half, -q for the second


def full_turn_on(q, axis, samples=121):
    """The rotations of a further full turn (360 degrees) about ``axis`` after q, as matrices, in order."""
    turns = [rot.axis_angle_to_quat(axis, phi) for phi in np.linspace(0.0, 2.0 * np.pi, samples)]
    return [rot.quat_to_matrix(rot.quat_multiply(turn, q)) for turn in turns]


@lesson.step(seconds=COVER_SECONDS, snapshot=4.5)
def q_and_minus_q_among_all_rotations(s, t):
    r"""$q$ and $-q$: two points, one rotation

    Among the unit quaternions (middle) each rotation is two opposite points, $q$ and $-q$:
    solid where $w \ge 0$, a ring where $w < 0$. The orientation is set as
    $q = (\frac{1}{2}, \frac{1}{2}, \frac{1}{2}, \frac{1}{2})$ first, then, half-way through the step,
    as $-q$: the labels $q$ and $-q$ swap, the points stay, and so do the ball's point (left) and
    the Euler angles (right): one rotation. The black path turns on by a full $360^\circ$ about
    the same axis: it runs from $q$ through the middle to $-q$."""
    s.mode("space", paths="turn", turn_speed_deg_per_s=0.0, in_a_row=True)  # its own full turn is drawn below
    s.camera(distance=5.6)  # a little farther than the default: the ball's top and its labels in the views
    q = rot.axis_angle_to_quat(COVER_AXIS, COVER_ANGLE)
    sign = 1.0 if t < COVER_SECONDS / 2 else -1.0
    s.quaternion(*(sign * q))
    turn = full_turn_on(q, COVER_AXIS)
    s.space_path(turn, color=BLACK)
    gap = np.abs(rot.quat_to_matrix(q) - rot.quat_to_matrix(-q)).max()
    s.say(f"set as {'$q$' if sign > 0 else '$-q$'} = {fmt(sign * q)};  largest $|R(q) - R(-q)|$ = {gap:.1e}")
    q_360 = rot.quat_multiply(rot.axis_angle_to_quat(COVER_AXIS, 2.0 * np.pi), q)
    s.say(f"$q$ = {fmt(q)} turned on by $360^\\circ$: {fmt(q_360)} $= -q$")


if __name__ == "__main__":
    lesson.main()
