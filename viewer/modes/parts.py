"""Scene parts that every mode builds from: the lecture's cubes, arrows, axes, the grid.

All sizes are in world units; every function returns ``viewer.scene`` items.
"""

from functools import lru_cache

import numpy as np

from .. import rotations as rot
from .. import scene as sd

# The lecture's practice code: glScalef(.25, .25, .25), cubes at 2.5 along each axis.
CUBE_SCALE = 0.25
CUBE_OFFSET = 2.5
CUBE_COLORS = {  # glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ...)
    "gray": (0.5, 0.5, 0.5),
    "red": (1.0, 0.0, 0.0),
    "green": (0.0, 1.0, 0.0),
    "blue": (0.0, 0.0, 1.0),
}
#: Object-space centres of the four cubes before the 0.25 scale.
CUBE_CENTERS = {
    "gray": (0.0, 0.0, 0.0),
    "red": (CUBE_OFFSET, 0.0, 0.0),
    "green": (0.0, CUBE_OFFSET, 0.0),
    "blue": (0.0, 0.0, CUBE_OFFSET),
}

AXIS_COLORS = ((0.86, 0.12, 0.12), (0.10, 0.62, 0.16), (0.12, 0.30, 0.90))  # x, y, z
# The object's own axes: darker than the world's on the light background, lighter on the dark one,
# so that on both they stand apart from the world axes (and from the background).
LOCAL_AXIS_COLORS = {
    "light": ((0.50, 0.02, 0.02), (0.02, 0.34, 0.06), (0.03, 0.10, 0.50)),
    "dark": ((1.00, 0.58, 0.58), (0.62, 1.00, 0.62), (0.62, 0.74, 1.00)),
}
GLOBAL_AXIS_LENGTH, GLOBAL_AXIS_RADIUS = 1.35, 0.014
LOCAL_AXIS_LENGTH, LOCAL_AXIS_RADIUS = 1.2, 0.010
AXIS_NAMES, LOCAL_AXIS_NAMES = ("x", "y", "z"), ("x'", "y'", "z'")
AXIS_LABEL_SIZE = 20.0  # pixels at UI scale 1
LABEL_BACKGROUNDS = {"light": (1.0, 1.0, 1.0, 0.75), "dark": (0.0, 0.0, 0.0, 0.55)}

# A flat clear colour: on llvmpipe a full-screen gradient pass would cost as
# much as the whole scene, and a plain light gray projects just as well.
BACKGROUNDS = {"light": (0.93, 0.94, 0.955), "dark": (0.11, 0.115, 0.135)}
GRID_COLORS = {"light": (0.35, 0.38, 0.45, 0.6), "dark": (0.7, 0.72, 0.78, 0.4)}

# Rotations taking model +z (the direction of the cylinder and cone meshes)
# to the x, y and z axes; each is a cyclic permutation of the axes.
AXIS_FRAMES = (
    np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),  # z -> x
    np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]),  # z -> y
    np.eye(3),  # z -> z
)


def model_matrix(R=np.eye(3), translation=(0.0, 0.0, 0.0), scale=1.0):  # noqa: B008 (R is read, never written)
    """4x4 model matrix  T(translation) [R * scale]: model space -> world space."""
    M = np.eye(4)
    M[:3, :3] = np.asarray(R, dtype=np.float64) * scale
    M[:3, 3] = translation
    return M


def world_cube_centers(R):
    """World-space centres of the four cubes for the orientation R: {name: (3,)}."""
    R = np.asarray(R, dtype=np.float64)
    return {name: R @ (CUBE_SCALE * np.asarray(c)) for name, c in CUBE_CENTERS.items()}


def lecture_cubes(M, alpha=1.0):
    """The lecture's four cubes carried by the 4x4 matrix M (any matrix: a rotation, a shear, ...)."""
    return [sd.MeshItem("cube", M @ local, (*CUBE_COLORS[name], alpha)) for name, local in _CUBE_MODELS.items()]


#: Each cube's own model matrix, glScalef(.25) then glTranslatef(center): the same for every frame.
_CUBE_MODELS = {
    name: model_matrix(scale=CUBE_SCALE) @ model_matrix(translation=center) for name, center in CUBE_CENTERS.items()
}


def arrow(direction_frame, length, radius, color, unlit=0.0, origin=(0.0, 0.0, 0.0), xray=False):
    """An arrow (a shaft and a cone) from ``origin`` along the third column of ``direction_frame``.

    ``direction_frame`` is a 3x3 matrix whose third column is the arrow's
    (unit) direction; its first two columns orient the round cross-section.
    ``xray``: a key vector, also seen (see-through) where the bodies hide it (True, or its alpha there).
    """
    frame = np.asarray(direction_frame, dtype=np.float64)
    origin = np.asarray(origin, dtype=np.float64)
    head_length, head_radius = 9.0 * radius, 3.2 * radius
    shaft = model_matrix(frame, translation=origin) @ np.diag([radius, radius, length - head_length, 1.0])
    head = model_matrix(frame, translation=origin + frame @ np.array([0.0, 0.0, length - head_length])) @ np.diag(
        [head_radius, head_radius, head_length, 1.0]
    )
    return [sd.MeshItem("cylinder", shaft, color, unlit, xray=xray), sd.MeshItem("cone", head, color, unlit, xray=xray)]


def cross3(a, b):
    """a x b of two 3-vectors (np.cross costs ten times more on vectors this small)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def frame_along(direction):
    """A rotation whose third column is the unit vector along ``direction`` (model +z -> direction)."""
    z = np.asarray(direction, float) / np.linalg.norm(direction)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = cross3(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, cross3(z, x), z])


def axis_arrows(R, length, radius, colors, unlit):
    """Three arrows along the columns of R (x, y, z), coloured ``colors``."""
    items = []
    for axis in range(3):
        items += arrow(np.asarray(R) @ AXIS_FRAMES[axis], length, radius, colors[axis], unlit)
    return items


def axis_labels(R, length, names, colors, background="light", ui_scale=1.0):
    """Labels ``names`` just beyond the tips of the arrows along the columns of R."""
    R = np.asarray(R, dtype=np.float64)
    if background == "dark":  # on a dark box the axis colour is lightened, so the letter stays readable
        colors = [tuple(0.55 * np.asarray(c) + 0.45) for c in colors]
    return [
        sd.Label(
            names[axis],
            R[:, axis] * length,
            colors[axis],
            size=AXIS_LABEL_SIZE * ui_scale,
            align="center",
            background=LABEL_BACKGROUNDS[background],
            away_from=(0.0, 0.0, 0.0),
        )
        for axis in range(3)
    ]


def global_axes(labels=False, background="light", ui_scale=1.0):
    """The world x/y/z axes in red/green/blue; with ``labels``, named x, y, z at their tips."""
    return list(_global_axes(bool(labels), background, float(ui_scale)))


@lru_cache(maxsize=16)
def _global_axes(labels, background, ui_scale):
    """The world axes never move: made once per look, not every frame (a tuple: nobody changes it)."""
    items = axis_arrows(np.eye(3), GLOBAL_AXIS_LENGTH, GLOBAL_AXIS_RADIUS, AXIS_COLORS, unlit=0.35)
    if labels:
        items += axis_labels(np.eye(3), GLOBAL_AXIS_LENGTH, AXIS_NAMES, AXIS_COLORS, background, ui_scale)
    for item in items:
        if isinstance(item, sd.MeshItem):
            item.model.flags.writeable = False  # shared by every frame's scene
    return tuple(items)


def local_axes(R, background="light", labels=False, ui_scale=1.0):
    """The object's own frame along the columns of R: thinner arrows, in the background's local shades;
    with ``labels``, named x', y', z' at their tips."""
    colors = LOCAL_AXIS_COLORS[background]
    items = axis_arrows(R, LOCAL_AXIS_LENGTH, LOCAL_AXIS_RADIUS, colors, unlit=0.2 if background == "light" else 0.6)
    if labels:
        items += axis_labels(R, LOCAL_AXIS_LENGTH, LOCAL_AXIS_NAMES, colors, background, ui_scale)
    return items


def ground_grid(background):
    return sd.Grid(color=GRID_COLORS[background])


# The rotation's own axis (explore mode): orange for the axis and its angle, purple for v = angle * axis.
ROTATION_AXIS_COLOR = (0.95, 0.50, 0.0)
ROTATION_VECTOR_COLOR = (0.55, 0.15, 0.75)
ROTATION_AXIS_HALF_LENGTH = 2.1
ROTATION_VECTOR_RADIUS = 0.014  # world units at UI scale 1; it grows with the UI scale, as the labels do
ARC_CENTER = 1.45  # the angle's arc: around the axis, this far out along it (either way)
ARC_CHORD = 0.35  # ... its radius chosen so that the arc spans at least this much (world units)
ARC_RADIUS_RANGE = (0.35, 0.5)
ARC_FACING = 0.35  # the arc moves to the axis's other end when seen more edge-on than this


def rotation_axis(R, background="light", ui_scale=1.0, eye=None):
    """The axis-angle form of R drawn: the axis u through the origin, the rotation vector v = theta u
    as an arrow theta world units long (theta in radians), and the arc of the angle (:func:`angle_arc`,
    turned towards the camera at ``eye``).  Nothing for the identity, whose axis is undefined.

    u, v and the arc are key vectors: ``xray``, so they show through the cubes that hide them
    (v is shorter than the cubes reach, 0.875, for every theta below 50 deg)."""
    return rotation_axis_and_vector(R, background, ui_scale) + angle_arc(R, eye, background, ui_scale)


def rotation_axis_and_vector(R, background="light", ui_scale=1.0):
    """The axis line u (past the tip of v) and the arrow v = theta u, with their labels."""
    u, theta = rot.matrix_to_axis_angle(R)
    if theta < 1e-6:
        return []
    label_size = AXIS_LABEL_SIZE * ui_scale
    box = LABEL_BACKGROUNDS[background]
    half = max(ROTATION_AXIS_HALF_LENGTH, theta + 0.5)  # past the tip of v, which is theta long
    # The line stops where v runs along it: seen through the cubes it would cover v's shaft.
    line = (*ROTATION_AXIS_COLOR, 0.9)
    items = [
        sd.Polyline([-half * u, np.zeros(3)], line, width=2.5 * ui_scale, xray=True),
        sd.Polyline([theta * u, half * u], line, width=2.5 * ui_scale, xray=True),
        sd.Label(
            "u",
            half * u,
            ROTATION_AXIS_COLOR,
            size=label_size,
            align="center",
            background=box,
            away_from=(0.0, 0.0, 0.0),
        ),
    ]
    # The head is 9 radii long: a short v gets a thinner arrow, so that its shaft still shows.
    radius = min(ROTATION_VECTOR_RADIUS * ui_scale, theta / 16.0)
    # Where the cubes hide v it shows at 75 %: the vector the step is about reads through them.
    items += arrow(frame_along(u), theta, radius, ROTATION_VECTOR_COLOR, unlit=0.4, xray=0.75)
    v_label = ROTATION_VECTOR_COLOR if background != "dark" else tuple(0.55 * np.asarray(ROTATION_VECTOR_COLOR) + 0.45)
    items.append(
        sd.Label("v", theta * u, v_label, size=label_size, align="center", background=box, away_from=(0.0, 0.0, 0.0))
    )
    return items


def arc_radius(theta):
    """The arc's radius: its chord 2 r sin(theta / 2) at least ARC_CHORD, within ARC_RADIUS_RANGE."""
    low, high = ARC_RADIUS_RANGE
    return float(np.clip(ARC_CHORD / (2.0 * np.sin(theta / 2.0)), low, high))


def arc_facing(center, u, eye):
    """How face-on the eye sees a circle around u centred at ``center``: |cos| of the angle between
    u and the line of sight, |(center - eye) . u| / |center - eye| (1 face-on, 0 edge-on); the
    circle's picture is an ellipse whose minor axis is about this fraction of its major axis."""
    sight = np.asarray(center, dtype=np.float64) - np.asarray(eye, dtype=np.float64)
    return abs(sight @ u) / np.linalg.norm(sight)


def arc_center(u, eye=None):
    """The arc's centre: ARC_CENTER along +u, by the tip of v, unless the eye sees it there less
    face-on than ARC_FACING and better at -u (a turn about u has the same sense drawn at either end)."""
    plus, minus = ARC_CENTER * u, -ARC_CENTER * u
    if eye is None or arc_facing(plus, u, eye) >= ARC_FACING:
        return plus
    return minus if arc_facing(minus, u, eye) > arc_facing(plus, u, eye) else plus


def arc_near_point(u, center, eye):
    """The unit vector, perpendicular to u, from the arc's centre towards the eye.

    A circle around u lies in the plane perpendicular to u; its point nearest the camera is
    where it crosses in front of the axis on screen, and the direction u x (that vector) is
    the one the camera sees at full length, across the axis.  Looking along u, or with no
    eye, the world axis least aligned with u is used."""
    if eye is not None:
        toward = np.asarray(eye, dtype=np.float64) - center
        toward = toward - u * (toward @ u)
        if np.linalg.norm(toward) > 1e-6:
            return toward / np.linalg.norm(toward)
    helper = np.eye(3)[int(np.argmin(np.abs(u)))]
    helper = helper - u * (helper @ u)
    return helper / np.linalg.norm(helper)


def angle_arc(R, eye=None, background="light", ui_scale=1.0):
    """The arc of the angle theta around u at :func:`arc_center`, seen from ``eye``; the head shows
    the sense (right-hand rule), the label its degrees; a faint full circle shows its plane.

    Where it sits on its circle: its middle 45 deg on from the point nearest the eye
    (:func:`arc_near_point`).  Seen edge-on (u across the screen) it then runs across the screen
    beside the axis, at 71 % of its full chord 2 r sin(theta / 2), and seen at a slant it stays
    off the axis line, which has its colour."""
    u, theta = rot.matrix_to_axis_angle(R)
    if theta < 1e-6:
        return []
    center = arc_center(u, eye)
    radius = arc_radius(theta)
    near = arc_near_point(u, center, eye)
    first = np.pi / 4.0 - theta / 2.0
    steps = np.linspace(first, first + theta, max(8, int(np.degrees(theta) / 4)))
    # near turned by phi about u (Rodrigues' formula for a vector perpendicular to u):
    # cos(phi) near + sin(phi) (u x near); for the arc's steps and the full circle's 49 at once.
    side = cross3(u, near)
    phi = np.concatenate([steps, np.linspace(0.0, 2.0 * np.pi, 49)])[:, None]
    points = center + radius * (np.cos(phi) * near + np.sin(phi) * side)
    ring, circle = points[: len(steps)], points[len(steps) :]
    items: list = [
        sd.Polyline(circle, (*ROTATION_AXIS_COLOR, 0.45), width=1.5 * ui_scale),
        sd.Polyline(ring, ROTATION_AXIS_COLOR, width=3.5 * ui_scale, xray=True),
    ]
    end = steps[-1]
    tangent = np.cos(end) * side - np.sin(end) * near  # the arc's direction at its end: d/dphi of the point
    head_length, head_radius = 0.09 * ui_scale, 0.035 * ui_scale
    items.append(
        sd.MeshItem(
            "cone",
            model_matrix(frame_along(tangent), ring[-1] - 0.5 * head_length * tangent)
            @ np.diag([head_radius, head_radius, head_length, 1.0]),
            ROTATION_AXIS_COLOR,
            0.5,
            xray=True,
        )
    )
    # The label just past the head, on the ray from the centre: outside the circle, off the arc.
    items.append(
        sd.Label(
            f"{np.degrees(theta):.1f} deg",
            ring[-1],
            ROTATION_AXIS_COLOR,
            size=AXIS_LABEL_SIZE * ui_scale,
            align="center",
            background=LABEL_BACKGROUNDS[background],
            away_from=center,
        )
    )
    return items
