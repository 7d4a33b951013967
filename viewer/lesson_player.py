"""Running a lesson file: its steps, its clock, reloading it when it is saved.

The file itself runs in a worker process (viewer.lesson_worker): this module
never imports or executes it.  Any error (a syntax error, an exception at
load or in a step, a step that runs too long or ends its process) becomes a
:class:`LessonError` that names the file, the line and the message.

A :class:`LessonPlayer` sits on a viewer.session.Session (``session.lesson``):
the session calls :meth:`LessonPlayer.advance` after each advance of its
clock and :meth:`LessonPlayer.decorate` on each scene, so the window and
headless mode show the same step at the same time.  A failing step keeps the
last good picture and reports the error; a failing reload keeps the last
good lesson.
"""

import dataclasses
import os
import time

from . import scene as sd
from .lesson_worker import STEP_TIME_LIMIT, LessonError, LessonWorker, StepFrame, lesson_error, load_lesson, step_state
from .settings import section_to_dict
from .state import CORE_SECTIONS, ViewerState

__all__ = ["LessonError", "LessonPlayer", "lesson_error", "load_lesson", "side_by_side", "step_state"]

CAPTION_SIZE = 1.0 / 30.0  # the caption's text height as a fraction of the frame's, at text size 1x


def _stamp(path):
    """What changes when the file is saved (its modification time and size), or None if it is gone."""
    try:
        info = os.stat(path)
    except OSError:
        return None
    return info.st_mtime_ns, info.st_size


def side_by_side(view, panes):
    """The view split into len(panes) equal viewports, left to right, each with its pane's drawings.

    Every copy keeps the view's camera and items, so the same orientation drawn in two panes
    gives the same picture, shifted by the pane's width."""
    x, y, w, h = view.viewport
    n = len(panes)
    return [
        dataclasses.replace(view, items=[*view.items, *drawings], viewport=(x + i * w / n, y, w / n, h))
        for i, drawings in enumerate(panes)
    ]


class LessonPlayer:
    """One lesson file on a session: the current step, its clock, its drawings and its errors."""

    def __init__(self, path, start=0, time_limit=STEP_TIME_LIMIT, worker=None):
        """``time_limit``: the seconds a step's call may run; ``worker``: a viewer.lesson_worker.LessonWorker
        already loaded with this file, to share (several players on one unchanged file, as the tests do;
        a reload gives this player a fresh worker of its own)."""
        self.path = os.fspath(path)
        self.start = start  # the step to show first (also when a broken file first loads later)
        self.load_error = None  # a LessonError from reading the file (the last good lesson runs on)
        self.step_error = None  # a LessonError from running the current step
        self.message = ""  # e.g. "reloaded at 10:42:07"
        self.reloads = 0  # how many times a saved file was loaded again
        self.index = 0
        self.step_time = 0.0  # seconds since the current step began
        self.paused = False
        self.running = False  # the current step began well: its animation may run
        self.show_caption = True  # False: the words stay off the picture (a handout prints them beside it)
        self._stage = StepFrame()  # the drawings and notes of the last good call
        self._stamp = _stamp(self.path)
        #: the file's own process (viewer.lesson_worker): each load of the file a fresh one
        self.worker = worker if worker is not None else LessonWorker(self.path, time_limit)
        self.lesson = self.worker.info  # the last good lesson's LessonInfo (None if the file never loaded)
        if self.lesson is None:
            try:
                self.lesson = self.worker.load()
            except LessonError as exc:
                self.load_error = exc

    def close(self):
        """Stop the lesson's worker process (a later step call would start a new one)."""
        self.worker.close()

    @property
    def error(self):
        """The LessonError to show (the file's first, then the step's), or None."""
        return self.load_error or self.step_error

    # -- the steps -------------------------------------------------------------------

    @property
    def steps(self):
        return self.lesson.steps if self.lesson else []

    @property
    def step(self):
        return self.steps[self.index] if self.steps else None

    @property
    def notes(self):
        """The lines the step added with ``s.say`` in its last good call."""
        return list(self._stage.notes)

    @property
    def title(self):
        return self.lesson.title if self.lesson else os.path.basename(self.path)

    def begin(self, session, index, camera="class"):
        """Show step ``index`` (clamped to the lesson) from its start: a fresh state, then the step.

        ``camera``: "class" keeps the camera the class moved unless the step
        sets one (moving between steps); "keep" keeps it always (a reload);
        "step" takes the step's (the first step, headless pictures).
        """
        if not self.steps:
            return
        self.index = min(max(int(index), 0), len(self.steps) - 1)
        self.step_time, self.paused = 0.0, False
        fresh = step_state()
        result = self._run(fresh, 0.0)
        self.running = result is not None
        if result is None:
            return  # the last good picture stays, with the error, until the step is fixed or left
        changed, stage = result
        fresh = changed if changed is not None else fresh
        live = session.state
        if camera == "keep" or (camera == "class" and fresh.camera == ViewerState().camera):
            fresh.camera = live.camera  # a reload, or the step did not choose a view: keep the class's
        fresh.display.ui_scale = live.display.ui_scale  # the room's text size is the instructor's
        session.load(fresh)
        session.history.clear()
        self._stage = stage

    def next(self, session):
        if self.index + 1 < len(self.steps):
            self.begin(session, self.index + 1)

    def previous(self, session):
        if self.index > 0:
            self.begin(session, self.index - 1)

    def restart(self, session):
        self.begin(session, self.index)

    def _run(self, state, t):
        """Call the current step at ``t`` on a copy of ``state``, in the lesson's worker.

        Returns (the state it leaves, or None if unchanged; its StepFrame), or
        None (and ``step_error``) if it failed, ran too long or ended its process.
        """
        try:
            result = self.worker.run_step(self.index, t, state)
        except LessonError as exc:
            self.step_error = exc
            return None
        self.step_error = None
        return result

    # -- the clock ----------------------------------------------------------------------

    @property
    def animating(self):
        """True while the step's animation runs (frames must keep coming)."""
        step = self.step
        if step is None or not step.animated or self.paused or not self.running:
            return False
        return step.seconds is None or self.step_time < step.seconds

    def advance(self, session, dt):
        """After the session's clock moved by ``dt``: an animated step runs again at its new t.

        Paused, or after its last frame (t = seconds), the step leaves the
        state to the class.  A call that fails leaves the state as it was.
        """
        if not self.animating:
            return
        step = self.step
        self.step_time += dt
        if step.seconds is not None:
            self.step_time = min(self.step_time, step.seconds)
        result = self._run(session.state, self.step_time)
        if result is None:
            self.running = False  # the state stays as the last good frame left it
            return
        changed, self._stage = result
        if changed is None:
            return
        state = session.state
        before = (state.orientation.copy(), state.euler.order, state.euler.intrinsic, state.euler.angles_deg)
        take_state(state, changed)
        after = (state.orientation, state.euler.order, state.euler.intrinsic, state.euler.angles_deg)
        if not ((before[0] == after[0]).all() and before[1:] == after[1:]):
            session.sync.reload()  # the step moved the orientation: the panels follow

    def decoration_key(self):
        """What :meth:`decorate` adds depends on this alone (the session's scene cache keys on it).

        The stage itself is in it, not its id: a new stage (each frame of an
        animated step) is never mistaken for a freed one at the same address.
        """
        return (
            _Same(self._stage),
            self.index,
            self.show_caption,
            str(self.error) if self.error else None,
            self.reloads,
            len(self.steps),
        )

    def decorate(self, scene, state):
        """The step's drawings over the first view, and its words as the scene's caption.

        Both grow with the text size the instructor set (``s = display.ui_scale``),
        as the modes' own labels do: a step's label of ``size`` pixels is drawn
        ``s * size`` pixels high (its offset ``s`` times as far), and the
        caption's height is ``s * CAPTION_SIZE`` of the frame's (at most 1/4),
        shrunk to fit its band no further than ``s * min_size`` pixels.  The
        window and the headless pictures both come through here.
        """
        scale = state.display.ui_scale
        if scene.views:
            view = scene.views[0]
            # a new list: a mode may cache its own
            view.items = [*view.items, *(scaled_label(item, scale) for item in self._stage.drawings)]
            if self._stage.panes:
                scene.views[:1] = side_by_side(
                    view, [[scaled_label(item, scale) for item in pane] for pane in self._stage.panes]
                )
        if self.show_caption or self.error:
            scene.caption = self.caption()
            if scene.caption is not None:
                scene.caption.size = min(CAPTION_SIZE * scale, 0.25)
                scene.caption.min_size *= scale
        return scene

    def caption(self):
        """The caption band: the step's title and text and its notes, or the error to fix."""
        if self.error:
            kept = "the last good version stays on screen" if self.lesson else "nothing to show yet"
            return sd.Caption(
                title=f"Error in {self.error}",
                text=f"Fix the file and save it: the viewer reloads it ({kept}).",
                title_color=(0.75, 0.05, 0.05, 1.0),
            )
        step = self.step
        if step is None:
            return None
        text = "\n".join(filter(None, [step.text, *self._stage.notes]))
        return sd.Caption(title=f"{self.index + 1}/{len(self.steps)}  {step.title}", text=text)

    # -- reloading ----------------------------------------------------------------------

    def reload_if_changed(self, session):
        """If the file was saved since it was read, load it again; True if it was reloaded.

        A good file replaces the lesson and shows the same step again (same
        camera); a broken one leaves the last good lesson running and sets
        ``load_error``.
        """
        stamp = _stamp(self.path)
        if stamp == self._stamp or stamp is None:
            return False
        self._stamp = stamp
        worker = LessonWorker(self.path, self.worker.time_limit)  # a fresh process: nothing of the last one stays
        try:
            lesson = worker.load()
        except LessonError as exc:
            self.load_error = exc
            return False
        self.worker.close()
        self.worker = worker
        first_load = self.lesson is None
        self.lesson, self.load_error = lesson, None
        self.begin(session, self.start if first_load else self.index, camera="step" if first_load else "keep")
        self.reloads += 1
        self.message = f"reloaded {os.path.basename(self.path)} at {time.strftime('%H:%M:%S')}"
        return True


def take_state(state, new):
    """Make ``state`` show ``new`` in place, keeping each section object whose values did not change
    (the panels may hold one, e.g. the interpolation lab's ends)."""
    state.orientation, state.quaternion_wxyz, state.mode = new.orientation, new.quaternion_wxyz, new.mode
    for name, _ in CORE_SECTIONS:
        if section_to_dict(getattr(state, name)) != section_to_dict(getattr(new, name)):
            setattr(state, name, getattr(new, name))
    for cls, section in new.mode_settings.items():
        old = state.mode_settings.get(cls)
        if old is None or section_to_dict(old) != section_to_dict(section):
            state.mode_settings[cls] = section


def scaled_label(item, scale):
    """``item`` itself, or for a viewer.scene.Label a copy ``scale`` times as big (size and offset)."""
    if not isinstance(item, sd.Label) or scale == 1.0:
        return item
    dx, dy = item.offset
    return dataclasses.replace(item, size=item.size * scale, offset=(dx * scale, dy * scale))


class _Same:
    """Wraps an object so that two wrappers are equal only when they hold the very same object."""

    __slots__ = ("obj",)

    def __init__(self, obj):
        self.obj = obj

    def __eq__(self, other):
        return isinstance(other, _Same) and other.obj is self.obj

    def __hash__(self):
        return id(self.obj)
