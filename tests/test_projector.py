"""What the class sees: every cube and axis visible and named, beside a panel that fits.

Checks that do not trust the golden images: the camera math says where the
cubes, the axis tips and their labels must be, for the window sizes and text
sizes of a lecture hall, and the pictures are searched for them.
"""

import numpy as np
import pytest

from pixel_checks import colour_mask
from viewer import camera as cam
from viewer import rotations as rot
from viewer import scene as sd
from viewer.modes import parts
from viewer.modes.explore import ExploreSettings
from viewer.session import Session
from viewer.state import Camera, ViewerState
from viewer.ui.panels import UIContext

CORNERS = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)


def cube_corners(R):
    """{name: the 8 world corners of that cube} at orientation R."""
    return {name: (R @ (parts.CUBE_SCALE * (np.asarray(c) + CORNERS)).T).T for name, c in parts.CUBE_CENTERS.items()}


@pytest.mark.parametrize(
    "euler",
    [(30, 30, 0), (30, 90, 0), (0, 90, 0), (0, 0, 0)],
    ids=["lecture", "pitch-90", "pitch-90-no-yaw", "identity"],
)
def test_every_cube_shows_in_the_default_view(render, euler):
    """From the default camera all four cubes have pixels of their own colour, axes and labels drawn too."""
    state = ViewerState()
    state.orientation = rot.euler_to_matrix(np.radians(euler), "ZYX")
    state.settings(ExploreSettings).show_rotation_axis = False  # its orange would count as red
    image = render(state, (480, 360))
    V, P = cam.view_projection(state.camera, 480 / 360)
    for name, corners in cube_corners(state.orientation).items():
        pixels = cam.project_to_pixels(corners, V, P, 480, 360)
        lo, hi = np.floor(pixels.min(axis=0)).astype(int), np.ceil(pixels.max(axis=0)).astype(int)
        box = image[max(lo[1], 0) : hi[1], max(lo[0], 0) : hi[0]]
        if name == "gray":
            mask = colour_mask(box, "gray")
        else:
            mask = colour_mask(box, name)
        assert mask.sum() >= 40, f"{euler}: only {mask.sum()} pixels of the {name} cube show"


def _labels_scene(R, labels, background="light"):
    items = parts.global_axes(labels, background) + parts.local_axes(R, background, labels)
    return sd.Scene([sd.View(sd.ViewCamera.orbit(Camera()), items)], background=parts.BACKGROUNDS[background])


@pytest.mark.parametrize("background", ["light", "dark"])
def test_each_axis_label_sits_just_beyond_the_tip_the_camera_math_predicts(draw, background):
    """The label pixels (the picture with labels minus the one without) near each tip lie beyond it,
    away from the origin on screen, within a label's size."""
    R = rot.euler_to_matrix(np.radians([30, 30, 0]), "ZYX")
    size = (640, 480)
    with_labels = draw(_labels_scene(R, True, background), size).astype(int)
    without = draw(_labels_scene(R, False, background), size).astype(int)
    changed = np.abs(with_labels - without).max(axis=2) > 30
    V, P = cam.view_projection(Camera(), size[0] / size[1])
    origin = cam.project_to_pixels(np.zeros(3), V, P, *size)
    label_px = parts.AXIS_LABEL_SIZE
    tips = [
        (name, frame[:, axis] * length)
        for frame, length, names in (
            (np.eye(3), parts.GLOBAL_AXIS_LENGTH, parts.AXIS_NAMES),
            (R, parts.LOCAL_AXIS_LENGTH, parts.LOCAL_AXIS_NAMES),
        )
        for axis, name in enumerate(names)
    ]
    ys, xs = np.nonzero(changed)
    found = np.column_stack([xs, ys]) + 0.5
    for name, tip in tips:
        at = cam.project_to_pixels(tip, V, P, *size)
        direction = (at - origin) / np.linalg.norm(at - origin)
        near = found[np.linalg.norm(found - (at + direction * label_px), axis=1) < 1.6 * label_px]
        assert len(near) > 30, f"no label drawn beyond the tip of {name} at {at.round(1)}"
        offset = near.mean(axis=0) - at
        assert offset @ direction > 0.3 * label_px, f"the {name} label is not beyond its tip: {offset}"


@pytest.mark.parametrize("size", [(800, 600), (1280, 800), (1600, 1000)])
@pytest.mark.parametrize("ui_scale", [1.0, 1.5, 2.0])
def test_the_cubes_and_axis_tips_lie_inside_the_scene_viewport_beside_the_panel(size, ui_scale):
    """For the default view, the projected boxes of the four cubes and the global axis tips lie in the
    viewport that the panel column leaves, at every window size and text size of a lecture hall."""
    state = ViewerState()
    state.display.ui_scale = ui_scale
    ui = UIContext(session=Session(state))
    width, height = size
    panel = ui.panel_width(width)
    assert 0 < panel <= 0.45 * width + 0.5, panel
    scene_w = width - panel
    V, P = cam.view_projection(state.camera, scene_w / height)
    points = np.vstack(
        [
            *cube_corners(state.orientation).values(),
            np.eye(3) * parts.GLOBAL_AXIS_LENGTH,
            state.orientation * parts.LOCAL_AXIS_LENGTH,
        ]
    )
    pixels = cam.project_to_pixels(points, V, P, scene_w, height)
    margin = parts.AXIS_LABEL_SIZE * ui_scale  # room for a label (its box reaches about its height) past each tip
    assert pixels[:, 0].min() >= margin and pixels[:, 0].max() <= scene_w - margin, (size, ui_scale, pixels[:, 0])
    assert pixels[:, 1].min() >= margin and pixels[:, 1].max() <= height - margin, (size, ui_scale, pixels[:, 1])


def test_at_ui_scale_2_in_1280x800_the_cubes_show_right_of_the_panel(headless):
    state = ViewerState()
    state.display.ui_scale = 2.0
    state.settings(ExploreSettings).show_rotation_axis = False
    image = headless.render(state, (1280, 800), panels=True)
    panel = UIContext(session=Session(state)).panel_width(1280)
    V, P = cam.view_projection(state.camera, (1280 - panel) / 800)
    for name, centre in parts.world_cube_centers(state.orientation).items():
        if name == "gray":
            continue
        x, y = cam.project_to_pixels(centre, V, P, 1280 - panel, 800)
        mask = colour_mask(image, name)
        mask[:, : int(panel)] = False  # the panel's own blue widgets
        near = mask[int(y) - 40 : int(y) + 40, int(x + panel) - 40 : int(x + panel) + 40]
        assert near.sum() > 500, f"the {name} cube is not drawn where the math puts it beside the panel"
