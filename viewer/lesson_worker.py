"""Lesson code in its own process: the lesson file's load and its steps run in a worker, never in the viewer.

A lesson file is the class's (or a student's) Python.  If it ran in the
viewer's process, an endless loop would freeze the window for good,
``sys.exit`` would close it, and a patch of ``viewer.rotations`` or an
``os.chdir`` would outlive the file.  So the viewer (viewer.lesson_player,
the exports) keeps the session, the window and the files, and a
:class:`LessonWorker` runs the file in a child process that hands back
plain data only:

* ``load``: the lesson's title, intro and steps (:class:`LessonInfo`,
  :class:`StepInfo`: titles, captions, seconds, snapshot times);
* ``step``: for step i at time t, given the state it starts from (a
  viewer.state_file dict), the state it leaves (a dict, or None when the
  step did not change it) and its drawings, panes and notes
  (:class:`StepFrame`; viewer.scene items are dataclasses of numpy arrays).

A call that runs past its time limit (``STEP_TIME_LIMIT`` for a step,
``LOAD_TIME_LIMIT`` for the load) is stopped by killing the worker, and
becomes that step's :class:`LessonError` ("step 3 ran longer than 2 s"); so
do ``sys.exit``, any BaseException and a worker that dies (``os._exit``, a
crash).  The next call starts a fresh worker; each reload of the file is a
fresh worker too, so nothing the file did survives it.

Why a subprocess speaking over its stdin and stdout, and not
``multiprocessing``: the child starts as ``python -c`` importing this module
alone (numpy, viewer.lesson, viewer.state_file: about 0.2 s), the same way on
Linux, macOS and Windows; multiprocessing's "spawn" would also import the
parent's ``__main__`` in the child (pytest, or the lesson file itself when it
runs as a script).  The messages are pickles with an 8-byte length before
each; the parent reads them on a thread, so waiting with a time limit works
on every system (``select`` on pipes does not on Windows), and unpickles
them allowing only plain data and viewer.scene's items.  In the child the
protocol's pipes are moved off file descriptors 0 and 1: a step's ``print``
goes to stderr, its ``input()`` reads nothing.

Kept small per frame (an animated step is called every frame): the worker
stays up for the whole load of the file (the lesson is never sent again),
the parent sends the state only when it differs from the one the worker
handed back last (the class moved something), and the worker sends the
state back only when the step changed it.  ``benchmarks/bench_lesson_worker.py``
measures the round trip (docs/benchmarks.md).  From its second worker on, a
process keeps one spare started in advance (imports done, no lesson run
yet; it takes the viewer's folder and environment when it loads), so a
reload costs the file's load and not the imports.
"""

import io
import os
import pickle
import queue
import runpy
import struct
import subprocess
import sys
import threading
import traceback
import weakref
from dataclasses import dataclass, field

from . import scene as sd
from .lesson import Lesson, Stage
from .modes.explore import ExploreSettings
from .state import ViewerState
from .state import fingerprint as state_fingerprint
from .state_file import state_from_dict, state_to_dict
from .worker_limits import LOAD_TIME_FACTOR, LOAD_TIME_LIMIT, STEP_TIME_LIMIT  # noqa: E402 (kept here for their readers)


class LessonError(Exception):
    """A lesson that failed: ``path``, ``line`` (or None) and ``message``; ``details`` is the traceback."""

    def __init__(self, path, line, message, details=""):
        super().__init__(message)
        self.path, self.line, self.message, self.details = path, line, message, details

    def __str__(self):
        where = f"{self.path}, line {self.line}" if self.line else self.path
        return f"{where}: {self.message}"


def lesson_error(exc, path, shown=None):
    """The LessonError for an exception raised by the lesson file ``path`` (its own innermost line).

    ``shown``: the path the error names (as the command line gave it), default ``path``.
    """
    shown = path if shown is None else shown
    if isinstance(exc, LessonError):
        return exc
    details = "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
    message = f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__
    if isinstance(exc, SyntaxError) and exc.filename and os.path.abspath(exc.filename) == os.path.abspath(path):
        return LessonError(shown, exc.lineno, f"SyntaxError: {exc.msg}", details)
    line = None
    for frame in traceback.extract_tb(exc.__traceback__):
        if os.path.abspath(frame.filename) == os.path.abspath(path):
            line = frame.lineno  # the lesson's own line nearest the error
    return LessonError(shown, line, message, details)


def step_state():
    """The state every step starts from: the default one, without the explore mode's drawing of the
    rotation axis (a step draws what it explains; ``s.show(rotation_axis=True)`` brings it back)."""
    state = ViewerState()
    state.settings(ExploreSettings).show_rotation_axis = False
    return state


def load_lesson(path, shown=None):
    """Run the lesson file ``path`` in this process; its ``Lesson`` (the one named ``lesson``, or the only one).

    The viewer never calls this itself: its worker process does (:class:`LessonWorker`).
    ``shown``: the path errors name (default ``path``).
    """
    path = os.fspath(path)
    shown = path if shown is None else os.fspath(shown)
    if not os.path.isfile(path):
        raise LessonError(shown, None, "no such lesson file" if not os.path.exists(path) else "not a regular file")
    try:
        namespace = runpy.run_path(path, run_name="__lesson__")
    except BaseException as exc:  # SystemExit and KeyboardInterrupt in a lesson are its errors too
        if isinstance(exc, KeyboardInterrupt) and not _IN_WORKER:  # in the viewer's process: Ctrl+C
            raise
        raise lesson_error(exc, path, shown) from None
    lessons = [value for value in namespace.values() if isinstance(value, Lesson)]
    lesson = namespace.get("lesson") if isinstance(namespace.get("lesson"), Lesson) else None
    if lesson is None and len(lessons) == 1:
        lesson = lessons[0]
    if lesson is None:
        found = "no Lesson" if not lessons else f"{len(lessons)} Lessons and none named 'lesson'"
        raise LessonError(shown, None, f'the file defines {found}; write lesson = Lesson("title")')
    if not lesson.steps:
        raise LessonError(shown, None, f"the lesson {lesson.title!r} has no steps; add one with @lesson.step")
    return lesson


# --------------------------------------------------------------------------
# The plain data that crosses between the processes
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class StepInfo:
    """What the viewer knows of a step: its words and its clock (viewer.lesson.Step without the function)."""

    name: str
    title: str
    text: str
    animated: bool  # the function takes (s, t) and runs every frame
    seconds: float | None  # the animation stops at t = seconds (None: it runs on)
    snapshot: float  # the t of the step's picture in --snapshot, --handout


@dataclass(frozen=True)
class LessonInfo:
    """What the viewer knows of a loaded lesson: its title, intro and steps."""

    title: str
    intro: str
    steps: tuple[StepInfo, ...]
    exercises: tuple[str, ...] = ()  # the names of the exercises it declares


@dataclass
class StepFrame:
    """What one call of a step drew: items over the first view, each pane's items, the lines under the caption."""

    drawings: list = field(default_factory=list)
    panes: list = field(default_factory=list)
    notes: list = field(default_factory=list)


def lesson_info(lesson):
    steps = tuple(StepInfo(s.name, s.title, s.text, s.animated, s.seconds, s.snapshot) for s in lesson.steps)
    return LessonInfo(lesson.title, lesson.intro, steps, tuple(a.exercise.name for a in lesson.exercises))


# --------------------------------------------------------------------------
# The viewer's side
# --------------------------------------------------------------------------

_ALLOWED_NUMPY = {"_reconstruct", "ndarray", "dtype", "scalar", "_frombuffer"}
_ALLOWED_HERE = {"StepInfo", "LessonInfo", "StepFrame"}


class _PlainUnpickler(pickle.Unpickler):
    """Unpickles plain data, numpy arrays, viewer.scene's items and this module's records, nothing else."""

    def find_class(self, module, name):
        allowed = (
            (module.split(".")[0] == "numpy" and name in _ALLOWED_NUMPY)
            or (module == sd.__name__ and isinstance(getattr(sd, name, None), type))
            or (module == __name__ and name in _ALLOWED_HERE)
            or (module == "builtins" and name in ("tuple", "list", "dict", "set", "frozenset", "complex"))
        )
        if not allowed:
            raise pickle.UnpicklingError(f"the lesson's process sent {module}.{name}, which is not plain data")
        return super().find_class(module, name)


def _write_message(stream, message):
    data = pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL)
    stream.write(struct.pack("<Q", len(data)) + data)
    stream.flush()
    return len(data)


def _read_exactly(stream, n):
    chunks = []
    while n:
        chunk = stream.read(n)
        if not chunk:
            return None
        chunks.append(chunk)
        n -= len(chunk)
    return b"".join(chunks)


def _read_frames(stream, inbox):
    """The parent's reader thread: each message's bytes onto ``inbox``, then None at the end of the pipe."""
    try:
        while True:
            head = _read_exactly(stream, 8)
            data = head and _read_exactly(stream, struct.unpack("<Q", head)[0])
            if data is None:
                break
            inbox.put(data)
    except (OSError, ValueError):
        pass
    inbox.put(None)


def _child_env():
    """The child's environment: this process's ``viewer`` first on its path, so it imports the same code."""
    env = dict(os.environ)
    package_root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [package_root, env.get("PYTHONPATH")]))
    return env


def _kill(process):
    """Stop the worker ``process`` for good (it may be in an endless loop) and reap it."""
    if process.poll() is None:
        process.kill()
    try:
        process.wait(5)
    except subprocess.TimeoutExpired:
        pass
    for stream in (process.stdin, process.stdout):
        try:
            stream.close()
        except OSError:
            pass


class _Child:
    """One worker process from the viewer's side: the process, and the answers its reader thread collects."""

    def __init__(self):
        self.process = subprocess.Popen(
            [sys.executable, "-c", "from viewer.lesson_worker import serve; serve()"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            env=_child_env(),
        )
        self.inbox: queue.Queue = queue.Queue()
        threading.Thread(target=_read_frames, args=(self.process.stdout, self.inbox), daemon=True).start()
        self.close = weakref.finalize(self, _kill, self.process)  # also at the interpreter's exit

    @property
    def alive(self):
        return self.process.poll() is None


_SPARE: list[_Child] = []  # at most one process that has done its imports and waits for its first load
_STARTED = [0]  # worker processes handed out in this process so far


def _fresh_child():
    """A worker process that has run no lesson yet: the spare one if it waits, else a new one.

    From the second on (a viewer that reloads, the tests), another spare is started to wait for the
    next load, so a reload costs the load of the file and not the imports; a single export never
    starts one.
    """
    child = _SPARE.pop() if _SPARE else None
    if child is None or not child.alive:
        child = _Child()
    _STARTED[0] += 1
    if _STARTED[0] >= 2:
        _SPARE.append(_Child())
    return child


class LessonWorker:
    """A lesson file run in a child process, from the viewer's side: :meth:`load`, then :meth:`run_step`.

    ``path`` is the file as the command line named it (errors say so);
    ``time_limit`` the seconds a step's call may take (the load may take
    ``max(LOAD_TIME_LIMIT, LOAD_TIME_FACTOR * time_limit)`` unless ``load_time_limit`` says).  Errors are
    raised as :class:`LessonError`.  After a call that killed or lost the
    worker, the next call starts a fresh one and loads the file again.
    """

    def __init__(self, path, time_limit=STEP_TIME_LIMIT, load_time_limit=None):
        self.path = os.fspath(path)
        self.absolute = os.path.abspath(self.path)  # the child starts in this process's folder, but may move
        self.time_limit = float(time_limit)
        if load_time_limit is None:
            load_time_limit = max(LOAD_TIME_LIMIT, LOAD_TIME_FACTOR * self.time_limit)
        self.load_time_limit = float(load_time_limit)
        self.info = None  # the LessonInfo of the last good load
        self.starts = 0  # how many worker processes were started (a measure for the tests and benchmark)
        self.bytes_sent = self.bytes_received = 0  # the messages' sizes, both ways (the benchmark reads them)
        self._child = None  # the _Child process, while one runs
        self._last_state = None  # the fingerprint of the state the worker handed back last (it holds that one)

    # -- the process --------------------------------------------------------------

    def _start(self):
        self.close()
        self._child = _fresh_child()
        self.starts += 1

    def close(self):
        """Stop the worker process, if one runs."""
        if self._child is not None:
            self._child.close()
        self._child = None
        self._last_state = None

    @property
    def alive(self):
        return self._child is not None and self._child.alive

    def _call(self, request, limit, what):
        """Send ``request``, wait up to ``limit`` seconds for the answer; the answer, or LessonError."""
        assert self._child is not None
        process, inbox = self._child.process, self._child.inbox
        try:
            self.bytes_sent += _write_message(process.stdin, request)
        except (OSError, ValueError):
            pass  # the worker is gone: its end is read below
        try:
            data = inbox.get(timeout=limit)
        except queue.Empty:
            self.close()
            raise LessonError(self.path, None, f"{what} ran longer than {limit:g} s") from None
        if data is None:
            code = process.wait()
            self.close()
            raise LessonError(self.path, None, f"{what} ended the lesson's process ({_exit_reason(code)})")
        self.bytes_received += len(data)
        try:
            answer = _PlainUnpickler(io.BytesIO(data)).load()
        except Exception as exc:
            self.close()
            raise LessonError(self.path, None, f"{what} sent what the viewer cannot read: {exc}") from None
        if answer[0] == "error":
            raise LessonError(*answer[1])
        return answer[1]

    # -- the calls ----------------------------------------------------------------

    def load(self):
        """Start a fresh worker on the file and load it: its LessonInfo (also kept as ``info``)."""
        self._start()
        request = ("load", self.absolute, self.path, list(sys.path), os.getcwd(), dict(os.environ))
        try:
            info = self._call(request, self.load_time_limit, "loading the file")
        except LessonError:
            self.close()
            raise
        self.info = info
        return info

    def run_step(self, index, t, state):
        """Call step ``index`` (0-based) at ``t`` on ``state`` (a ViewerState, left alone).

        Returns (the state it leaves, or None if the step did not change
        ``state``; its StepFrame).  A worker that is not running (a call
        before killed it) is started and loads the file first.
        """
        if not self.alive:
            self.load()
        what = f"step {index + 1}"
        sent = state_fingerprint(state)
        data = None if sent == self._last_state else state_to_dict(state)
        self._last_state = None  # after an error the worker holds no state: the next call sends it
        changed, frame = self._call(("step", index, float(t), data), self.time_limit, what)
        if changed is None:
            self._last_state = sent
            return None, frame
        try:
            new_state = state_from_dict(changed)
        except ValueError as exc:  # a state changed past the Stage's checks
            raise LessonError(self.path, None, f"{what} left a state the viewer cannot show: {exc}") from None
        self._last_state = state_fingerprint(new_state)
        return new_state, frame


def _exit_reason(code):
    if code is not None and code < 0:
        import signal

        try:
            name = signal.Signals(-code).name
        except ValueError:
            name = f"signal {-code}"
        return f"it crashed: {name}"
    return f"it exited with code {code}: a lesson cannot end the viewer"


# --------------------------------------------------------------------------
# The worker's side
# --------------------------------------------------------------------------

_IN_WORKER = False


def serve():
    """The worker's main loop: read requests on stdin, answer on stdout, until stdin closes.

    The requests come in on a thread, which ends the process when the
    viewer closes the pipe (or dies), even while a step loops forever.
    """
    global _IN_WORKER
    _IN_WORKER = True
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl+C is the viewer's to handle (it stops this process)
    requests = os.fdopen(os.dup(0), "rb")
    replies = os.fdopen(os.dup(1), "wb")
    devnull = os.open(os.devnull, os.O_RDWR)
    os.dup2(devnull, 0)  # input() in a step reads nothing
    try:
        os.dup2(2, 1)  # print() in a step goes to stderr, not into the replies
    except OSError:  # no stderr (a windowless start on Windows): nowhere
        os.dup2(devnull, 1)
    inbox: queue.Queue = queue.Queue()

    def receive():
        while True:
            head = _read_exactly(requests, 8)
            data = head and _read_exactly(requests, struct.unpack("<Q", head)[0])
            if data is None:
                os._exit(0)  # the viewer is gone: so is its worker
            inbox.put(pickle.loads(data))

    threading.Thread(target=receive, daemon=True).start()
    worker = _Worker()
    while True:
        request = inbox.get()
        try:
            answer = ("ok", worker.handle(request))
        except LessonError as exc:
            answer = ("error", (exc.path, exc.line, exc.message, exc.details))
        except BaseException as exc:  # e.g. a state the step left that the state file cannot hold
            error = lesson_error(exc, worker.path, worker.shown)
            answer = ("error", (error.path, error.line, error.message, error.details))
        try:
            _write_message(replies, answer)
        except Exception as exc:  # e.g. drawings that do not pickle
            error = LessonError(worker.shown, None, f"the step's drawings cannot be sent: {type(exc).__name__}: {exc}")
            _write_message(replies, ("error", (error.path, error.line, error.message, "")))


class _Worker:
    """The lesson as loaded in the worker, and the state its last step call left."""

    def __init__(self):
        self.lesson = None
        self.path = self.shown = ""
        self.state = None

    def handle(self, request):
        kind = request[0]
        if kind == "load":
            _, self.path, self.shown, path_list, folder, environment = request
            sys.path[:] = path_list  # the viewer's, its folder and its environment now (a spare started earlier)
            os.chdir(folder)
            os.environ.clear()
            os.environ.update(environment)
            self.lesson = load_lesson(self.path, self.shown)
            return lesson_info(self.lesson)
        _, index, t, data = request
        assert self.lesson is not None, "a step before the load"
        if data is not None:
            self.state = state_from_dict(data)
        step = self.lesson.steps[index]
        before = state_fingerprint(self.state)
        stage = Stage(self.state, t)
        try:
            if step.animated:
                step.function(stage, t)
            else:
                step.function(stage)
        except BaseException as exc:  # sys.exit, KeyboardInterrupt: the step's error, as any other
            self.state = None  # half-changed: the viewer sends the state it keeps with the next call
            raise lesson_error(exc, self.path, self.shown) from None
        frame = StepFrame(stage.drawings, stage.panes, stage.notes)
        changed = None if state_fingerprint(self.state) == before else state_to_dict(self.state)
        return changed, frame
