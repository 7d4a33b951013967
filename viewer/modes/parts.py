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
CUBE_CENTERS = {"gray": (0.0, 0.0, 0.0), "red": (CUBE_OFFSET, 0.0, 0.0),
                "green": (0.0, CUBE_OFFSET, 0.0), "blue": (0.0, 0.0, CUBE_OFFSET)}

AXIS_COLORS = ((0.86, 0.12, 0.12), (0.10, 0.62, 0.16), (0.12, 0.30, 0.90))   # x, y, z
# The object's own axes: darker than the world's on the light background, lighter on the dark one,
# so that on both they stand apart from the world axes (and from the background).
LOCAL_AXIS_COLORS = {"light": ((0.50, 0.02, 0.02), (0.02, 0.34, 0.06), (0.03, 0.10, 0.50)),
                     "dark": ((1.00, 0.58, 0.58), (0.62, 1.00, 0.62), (0.62, 0.74, 1.00))}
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
    np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),   # z -> x
    np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]),   # z -> y
    np.eye(3),                                                      # z -> z
)


def model_matrix(R=np.eye(3), translation=(0.0, 0.0, 0.0), scale=1.0):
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
_CUBE_MODELS = {name: model_matrix(scale=CUBE_SCALE) @ model_matrix(translation=center)
                for name, center in CUBE_CENTERS.items()}


def arrow(direction_frame, length, radius, color, unlit=0.0, origin=(0.0, 0.0, 0.0), xray=False):
    """An arrow (a shaft and a cone) from ``origin`` along the third column of ``direction_frame``.

    ``direction_frame`` is a 3x3 matrix whose third column is the arrow's
    (unit) direction; its first two columns orient the round cross-section.
    ``xray``: a key vector, also seen (see-through) where the bodies hide it.
    """
    frame = np.asarray(direction_frame, dtype=np.float64)
    origin = np.asarray(origin, dtype=np.float64)
    head_length, head_radius = 9.0 * radius, 3.2 * radius
    shaft = model_matrix(frame, translation=origin) @ np.diag([radius, radius, length - head_length, 1.0])
    head = (model_matrix(frame, translation=origin + frame @ np.array([0.0, 0.0, length - head_length]))
            @ np.diag([head_radius, head_radius, head_length, 1.0]))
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
    return [sd.Label(names[axis], R[:, axis] * length, colors[axis], size=AXIS_LABEL_SIZE * ui_scale,
                     align="center", background=LABEL_BACKGROUNDS[background], away_from=(0.0, 0.0, 0.0))
            for axis in range(3)]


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
ROTATION_AXIS_HALF_LENGTH = 1.8
ARC_RADIUS, ARC_CENTER = 0.3, 1.45   # the angle's arc: around the axis, this far out along it


def rotation_axis(R, background="light", ui_scale=1.0):
    """The axis-angle form of R drawn: the axis u through the origin, an arc of the angle theta around
    it (right-hand rule: the arrow head shows the sense), and the rotation vector v = theta u as an arrow
    theta world units long (theta in radians).  Nothing for the identity, whose axis is undefined."""
    u, theta = rot.matrix_to_axis_angle(R)
    if theta < 1e-6:
        return []
    label_size = AXIS_LABEL_SIZE * ui_scale
    box = LABEL_BACKGROUNDS[background]
    half = max(ROTATION_AXIS_HALF_LENGTH, theta + 0.35)  # past the tip of v, which is theta long
    items = [sd.Polyline([-half * u, half * u], (*ROTATION_AXIS_COLOR, 0.9), width=2.5 * ui_scale),
             sd.Label("u", half * u, ROTATION_AXIS_COLOR, size=label_size, align="center",
                      background=box, away_from=(0.0, 0.0, 0.0))]
    # The arc starts on the world axis least aligned with u, made perpendicular to it.
    helper = np.eye(3)[int(np.argmin(np.abs(u)))]
    start = helper - u * (helper @ u)
    start /= np.linalg.norm(start)
    center = ARC_CENTER * u
    steps = np.linspace(0.0, theta, max(8, int(np.degrees(theta) / 4)))
    # One batched call a frame: the arc's turns (the last one by theta itself), then the one by theta / 2.
    turns = rot.axis_angle_to_matrix(u, np.append(steps, theta / 2))
    ring = center + ARC_RADIUS * (turns[:-1] @ start)
    items.append(sd.Polyline(ring, ROTATION_AXIS_COLOR, width=3.0 * ui_scale))
    tangent = turns[-2] @ cross3(u, start)  # the arc's direction at its end
    head_length, head_radius = 0.08, 0.03
    items.append(sd.MeshItem("cone", model_matrix(frame_along(tangent), ring[-1] - 0.5 * head_length * tangent)
                             @ np.diag([head_radius, head_radius, head_length, 1.0]), ROTATION_AXIS_COLOR, 0.5))
    middle = center + 1.35 * ARC_RADIUS * (turns[-1] @ start)
    items.append(sd.Label(f"{np.degrees(theta):.1f} deg", middle, ROTATION_AXIS_COLOR, size=label_size,
                          align="center", background=box, away_from=center))
    items += arrow(frame_along(u), theta, 0.012, ROTATION_VECTOR_COLOR, unlit=0.4)
    items.append(sd.Label("v", theta * u, ROTATION_VECTOR_COLOR, size=label_size, align="center",
                          background=box, away_from=(0.0, 0.0, 0.0)))
    return items
