"""The interpolation lab's panel: the two ends, t and the methods, and the charts against t."""

import numpy as np
from imgui_bundle import imgui, implot

from .. import interpolation as interp
from .. import rotations as rot
from ..modes import interpolate
from ..state import EulerSettings
from ..sync import OrientationSync
from .orientation_panels import axis_angle_panel, euler_panel, quaternion_panel
from .style import GRAY, opaque, wrapped


class _End:
    """One end of the interpolation, as the orientation panels see a state: ``orientation`` and ``euler``."""

    def __init__(self, settings, field, euler):
        self.settings, self.field = settings, field
        self.euler = EulerSettings(order=euler.order, intrinsic=euler.intrinsic)

    @property
    def orientation(self):
        return rot.quat_to_matrix(getattr(self.settings, self.field))

    @orientation.setter
    def orientation(self, R):
        setattr(self.settings, self.field, tuple(float(v) for v in rot.matrix_to_quat(R)))

    @property
    def quaternion_wxyz(self):
        return tuple(getattr(self.settings, self.field))

    @quaternion_wxyz.setter
    def quaternion_wxyz(self, q):
        """The sign the panel shows (a typed quaternion, -q pressed) is the one the end keeps."""
        setattr(self.settings, self.field, tuple(float(v) for v in q))

    def given_quaternion(self):
        """The end as it is kept, a quaternion: its sign is the one the panel shows (q0 . q1 < 0 shows)."""
        return rot.quat_normalize(np.asarray(getattr(self.settings, self.field), dtype=float))


class _EndUI:
    """The panels' context with ``state`` and ``sync`` swapped for one end's."""

    def __init__(self, ui, end, sync):
        self._ui, self.state, self.sync = ui, end, sync

    def __getattr__(self, name):
        return getattr(self._ui, name)


def _ends(ui):
    """The two ends' sync models, kept in the session while the settings object lives."""
    settings = ui.state.settings(interpolate.InterpolateSettings)
    ends = ui.session.mode_data.get(__name__)
    if ends is None or ends["settings"] is not settings:
        ends = {"settings": settings, "editing": "start"}
        for field, name in (("start_wxyz", "start"), ("end_wxyz", "end")):
            end = _End(settings, field, ui.state.euler)
            ends[name] = (end, OrientationSync(end))
        ui.session.mode_data[__name__] = ends
    return ends


def _reload(ends):
    for name in ("start", "end"):
        ends[name][1].reload()


def follow_convention(ui, ends, edited=None):
    """One Euler convention for the lab: the state's (it also drives euler_lerp).

    A convention chosen in an end's Euler panel (``edited``) becomes the
    state's; then both ends re-express their orientation in it, through
    their sync models, so the angles shown never change meaning.
    """
    euler = ui.state.euler
    if edited is not None and (edited.euler.order, edited.euler.intrinsic) != (euler.order, euler.intrinsic):
        ui.sync.set_convention(order=edited.euler.order, intrinsic=edited.euler.intrinsic)
    for name in ("start", "end"):
        end, sync = ends[name]
        if (end.euler.order, end.euler.intrinsic) != (euler.order, euler.intrinsic):
            sync.set_convention(order=euler.order, intrinsic=euler.intrinsic)


def ends_panel(ui):
    settings = ui.state.settings(interpolate.InterpolateSettings)
    ends = _ends(ui)
    current = interpolate.current_preset(settings)
    imgui.text("preset: a lecture case")
    imgui.set_next_item_width(-1.0)  # the whole column: the chosen name is never clipped
    if imgui.begin_combo("##preset", current or "(your own ends)"):
        for name, preset in interpolate.PRESETS.items():
            if imgui.selectable(name, name == current)[0]:
                interpolate.apply_preset(settings, name)
                _reload(ends)
            if imgui.is_item_hovered():
                imgui.set_tooltip(preset.note)
        imgui.end_combo()
    if current:
        wrapped(GRAY, interpolate.PRESETS[current].note)  # its measured numbers
    imgui.text("edit the")
    for name in ("start", "end"):
        imgui.same_line()
        if imgui.radio_button(name, ends["editing"] == name):
            ends["editing"] = name
    end, sync = ends[ends["editing"]]
    if imgui.button("set from current"):
        sync.set_matrix(ui.state.orientation)
    if imgui.is_item_hovered():
        imgui.set_tooltip(f"the orientation of the other modes becomes the {ends['editing']}")
    follow_convention(ui, ends)
    proxy = _EndUI(ui, end, sync)
    for title, panel in (
        ("Euler angles", euler_panel),
        ("axis-angle", axis_angle_panel),
        ("quaternion", quaternion_panel),
    ):
        imgui.push_id(title)
        imgui.text_colored(GRAY, f"{ends['editing']}: {title}")
        panel(proxy)
        imgui.pop_id()
    follow_convention(ui, ends, edited=end)


def t_panel(ui):
    settings = ui.state.settings(interpolate.InterpolateSettings)
    moved, t = imgui.slider_float("t", settings.t, 0.0, 1.0, "%.3f")
    if moved:  # the window clamps: the slider cannot leave [0, 1]
        settings.t = float(min(max(t, 0.0), 1.0))
    clicked, playing = imgui.checkbox("play (space)", settings.playing)
    if clicked:
        if playing:
            interpolate.play(settings)
        else:
            settings.playing = False
    imgui.same_line()
    _, settings.loop = imgui.checkbox("loop", settings.loop)
    moved, speed = imgui.slider_float("speed", settings.speed_per_s, 0.05, 2.0, "%.2f t/s")
    if moved:
        settings.speed_per_s = float(speed)
    _, settings.shortest = imgui.checkbox("shortest path", settings.shortest)
    wrapped(GRAY, "the quaternion methods flip q1 when q0 . q1 < 0")
    for k, method in enumerate(interp.METHODS):
        if k % 2:
            imgui.same_line(ui.panel_width() * 0.5)
        colour = imgui.ImVec4(*interpolate.COLORS[method], 1.0)
        imgui.push_style_color(imgui.Col_.check_mark, colour)
        _, shown = imgui.checkbox(method, getattr(settings, method))
        imgui.pop_style_color()
        setattr(settings, method, shown)
    choices = ("",) + interp.METHODS
    imgui.set_next_item_width(-1.0)
    if imgui.begin_combo("##focus", f"big view: {settings.focus}" if settings.focus else "big view: none"):
        for choice in choices:
            if imgui.selectable(choice or "none (all views the same size)", choice == settings.focus)[0]:
                settings.focus = choice
        imgui.end_combo()


def legend(entries):
    """A legend of (label, colour) entries: a colour square and the label each, wrapped to the column.

    Drawn with imgui rather than implot's own legend, which keeps to one row
    and cuts the last entries off when the text is large (UI scale 2).
    """
    size = imgui.get_text_line_height()
    inner, spacing = imgui.get_style().item_inner_spacing.x, imgui.get_style().item_spacing.x
    available = imgui.get_content_region_avail().x
    used = 0.0
    for k, (label, colour) in enumerate(entries):
        width = size + inner + imgui.calc_text_size(label).x
        if k and used + spacing + width <= available:
            imgui.same_line()
            used += spacing + width
        else:
            used = width
        corner = imgui.get_cursor_screen_pos()
        imgui.get_window_draw_list().add_rect_filled(
            corner, imgui.ImVec2(corner.x + size, corner.y + size), imgui.get_color_u32(opaque(colour))
        )
        imgui.dummy(imgui.ImVec2(size, size))
        imgui.same_line(0.0, inner)
        imgui.text(label)


def _plot(title, ylabel, series, ui, y_limits=None):
    """One implot chart against t of ``series``: [(label, colour, xs, ys)]; a marker at the current t.

    The chart has no legend of its own: :func:`legend` draws it, wrapped, above the chart.
    """
    height = 210.0 * ui.state.display.ui_scale
    if implot.begin_plot(title, imgui.ImVec2(-1, height), implot.Flags_.no_legend):
        implot.setup_axes("t", ylabel)
        implot.setup_axis_limits(implot.ImAxis_.x1, 0.0, 1.0, implot.Cond_.always)
        if y_limits:
            low, high = y_limits
            implot.setup_axis_limits(implot.ImAxis_.y1, low, high, implot.Cond_.always)
        for label, colour, xs, ys in series:
            spec = implot.Spec(line_color=opaque(colour), line_weight=2.0 * ui.state.display.ui_scale)
            implot.plot_line(
                label, np.ascontiguousarray(xs, dtype=float), np.ascontiguousarray(ys, dtype=float), spec=spec
            )
        t = ui.state.settings(interpolate.InterpolateSettings).t
        implot.plot_inf_lines("##t", np.array([t], dtype=float))
        implot.end_plot()


def charts_panel(ui):
    settings = ui.state.settings(interpolate.InterpolateSettings)
    data = interpolate.session_curves(ui.state)
    shown = settings.methods()
    wrapped(GRAY, "Angular speed: slerp's line is flat. Geodesic angle to the end (of the nearest rotation).")
    legend([(m, interpolate.COLORS[m]) for m in shown])
    _plot(
        "angular speed##speed",
        "deg / t",
        [(m, interpolate.COLORS[m], data[m]["speed"][0], np.degrees(data[m]["speed"][1])) for m in shown],
        ui,
    )
    _plot(
        "to the end##to_end",
        "deg",
        [(m, interpolate.COLORS[m], data[m]["t"], np.degrees(data[m]["to_end"])) for m in shown],
        ui,
    )
    series = []
    if "quat_lerp" in shown:
        series.append(
            ("|q| (quat_lerp)", interpolate.COLORS["quat_lerp"], data["quat_lerp"]["t"], data["quat_lerp"]["q_norm"])
        )
    if "matrix_lerp" in shown:
        m = data["matrix_lerp"]
        series += [
            ("det M (matrix_lerp)", interpolate.COLORS["matrix_lerp"], m["t"], m["det"]),
            ("max|MM^T - I|", (0.5, 0.5, 0.5), m["t"], m["orthogonality"]),
        ]
    if series:
        legend([(label, colour) for label, colour, _, _ in series])
        _plot("leaving the rotations##defects", "", series, ui, y_limits=(-0.05, 1.25))
    wrapped(
        GRAY,
        "Measured over t from 0 to 1: the path's length over the direct turn (1.00: no detour), "
        "and the fastest speed over the slowest (1.00: even).",
    )
    for m in shown:
        imgui.text_colored(
            imgui.ImVec4(*interpolate.COLORS[m], 1.0),
            f"{m}: path {data[m]['path_ratio']:.2f}x, speed {data[m]['speed_ratio']:.2f}x",
        )


SECTIONS = (
    ("Start and end", ends_panel),
    ("t and the methods", t_panel),
    ("Charts against t", charts_panel),
)
