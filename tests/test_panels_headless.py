"""The side panels drawn headless: the full window, as the viewer shows it.

Golden images (same policy as test_render_snapshots.py) plus checks that do
not trust them: the scene sits right of the panel column, where the camera
math puts it, and the panel grows with the UI scale.
"""

import numpy as np
import pytest
from imgui_bundle import imgui

from image_compare import check_against_baseline
from pixel_checks import centroid, colour_mask
from scene_states import PANEL_SIZE as SIZE
from scene_states import PANEL_STATES, panel_state
from viewer import camera as cam
from viewer import modes
from viewer.modes.parts import world_cube_centers
from viewer.ui.panels import PANEL_WIDTH


@pytest.fixture
def render_panels(headless):
    def _render(state, size=SIZE):
        image = headless.render(state, size, panels=True)
        assert headless.ctx.error == "GL_NO_ERROR"
        return image

    return _render


@pytest.mark.parametrize("name", sorted(PANEL_STATES))
def test_panel_snapshot_matches_baseline(name, render_panels, headless, request):
    actual = render_panels(PANEL_STATES[name]())
    check_against_baseline(name, actual, headless.ctx, request.config.getoption("--update-snapshots"))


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


@pytest.mark.parametrize("background", ["light", "dark"])
@pytest.mark.parametrize("column", ["open", "collapsed", "its edge hovered"])
def test_the_column_background_painted_by_the_host_is_imguis_own(background, column, headless, monkeypatch):
    """The host clears the column in imgui's window colour (a cheap clear on software GL) and the
    column's windows draw no background: the picture is the one imgui's own background gives (the
    border, and the resize edge's highlight under the pointer, included)."""
    from viewer.headless import PanelFrames
    from viewer.session import Session
    from viewer.ui import panels

    def picture():
        with PanelFrames(headless, Session(panel_state(background=background)), (640, 400)) as frames:
            frames.ui.layout.panels_collapsed = column == "collapsed"
            frames.draw(read=False)
            if column == "its edge hovered":
                imgui.get_io().add_mouse_pos_event(frames.ui.panel_width() - 1.0, 200.0)
                for _ in range(3):  # imgui lights the edge after the pointer has rested on it a moment
                    frames.draw(read=False, dt=0.2)
            return frames.draw()

    by_host = picture()
    monkeypatch.setattr(panels, "HOST_PAINTS_COLUMN", False)  # imgui's own background quad
    by_imgui = picture()
    assert by_host.shape == by_imgui.shape
    assert np.array_equal(by_host, by_imgui)


@pytest.mark.parametrize("mode", sorted(modes.REGISTRY))
def test_sections_below_the_fold_are_blanks_of_their_height_and_the_column_looks_the_same(mode, headless, monkeypatch):
    """A section out of view is not computed (its last height stands in): same pixels, scroll bar
    included, at the top of the column and scrolled half-way down, and every section computed
    again once it is scrolled into view."""
    from viewer.headless import PanelFrames
    from viewer.session import Session
    from viewer.ui import panels

    computed, at_the_top, half_way = [], [], []

    def pictures():
        state = panel_state()
        state.mode = mode
        with PanelFrames(headless, Session(state), (900, 400)) as frames:
            shots = []
            for _ in range(3):
                frames.draw(read=False)
            computed.clear()
            shots.append(frames.draw())
            at_the_top.append(list(computed))
            for _ in range(6):  # half-way down the column: the wheel over it
                imgui.get_io().add_mouse_pos_event(100.0, 200.0)
                imgui.get_io().add_mouse_wheel_event(0.0, -2.0)
                frames.draw(read=False)
            computed.clear()
            shots.append(frames.draw())
            half_way.append(list(computed))
            return shots

    monkeypatch.setattr(panels, "SECTION_REFRESH_FRAMES", 10**6)  # no measuring again in these few frames
    original = panels._section

    def counting(ui, title, panel):
        def counted(ui):
            computed.append(title)
            panel(ui)

        original(ui, title, counted)

    monkeypatch.setattr(panels, "_section", counting)
    culled = pictures()
    monkeypatch.setattr(panels, "_section", lambda ui, title, panel: panel(ui))
    full = pictures()
    for a, b in zip(culled, full):
        assert np.array_equal(a, b)
    state = panel_state()
    state.mode = mode
    titles = [title for title, _ in panels.sections(Session(state))]
    top, middle = at_the_top[0], half_way[0]
    assert top == titles[: len(top)] and 0 < len(top) < len(titles)  # the first few, then none
    assert middle and middle[0] != titles[0] and set(middle) - set(top)  # scrolled: those in view now


def test_a_section_out_of_view_that_grows_is_measured_again_soon(headless, monkeypatch):
    """A section's text may grow while it is out of view (a warning, a lesson's next step): it is
    drawn again within SECTION_REFRESH_FRAMES frames, and the column (scroll bar) is then the one
    drawn without blanks."""
    from viewer.headless import PanelFrames
    from viewer.session import Session
    from viewer.ui import panels

    grown = {"lines": 0}
    classroom = panels.classroom_panel

    def growing(ui):
        classroom(ui)
        for n in range(grown["lines"]):
            imgui.text(f"one more line {n}")

    monkeypatch.setattr(panels, "COMMON_SECTIONS", (("View", panels.view_panel), ("Classroom", growing)))

    def picture(culled):
        if not culled:
            monkeypatch.setattr(panels, "_section", lambda ui, title, panel: panel(ui))
        grown["lines"] = 0
        with PanelFrames(headless, Session(panel_state()), (900, 400)) as frames:
            for _ in range(4):
                frames.draw(read=False)
            grown["lines"] = 12  # far below the column's edge
            for _ in range(panels.SECTION_REFRESH_FRAMES + 1):
                frames.draw(read=False)
            line = imgui.get_font_size()  # the text size while imgui's context lives
            return frames.draw(), frames.ui.section_heights, line

    culled, heights, line = picture(True)
    drawn, _, _ = picture(False)
    classroom_height = [h for (_, title, *_), (h, *_) in heights.items() if title == "Classroom"]
    assert classroom_height and classroom_height[0] > 12 * line  # measured again with its new lines
    assert np.array_equal(culled, drawn)


def test_unchanged_panels_are_copied_from_the_kept_picture_with_the_same_pixels(headless, monkeypatch):
    """While imgui draws the same shapes, all in the column, the column is copied back (the scene may
    move: an orbit); a hover, a window over the scene or a new formula draws them again."""
    from viewer import orbit
    from viewer.headless import PanelFrames
    from viewer.session import Session
    from viewer.window_frame import PanelLayer

    def frames_of(session, steps):
        with PanelFrames(headless, session, (900, 500)) as frames:
            for _ in range(4):  # windows size themselves, the fonts are uploaded; kept from the second same
                frames.draw(read=False)
            shots = []
            for step in steps:
                step(frames)
                shots.append((frames.draw(), frames.frame.panels.last_path))
            return shots

    def hover(frames):
        imgui.get_io().add_mouse_pos_event(40.0, 40.0)  # over "<< collapse"

    def away(frames):
        imgui.get_io().add_mouse_pos_event(700.0, 300.0)  # over the scene: nothing in the column lit

    def help_window(frames):
        frames.ui.show_help = True  # a window over the scene

    steps = [
        lambda frames: None,
        lambda frames: orbit.orbit(frames.ui.state.camera, 40.0, 10.0),  # the scene moves, the panels do not
        hover,
        away,
        help_window,
        lambda frames: None,  # the same shapes again, but the help window lies over the scene
        lambda frames: None,
    ]
    kept = frames_of(Session(panel_state()), steps)
    assert [path for _, path in kept] == ["kept", "kept", "drawn", "drawn", "drawn", "drawn", "drawn"]
    monkeypatch.setattr(PanelLayer, "_shapes", staticmethod(lambda *args: None))  # never kept
    drawn = frames_of(Session(panel_state()), steps)
    assert all(path == "drawn" for _, path in drawn)
    for (a, _), (b, _) in zip(kept, drawn):
        assert np.array_equal(a, b)
    assert not np.array_equal(kept[0][0], kept[1][0])  # the orbit did move the scene


def test_scene_is_drawn_right_of_the_panel_where_the_math_puts_it(render_panels):
    state = panel_state(show_global_axes=False, show_local_axes=False, show_grid=False)
    state.orientation = np.eye(3)
    image = render_panels(state)
    _scene_centroids_match(image, state, int(PANEL_WIDTH))


def test_panel_column_has_text_and_a_plain_background(render_panels):
    image = render_panels(panel_state()).astype(int)
    panel = image[:, : int(PANEL_WIDTH) - 10]
    brightness = panel.mean(axis=-1)
    assert np.mean(brightness > 200) > 0.5  # mostly the light panel background
    assert np.count_nonzero(brightness < 90) > 2000  # and a lot of dark text


def test_ui_scale_makes_the_panel_wider_and_moves_the_scene(render_panels):
    state = panel_state(show_global_axes=False, show_local_axes=False, show_grid=False, ui_scale=1.5)
    state.orientation = np.eye(3)
    image = render_panels(state)
    # 1.5 times as wide, but never more than 45 % of the window (here 461 of 1024 pixels)
    _scene_centroids_match(image, state, int(round(min(PANEL_WIDTH * 1.5, 0.45 * SIZE[0]))))


def test_the_gimbal_panel_plots_the_euler_angles_of_a_running_motion(headless):
    """A sweep 2 s on: the plot has samples, and its lines are drawn in the angles' colours."""
    from scene_states import gimbal_state
    from viewer.modes import gimbal
    from viewer.session import Session

    session = Session(gimbal_state("ZYX", (30, 60, 20)))
    still = headless.render_session(session, (1024, 1400), panels=True)
    gimbal.start(session, "lost")
    for _ in range(120):
        session.advance(1 / 30)
    image = headless.render_session(session, (1024, 1400), panels=True)
    assert headless.ctx.error == "GL_NO_ERROR"
    assert len(session.history) == 120

    def line_pixels(picture, colour):
        panel = picture[:, : int(PANEL_WIDTH) - 10].astype(int)
        return np.count_nonzero(np.abs(panel - np.array(colour) * 255).max(axis=-1) < 40)

    for colour in gimbal_panel_colours():
        assert line_pixels(image, colour) > line_pixels(still, colour) + 100, f"no plotted line in {colour}"


def gimbal_panel_colours():
    from viewer.ui.gimbal_panel import plot_colours

    return plot_colours("ZYX")


def test_the_interpolation_panel_charts_every_shown_method(headless):
    """The charts against t: a line in each method's colour (the panel drawn tall enough to show them)."""
    from scene_states import interpolate_state
    from viewer.modes.interpolate import COLORS

    state = interpolate_state("near-gimbal-lock")
    image = headless.render(state, (1024, 1500), panels=True)
    panel = image[:, : int(PANEL_WIDTH) - 10].astype(int)
    for method, colour in COLORS.items():
        near = np.abs(panel - np.array(colour) * 255).max(axis=-1) < 30
        assert near.sum() > 150, f"no {method} line in the charts ({near.sum()} pixels)"
