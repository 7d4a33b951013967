"""Camera math in numpy: the orbit camera, look-at and perspective matrices.

Column vectors, as everywhere in this project: a world-space point p goes to
clip space as ``P @ V @ [p, 1]``.  Sending these matrices to GLSL (which is
column-major) is done in one place: ``viewer.render.gl_matrix``.
"""

from functools import lru_cache

import numpy as np


def _cross(a, b):
    """a x b of two 3-vectors: np.cross's products and differences, without its cost on one vector."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def look_at(eye, target, up=(0.0, 1.0, 0.0)):
    """The view matrix V of gluLookAt: world space -> eye space (4, 4).

    The camera sits at ``eye`` looking at ``target``; in eye space it looks
    down -z with +y up and +x to the right.
    """
    eye, target, up = (np.asarray(a, dtype=np.float64) for a in (eye, target, up))
    forward = target - eye
    forward /= np.linalg.norm(forward)
    right = _cross(forward, up)
    if np.linalg.norm(right) < 1e-12:  # looking straight along `up`: pick another up
        right = _cross(forward, (0.0, 0.0, -1.0))
    right /= np.linalg.norm(right)
    true_up = _cross(right, forward)
    V = np.eye(4)
    V[0, :3], V[1, :3], V[2, :3] = right, true_up, -forward
    V[:3, 3] = -V[:3, :3] @ eye
    return V


def perspective(fovy_deg, aspect, near, far):
    """The projection matrix P of gluPerspective: eye space -> clip space (4, 4)."""
    f = 1.0 / np.tan(np.radians(fovy_deg) / 2.0)
    P = np.zeros((4, 4))
    P[0, 0] = f / aspect
    P[1, 1] = f
    P[2, 2] = (far + near) / (near - far)
    P[2, 3] = 2.0 * far * near / (near - far)
    P[3, 2] = -1.0
    return P


def orbit_eye(azimuth_deg, elevation_deg, distance, target=(0.0, 0.0, 0.0)):
    """World-space eye position of the orbit camera around ``target``.

    The lecture's camera is ``gluLookAt(5 sin a, h, 5 cos a, 0, 0, 0, 0, 1, 0)``:
    azimuth ``a`` turns about the world y axis, measured from +z towards +x.
    Here the height comes from an elevation angle so that the distance stays
    fixed: eye = target + d (cos e sin a, sin e, cos e cos a).
    """
    a, e = np.radians(azimuth_deg), np.radians(elevation_deg)
    offset = distance * np.array([np.cos(e) * np.sin(a), np.sin(e), np.cos(e) * np.cos(a)])
    return np.asarray(target, dtype=np.float64) + offset


def orbit_view_matrix(camera):
    """V of the orbit camera ``camera`` (a ``viewer.state.Camera``): world space -> eye space.

    A new array each call, made once per camera position (an animation's frames keep the camera)."""
    target = tuple(float(v) for v in camera.target)
    return _orbit_view_matrix(
        float(camera.azimuth_deg), float(camera.elevation_deg), float(camera.distance), target
    ).copy()


@lru_cache(maxsize=8)
def _orbit_view_matrix(azimuth_deg, elevation_deg, distance, target):
    return look_at(orbit_eye(azimuth_deg, elevation_deg, distance, target), target)


def fitted_fovy(fovy_deg, aspect):
    """The vertical field of view that gives ``fovy_deg`` across the viewport's narrower side.

    A landscape viewport (aspect w / h >= 1) keeps ``fovy_deg`` as it is, as
    gluPerspective does; a portrait one (a panel beside a narrow window) widens
    it so that the horizontal field is ``fovy_deg``: the scene fits its width.
    """
    if aspect >= 1.0:
        return fovy_deg
    return float(np.degrees(2.0 * np.arctan(np.tan(np.radians(fovy_deg) / 2.0) / aspect)))


def view_projection(camera, aspect):
    """(V, P) for a ``viewer.state.Camera`` and a viewport aspect ratio w / h."""
    return orbit_view_matrix(camera), perspective(fitted_fovy(camera.fovy_deg, aspect), aspect, camera.near, camera.far)


def project_to_pixels(points, V, P, width, height):
    """Window pixel coordinates (x right, y down, origin top-left) of world points (..., 3).

    The same transform as the vertex shader plus the viewport transform, for
    tests that check where something must appear on screen.
    """
    points = np.asarray(points, dtype=np.float64)
    homogeneous = np.concatenate([points, np.ones(points.shape[:-1] + (1,))], axis=-1)
    clip = homogeneous @ (P @ V).T
    ndc = clip[..., :3] / clip[..., 3:4]
    x = (ndc[..., 0] + 1.0) * 0.5 * width
    y = (1.0 - ndc[..., 1]) * 0.5 * height
    return np.stack([x, y], axis=-1)


def project_to_frame_heights(points, V, fovy_deg):
    """Where world points (..., 3) appear on screen, in units of the frame's height, (x right, y down).

    A perspective camera with a vertical field of view ``fovy_deg`` scales both
    screen axes alike, so distances measured this way are the same in a frame
    of any size and any (landscape) aspect: pixels = this * the frame's height,
    plus the frame's centre.  The modes place labels with it, knowing no frame.
    """
    points = np.asarray(points, dtype=np.float64)
    homogeneous = np.concatenate([points, np.ones(points.shape[:-1] + (1,))], axis=-1)
    eye_space = homogeneous @ np.asarray(V, dtype=np.float64).T
    scale = 0.5 / np.tan(np.radians(fovy_deg) / 2.0) / -eye_space[..., 2:3]
    return eye_space[..., :2] * scale * np.array([1.0, -1.0])
