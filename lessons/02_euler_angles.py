r"""Lesson 2: Euler angles, built up one factor at a time.

The three basic rotations Rx, Ry, Rz written out, ZYX (yaw, pitch, roll) and
ZXZ, why there are 12 orders, intrinsic against extrinsic on the same angles,
and the lecture's practice scene with its glRotate reading.  Angles in degrees.

    python lessons/02_euler_angles.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import BLUE, GREEN, ORANGE, RED, TEAL, Lesson, ease

lesson = Lesson(
    "Euler angles",
    intro="Three angles, three turns about coordinate axes, one after the other. "
    "The order of the axes and whether they move with the body both matter.",
)

BASIC = (("x", rot.rot_x, RED), ("y", rot.rot_y, GREEN), ("z", rot.rot_z, BLUE))


def carried(axis):
    """The basic rotation about ``axis`` (0, 1, 2) turns the next axis in the cyclic order x -> y -> z -> x
    towards the one after it: Rx carries y to z, Ry carries z to x, Rz carries x to y."""
    return (axis + 1) % 3, (axis + 2) % 3


@lesson.step(seconds=2, snapshot=2.0)
def basic_rotations(s, t):
    r"""The three basic rotations, and why $R_y$'s signs differ

    $$R_x(\theta) = \begin{bmatrix} 1 & 0 & 0 \\ 0 & \cos\theta & -\sin\theta \\ 0 & \sin\theta & \cos\theta \end{bmatrix} \quad R_y(\theta) = \begin{bmatrix} \cos\theta & 0 & \sin\theta \\ 0 & 1 & 0 \\ -\sin\theta & 0 & \cos\theta \end{bmatrix} \quad R_z(\theta) = \begin{bmatrix} \cos\theta & -\sin\theta & 0 \\ \sin\theta & \cos\theta & 0 \\ 0 & 0 & 1 \end{bmatrix}$$

    Each turns one axis towards the next in the cyclic order $x \to y \to z \to x$: $R_x$ takes
    $y$ to $z$, $R_z$ takes $x$ to $y$, and $R_y$ takes $z$ to $x$, so its $+\sin\theta$ sits in
    row 1, column 3, above the diagonal (the arcs: $30^\circ$ each)."""
    s.show(cubes=False, local_axes=False)
    s.camera(azimuth=35, elevation=25, distance=4.6)
    angle = np.radians(30.0) * ease(t, 0, 2)
    s.side_by_side(3)
    notes = []
    for view, (name, basic, color) in enumerate(BASIC):
        R = basic(angle)
        moved, towards = carried(view)
        with s.view(view):
            s.axis(np.eye(3)[view], color=color, length=1.1)
            s.body(R, size=0.6, color=TEAL, label=f"$R_{name}({np.degrees(angle):.0f}^\\circ)$")
            s.arc(
                np.eye(3)[view],
                np.degrees(angle),
                start=np.eye(3)[moved],
                radius=1.1,
                color=ORANGE,
                width=5.0,
                label=f"${'xyz'[moved]} \\to {'xyz'[towards]}$",
            )
        # the entry that carries the moved axis towards the next: row `towards`, column `moved` (1-based below)
        notes.append(f"$(R_{name})_{{{towards + 1}{moved + 1}}} = {R[towards, moved]:+.3f}$")
    s.say(",  ".join(notes) + "  (the $+\\sin\\theta$ entries)")


@lesson.step(seconds=2)
def yaw(s, t):
    r"""ZYX, first factor: yaw about z

    $R = R_z(\text{yaw})\,R_y(\text{pitch})\,R_x(\text{roll})$. Read intrinsically, left to
    right: first turn $30^\circ$ about $z$."""
    s.euler("ZYX", 30 * ease(t, 0, 2), 0, 0)
    s.ghost()


@lesson.step(seconds=2)
def pitch(s, t):
    r"""Second factor: pitch about the new y

    Intrinsic angles turn about the body's own, already turned axes: $30^\circ$ about
    its $y'$ axis (the thin dark green arrow), not the world's."""
    s.euler("ZYX", 30, 30 * ease(t, 0, 2), 0)
    s.ghost(rot.rot_z(np.radians(30)))


@lesson.step(seconds=2)
def roll(s, t):
    r"""Third factor: roll about the newest x

    Last, $40^\circ$ about the body's own $x$ axis ($x'$ on screen). Three numbers $(30^\circ, 30^\circ, 40^\circ)$
    have given one orientation $R = R_z(30^\circ)\,R_y(30^\circ)\,R_x(40^\circ)$."""
    s.euler("ZYX", 30, 30, 40 * ease(t, 0, 2))
    s.ghost(rot.rot_z(np.radians(30)) @ rot.rot_y(np.radians(30)))


@lesson.step(seconds=6)
def zxz(s, t):
    r"""ZXZ: the classic order

    Proper Euler angles turn about the first axis again at the end:
    $R = R_z(\alpha)\,R_x(\beta)\,R_z(\gamma)$, here $(40^\circ, 60^\circ, 30^\circ)$, one
    factor every two seconds. Any of the 12 orders works; the Euler panel switches
    between them.

    $$R = \begin{bmatrix} \cos\alpha & -\sin\alpha & 0 \\ \sin\alpha & \cos\alpha & 0 \\ 0 & 0 & 1 \end{bmatrix} \begin{bmatrix} 1 & 0 & 0 \\ 0 & \cos\beta & -\sin\beta \\ 0 & \sin\beta & \cos\beta \end{bmatrix} \begin{bmatrix} \cos\gamma & -\sin\gamma & 0 \\ \sin\gamma & \cos\gamma & 0 \\ 0 & 0 & 1 \end{bmatrix}$$"""
    s.euler("ZXZ", 40 * ease(t, 0, 2), 60 * ease(t, 2, 2), 30 * ease(t, 4, 2))
    s.ghost()


def allowed_orders():
    """Every sequence of three axes with no axis twice in a row: 3 choices, then 2, then 2."""
    return [a + b + c for a in "XYZ" for b in "XYZ" for c in "XYZ" if a != b and b != c]


@lesson.step
def twelve_orders(s):
    r"""Why 12 orders

    Any three axes work as long as no axis comes twice in a row: 3 choices for the
    first, 2 for the second, 2 for the third, $3 \cdot 2 \cdot 2 = 12$. Six use three
    different axes (Tait-Bryan: XYZ, ZYX, ...), six repeat the first at the end (proper:
    ZXZ, XYX, ...). Twice in a row adds up: $R_x(a)\,R_x(b) = R_x(a + b)$, so XXY
    (left) has only two numbers: it equals $R_x(a + b)\,R_y(c)$ (right)."""
    s.show(cubes=False, local_axes=False)
    a, b, c = 20.0, 40.0, 30.0
    xxy = rot.rot_x(np.radians(a)) @ rot.rot_x(np.radians(b)) @ rot.rot_y(np.radians(c))
    xy = rot.rot_x(np.radians(a + b)) @ rot.rot_y(np.radians(c))
    s.side_by_side(2)
    with s.view(0):
        s.body(xxy, size=0.8, color=TEAL, label=f"$R_x({a:.0f}^\\circ)\\,R_x({b:.0f}^\\circ)\\,R_y({c:.0f}^\\circ)$")
    with s.view(1):
        s.body(xy, size=0.8, color=ORANGE, label=f"$R_x({a + b:.0f}^\\circ)\\,R_y({c:.0f}^\\circ)$")
    orders = allowed_orders()
    tait_bryan = [o for o in orders if len(set(o)) == 3]
    proper = [o for o in orders if o[0] == o[2]]
    s.say(
        f"{len(orders)} orders: {len(tait_bryan)} Tait-Bryan ({', '.join(tait_bryan)}), "
        f"{len(proper)} proper ({', '.join(proper)})"
    )
    s.say(f"the two bodies differ by {np.degrees(rot.geodesic_angle(xxy, xy)):.1e}$^\\circ$")


@lesson.step
def intrinsic_or_extrinsic(s):
    r"""Intrinsic or extrinsic: the same angles, two answers

    Left: intrinsic ZYX $(30^\circ, 30^\circ, 40^\circ)$, each turn about the body's new axes:
    $R_z R_y R_x$. Right: extrinsic ZYX, about the fixed world axes in the order $z, y, x$:
    that is $R_x R_y R_z$, the factors in the other order."""
    s.show(cubes=False, local_axes=False)
    angles = np.radians([30, 30, 40])
    s.side_by_side(2)  # two views of one camera: each body seen the same way
    with s.view(0):
        s.body(
            rot.euler_to_matrix(angles, "ZYX", intrinsic=True), size=0.8, color=TEAL, label="intrinsic: $R_z R_y R_x$"
        )
    with s.view(1):
        s.body(
            rot.euler_to_matrix(angles, "ZYX", intrinsic=False),
            size=0.8,
            color=ORANGE,
            label="extrinsic: $R_x R_y R_z$",
        )
    gap = rot.geodesic_angle(
        rot.euler_to_matrix(angles, "ZYX", intrinsic=False), rot.euler_to_matrix(angles[::-1], "XYZ", intrinsic=True)
    )
    s.say(
        f"Extrinsic ZYX with angles $(a, b, c)$ = intrinsic XYZ with $(c, b, a)$: here they differ by "
        f"{np.degrees(gap):.1e}$^\\circ$."
    )


@lesson.step(snapshot=1.0)
def the_practice_scene(s, t):
    r"""The lecture's practice: xang = t

    M = Rz @ Ry @ Rx with zang = yang = $30^\circ$ and xang = $t$ (in radians: one radian a
    second). In OpenGL: glRotate(30, 0,0,1); glRotate(30, 0,1,0); glRotate(degrees(xang), 1,0,0)
    (glRotate takes degrees). Each glRotate multiplies on the right, so the last call turns
    the cubes first."""
    roll = (np.degrees(t) + 180.0) % 360.0 - 180.0  # xang in degrees, wrapped to [-180, 180)
    s.euler("ZYX", 30, 30, roll)
    R = s.orientation
    s.say(
        f"xang = {t:.2f} rad = {np.degrees(t):.1f}$^\\circ$;  row 1 of M[:3,:3]: "
        f"$(R_{{11}}, R_{{12}}, R_{{13}})$ = ({R[0, 0]:.3f}, {R[0, 1]:.3f}, {R[0, 2]:.3f})"
    )


if __name__ == "__main__":
    lesson.main()
