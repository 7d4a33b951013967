"""The conventions section: what the numbers mean here and elsewhere, and the orientation as code to copy."""

from imgui_bundle import imgui

from .. import conventions
from .style import GRAY, ORANGE, wrapped


def conventions_panel(ui):
    euler = ui.state.euler
    for line in conventions.conventions(euler.order, euler.intrinsic):
        wrapped(GRAY, line)
    angles = [float(a) for a in ui.sync.euler_deg]
    for line in conventions.misreadings(ui.state.orientation, euler.order, euler.intrinsic, angles):
        wrapped(ORANGE, line)
    targets = list(conventions.TARGETS)
    index = targets.index(ui.code_target) if ui.code_target in targets else 0
    changed, index = imgui.combo("code for", index, targets)
    ui.code_target = targets[index]
    code = conventions.code_for(ui.state, ui.sync.euler_deg, ui.code_target)
    lines = code.count("\n") + 1
    imgui.input_text_multiline("##code", code, imgui.ImVec2(-1, imgui.get_text_line_height() * (lines + 0.5)),
                               imgui.InputTextFlags_.read_only)
    if imgui.button("copy to the clipboard (C)"):
        if ui.actions.copy_text:
            ui.actions.copy_text(code)
        else:
            imgui.set_clipboard_text(code)
        ui.message = f"copied the {ui.code_target} code for this orientation"
    wrapped(GRAY, "python -m viewer convert --to NAME prints the same code")


SECTIONS = (("Conventions and code", conventions_panel),)
