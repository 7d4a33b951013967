"""Triangle meshes as numpy arrays: interleaved (position, normal) float32 rows.

All in model space.  The solid meshes return ``(vertices, indices)`` with
vertices of shape (n, 6) = (x, y, z, nx, ny, nz) and indices of shape (m, 3);
the grid is line segments only.
"""

import numpy as np


def cube():
    """The lecture's cube: side 2, centred at the origin (corners at +-1), 24 vertices.

    Each face has its own four vertices so that its normal is flat.
    """
    vertices: list[np.ndarray] = []  # rows (position, normal)
    indices: list[tuple[int, int, int]] = []
    for axis in range(3):
        for sign in (1.0, -1.0):
            normal = np.zeros(3)
            normal[axis] = sign
            u, v = np.eye(3)[(axis + 1) % 3], np.eye(3)[(axis + 2) % 3]  # u x v = normal
            if sign < 0:
                u, v = v, u  # keep the winding counter-clockwise seen from outside
            base = len(vertices)
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                vertices.append(np.concatenate([normal + du * u + dv * v, normal]))
            indices += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return np.array(vertices, dtype="f4"), np.array(indices, dtype="i4")


def cylinder(segments=24):
    """A cylinder of radius 1 from z = 0 to z = 1 (side only), smooth normals."""
    angles = np.linspace(0.0, 2.0 * np.pi, segments, endpoint=False)
    ring = np.stack([np.cos(angles), np.sin(angles), np.zeros(segments)], axis=-1)
    bottom = np.concatenate([ring, ring], axis=-1)
    top = bottom.copy()
    top[:, 2] = 1.0
    vertices = np.concatenate([bottom, top]).astype("f4")
    indices = []
    for i in range(segments):
        j = (i + 1) % segments
        indices += [(i, j, segments + j), (i, segments + j, segments + i)]
    return vertices, np.array(indices, dtype="i4")


def cone(segments=24):
    """A cone with base radius 1 at z = 0 and its tip at z = 1, with a base disc."""
    angles = np.linspace(0.0, 2.0 * np.pi, segments, endpoint=False)
    ring = np.stack([np.cos(angles), np.sin(angles), np.zeros(segments)], axis=-1)
    side_normals = ring + np.array([0.0, 0.0, 1.0])  # slope 1: normal at 45 degrees
    side_normals /= np.linalg.norm(side_normals, axis=-1, keepdims=True)
    vertices: list[np.ndarray] = []  # rows (position, normal)
    indices: list[tuple[int, int, int]] = []
    for i in range(segments):  # one tip vertex per segment keeps the normals smooth
        j = (i + 1) % segments
        base = len(vertices)
        tip_normal = side_normals[i] + side_normals[j]
        tip_normal /= np.linalg.norm(tip_normal)
        vertices += [
            np.concatenate([ring[i], side_normals[i]]),
            np.concatenate([ring[j], side_normals[j]]),
            np.concatenate([(0.0, 0.0, 1.0), tip_normal]),
        ]
        indices.append((base, base + 1, base + 2))
    centre = len(vertices)
    vertices.append(np.array([0.0, 0.0, 0.0, 0.0, 0.0, -1.0]))
    for i in range(segments):
        vertices.append(np.concatenate([ring[i], (0.0, 0.0, -1.0)]))
    for i in range(segments):
        j = (i + 1) % segments
        indices.append((centre, centre + 1 + j, centre + 1 + i))
    return np.array(vertices, dtype="f4"), np.array(indices, dtype="i4")


def _grid_triangles(rows, columns):
    """Two triangles per cell of a (rows + 1) x (columns + 1) grid of vertices stored row by row.

    Counter-clockwise seen from outside when the row parameter runs "down"
    and the column parameter "right" of the outward normal (as below).
    """
    indices = []
    for i in range(rows):
        for j in range(columns):
            a, b = i * (columns + 1) + j, (i + 1) * (columns + 1) + j
            indices += [(a, b, b + 1), (a, b + 1, a + 1)]
    return np.array(indices, dtype="i4")


def sphere(segments=32, rings=16):
    """A sphere of radius 1 centred at the origin (latitude-longitude), smooth normals."""
    theta = np.linspace(0.0, np.pi, rings + 1)  # from +z down to -z
    phi = np.linspace(0.0, 2.0 * np.pi, segments + 1)  # the seam's vertices are doubled
    t, p = np.meshgrid(theta, phi, indexing="ij")
    points = np.stack([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)], axis=-1).reshape(-1, 3)
    vertices = np.concatenate([points, points], axis=-1).astype("f4")  # normal = position
    return vertices, _grid_triangles(rings, segments)


def dot():
    """A sphere of radius 1 with few facets (12 around, 6 down): a marker a few pixels wide, which a
    software renderer draws for an eighth of a full sphere's vertices."""
    return sphere(12, 6)


def torus(tube_radius=0.05, segments=96, tube_segments=16):
    """A ring of radius 1 about the z axis (in the x-y plane), tube radius ``tube_radius``."""
    if not 0.0 < tube_radius < 1.0:
        raise ValueError(f"the tube radius must be in (0, 1), got {tube_radius!r}")
    u = np.linspace(0.0, 2.0 * np.pi, segments + 1)  # around the ring
    v = np.linspace(0.0, 2.0 * np.pi, tube_segments + 1)  # around the tube
    uu, vv = np.meshgrid(u, v, indexing="ij")
    ring_direction = np.stack([np.cos(uu), np.sin(uu), np.zeros_like(uu)], axis=-1)
    normals = np.cos(vv)[..., None] * ring_direction + np.sin(vv)[..., None] * np.array([0.0, 0.0, 1.0])
    points = ring_direction + tube_radius * normals
    vertices = np.concatenate([points, normals], axis=-1).reshape(-1, 6).astype("f4")
    return vertices, _grid_triangles(segments, tube_segments)


def grid_lines(half_size=2.0, step=0.25):
    """Line segments of a square grid in the x-z plane (y = 0): (n, 3) float32 endpoints."""
    ticks = np.arange(-half_size, half_size + step / 2, step)
    points = []
    for t in ticks:
        points += [(t, 0.0, -half_size), (t, 0.0, half_size), (-half_size, 0.0, t), (half_size, 0.0, t)]
    return np.array(points, dtype="f4")
