"""The conventions section: what the numbers mean here and elsewhere, and the orientation as code to copy."""

from functools import lru_cache

import numpy as np
from imgui_bundle import imgui

from .. import conventions
from . import style
from .style import GRAY, ORANGE, wrapped


@lru_cache(maxsize=8)
def _texts(matrix_bytes, order, intrinsic, angles, quat, target):
    """(statements, misreadings, code): made once per orientation, not every frame (the quaternion: the
    panels' own, of either sign, so that the code shows the numbers the quaternion panel shows)."""
    R = np.frombuffer(matrix_bytes).reshape(3, 3)
    return (
        conventions.conventions(order, intrinsic),
        conventions.misreadings(R, order, intrinsic, angles, quat),
        conventions.snippets(R, order, intrinsic, angles, quat)[target],
    )


def conventions_panel(ui):
    euler = ui.state.euler
    targets = list(conventions.TARGETS)
    index = targets.index(ui.code_target) if ui.code_target in targets else 0
    statements, misreadings, code = _texts(
        np.ascontiguousarray(ui.state.orientation, dtype=float).tobytes(),
        euler.order,
        euler.intrinsic,
        tuple(float(a) for a in ui.sync.euler_deg),
        tuple(float(v) for v in ui.sync.readout.quat),
        targets[index],
    )
    for line in statements:
        wrapped(GRAY, line)
    for line in misreadings:
        wrapped(ORANGE, line)
    changed, index = style.combo("code for", index, targets)
    ui.code_target = targets[index]
    lines = code.count("\n") + 1
    imgui.input_text_multiline(
        "##code", code, imgui.ImVec2(-1, imgui.get_text_line_height() * (lines + 0.5)), imgui.InputTextFlags_.read_only
    )
    if style.button("copy to the clipboard (C)"):
        if ui.actions.copy_text:
            ui.actions.copy_text(code)
        else:
            imgui.set_clipboard_text(code)
        ui.message = f"copied the {ui.code_target} code for this orientation"
    wrapped(GRAY, "python -m viewer convert --to NAME prints the same code")


SECTIONS = (("Conventions and code", conventions_panel),)
