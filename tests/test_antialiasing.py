"""The window's anti-aliasing policy (viewer.antialiasing, viewer.window_frame.WindowFrame), headless.

The window's frame composer runs here on the session's EGL context with a
clock of our own, so that "moving", "settled" and "kept" frames come when
the test says.  Its pixels are compared with the renderer's own pictures of
the same scene: a moving frame is the scene without MSAA, a settled one the
scene with MSAA, and a kept one the settled one again.
"""

import numpy as np
import pytest

from viewer import rotations as rot
from viewer.antialiasing import ANTIALIASING_CHOICES, effective_policy, is_software_renderer
from viewer.modes.explore import ExploreSettings
from viewer.render import OffscreenTarget
from viewer.render.compositor import SETTLE_SECONDS
from viewer.session import Session
from viewer.settings import SettingsError
from viewer.state import ViewerState
from viewer.state_file import state_from_dict, state_to_dict
from viewer.ui.panels import UIContext
from viewer.window_frame import PANEL_GAP_COLOR, WindowFrame

SIZE = (320, 200)


@pytest.mark.parametrize(
    "name, software",
    [
        ("llvmpipe (LLVM 15.0.6, 256 bits)", True),
        ("softpipe", True),
        ("Mesa X11 swrast", True),
        ("Google SwiftShader", True),
        ("Microsoft Basic Render Driver", True),
        ("GDI Generic", True),
        ("Apple Software Renderer", True),
        ("NVIDIA GeForce RTX 3060/PCIe/SSE2", False),
        ("Mesa Intel(R) UHD Graphics 620 (KBL GT2)", False),
        ("AMD Radeon Pro 5500M OpenGL Engine", False),
        ("Apple M1", False),
        ("", False),
    ],
)
def test_software_renderers_are_told_from_gpus_by_their_gl_renderer_string(name, software):
    assert is_software_renderer(name) is software


def test_auto_means_when_still_on_software_and_every_frame_on_a_gpu():
    assert effective_policy("auto", software=True) == "when still"
    assert effective_policy("auto", software=False) == "every frame"
    for setting in ("every frame", "when still"):
        assert effective_policy(setting, True) == effective_policy(setting, False) == setting
    with pytest.raises(ValueError, match="antialiasing must be one of auto, every frame, when still"):
        effective_policy("sometimes", True)


def test_the_setting_is_saved_and_loaded_and_a_bad_one_is_refused_by_name():
    state = ViewerState()
    assert state.display.antialiasing == "auto"
    state.display.antialiasing = "when still"
    assert state_from_dict(state_to_dict(state)).display.antialiasing == "when still"
    data = state_to_dict(state)
    data["display"]["antialiasing"] = "always"
    with pytest.raises(SettingsError, match="display.antialiasing"):
        state_from_dict(data)
    assert set(ANTIALIASING_CHOICES) == {"auto", "every frame", "when still"}


class _NoPanels:
    """Stands in for the imgui renderer: the tests look at the scene, not at the panels."""

    def render(self, draw_data):
        pass


class Clock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


@pytest.fixture
def composer(headless):
    """(frame composer, its clock, the window-sized target it draws into, a UI context with a session)."""
    clock = Clock()
    frame = WindowFrame(headless.ctx, headless.renderer, clock=clock)
    window = OffscreenTarget(headless.ctx, SIZE, samples=0)
    state = ViewerState()
    state.display.antialiasing = "when still"
    ui = UIContext(session=Session(state))
    yield frame, clock, window, ui
    frame.release()
    window.release()
    assert headless.ctx.error == "GL_NO_ERROR"


def _draw(composer):
    frame, _, window, ui = composer
    viewport = frame.draw(ui, ui.session.scene(), window.framebuffer, SIZE, SIZE, None, _NoPanels())
    return frame.last_path, viewport, window.read_rgb()


def _scene_pixels(image, viewport):
    x, y, w, h = viewport
    return image[SIZE[1] - y - h : SIZE[1] - y, x : x + w]


def _turn(ui, degrees):
    ui.sync.set_euler(np.array(ui.sync.euler_deg) + [degrees, 0.0, 0.0])


def test_when_still_moving_frames_skip_msaa_and_the_settled_one_has_it_then_is_kept(composer, draw):
    frame, clock, _, ui = composer
    path, viewport, moving = _draw(composer)
    assert path == "direct"
    scene = ui.session.scene()
    x, y, w, h = viewport
    assert x > 0 and (w, h) == (SIZE[0] - x, SIZE[1])
    # lit per vertex (the cheap lighting of a moving frame under "when still")
    np.testing.assert_array_equal(_scene_pixels(moving, viewport), draw(scene, (w, h), 0, "per vertex"))
    assert (moving[:, : x - 1] == np.round(np.array(PANEL_GAP_COLOR[:3]) * 255)).all()  # the strip under the panels

    clock.now += SETTLE_SECONDS / 2  # not long enough still: drawn without MSAA again
    assert frame.settle_in(ui.state.display) == pytest.approx(SETTLE_SECONDS / 2)
    assert _draw(composer)[0] == "direct"
    clock.now += SETTLE_SECONDS
    assert frame.settle_in(ui.state.display) == 0.0
    path, _, settled = _draw(composer)
    assert path == "msaa" and frame.settle_in(ui.state.display) is None
    smooth = draw(scene, (w, h), samples=4)
    np.testing.assert_array_equal(_scene_pixels(settled, viewport), smooth)
    assert np.count_nonzero(smooth != draw(scene, (w, h), samples=0)) > 100  # MSAA did change the edges

    for _ in range(3):  # nothing changes: the settled picture is copied again, not drawn
        clock.now += 1.0
        path, _, kept = _draw(composer)
        assert path == "kept"
        np.testing.assert_array_equal(kept, settled)

    _turn(ui, 10.0)  # the state changes: a new scene description, drawn without MSAA at once
    assert ui.session.scene() is not scene
    path, _, turned = _draw(composer)
    assert path == "direct" and not np.array_equal(turned, settled)


def test_the_same_state_gives_the_same_scene_description_and_any_change_a_new_one(composer):
    _, _, _, ui = composer
    session = ui.session
    first = session.scene()
    assert session.scene() is first
    session.advance(0.5)  # time passes, the state does not move (nothing plays): the same picture
    assert session.scene() is first
    for change in (
        lambda s: setattr(s.camera, "azimuth_deg", s.camera.azimuth_deg + 1e-9),
        lambda s: setattr(s.display, "background", "dark"),
        lambda s: setattr(s.display, "ui_scale", 1.5),
        lambda s: s.settings(ExploreSettings).__setattr__("show_rotation_axis", False),
        lambda s: setattr(s, "orientation", rot.euler_to_matrix([0.1, 0.2, 0.3], "ZYX")),
    ):
        before = session.scene()
        change(session.state)
        assert session.scene() is not before
        assert session.scene() is session.scene()


def test_every_frame_draws_each_change_with_msaa_and_keeps_a_still_one(composer, draw):
    frame, clock, _, ui = composer
    ui.state.display.antialiasing = "every frame"
    path, viewport, image = _draw(composer)
    assert path == "msaa"
    np.testing.assert_array_equal(_scene_pixels(image, viewport), draw(ui.session.scene(), viewport[2:], samples=4))
    assert _draw(composer)[0] == "kept"
    _turn(ui, 5.0)
    assert _draw(composer)[0] == "msaa"
    assert frame.settle_in(ui.state.display) is None


def test_without_samples_a_moving_frame_is_direct_and_a_still_one_is_drawn_once_then_kept(composer, draw):
    _, _, _, ui = composer
    ui.state.display.msaa_samples = 0
    path, viewport, moving = _draw(composer)
    assert path == "direct"
    path, _, still = _draw(composer)
    assert path == "plain"
    scene, (x, _, w, h) = ui.session.scene(), viewport
    # The moving frame is lit per vertex, the still one per pixel, as every headless picture.
    np.testing.assert_array_equal(_scene_pixels(moving, viewport), draw(scene, (w, h), 0, "per vertex"))
    np.testing.assert_array_equal(_scene_pixels(still, viewport), draw(scene, (w, h), 0))
    np.testing.assert_array_equal(still[:, :x], moving[:, :x])
    # The same picture but for shading within the faces: the same pixels covered, colours close.
    difference = np.abs(still.astype(int) - moving.astype(int)).max(axis=2)
    assert (difference > 0).any()  # lit another way
    assert np.count_nonzero(difference > 8) < 0.01 * difference.size and np.percentile(difference, 99) <= 2
    assert _draw(composer)[0] == "kept"


def test_headless_pictures_always_have_their_full_msaa(headless, draw):
    frame = WindowFrame(headless.ctx, headless.renderer, interactive=False)
    window = OffscreenTarget(headless.ctx, SIZE, samples=0)
    try:
        state = ViewerState()
        state.display.antialiasing = "when still"
        ui = UIContext(session=Session(state))
        assert frame.policy(state.display) == "every frame"
        viewport = frame.draw(ui, ui.session.scene(), window.framebuffer, SIZE, SIZE, None, _NoPanels())
        assert frame.last_path == "msaa"
        np.testing.assert_array_equal(
            _scene_pixels(window.read_rgb(), viewport), draw(ui.session.scene(), viewport[2:], samples=4)
        )
    finally:
        frame.release()
        window.release()


def test_a_screenshot_frame_is_anti_aliased_even_while_the_picture_moves(composer, draw):
    frame, _, window, ui = composer
    assert _draw(composer)[0] == "direct"
    _turn(ui, 3.0)
    viewport = frame.draw(ui, ui.session.scene(), window.framebuffer, SIZE, SIZE, None, _NoPanels(), picture_taken=True)
    assert frame.last_path == "msaa"
    np.testing.assert_array_equal(
        _scene_pixels(window.read_rgb(), viewport), draw(ui.session.scene(), viewport[2:], samples=4)
    )


def test_a_screenshot_without_samples_while_the_picture_moves_is_lit_per_pixel(composer, draw):
    """--samples 0: no MSAA to add, but a screenshot is still the still picture's lighting, not the
    moving frames' cheaper one."""
    frame, _, window, ui = composer
    ui.state.display.msaa_samples = 0
    assert _draw(composer)[0] == "direct"
    _turn(ui, 3.0)
    viewport = frame.draw(ui, ui.session.scene(), window.framebuffer, SIZE, SIZE, None, _NoPanels(), picture_taken=True)
    assert frame.last_path == "plain"
    np.testing.assert_array_equal(_scene_pixels(window.read_rgb(), viewport), draw(ui.session.scene(), viewport[2:], 0))
