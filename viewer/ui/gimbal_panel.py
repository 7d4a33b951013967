"""The gimbal mode's panel: the Euler angles, the lock meter, the exercise and the angles over time."""

import numpy as np
from imgui_bundle import imgui, implot

from ..modes import gimbal, parts
from . import style
from .formulas import formula, matrix_latex
from .orientation_panels import euler_panel
from .style import GRAY, GREEN, ORANGE, RED, opaque, wrapped


def plot_colours(order):
    """Each angle's line in the colour of the axis it turns about (as its ring); a proper Euler
    order's third angle, about the first angle's axis again, in a lighter shade of it."""
    colours: list[tuple[float, ...]] = [parts.AXIS_COLORS[gimbal.AXIS_INDEX[letter]] for letter in order]
    if order[0] == order[2]:
        colours[2] = tuple(0.55 * c + 0.45 for c in colours[2])
    return colours


def _rig_reading(ui):
    """One line that says which ring turns about what, outer first."""
    euler = ui.state.euler
    names = gimbal.angle_names(euler.order)
    sequence = (0, 1, 2) if euler.intrinsic else (2, 1, 0)
    rings = ", ".join(
        f"{where} {names[n]} about {euler.order[n]}" for where, n in zip(("outer", "middle", "inner"), sequence)
    )
    reading = (
        "intrinsic: each ring turns about an axis carried by the rings outside it"
        if euler.intrinsic
        else "extrinsic (fixed axes): the outer ring turns about the axis applied last, "
        "so the rig is the reversed order's"
    )
    wrapped(GRAY, f"rings: {rings}. {reading}.")


def meter_panel(ui):
    euler = ui.state.euler
    angles = np.array(ui.sync.euler_deg, dtype=float)
    gauge = gimbal.meter(angles, euler.order, euler.intrinsic)
    names = gimbal.angle_names(euler.order)
    colour = RED if gauge.locked else ORANGE if gauge.warning else GREEN
    imgui.text("smallest singular value of J:")
    imgui.progress_bar(min(gauge.sigma_min, 1.0), imgui.ImVec2(-1, 0), f"{gauge.sigma_min:.3f}")
    imgui.text_colored(colour, f"{names[1]} is {gauge.distance_deg:.1f} deg from the lock")
    outer, inner = (names[0], names[2]) if euler.intrinsic else (names[2], names[0])
    if gauge.locked:
        wrapped(
            RED,
            f"GIMBAL LOCK: the {outer} ring (outer) and the {inner} ring (inner) turn about the "
            f"same axis. One degree of freedom is lost: no change of the three angles turns "
            f"about the magenta direction.",
        )
    elif gauge.warning:
        wrapped(
            ORANGE,
            f"Near gimbal lock: the outer and inner axes are {gauge.distance_deg:.1f} deg apart; "
            f"turning about the magenta direction needs ever faster angle changes.",
        )
    _rig_reading(ui)
    if imgui.tree_node("J, the Euler rate matrix"):
        formula(r"\omega = J\,\dot{\boldsymbol{\theta}}")
        wrapped(GRAY, "Its columns are the rings' axes in the world.")
        formula("J = " + matrix_latex(gauge.J))
        imgui.tree_pop()
    settings = ui.state.settings(gimbal.GimbalSettings)
    _, settings.show_rate_axes = style.checkbox("show the columns of J as arrows", settings.show_rate_axes)


def exercise_panel(ui):
    settings = ui.state.settings(gimbal.GimbalSettings)
    session = ui.session
    if style.button("lock it (L)"):
        gimbal.lock(session)
    imgui.same_line()
    if style.button("show all four cubes (V)"):
        gimbal.show_all_cubes(session)
    for motion, label in (
        ("sweep", "sweep past the lock (W)"),
        ("lost", "turn about the lost direction (T)"),
        ("build", "build up the three factors (B)"),
    ):
        playing = settings.motion == motion
        if style.button(("stop: " if playing else "") + label):
            gimbal.start(session, "none" if playing else motion)
    if settings.motion in ("sweep", "lost"):
        wrapped(
            GRAY,
            f"The body turns steadily about the gray turn axis, on a path that passes "
            f"{settings.pass_distance_deg:.0f} deg by the lock: watch the angles race there.",
        )
        moved, distance = imgui.slider_float("pass by the lock at", settings.pass_distance_deg, 0.0, 30.0, "%.1f deg")
        if moved:
            settings.pass_distance_deg = float(distance)
            gimbal.start(session, settings.motion)  # the same motion on the new path
    if settings.motion == "lost":
        moved, speed = imgui.slider_float("turn speed", settings.lost_speed_deg_per_s, -90.0, 90.0, "%.0f deg/s")
        if moved:
            settings.lost_speed_deg_per_s = float(speed)
    if settings.motion == "sweep":
        moved, amplitude = imgui.slider_float("sweep +-", settings.sweep_amplitude_deg, 1.0, 60.0, "%.0f deg")
        if moved:
            settings.sweep_amplitude_deg = float(amplitude)
    if settings.motion == "build":
        step = min(int(settings.motion_time // settings.build_step_s), 2)
        names = gimbal.angle_names(ui.state.euler.order)
        wrapped(GRAY, f"factor {step + 1} of 3: turning {names[step if ui.state.euler.intrinsic else 2 - step]}")


def plot_series(times, angles):
    """(times, angles) ready to plot: a NaN between two samples where an angle wraps (jumps by more than
    180 deg, e.g. 179 -> -179), so the line breaks there instead of crossing the chart; and the y range:
    the canonical +-180 when the angles fit it, else the data's own range (unwrapped angles)."""
    times, angles = np.asarray(times, dtype=float), np.asarray(angles, dtype=float)
    jumps = np.nonzero(np.any(np.abs(np.diff(angles, axis=0)) > 180.0, axis=1))[0] + 1
    times = np.insert(times, jumps, np.nan)
    angles = np.insert(angles, jumps, np.nan, axis=0)
    low, high = float(np.nanmin(angles)), float(np.nanmax(angles))
    if low >= -180.0 - 1e-9 and high <= 180.0 + 1e-9:
        return times, angles, (-190.0, 190.0)
    pad = max(10.0, 0.05 * (high - low))
    return times, angles, (low - pad, high + pad)


def plot_panel(ui):
    history = ui.session.history
    names = gimbal.angle_names(ui.state.euler.order)
    if not history:
        wrapped(
            GRAY,
            "Start a motion (W, T or B): the three Euler angles are plotted against time here. "
            "Where the turn passes the lock the outer two angles race.",
        )
    if style.begin_chart("##euler angles", 220.0, ui.state.display.ui_scale, legend=names):
        implot.setup_axes("t (s)", "deg")
        if history:
            times, angles, (low, high) = plot_series([t for t, _ in history], [a for _, a in history])
            implot.setup_axis_limits(implot.ImAxis_.y1, low, high, implot.Cond_.always)
            implot.setup_axis_limits(
                implot.ImAxis_.x1,
                float(np.nanmin(times)),
                float(max(np.nanmax(times), np.nanmin(times) + 1.0)),
                implot.Cond_.always,
            )
            for n, colour in enumerate(plot_colours(ui.state.euler.order)):
                spec = implot.Spec(
                    line_color=opaque(colour),
                    line_weight=2.0 * ui.state.display.ui_scale,
                    flags=implot.LineFlags_.skip_nan,
                )
                implot.plot_line(names[n], times, np.ascontiguousarray(angles[:, n]), spec=spec)
        else:
            implot.setup_axis_limits(implot.ImAxis_.y1, -190.0, 190.0, implot.Cond_.always)
        implot.end_plot()


SECTIONS = (
    ("Euler angles", euler_panel),
    ("Gimbal lock meter", meter_panel),
    ("The lecture's exercise", exercise_panel),
    ("Euler angles against time", plot_panel),
)
