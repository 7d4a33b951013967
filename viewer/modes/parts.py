"""Scene parts that every mode builds from: the lecture's cubes, arrows, axes, the grid.

All sizes are in world units; every function returns ``viewer.scene`` items.
"""

import numpy as np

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
LOCAL_AXIS_COLORS = ((0.55, 0.05, 0.05), (0.04, 0.38, 0.08), (0.05, 0.15, 0.55))
GLOBAL_AXIS_LENGTH, GLOBAL_AXIS_RADIUS = 1.35, 0.014
LOCAL_AXIS_LENGTH, LOCAL_AXIS_RADIUS = 1.15, 0.009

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
    return [sd.MeshItem("cube", M @ model_matrix(scale=CUBE_SCALE) @ model_matrix(translation=center),
                        (*CUBE_COLORS[name], alpha))
            for name, center in CUBE_CENTERS.items()]


def arrow(direction_frame, length, radius, color, unlit=0.0, origin=(0.0, 0.0, 0.0)):
    """An arrow (a shaft and a cone) from ``origin`` along the third column of ``direction_frame``.

    ``direction_frame`` is a 3x3 matrix whose third column is the arrow's
    (unit) direction; its first two columns orient the round cross-section.
    """
    frame = np.asarray(direction_frame, dtype=np.float64)
    origin = np.asarray(origin, dtype=np.float64)
    head_length, head_radius = 9.0 * radius, 3.2 * radius
    shaft = model_matrix(frame, translation=origin) @ np.diag([radius, radius, length - head_length, 1.0])
    head = (model_matrix(frame, translation=origin + frame @ np.array([0.0, 0.0, length - head_length]))
            @ np.diag([head_radius, head_radius, head_length, 1.0]))
    return [sd.MeshItem("cylinder", shaft, color, unlit), sd.MeshItem("cone", head, color, unlit)]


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


def global_axes():
    """The world x/y/z axes in red/green/blue."""
    return axis_arrows(np.eye(3), GLOBAL_AXIS_LENGTH, GLOBAL_AXIS_RADIUS, AXIS_COLORS, unlit=0.35)


def local_axes(R):
    """The object's own frame: thinner, darker axes along the columns of R."""
    return axis_arrows(R, LOCAL_AXIS_LENGTH, LOCAL_AXIS_RADIUS, LOCAL_AXIS_COLORS, unlit=0.2)


def ground_grid(background):
    return sd.Grid(color=GRID_COLORS[background])
