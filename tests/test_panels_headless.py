"""The side panels drawn headless: the full window, as the viewer shows it.

Golden images (same policy as test_render_snapshots.py) plus checks that do
not trust them: the scene sits right of the panel column, where the camera
math puts it, and the panel grows with the UI scale.
"""

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from image_compare import compare
from test_render_semantics import centroid, colour_mask
from viewer import camera as cam
from viewer import rotations as rot
from viewer.render.scene import world_cube_centers
from viewer.state import ViewerState
from viewer.ui.panels import PANEL_WIDTH

SNAPSHOTS = Path(__file__).parent / "snapshots"
OUTPUT = Path(__file__).parent.parent / "test-output" / "snapshots"
SIZE = (1024, 640)


def panel_state(**display):
    state = ViewerState()
    for name, value in display.items():
        setattr(state.display, name, value)
    return state


PANEL_STATES = {
    "panels_lecture": lambda: panel_state(),
    "panels_gimbal_locked_dark": lambda: _gimbal_locked(panel_state(background="dark")),
}


def _gimbal_locked(state):
    """ZYX (40, 90, 25): the panel must show these angles, not (15, 90, 0) of the same matrix."""
    state.orientation = rot.euler_to_matrix(np.radians([40, 90, 25]), "ZYX")
    state.euler.angles_deg = (40.0, 90.0, 25.0)
    return state


@pytest.fixture
def render_panels(headless):
    def _render(state, size=SIZE):
        image = headless.render(state, size, panels=True)
        assert headless.ctx.error == "GL_NO_ERROR"
        return image
    return _render


@pytest.mark.parametrize("name", sorted(PANEL_STATES))
def test_panel_snapshot_matches_baseline(name, render_panels, request):
    actual = render_panels(PANEL_STATES[name]())
    path = SNAPSHOTS / f"{name}.png"
    if request.config.getoption("--update-snapshots"):
        Image.fromarray(actual).save(path)
        return
    assert path.exists(), f"no baseline {path}; run the tests once with --update-snapshots"
    expected = np.asarray(Image.open(path).convert("RGB"))
    ok, report, diff = compare(actual, expected)
    if not ok:
        OUTPUT.mkdir(parents=True, exist_ok=True)
        for label, image in (("actual", actual), ("expected", expected), ("diff", diff)):
            if image is not None:
                Image.fromarray(image).save(OUTPUT / f"{name}-{label}.png")
        pytest.fail(f"{name}: {report}; images in {OUTPUT}")


def _scene_centroids_match(image, state, panel_px):
    width, height = SIZE
    V, P = cam.view_projection(state.camera, (width - panel_px) / height)
    for name, centre in world_cube_centers(state.orientation).items():
        if name == "gray":
            continue
        x, y = cam.project_to_pixels(centre, V, P, width - panel_px, height)
        expected = np.array([x + panel_px, y])
        mask = colour_mask(image, name)
        mask[:, :panel_px] = False  # the panel has blue widgets of its own
        found = centroid(mask)
        assert found is not None and np.linalg.norm(found - expected) < 4.0, (name, found, expected)


def test_scene_is_drawn_right_of_the_panel_where_the_math_puts_it(render_panels):
    state = panel_state(show_global_axes=False, show_local_axes=False, show_grid=False)
    state.orientation = np.eye(3)
    image = render_panels(state)
    _scene_centroids_match(image, state, int(PANEL_WIDTH))


def test_panel_column_has_text_and_a_plain_background(render_panels):
    image = render_panels(panel_state()).astype(int)
    panel = image[:, : int(PANEL_WIDTH) - 10]
    brightness = panel.mean(axis=-1)
    assert np.mean(brightness > 200) > 0.5          # mostly the light panel background
    assert np.count_nonzero(brightness < 90) > 2000  # and a lot of dark text


def test_ui_scale_makes_the_panel_wider_and_moves_the_scene(render_panels):
    state = panel_state(show_global_axes=False, show_local_axes=False, show_grid=False, ui_scale=1.5)
    state.orientation = np.eye(3)
    image = render_panels(state)
    _scene_centroids_match(image, state, int(round(PANEL_WIDTH * 1.5)))
