"""Running a lesson file: loading it, its steps, its clock, reloading it when it is saved.

:func:`load_lesson` runs a lesson file and returns its ``Lesson``; any
error (a syntax error, an exception at load or in a step) becomes a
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
import runpy
import time
import traceback

from . import scene as sd
from .lesson import Lesson, Stage
from .modes.explore import ExploreSettings
from .state import ViewerState

CAPTION_SIZE = 1.0 / 30.0  # the caption's text height as a fraction of the frame's, at text size 1x


class LessonError(Exception):
    """A lesson that failed: ``path``, ``line`` (or None) and ``message``; ``details`` is the traceback."""

    def __init__(self, path, line, message, details=""):
        super().__init__(message)
        self.path, self.line, self.message, self.details = path, line, message, details

    def __str__(self):
        where = f"{self.path}, line {self.line}" if self.line else self.path
        return f"{where}: {self.message}"


def lesson_error(exc, path):
    """The LessonError for an exception raised by the lesson file ``path`` (its own innermost line)."""
    if isinstance(exc, LessonError):
        return exc
    details = "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
    message = f"{type(exc).__name__}: {exc}"
    if isinstance(exc, SyntaxError) and exc.filename and os.path.abspath(exc.filename) == os.path.abspath(path):
        return LessonError(path, exc.lineno, f"SyntaxError: {exc.msg}", details)
    line = None
    for frame in traceback.extract_tb(exc.__traceback__):
        if os.path.abspath(frame.filename) == os.path.abspath(path):
            line = frame.lineno  # the lesson's own line nearest the error
    return LessonError(path, line, message, details)


def step_state():
    """The state every step starts from: the default one, without the explore mode's drawing of the
    rotation axis (a step draws what it explains; ``s.show(rotation_axis=True)`` brings it back)."""
    state = ViewerState()
    state.settings(ExploreSettings).show_rotation_axis = False
    return state


def load_lesson(path):
    """Run the lesson file ``path``; its ``Lesson`` (the one named ``lesson``, or the only one)."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise LessonError(path, None, "no such lesson file" if not os.path.exists(path) else "not a regular file")
    try:
        namespace = runpy.run_path(path, run_name="__lesson__")
    except BaseException as exc:  # SystemExit and KeyboardInterrupt in a lesson are its errors too
        if isinstance(exc, KeyboardInterrupt):
            raise
        raise lesson_error(exc, path) from None
    lessons = [value for value in namespace.values() if isinstance(value, Lesson)]
    lesson = namespace.get("lesson") if isinstance(namespace.get("lesson"), Lesson) else None
    if lesson is None and len(lessons) == 1:
        lesson = lessons[0]
    if lesson is None:
        found = "no Lesson" if not lessons else f"{len(lessons)} Lessons and none named 'lesson'"
        raise LessonError(path, None, f'the file defines {found}; write lesson = Lesson("title")')
    if not lesson.steps:
        raise LessonError(path, None, f"the lesson {lesson.title!r} has no steps; add one with @lesson.step")
    return lesson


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

    def __init__(self, path, lesson=None, start=0):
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
        self._stage = Stage(step_state())  # the drawings and notes of the last good call
        self._stamp = _stamp(self.path)
        if lesson is None:
            try:
                lesson = load_lesson(self.path)
            except LessonError as exc:
                self.load_error = exc
        self.lesson = lesson  # the last good lesson (None if the file never loaded)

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
        stage = self._run(fresh, 0.0)
        self.running = stage is not None
        if stage is None:
            return  # the last good picture stays, with the error, until the step is fixed or left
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
        """Call the current step on ``state`` at ``t``: its Stage, or None (and step_error) if it failed."""
        step = self.step
        stage = Stage(state, t)
        try:
            if step.animated:
                step.function(stage, t)
            else:
                step.function(stage)
        except Exception as exc:
            self.step_error = lesson_error(exc, self.path)
            return None
        self.step_error = None
        return stage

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
        state = session.state
        backup = state.copy()
        before = (state.orientation.copy(), state.euler.order, state.euler.intrinsic, state.euler.angles_deg)
        stage = self._run(state, self.step_time)
        if stage is None:
            self.running = False
            state.replace_with(backup)
            session.sync.reload()
            return
        self._stage = stage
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
        try:
            lesson = load_lesson(self.path)
        except LessonError as exc:
            self.load_error = exc
            return False
        first_load = self.lesson is None
        self.lesson, self.load_error = lesson, None
        self.begin(session, self.start if first_load else self.index, camera="step" if first_load else "keep")
        self.reloads += 1
        self.message = f"reloaded {os.path.basename(self.path)} at {time.strftime('%H:%M:%S')}"
        return True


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
