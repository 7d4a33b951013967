"""The lesson's panel section: where the class is in the lesson, the buttons to move, the errors."""

from imgui_bundle import imgui

from .. import typeset
from . import style
from .style import GRAY, GREEN, same_line_if_fits, show_error, wrapped


def lesson_panel(ui):
    player, session = ui.session.lesson, ui.session
    imgui.text(player.title)
    step = player.step
    if step is not None:
        wrapped(GRAY, f"step {player.index + 1} of {len(player.steps)}: {typeset.plain_text(step.title)}")
    if style.button("< previous (left)"):
        player.previous(session)
    same_line_if_fits("next (space) >", box=False)
    if style.button("next (space) >"):
        player.next(session)
    same_line_if_fits("again (Home)", box=False)
    if style.button("again (Home)"):
        player.restart(session)
    if step is not None and step.animated:
        _, player.paused = style.checkbox("pause the animation (A)", player.paused)
        imgui.same_line()
        imgui.text(f"   t = {player.step_time:.1f} s" + (f" of {step.seconds:g}" if step.seconds else ""))
    if imgui.tree_node("all steps"):
        for index, each in enumerate(player.steps):
            clicked, _ = imgui.selectable(f"{index + 1}. {typeset.plain_text(each.title)}", index == player.index)
            if clicked:
                player.begin(session, index)
        imgui.tree_pop()
    if player.error:
        show_error(str(player.error))
        wrapped(GRAY, "Fix the file and save it: the viewer reloads it and stays at this step.")
    wrapped(GREEN, player.message)


SECTIONS = (("Lesson", lesson_panel),)
