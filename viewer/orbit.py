"""The orbit camera's response to the mouse and the arrow keys (no glfw here).

The window turns input events into these calls; they change a
``viewer.state.Camera`` in place.
"""

import numpy as np

from . import camera as cam
from .representations import wrap180

ORBIT_DEG_PER_PIXEL = 0.4
ZOOM_PER_WHEEL_STEP = 0.9
MIN_DISTANCE, MAX_DISTANCE = 1.2, 60.0
MAX_ELEVATION = 89.0
ARROW_AZIMUTH_STEP = 10.0  # the lecture's practice code: gCamAng += radians(10)
ARROW_ELEVATION_STEP = 5.0  # ... and gCamHeight += .1 (as an angle here)


def _clamp(value, low, high):
    return min(max(value, low), high)


def orbit(camera, dx, dy):
    """Left drag by (dx, dy) pixels: turn around the target (drag right = scene turns right)."""
    camera.azimuth_deg = float(wrap180(camera.azimuth_deg - ORBIT_DEG_PER_PIXEL * dx))
    camera.elevation_deg = _clamp(camera.elevation_deg + ORBIT_DEG_PER_PIXEL * dy, -MAX_ELEVATION, MAX_ELEVATION)


def pan(camera, dx, dy, viewport_height, viewport_width=None):
    """Right/middle drag by (dx, dy) pixels: slide the target in the view plane, 1:1 at the target.

    The lens keeps its field of view across the viewport's narrower side
    (camera.fitted_fovy), so a pixel at the target is 2 d tan(fovy / 2) / min(w, h).
    """
    V = cam.orbit_view_matrix(camera)
    right, up = V[0, :3], V[1, :3]
    side = min(viewport_height, viewport_width or viewport_height)
    world_per_pixel = 2.0 * camera.distance * np.tan(np.radians(camera.fovy_deg) / 2.0) / max(side, 1)
    target = np.asarray(camera.target) - world_per_pixel * (dx * right - dy * up)
    camera.target = tuple(float(t) for t in target)


def zoom(camera, wheel_steps):
    """Mouse wheel: each step up brings the camera 10% closer."""
    camera.distance = _clamp(camera.distance * ZOOM_PER_WHEEL_STEP**wheel_steps, MIN_DISTANCE, MAX_DISTANCE)


def arrow_key(camera, key):
    """``key`` is "left", "right", "up" or "down", as in the lecture's practice code."""
    if key in ("left", "right"):
        step = ARROW_AZIMUTH_STEP if key == "right" else -ARROW_AZIMUTH_STEP
        camera.azimuth_deg = float(wrap180(camera.azimuth_deg + step))
    elif key in ("up", "down"):
        step = ARROW_ELEVATION_STEP if key == "up" else -ARROW_ELEVATION_STEP
        camera.elevation_deg = _clamp(camera.elevation_deg + step, -MAX_ELEVATION, MAX_ELEVATION)
    else:
        raise ValueError(f"key must be left, right, up or down, got {key!r}")
