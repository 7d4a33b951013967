"""Panels that edit the one orientation, each representation in sync (imgui).

They read and edit the orientation only through ``ui.sync``
(viewer.sync.OrientationSync), so every other panel follows at once; any
mode may show them among its sections.  Typed rows are committed as a row
(viewer.ui.rows); notes and errors have a place of their own that never
changes height (viewer.ui.style.message_area), so nothing moves under the mouse.
"""

import numpy as np
from imgui_bundle import imgui

from .. import representations as rep
from .. import rotations as rot
from ..messages import fixed, no_minus_zero
from . import style
from .formulas import formula, matrix_latex
from .rows import edit_row
from .style import GRAY, GREEN, ORANGE, RED, message_area, same_line_if_fits

# ZYX (yaw-pitch-roll) and ZXZ first, as the lecture introduces them.
ORDER_MENU = ("ZYX", "ZXZ") + tuple(o for o in rot.EULER_ORDERS if o not in ("ZYX", "ZXZ"))
ORDER_LABELS = {"ZYX": "ZYX (yaw-pitch-roll)", "ZXZ": "ZXZ (classic Euler)"}


def slider_range(value_deg, canonical=None):
    """The range an Euler slider spans.

    ``canonical`` (low, high): the angle's canonical range (the default readout), widened only if the
    value lies outside it.  Otherwise (unwrapped angles, which run on: an animation past 180 reads 181)
    the 360 degrees of the turn its value is in, [180, 540] rather than a handle pinned at 180.
    """
    if canonical is not None and canonical[0] - 1e-9 <= value_deg <= canonical[1] + 1e-9:
        return canonical
    low = 360.0 * round(value_deg / 360.0) - 180.0
    return low, low + 360.0


def euler_formula(factors):
    """The product the Euler panel shows, in LaTeX: R = R_z(30.0^\\circ)\\,R_y(...)..., left to right."""
    return "R = " + r"\,".join(rf"R_{{{name[1]}}}({name[3:-1]}^\circ)" for name, _ in factors)


def euler_panel(ui):
    sync, euler = ui.sync, ui.state.euler
    if style.begin_combo("order", ORDER_LABELS.get(euler.order, euler.order)):
        for order in ORDER_MENU:
            clicked, _ = imgui.selectable(ORDER_LABELS.get(order, order), order == euler.order)
            if clicked:
                sync.set_convention(order=order)
        imgui.end_combo()
    if style.radio_button("intrinsic (new axes)", euler.intrinsic):
        sync.set_convention(intrinsic=True)
    same_line_if_fits("extrinsic (fixed)")
    if style.radio_button("extrinsic (fixed)", not euler.intrinsic):
        sync.set_convention(intrinsic=False)

    angles = [no_minus_zero(a, 1) for a in sync.euler_deg]  # what the sliders show
    names = {"ZYX": ("yaw (z)", "pitch (y)", "roll (x)")}.get(
        euler.order, tuple(f"{'abc'[n]} ({axis.lower()})" for n, axis in enumerate(euler.order))
    )
    edited = [float(a) for a in sync.euler_deg]  # the unmoved sliders keep full precision
    changed = False
    ranges = rep.euler_ranges(euler.order) if not euler.unwrapped else (None, None, None)
    for n in range(3):
        low, high = slider_range(angles[n], ranges[n])
        moved, value = imgui.slider_float(names[n], angles[n], low, high, "%.1f deg")
        if moved:  # only the moved slider: the others keep full precision
            edited[n], changed = value, True
    imgui.text("type the angles (deg):")
    same_line_if_fits("unwrapped angles")  # on the text's line: the panels below keep their place
    clicked, unwrapped = imgui.checkbox("unwrapped angles", euler.unwrapped)
    if clicked:
        sync.set_convention(unwrapped=unwrapped)
    if imgui.is_item_hovered():
        imgui.set_tooltip("continuous angles, which may leave the canonical ranges: an animation past 180 reads 181")
    typed = edit_row(ui, "euler", [float(a) for a in sync.euler_deg], "%.2f")
    if typed is not None:
        edited, changed = typed, True
    if changed:
        sync.set_euler(edited)
    lock = (
        "GIMBAL LOCK: the first and third axes line up; one degree of freedom is lost"
        if sync.readout.gimbal_locked
        else ""
    )
    message_area("euler", [(RED, sync.errors["euler"]), (ORANGE, lock), (GRAY, sync.notes["euler"])])

    factors = sync.euler_factors()
    formula(euler_formula(factors))
    if imgui.tree_node("factors and their product"):
        for name, M in factors + [("R", ui.state.orientation)]:
            label = rf"R_{{{name[1]}}}({name[3:-1]}^\circ)" if name != "R" else "R"
            formula(f"{label} = {matrix_latex(M)}")
        imgui.tree_pop()


def axis_angle_panel(ui):
    sync = ui.sync
    axis, angle = sync.axis_angle
    imgui.text("axis (x, y, z), made unit when applied:")
    typed = edit_row(ui, "axis", [float(a) for a in axis], "%.3f")
    moved, new_angle = imgui.slider_float("angle", float(angle), 0.0, 360.0, "%.1f deg")
    if typed is not None or moved:
        sync.set_axis_angle(typed if typed is not None else axis, new_angle if moved else angle)
    message_area("axis_angle", [(RED, sync.errors["axis_angle"]), (ORANGE, sync.notes["axis_angle"])], lines=1)


def rotvec_panel(ui):
    sync = ui.sync
    v = [float(a) for a in sync.rotvec_deg]
    formula(r"v = \theta\,\hat{u}\quad (\text{deg})")
    typed = edit_row(ui, "rotvec", v, "%.2f")
    if typed is not None:
        sync.set_rotvec(typed)
    imgui.text_colored(GRAY, f"|v| = {np.linalg.norm(v):.2f} deg (angles in degrees)")
    message_area("rotvec", [(RED, sync.errors["rotvec"])], lines=1)


def quaternion_panel(ui):
    sync = ui.sync
    imgui.text("(w, x, y, z), made unit when applied:")
    typed = edit_row(ui, "quaternion", [float(a) for a in sync.quat], "%.3f")
    if typed is not None:
        sync.set_quaternion(typed)
    if style.button("show -q"):
        sync.negate_quaternion()
    imgui.same_line()
    imgui.text_colored(GRAY, "q and -q: one orientation")
    message_area("quaternion", [(RED, sync.errors["quaternion"]), (ORANGE, sync.notes["quaternion"])], lines=2)


def matrix_panel(ui):
    sync = ui.sync
    draft = np.array(sync.matrix_draft, dtype=float)
    edited = draft.copy()
    changed = False
    imgui.text("rows (applied when they make a rotation):")
    for i in range(3):
        typed = edit_row(ui, f"matrix row {i + 1}", [float(v) for v in draft[i]], "%.4f")
        if typed is not None:
            edited[i], changed = typed, True
    if changed:
        sync.edit_matrix(edited)
    orthogonality, det = rot.rotation_defects(sync.matrix_draft)
    colour = RED if sync.errors["matrix"] else GREEN
    imgui.text_colored(colour, f"max |R R^T - I| = {orthogonality:.2e}   det R = {fixed(det, 6)}")
    imgui.begin_disabled(not sync.matrix_problems)  # always there, so nothing below it moves
    if style.button("project to the nearest rotation"):
        sync.project_matrix()
    imgui.end_disabled()
    message_area("matrix", [(RED, sync.errors["matrix"]), (ORANGE, sync.notes["matrix"])], lines=2)


def compose_panel(ui):
    _, ui.step_deg = imgui.slider_float("step", ui.step_deg, 1.0, 90.0, "%.0f deg")
    for frame, rule in (("global", "R <- R_step R"), ("local", "R <- R R_step")):
        imgui.text(f"about the {frame} axes:  {rule}")
        for axis, name in enumerate("xyz"):
            if axis:
                imgui.same_line()
            if imgui.button(f"+{name}##{frame}"):
                ui.sync.step(axis, ui.step_deg, frame)
            imgui.same_line()
            if imgui.button(f"-{name}##{frame}"):
                ui.sync.step(axis, -ui.step_deg, frame)
