"""Panels that edit the one orientation, each representation in sync (imgui).

They read and edit the orientation only through ``ui.sync``
(viewer.sync.OrientationSync), so every other panel follows at once; any
mode may show them among its sections.
"""

import numpy as np
from imgui_bundle import imgui

from .. import rotations as rot
from .style import GRAY, GREEN, RED, show_error, show_note

# ZYX (yaw-pitch-roll) and ZXZ first, as the lecture introduces them.
ORDER_MENU = ("ZYX", "ZXZ") + tuple(o for o in rot.EULER_ORDERS if o not in ("ZYX", "ZXZ"))
ORDER_LABELS = {"ZYX": "ZYX (yaw-pitch-roll)", "ZXZ": "ZXZ (classic Euler)"}


def euler_panel(ui):
    sync, euler = ui.sync, ui.state.euler
    if imgui.begin_combo("order", ORDER_LABELS.get(euler.order, euler.order)):
        for order in ORDER_MENU:
            clicked, _ = imgui.selectable(ORDER_LABELS.get(order, order), order == euler.order)
            if clicked:
                sync.set_convention(order=order)
        imgui.end_combo()
    if imgui.radio_button("intrinsic (new axes)", euler.intrinsic):
        sync.set_convention(intrinsic=True)
    imgui.same_line()
    if imgui.radio_button("extrinsic (fixed)", not euler.intrinsic):
        sync.set_convention(intrinsic=False)

    angles = [float(a) for a in sync.euler_deg]
    names = {"ZYX": ("yaw (z)", "pitch (y)", "roll (x)")}.get(
        euler.order, tuple(f"{'abc'[n]} ({axis.lower()})" for n, axis in enumerate(euler.order)))
    edited = list(angles)
    changed = False
    for n in range(3):
        moved, value = imgui.slider_float(names[n], angles[n], -180.0, 180.0, "%.1f deg")
        if moved:  # only the moved slider: the others keep full precision
            edited[n], changed = value, True
    typed, values = imgui.input_float3("type (deg)", angles, "%.2f",
                                       imgui.InputTextFlags_.enter_returns_true)
    if typed:
        edited, changed = list(values), True
    if changed:
        sync.set_euler(edited)
    show_error(sync.errors["euler"])
    if sync.readout.gimbal_locked:
        show_note("GIMBAL LOCK: the first and third axes line up; one degree of freedom is lost")

    factors = sync.euler_factors()
    formula = "R = " + " ".join(name for name, _ in factors)
    imgui.text(formula)
    if imgui.tree_node("factors and their product"):
        for name, M in factors + [("R", ui.state.orientation)]:
            imgui.text(name + " =")
            for row in M:
                imgui.text("   " + "  ".join(f"{v:7.3f}" for v in row))
        imgui.tree_pop()


def axis_angle_panel(ui):
    sync = ui.sync
    axis, angle = sync.axis_angle
    typed, new_axis = imgui.input_float3("axis", [float(a) for a in axis], "%.3f",
                                         imgui.InputTextFlags_.enter_returns_true)
    moved, new_angle = imgui.slider_float("angle", float(angle), 0.0, 360.0, "%.1f deg")
    if typed or moved:
        sync.set_axis_angle(new_axis if typed else axis, new_angle)
    show_note(sync.notes["axis_angle"])
    show_error(sync.errors["axis_angle"])


def rotvec_panel(ui):
    sync = ui.sync
    v = [float(a) for a in sync.rotvec_deg]
    typed, new_v = imgui.input_float3("v = angle * axis", v, "%.2f", imgui.InputTextFlags_.enter_returns_true)
    if typed:
        sync.set_rotvec(new_v)
    imgui.text_colored(GRAY, f"|v| = {np.linalg.norm(v):.2f} deg (angles in degrees)")
    show_error(sync.errors["rotvec"])


def quaternion_panel(ui):
    sync = ui.sync
    q = [float(a) for a in sync.quat]
    # imgui's ImVec4 has fields x, y, z, w; here they simply carry w, x, y, z in that order.
    typed, fields = imgui.input_float4("(w, x, y, z)", imgui.ImVec4(*q), "%.3f",
                                       imgui.InputTextFlags_.enter_returns_true)
    if typed:
        sync.set_quaternion([fields.x, fields.y, fields.z, fields.w])
    if imgui.button("show -q"):
        sync.negate_quaternion()
    imgui.same_line()
    imgui.text_colored(GRAY, "q and -q: one orientation")
    show_note(sync.notes["quaternion"])
    show_error(sync.errors["quaternion"])


def matrix_panel(ui):
    sync = ui.sync
    draft = np.array(sync.matrix_draft, dtype=float)
    edited = draft.copy()
    changed = False
    for i in range(3):
        typed, row = imgui.input_float3(f"row {i + 1}", [float(v) for v in draft[i]], "%.4f",
                                        imgui.InputTextFlags_.enter_returns_true)
        if typed:
            edited[i], changed = row, True
    if changed:
        sync.edit_matrix(edited)
    orthogonality, det = rot.rotation_defects(sync.matrix_draft)
    colour = RED if sync.errors["matrix"] else GREEN
    imgui.text_colored(colour, f"max |R R^T - I| = {orthogonality:.2e}   det R = {det:.6f}")
    show_error(sync.errors["matrix"])  # typed NaN, or not a rotation
    if sync.matrix_problems and imgui.button("project to the nearest rotation"):
        sync.project_matrix()
    show_note(sync.notes["matrix"])


def compose_panel(ui):
    _, ui.step_deg = imgui.slider_float("step", ui.step_deg, 1.0, 90.0, "%.0f deg")
    for frame, formula in (("global", "R <- R_step R"), ("local", "R <- R R_step")):
        imgui.text(f"about the {frame} axes:  {formula}")
        for axis, name in enumerate("xyz"):
            if axis:
                imgui.same_line()
            if imgui.button(f"+{name}##{frame}"):
                ui.sync.step(axis, ui.step_deg, frame)
            imgui.same_line()
            if imgui.button(f"-{name}##{frame}"):
                ui.sync.step(axis, -ui.step_deg, frame)
