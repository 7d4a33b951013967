"""Rows of numbers (an axis, a quaternion, a matrix row) edited as one, as in any form (imgui).

A row's fields show its values.  Typing changes a draft of the row, not the
orientation; the draft is applied (and renormalised) once, when the row is
committed: Enter, Tab out of its last field, or a click anywhere else.  Tab
from one field of the row to the next keeps the draft (typing the axis
1, 1, 1 gives (0.577, 0.577, 0.577), not the renormalised first component);
Esc in a field drops it.
"""

from imgui_bundle import imgui

from ..messages import no_minus_zero

# A row that is no longer active has been left (Enter, a click elsewhere) once it stays inactive this
# many frames.  Tab moves the focus over a few frames (imgui's navigation), so a row left by Tab waits
# longer: the next field of the row takes the focus within that time, a widget outside it does not.
IDLE_FRAMES_TO_COMMIT = 2
IDLE_FRAMES_AFTER_TAB = 12


def edit_row(ui, key, values, fmt="%.3f"):
    """Draw the row ``key`` showing ``values`` (its draft while one is typed); the row when committed, else None.

    The widget is as wide as the column allows; write its label on the line above.
    """
    drafts = ui.drafts
    label = f"##{key}"
    key = (key, imgui.get_id(label))  # the same row in two panels (the lab's two ends) has two drafts
    draft = drafts.get(key)
    decimals = int(fmt.split(".")[1][0]) if "." in fmt else 0
    shown = [no_minus_zero(v, decimals) for v in (draft["values"] if draft else values)]
    widget = {3: imgui.input_float3, 4: imgui.input_float4}[len(shown)]
    imgui.set_next_item_width(-1.0)
    changed, typed = widget(label, shown, fmt)
    active = imgui.is_item_active()
    if changed:
        draft = drafts.setdefault(key, {"idle": 0, "was_active": True, "tabbed": False})
        draft["values"] = [float(v) for v in typed]
    if draft is None:
        return None
    draft["drawn"] = ui.frames_drawn
    if draft["was_active"] and not active:  # just left a field: by Tab (maybe to the next one) or else
        if imgui.is_key_pressed(imgui.Key.escape):
            del drafts[key]  # Esc: the row goes back to what it shows
            return None
        draft["tabbed"] = imgui.is_key_down(imgui.Key.tab)
    draft["was_active"] = active
    if active:
        draft["idle"], draft["tabbed"] = 0, False
        return None
    draft["idle"] += 1
    if draft["idle"] < (IDLE_FRAMES_AFTER_TAB if draft["tabbed"] else IDLE_FRAMES_TO_COMMIT):
        return None
    del drafts[key]
    return draft["values"]
