"""Measuring what the class sees of a key vector: the picture with it, minus the picture without it."""

import numpy as np

from viewer import camera as cam
from viewer import scene as sd

#: A pixel "shows" an item when leaving the item out changes it by more than this (0..255, any channel).
VISIBLE_STEP = 24


def without(scene, drop):
    """A copy of ``scene`` whose views leave out the items for which ``drop(item)`` is true."""
    views = [
        sd.View(
            view.camera,
            [item for item in view.items if not drop(item)],
            view.viewport,
            view.label,
            view.background,
            view.label_size,
            view.label_color,
        )
        for view in scene.views
    ]
    return sd.Scene(views, scene.background, scene.caption)


def visible_mask(headless, scene, is_key, size):
    """(H, W) bool: the pixels where the items ``is_key`` picks change the picture."""
    shown = headless.render_scene(scene, size).astype(int)
    hidden = headless.render_scene(without(scene, is_key), size).astype(int)
    return np.abs(shown - hidden).max(axis=2) > VISIBLE_STEP


def coloured(color):
    """is_key for the mesh and line items drawn in ``color`` (RGB)."""
    color = np.asarray(color, dtype=float)
    return lambda item: isinstance(item, (sd.MeshItem, sd.Polyline)) and np.allclose(item.color[:3], color, atol=1e-6)


def pixels(points, view_camera, size):
    """Window pixels (x right, y down) of world points seen by a scene.ViewCamera in a frame of ``size``."""
    width, height = size
    return cam.project_to_pixels(
        np.asarray(points, dtype=float), view_camera.view, view_camera.projection(width / height), width, height
    )


def shown_along(mask, start, end, samples=40, reach=2):
    """The fraction of points along the screen segment start..end (5 % to 95 % of the way) where
    ``mask`` is set within ``reach`` pixels: 1.0 when the whole segment shows."""
    height, width = mask.shape
    hits = 0
    for f in np.linspace(0.05, 0.95, samples):
        x, y = np.round(start + f * (np.asarray(end) - start)).astype(int)
        window = mask[max(y - reach, 0) : min(y + reach + 1, height), max(x - reach, 0) : min(x + reach + 1, width)]
        hits += bool(window.any())
    return hits / samples
