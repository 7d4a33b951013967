"""Checks that do not trust the baselines: where must things be, given the math?

Each coloured cube's pixels are found by colour, and their centroid is compared
with the projection of the cube's centre R (0.25 * offset) through the same
camera matrices the renderer uses (viewer.camera).
"""

import numpy as np
import pytest

from pixel_checks import centroid, colour_mask
from scene_states import axes_only, cubes_only
from viewer import camera as cam
from viewer import rotations as rot
from viewer.modes.parts import CUBE_CENTERS, CUBE_SCALE, world_cube_centers

SIZE = (640, 480)


def matrices(state):
    return cam.view_projection(state.camera, SIZE[0] / SIZE[1])


def projected_boxes(state):
    """Screen bounding box and eye distance of each cube (from its 8 corners)."""
    V, P = matrices(state)
    eye = cam.orbit_eye(
        state.camera.azimuth_deg, state.camera.elevation_deg, state.camera.distance, state.camera.target
    )
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    boxes = {}
    for name, centre in CUBE_CENTERS.items():
        world = (state.orientation @ (CUBE_SCALE * (np.asarray(centre) + corners)).T).T
        pixels = cam.project_to_pixels(world, V, P, *SIZE)
        boxes[name] = (pixels.min(axis=0), pixels.max(axis=0), np.linalg.norm(world.mean(axis=0) - eye))
    return boxes


def unoccluded(boxes, name):
    lo, hi, depth = boxes[name]
    for other, (olo, ohi, odepth) in boxes.items():
        if other != name and odepth < depth and np.all(olo < hi) and np.all(lo < ohi):
            return False
    return True


ORIENTATIONS = {
    "identity": np.eye(3),
    "lecture": rot.euler_to_matrix(np.radians([30, 30, 0]), "ZYX"),
    "rz90": rot.rot_z(np.pi / 2),
    "rx-60": rot.rot_x(-np.pi / 3),
    "zxz": rot.euler_to_matrix(np.radians([45, 60, 30]), "ZXZ"),
    "gimbal": rot.euler_to_matrix(np.radians([40, 90, 25]), "ZYX"),
    "half-turn": rot.axis_angle_to_matrix([1, 1, 0], np.pi),
    **{f"random{i}": rot.quat_to_matrix(q) for i, q in enumerate(np.random.default_rng(7).normal(size=(6, 4)))},
}


@pytest.mark.parametrize("label", sorted(ORIENTATIONS))
def test_cube_pixels_lie_inside_their_projected_boxes(label, render):
    """Every pixel of a cube's colour lies inside the projection of that cube (+2 px)."""
    state = cubes_only(ORIENTATIONS[label])
    image = render(state, SIZE)
    for name, (lo, hi, _) in projected_boxes(state).items():
        ys, xs = np.nonzero(colour_mask(image, name))
        outside = (xs < lo[0] - 2) | (xs > hi[0] + 2) | (ys < lo[1] - 2) | (ys > hi[1] + 2)
        assert not outside.any(), f"{label}: {outside.sum()} {name} pixels outside its projection"


def test_unoccluded_cube_centroids_match_projected_centres(render):
    """Where no nearer cube overlaps it, a cube's centroid is its projected centre (< 3 px)."""
    checked = []
    for label, R in sorted(ORIENTATIONS.items()):
        state = cubes_only(R)
        image = render(state, SIZE)
        V, P = matrices(state)
        boxes = projected_boxes(state)
        for name, centre in world_cube_centers(state.orientation).items():
            if not unoccluded(boxes, name):
                continue
            expected = cam.project_to_pixels(centre, V, P, *SIZE)
            found = centroid(colour_mask(image, name))
            assert found is not None, f"{label}: no {name} pixels at all"
            assert np.linalg.norm(found - expected) < 3.0, (
                f"{label}: {name} cube centroid {found.round(1)}, the math puts it at {expected.round(1)}"
            )
            checked.append((label, name))
    assert len(checked) >= 12, f"only {len(checked)} cubes were checked: {checked}"
    assert {name for _, name in checked} >= {"red", "green", "blue"}


def test_rotating_90_about_z_moves_red_to_where_green_was(render):
    before = render(cubes_only(np.eye(3)), SIZE)
    after = render(cubes_only(rot.rot_z(np.pi / 2)), SIZE)
    green_before = centroid(colour_mask(before, "green"))
    red_after = centroid(colour_mask(after, "red"))
    assert np.linalg.norm(red_after - green_before) < 2.0, (red_after, green_before)
    # ... and the red cube really moved: it is far from where it was.
    red_before = centroid(colour_mask(before, "red"))
    assert np.linalg.norm(red_after - red_before) > 50


def test_global_axes_are_drawn_where_the_camera_math_puts_them(render):
    state = axes_only()
    image = render(state, SIZE)
    V, P = matrices(state)
    for axis, name in enumerate(("red", "green", "blue")):
        point = np.zeros(3)
        point[axis] = 0.8  # on the shaft, before the arrowhead
        x, y = np.round(cam.project_to_pixels(point, V, P, *SIZE)).astype(int)
        window = colour_mask(image, name)[y - 2 : y + 3, x - 2 : x + 3]
        assert window.any(), f"the {name} axis is not drawn at pixel {(x, y)}"


def test_default_view_is_a_right_handed_textbook_view(render):
    """From the default camera (in the +x +y +z octant) x points right, y up, z left."""
    state = axes_only()
    V, P = matrices(state)
    origin, x_tip, y_tip, z_tip = cam.project_to_pixels(np.vstack([np.zeros(3), np.eye(3)]), V, P, *SIZE)
    assert x_tip[0] > origin[0] + 50  # x to the right
    assert y_tip[1] < origin[1] - 50  # y up (pixel rows grow downwards)
    assert z_tip[0] < origin[0] - 50  # z to the left, towards the viewer
    image = render(state, SIZE)
    assert colour_mask(image, "red")[:, SIZE[0] // 2 :].sum() > colour_mask(image, "red")[:, : SIZE[0] // 2].sum()


def test_msaa_smooths_edges(render):
    """Anti-aliasing: with MSAA the edges have in-between colours, without it they do not."""
    sharp, smooth = cubes_only(np.eye(3)), cubes_only(np.eye(3))
    sharp.display.msaa_samples = 0

    def edge_levels(image):
        red = image[..., 0].astype(int) - np.maximum(image[..., 1], image[..., 2])
        return np.count_nonzero((red > 5) & (red < 35))  # partly red pixels: blended edges

    assert edge_levels(render(smooth, SIZE)) > 3 * max(edge_levels(render(sharp, SIZE)), 1)
