"""Finding things in rendered pictures by colour, for the tests that check where they are."""

import numpy as np


def colour_mask(image, name):
    """Pixels whose colour says they belong to the cube ``name``."""
    r, g, b = (image[..., c].astype(int) for c in range(3))
    if name == "red":
        return (r - np.maximum(g, b)) > 40
    if name == "green":
        return (g - np.maximum(r, b)) > 40
    if name == "blue":
        return (b - np.maximum(r, g)) > 40
    if name == "gray":  # the light background is brighter than 225 and slightly blue
        spread = np.maximum(np.maximum(r, g), b) - np.minimum(np.minimum(r, g), b)
        return (spread < 10) & (r < 215) & (r > 15)
    raise ValueError(name)


def centroid(mask):
    ys, xs = np.nonzero(mask)
    return np.array([xs.mean(), ys.mean()]) if len(xs) else None
