"""The back of the room: text follows the UI scale, no panel text is cut, the wheel scrolls the column.

Measured where the class would see it: label heights in headless pictures
(and in the scene descriptions the window draws from the same session), the
width of every widget's text against the panel column (tests/panel_fit.py),
and the column's scroll and a chart's limits after wheel turns fed to imgui.
"""

import textwrap

import numpy as np
import pytest
from PIL import Image

from lesson_files import shared_player
from panel_fit import watching_panels
from scene_states import interpolate_state
from subprocess_env import REPO_ROOT, run_viewer
from viewer import scene as sd
from viewer.headless import PanelFrames
from viewer.lesson_export import render_steps
from viewer.render.renderer import _CAPTION_MARGIN
from viewer.session import Session
from viewer.state import ViewerState
from viewer.ui.panels import HostActions

LESSONS = sorted((REPO_ROOT / "lessons").glob("[0-9][0-9]_*.py"))
WINDOW = (1280, 800)  # the window's default size

# One label on a dark, empty scene: its light box is the only bright thing above the caption.
LABEL_LESSON = textwrap.dedent('''
    from viewer.lesson import Lesson

    lesson = Lesson("Label sizes")

    @lesson.step
    def one_label(s):
        """A label alone"""
        s.show(background="dark", global_axes=False, local_axes=False, grid=False, cubes=False)
        s.label("HXH", (0.0, 0.0, 0.0), align="center")
''')


@pytest.fixture
def label_lesson(tmp_path):
    path = tmp_path / "label_lesson.py"
    path.write_text(LABEL_LESSON)
    return path


# --------------------------------------------------------------------------
# Labels and captions
# --------------------------------------------------------------------------


def _scene_at(path, index, ui_scale):
    player = shared_player(path)
    session = Session()
    session.state.display.ui_scale = ui_scale
    session.lesson = player
    player.begin(session, index, camera="step")
    assert player.error is None, player.error
    return session.scene()


def _text_sizes(scene):
    """Every text size of a scene description: its labels', its views' captions', its caption's."""
    sizes = [
        (type(item).__name__, item.text, item.size)
        for view in scene.views
        for item in view.items
        if isinstance(item, sd.Label)
    ]
    sizes += [("View", view.label, view.label_size) for view in scene.views if view.label]
    if scene.caption is not None:
        sizes.append(("Caption", scene.caption.title, scene.caption.size))
    return sizes


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.stem)
def test_every_text_of_every_lesson_step_is_twice_as_big_at_ui_scale_2(path):
    for index in range(len(shared_player(path).steps)):
        small, big = _text_sizes(_scene_at(path, index, 1.0)), _text_sizes(_scene_at(path, index, 2.0))
        assert [s[:2] for s in small] == [b[:2] for b in big]
        for (kind, text, one), (_, _, two) in zip(small, big):
            expected = min(2.0 * one, 0.25) if kind == "Caption" else 2.0 * one
            assert two == pytest.approx(expected), (path.stem, index, kind, text, one, two)


def test_every_label_of_the_explore_mode_is_twice_as_big_at_ui_scale_2():
    small, big = ViewerState(), ViewerState()
    big.display.ui_scale = 2.0
    one, two = (_text_sizes(Session(state).scene()) for state in (small, big))
    assert len(one) >= 6  # x, y, z, x', y', z', u, v, the angle
    assert [2.0 * s for _, _, s in one] == pytest.approx([s for _, _, s in two])


def _band(image):
    """The rows of the caption's light band across a dark scene: bright at both edges of the frame."""
    bright = image.min(axis=-1) > 150
    return bright[:, :4].all(axis=1) & bright[:, -4:].all(axis=1)


def _label_box(image):
    """(height, cap height) in pixels of the one label's light box, and of the dark letters in it."""
    bright = image.min(axis=-1) > 150
    band = _band(image)
    rows = np.flatnonzero(bright.any(axis=1) & ~band)
    rows = rows[rows < np.flatnonzero(band)[0]] if band.any() else rows
    assert len(rows), "no label box found"
    box = image[rows[0] : rows[-1] + 1]
    cols = np.flatnonzero((box.min(axis=-1) > 150).any(axis=0))
    inside = box[:, cols[0] : cols[-1] + 1]
    letters = np.flatnonzero((inside.max(axis=-1) < 90).any(axis=1))  # the black text on the light box
    return rows[-1] - rows[0] + 1, letters[-1] - letters[0] + 1


def test_a_lesson_label_is_twice_as_tall_at_ui_scale_2_headless(headless, label_lesson):
    heights = {}
    for scale in (1.0, 2.0):
        _, pictures = render_steps(headless, label_lesson, WINDOW, ui_scale=scale)
        heights[scale] = _label_box(pictures[0][1])
    (box1, cap1), (box2, cap2) = heights[1.0], heights[2.0]
    assert cap1 >= 11  # the 18-pixel label's capitals
    assert 1.8 <= box2 / box1 <= 2.2 and 1.8 <= cap2 / cap1 <= 2.2, heights


def test_lesson_snapshot_ui_scale_2_draws_labels_and_caption_twice_as_big(label_lesson, tmp_path):
    folders = {scale: tmp_path / f"scale-{scale}" for scale in ("1", "2")}
    for scale, folder in folders.items():
        result = run_viewer("lesson", label_lesson, "--snapshot", folder, "--size", "1280x800", "--ui-scale", scale)
        assert result.returncode == 0, result.stderr
    one, two = (np.asarray(Image.open(folder / "01-one-label.png").convert("RGB")) for folder in folders.values())
    assert not np.array_equal(one, two)
    (box1, cap1), (box2, cap2) = _label_box(one), _label_box(two)
    assert 1.8 <= box2 / box1 <= 2.2 and 1.8 <= cap2 / cap1 <= 2.2, (box1, box2, cap1, cap2)
    margins = 2 * _CAPTION_MARGIN  # the band's margins above and below its lines stay as they are
    assert 1.8 <= (_band(two).sum() - margins) / (_band(one).sum() - margins) <= 2.2  # its title and text


def test_lesson_snapshot_refuses_a_ui_scale_out_of_range(label_lesson, tmp_path):
    result = run_viewer("lesson", label_lesson, "--snapshot", tmp_path / "out", "--ui-scale", "9")
    assert result.returncode == 2 and "--ui-scale must be from 0.5 to 4.0" in result.stderr
    assert not (tmp_path / "out").exists()


# --------------------------------------------------------------------------
# Panel text that fits
# --------------------------------------------------------------------------

# The panel files of this part; gimbal_panel.py and interpolate_panel.py have their own test below.
SHARED_PANEL_FILES = (
    "panels.py",
    "style.py",
    "rows.py",
    "orientation_panels.py",
    "explore_panel.py",
    "conventions_panel.py",
    "lesson_panel.py",
)


def _window_actions():
    """A window's host actions: the panels then show its buttons (fullscreen, screenshot, save, load)."""
    nothing = lambda *args: None  # noqa: E731
    return HostActions(
        toggle_fullscreen=nothing,
        is_fullscreen=lambda: False,
        screenshot=lambda: "",
        save_state=nothing,
        load_state=nothing,
        quit=nothing,
        copy_text=nothing,
    )


def _sessions():
    from scene_states import gimbal_state

    yield "explore", Session(ViewerState())
    yield "gimbal", Session(gimbal_state("ZYX", (30, 89, 20)))
    yield "interpolate", Session(interpolate_state("near-gimbal-lock"))
    lesson = Session()
    lesson.lesson = shared_player(REPO_ROOT / "lessons" / "02_euler_angles.py")
    lesson.lesson.begin(lesson, 1, camera="step")
    yield "lesson", lesson


def _misfits(headless, session, ui_scale, width=WINDOW[0]):
    """Every panel call whose text did not fit, in a column drawn as in a ``width``-wide window.

    The frame is drawn very tall, so that every section shows at the column's width for that window.
    """
    session.state.display.ui_scale = ui_scale
    with PanelFrames(headless, session, (width, 4000), _window_actions()) as frames:
        frames.draw(read=False)  # windows that size themselves do so on their first frame
        with watching_panels() as misfits:
            frames.draw(read=False)
    return misfits


@pytest.fixture(scope="module")
def misfits_at_scale_2(headless):
    return {name: _misfits(headless, session, 2.0) for name, session in _sessions()}


@pytest.mark.parametrize("name", ["explore", "gimbal", "interpolate", "lesson"])
def test_no_text_of_the_shared_panels_is_cut_at_ui_scale_2_in_1280x800(misfits_at_scale_2, name):
    assert misfits_at_scale_2[name].by_file(*SHARED_PANEL_FILES) == []


@pytest.mark.parametrize("ui_scale", [1.0, 1.5])
def test_no_text_of_the_explore_and_lesson_panels_is_cut_at_other_scales(headless, ui_scale):
    for name, session in _sessions():
        if name in ("explore", "lesson"):
            assert _misfits(headless, session, ui_scale).found == [], (name, ui_scale)


def test_no_text_of_the_gimbal_and_interpolation_panels_is_cut_at_ui_scale_2(misfits_at_scale_2):
    assert misfits_at_scale_2["gimbal"].found + misfits_at_scale_2["interpolate"].found == []


def test_the_fit_check_finds_a_button_that_runs_past_the_edge(headless, monkeypatch):
    """The check can fail: a long button drawn with imgui directly (not style.button) is reported."""
    from imgui_bundle import imgui

    from viewer.ui import panels

    def long_button(ui):
        imgui.button("a button far too long to fit in the panel column at this text size")

    monkeypatch.setattr(panels, "COMMON_SECTIONS", panels.COMMON_SECTIONS + (("Long", long_button),))
    found = _misfits(headless, Session(ViewerState()), 2.0).found
    assert [(what, text) for _, _, what, text, _ in found] == [
        ("button past the column's edge", "a button far too long to fit in the panel column at this text size")
    ]


# --------------------------------------------------------------------------
# The wheel over a chart
# --------------------------------------------------------------------------


class ChartProbe:
    """A section with a chart (style.begin_chart), at the column's end; it records where the chart is."""

    def __init__(self, names=("one",)):
        self.names, self.rect, self.limits = names, None, None

    def __call__(self, ui):
        from imgui_bundle import implot

        from viewer.ui.style import begin_chart

        if begin_chart("##probe", 200.0, ui.state.display.ui_scale, legend=self.names):
            xs = np.linspace(0.0, 1.0, 50)
            for n, name in enumerate(self.names):
                implot.plot_line(name, xs, np.sin(xs * (n + 2)))
            pos, size = implot.get_plot_pos(), implot.get_plot_size()
            limits = implot.get_plot_limits()
            self.rect = (pos.x, pos.y, size.x, size.y)
            self.limits = (limits.x.min, limits.x.max, limits.y.min, limits.y.max)
            implot.end_plot()


def _column_scroll():
    from imgui_bundle import imgui

    return imgui.internal.find_window_by_name("Orientation").scroll.y


def _wheel(frames, x, y, turns, ctrl=False):
    from imgui_bundle import imgui

    io = imgui.get_io()  # one event a frame: imgui would hand a burst of them out over frames anyway
    io.add_mouse_pos_event(x, y)
    frames.draw(read=False)
    if ctrl:
        io.add_key_event(imgui.Key.mod_ctrl, True)
        frames.draw(read=False)
    io.add_mouse_wheel_event(0.0, turns)
    frames.draw(read=False)
    if ctrl:
        io.add_key_event(imgui.Key.mod_ctrl, False)
        frames.draw(read=False)


@pytest.mark.parametrize("ui_scale", [1.0, 2.0])
def test_the_wheel_over_a_chart_scrolls_the_column_and_ctrl_wheel_zooms_it(headless, monkeypatch, ui_scale):
    from viewer.ui import panels

    probe = ChartProbe()
    monkeypatch.setattr(panels, "COMMON_SECTIONS", panels.COMMON_SECTIONS + (("Chart", probe),))
    session = Session(ViewerState())
    session.state.display.ui_scale = ui_scale
    with PanelFrames(headless, session, WINDOW) as frames:
        frames.draw(read=False)
        for _ in range(30):  # down to the column's end, the wheel over the top of the column
            _wheel(frames, 100, 120, -5.0)
        bottom, limits = _column_scroll(), probe.limits
        assert bottom > 100 and probe.rect is not None
        x, y, w, h = probe.rect
        assert 0 <= y and y + h <= WINDOW[1], probe.rect  # the chart is on screen
        _wheel(frames, x + w / 2, y + h / 2, 1.0)
        assert _column_scroll() < bottom, "the wheel over the chart did not scroll the column"
        assert probe.limits == limits, "the wheel over the chart zoomed it"
        x, y, w, h = probe.rect
        scrolled = _column_scroll()
        _wheel(frames, x + w / 2, y + h / 2, 1.0, ctrl=True)
        assert _column_scroll() == scrolled, "Ctrl + wheel over the chart scrolled the column"
        zoomed = probe.limits
        assert zoomed[1] - zoomed[0] < 0.95 * (limits[1] - limits[0]), (limits, zoomed)


def test_the_wheel_over_the_interpolation_labs_chart_scrolls_the_column(headless, monkeypatch):
    """A chart drawn by a mode's own panel (implot directly) follows the same rule: the input map is global."""
    from imgui_bundle import implot

    rects = []
    end_plot = implot.end_plot

    def recording_end_plot():
        pos, size = implot.get_plot_pos(), implot.get_plot_size()
        rects.append((pos.x, pos.y, size.x, size.y))
        end_plot()

    monkeypatch.setattr(implot, "end_plot", recording_end_plot)
    session = Session(interpolate_state("near-gimbal-lock"))
    with PanelFrames(headless, session, WINDOW) as frames:
        frames.draw(read=False)
        for _ in range(40):
            _wheel(frames, 100, 120, -5.0)
        bottom = _column_scroll()
        on_screen = [r for r in rects[-4:] if r[1] > 0 and r[1] + r[3] < WINDOW[1]]
        assert on_screen, rects[-4:]
        x, y, w, h = on_screen[-1]
        _wheel(frames, x + w / 2, y + h / 2, 2.0)
        assert _column_scroll() < bottom


def test_a_charts_legend_shows_every_entry_at_ui_scale_2(headless, monkeypatch):
    """Five long names do not fit in one row at UI scale 2: they go one a line, each swatch drawn."""
    from imgui_bundle import implot

    from viewer.ui import panels

    names = ("slerp (the geodesic)", "Euler-angle lerp", "rotation-vector lerp", "normalised lerp", "matrix lerp")
    probe = ChartProbe(names)
    monkeypatch.setattr(panels, "sections", lambda session: (("Chart", probe),))
    session = Session(ViewerState())
    session.state.display.ui_scale = 2.0
    colours = []
    with PanelFrames(headless, session, (WINDOW[0], 3000)) as frames:
        frames.draw(read=False)
        image = frames.draw()
        for n in range(len(names)):
            c = implot.get_colormap_color(n)
            colours.append(np.array([c.x, c.y, c.z]) * 255)
    x, y, w, h = (int(v) for v in probe.rect)
    below = image[y + h : y + h + 400, x : x + w].astype(int)  # the legend, under the plot
    for name, colour in zip(names, colours):
        swatch = np.abs(below - colour).max(axis=-1) < 30
        assert swatch.sum() > 20, f"the legend entry {name!r} is not drawn"
