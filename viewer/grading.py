"""Grading exercise files: the student's code runs in a worker process, the verdict in this one.

``python -m viewer check my_file.py`` never imports the student's file.  It
starts a worker (a fresh Python, ``sys.executable``, the same on Linux, macOS
and Windows), which loads the file and calls the student's function on each
case's inputs.  The worker hands back plain data only, one JSON line each: the
answer as nested lists of floats and its shape, or why it cannot be that
(complex, not numbers, a huge int, NaN, the wrong shape, an ``__array__`` that
raises: viewer.exercises.plain_answer), or the exception's one-line message.
The grader then checks that data itself (shape, finite, real) and judges it
with its own copy of viewer.exercises: a file that sets the tolerance to
infinity or replaces the judge changes only the worker's copy.  JSON, never
pickle: reading what the worker sends cannot run its code here.

Limits, per case (and for loading the file):

* time: the grader waits ``Limits.seconds`` for each answer; past it the
  worker is killed (with anything it started), the case fails with "ran
  longer than 2 s", and the remaining cases run in a fresh worker;
* memory: the worker's address space is capped with ``setrlimit(RLIMIT_AS)``
  (POSIX; hard and soft, so the student cannot raise it).  On Windows
  there is no such limit and it is not enforced (:func:`memory_limit_note`);
* ``sys.exit``, ``os._exit``, any BaseException, a crash: that case fails
  with a hint, and the next case gets a fresh worker if this one is gone.

Protocol (each message a JSON line; the worker moves its pipes off fds 0
and 1 first, so the student's ``print`` and ``input`` cannot touch them):

    worker: {"ready": true}
    grader: {"load": path}             worker: {"loaded": [names]} or {"error": ..., "line": n, "details": ...}
    grader: {"call": n, "exercise": i, "args": [...], "shape": [3, 3]}
    worker: {"answer": n, "report": plain answer} or {"answer": n, "raised": "TypeName: message"}
"""

import json
import math
import os
import queue
import signal
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import dataclass, field

import numpy as np

from . import exercises
from .lesson_player import LessonError, lesson_error, load_lesson
from .worker_limits import DEFAULT_MEMORY_MB, DEFAULT_SECONDS  # noqa: E402 (the CLI reads them too)

STARTUP_SECONDS = 120.0  # a worker's own start (Python and numpy, before any student code): a cold disk is slow
MAX_LINE = 1 << 20  # the longest line the grader reads from a worker (an answer is a few hundred bytes)
MESSAGE_CHARS = 300  # a message from the worker is cut to this many characters
DETAILS_CHARS = 20000  # a traceback from the worker (shown with --traceback)
VIEWER_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@dataclass(frozen=True)
class Limits:
    seconds: float = DEFAULT_SECONDS
    memory_mb: int = DEFAULT_MEMORY_MB  # 0: no memory limit


@dataclass(frozen=True)
class CaseResult:
    exercise: exercises.Exercise
    result: exercises.Result
    seconds: float  # the round trip measured here: the call, the answer's conversion, the pipe


@dataclass
class Graded:
    """One submission: every case's result, or the error that stopped its file from loading."""

    path: str
    cases: list = field(default_factory=list)  # CaseResult, in the order of the file's exercises
    error: LessonError | None = None
    seconds: float = 0.0

    @property
    def passed(self):
        return sum(c.result.passed for c in self.cases)

    @property
    def total(self):
        return len(self.cases)

    @property
    def ok(self):
        return self.error is None and self.passed == self.total

    def first_failure(self):
        """ "case: message" of the first failing case, the load's error, or ""."""
        if self.error is not None:
            return f"error: {self.error}"
        for c in self.cases:
            if not c.result.passed:
                return f"{c.exercise.name}: {c.result.case.name}: {c.result.message}"
        return ""


def clean(text, limit=MESSAGE_CHARS):
    """A worker's text as one printable line, cut to ``limit`` (viewer.exercises.printable)."""
    return exercises.printable(text, limit)


def memory_limit_note(memory_mb):
    """ "" when the memory limit can be enforced here, else why not (Windows has no setrlimit)."""
    if memory_mb and not _has_setrlimit():
        return "the memory limit is not enforced on this system (no resource.setrlimit)"
    return ""


def _has_setrlimit():
    try:
        import resource  # noqa: F401 (POSIX only)
    except ImportError:
        return False
    return True


# --------------------------------------------------------------------------
# The worker process (runs the student's code; trusts nothing it returns)
# --------------------------------------------------------------------------


def _limit_resources(memory_mb, cpu_seconds):
    """Cap this process's address space and CPU time (hard limits too: the student cannot lift them)."""
    try:
        import resource
    except ImportError:
        return
    limits = [(resource.RLIMIT_CPU, cpu_seconds)]
    if memory_mb:
        limits.append((resource.RLIMIT_AS, memory_mb << 20))
    for which, value in limits:
        _, hard = resource.getrlimit(which)
        value = value if hard == resource.RLIM_INFINITY else min(value, hard)
        try:
            resource.setrlimit(which, (value, value))
        except (ValueError, OSError):
            pass


def _watch_parent():
    """End this worker when the grader is gone (killed without a chance to end its workers)."""
    parent = os.getppid()
    while True:
        time.sleep(1.0)
        if os.getppid() != parent:
            os._exit(3)


def _send(channel, message):
    channel.write(json.dumps(message, allow_nan=False).encode("ascii") + b"\n")
    channel.flush()


def worker_main(argv=None):
    """The worker: ``python -c "...worker_main()" MEMORY_MB CPU_SECONDS QUIET`` (see :func:`_command`)."""
    memory_mb, cpu_seconds, quiet = (int(a) for a in (sys.argv[1:] if argv is None else argv))
    # The protocol's pipes move to private descriptors; fd 0 reads nothing, fd 1 goes to stderr (or nowhere).
    commands = os.fdopen(os.dup(0), "rb")
    answers = os.fdopen(os.dup(1), "wb")
    null = os.open(os.devnull, os.O_RDWR)
    os.dup2(null, 0)
    os.dup2(null if quiet else 2, 1)
    if quiet:
        os.dup2(null, 2)
    sys.stdin = open(os.devnull, encoding="utf-8")
    threading.Thread(target=_watch_parent, daemon=True).start()
    _limit_resources(memory_mb, cpu_seconds)
    _send(answers, {"ready": True})
    attempts = []
    for line in commands:
        request = json.loads(line)
        if "load" in request:
            try:
                attempts = load_lesson(request["load"]).exercises
            except BaseException as exc:  # the file's own SystemExit, KeyboardInterrupt, ...
                error = exc if isinstance(exc, LessonError) else lesson_error(exc, request["load"])
                _send(answers, {"error": error.message, "line": error.line, "details": error.details[:DETAILS_CHARS]})
                continue
            _send(answers, {"loaded": [attempt.exercise.name for attempt in attempts]})
            continue
        reply = {"answer": request["call"]}
        try:
            answer = attempts[request["exercise"]].call(request["args"])
            reply["report"] = exercises.plain_answer(answer, request["shape"])
        except BaseException as exc:  # sys.exit, MemoryError, KeyboardInterrupt: this case's error
            reply = {"answer": request["call"], "raised": exercises.exception_text(exc)}
        try:
            _send(answers, reply)
        except (TypeError, ValueError):
            _send(answers, {"answer": request["call"], "raised": "the answer could not be sent"})


# --------------------------------------------------------------------------
# The grader's side
# --------------------------------------------------------------------------


class WorkerGone(Exception):
    """The worker ended (``os._exit``, a crash) or sent what is no message; ``str`` says how."""


class TimedOut(Exception):
    pass


class Stopped(Exception):
    """Grading was stopped (Ctrl+C): no new worker starts."""


def _command(limits, quiet):
    cases = sum(len(e.cases) for e in exercises.EXERCISES.values())
    cpu = math.ceil(limits.seconds * (cases + 2) + 30)  # a backstop only: the grader kills a slow case first
    start = f"import sys; sys.path.insert(0, {VIEWER_ROOT!r}); from viewer.grading import worker_main; worker_main()"
    return [sys.executable, "-c", start, str(limits.memory_mb), str(cpu), str(int(quiet))]


def _environment():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [VIEWER_ROOT, env.get("PYTHONPATH")]))
    for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        env[name] = "1"  # one thread each: the cores go to parallel submissions, and the address space stays small
    return env


class Worker:
    """One worker process and the thread that reads its lines."""

    def __init__(self, limits, quiet):
        self.limits = limits
        self.process = subprocess.Popen(
            _command(limits, quiet),
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL if quiet else None,
            env=_environment(),
            start_new_session=os.name == "posix",  # its own process group, killed whole
            creationflags=0 if os.name == "posix" else 0x200,  # CREATE_NEW_PROCESS_GROUP on Windows
        )
        assert self.process.stdin is not None and self.process.stdout is not None
        self.requests, self.replies = self.process.stdin, self.process.stdout
        self.lines: queue.Queue = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        """Put each line on the queue; None at the end (EOF, or a line too long). Closes the pipe then:
        only this thread reads it, and it never blocks the grader (a grandchild may hold it open)."""
        stream = self.replies
        try:
            while True:
                line = stream.readline(MAX_LINE)
                if not line.endswith(b"\n"):
                    break
                self.lines.put(line)
        except (OSError, ValueError):
            pass
        finally:
            self.lines.put(None)
            try:
                stream.close()
            except OSError:
                pass

    def send(self, message):
        try:
            self.requests.write(json.dumps(message).encode("ascii") + b"\n")
            self.requests.flush()
        except OSError:
            raise WorkerGone(self._how_it_ended()) from None

    def receive(self, seconds):
        """The next message (a dict), within ``seconds``; TimedOut or WorkerGone."""
        try:
            line = self.lines.get(timeout=seconds)
        except queue.Empty:
            raise TimedOut() from None
        if line is None:
            raise WorkerGone(self._how_it_ended())
        try:
            message = json.loads(line, parse_constant=_no_constant)
        except ValueError:
            message = None
        if not isinstance(message, dict):
            raise WorkerGone("it wrote something that is no message to the grader")
        return message

    def _how_it_ended(self):
        try:
            code = self.process.wait(timeout=5.0)
        except subprocess.TimeoutExpired:
            self.kill()
            return "it stopped talking to the grader"
        if code < 0:
            name = signal.Signals(-code).name if -code in signal.valid_signals() else str(-code)
            why = " (out of memory, or the CPU-time backstop?)" if name in ("SIGKILL", "SIGXCPU") else ""
            return f"the process was killed by {name}{why}"
        return f"the process ended with exit code {code} (os._exit, or a crash)"

    def kill(self):
        """End the worker and whatever it started (its process group on POSIX)."""
        if self.process.poll() is None:
            try:
                if os.name == "posix":
                    os.killpg(self.process.pid, signal.SIGKILL)
                else:
                    self.process.kill()
            except OSError:
                pass
        try:
            self.process.wait(timeout=10.0)
        except subprocess.TimeoutExpired:
            pass
        try:
            self.requests.close()
        except OSError:
            pass


def _no_constant(name):
    raise ValueError(f"{name} is not plain data")


def _plain_args(args):
    """A case's inputs as JSON values (arrays as nested lists; floats round-trip exactly)."""
    return [np.asarray(a, dtype=float).tolist() if isinstance(a, (np.ndarray, list, tuple)) else float(a) for a in args]


class Grader:
    """Grades submissions, each in its own workers; :meth:`stop` ends every worker it started."""

    def __init__(self, limits=Limits(), quiet=True):
        self.limits, self.quiet = limits, quiet
        self._live: set = set()
        self._lock = threading.Lock()
        self._stopped = threading.Event()

    def _start(self, path):
        """A fresh worker with ``path`` loaded: (worker, exercise names), or raises LessonError."""
        with self._lock:
            if self._stopped.is_set():
                raise Stopped()
            worker = Worker(self.limits, self.quiet)
            self._live.add(worker)
        try:
            worker.receive(STARTUP_SECONDS)
            worker.send({"load": os.path.abspath(path)})
            reply = worker.receive(self.limits.seconds)
        except TimedOut:
            self._end(worker)
            if self._stopped.is_set():
                raise Stopped() from None
            raise LessonError(
                path, None, f"loading the file ran longer than {self.limits.seconds:g} s (an endless loop?): stopped"
            ) from None
        except WorkerGone as exc:
            self._end(worker)
            if self._stopped.is_set():
                raise Stopped() from None
            raise LessonError(path, None, f"loading the file ended its worker: {exc}") from None
        if "error" in reply:
            self._end(worker)
            line = reply.get("line") if isinstance(reply.get("line"), int) else None
            raise LessonError(path, line, clean(reply["error"]), str(reply.get("details", ""))[:DETAILS_CHARS])
        names = reply.get("loaded")
        if not isinstance(names, list) or not all(isinstance(n, str) and n in exercises.EXERCISES for n in names):
            self._end(worker)
            raise LessonError(path, None, "the worker named exercises that do not exist")
        return worker, names

    def _end(self, worker):
        worker.kill()
        with self._lock:
            self._live.discard(worker)

    def stop(self):
        """Start no new worker, and kill the ones running (Ctrl+C)."""
        with self._lock:
            self._stopped.set()
            live = list(self._live)
        for worker in live:
            worker.kill()

    def grade(self, path):
        """Grade one file: a Graded with every case, or the error that kept the file from loading."""
        path = os.fspath(path)
        began = time.perf_counter()
        graded = Graded(path)
        pending = None  # (index of the file's exercise, Exercise, Case), still to run
        worker = None
        try:
            while pending is None or pending:
                try:
                    worker, names = self._start(path)
                except LessonError as exc:
                    if pending is None:  # the first load: the file is no exercise to grade
                        graded.error = exc
                        break
                    for _, exercise, case in pending:  # a reload after a lost worker: the rest fail with its error
                        graded.cases.append(CaseResult(exercise, exercises.Result(case, False, str(exc.message)), 0.0))
                    break
                if pending is None:
                    if not names:
                        graded.error = LessonError(
                            path, None, "this lesson has no exercises (lesson.exercise(name, function))"
                        )
                        break
                    pending = [
                        (i, exercises.get(n), case) for i, n in enumerate(names) for case in exercises.get(n).cases
                    ]
                while pending:
                    index, exercise, case = pending.pop(0)
                    result, seconds, lost = self._run_case(worker, index, exercise, case)
                    graded.cases.append(CaseResult(exercise, result, seconds))
                    if lost:
                        self._end(worker)
                        worker = None
                        break
        finally:
            if worker is not None:
                self._end(worker)
            graded.seconds = time.perf_counter() - began
        return graded

    def _run_case(self, worker, index, exercise, case):
        """(Result, seconds, whether the worker is lost) of one case."""
        shape = list(exercises.SHAPES[exercise.kind])
        began = time.perf_counter()
        yours = f"your {exercise.name}()"
        try:
            worker.send({"call": 0, "exercise": index, "args": _plain_args(case.args), "shape": shape})
            reply = worker.receive(self.limits.seconds)
        except TimedOut:
            seconds = time.perf_counter() - began
            message = f"{yours} ran longer than {self.limits.seconds:g} s (an endless loop?): stopped"
            return exercises.Result(case, False, message), seconds, True
        except WorkerGone as exc:
            seconds = time.perf_counter() - began
            if self._stopped.is_set():
                raise Stopped() from None
            message = f"{yours} ended the worker process: {exc}; a function returns its answer"
            return exercises.Result(case, False, message), seconds, True
        seconds = time.perf_counter() - began
        if reply.get("answer") != 0:
            return exercises.Result(case, False, "the worker sent an answer to another question"), seconds, True
        if "raised" in reply:
            return exercises.Result(case, False, self._raised(yours, clean(reply["raised"]))), seconds, False
        return exercises.judge_plain(exercise, case, reply.get("report")), seconds, False

    def _raised(self, yours, text):
        if text.startswith("SystemExit"):
            return f"{yours} raised {text}: sys.exit ends a program; a function returns its answer"
        if text.startswith("MemoryError"):
            limit = f" (the limit is {self.limits.memory_mb} MB)" if self.limits.memory_mb else ""
            return f"{yours} ran out of memory{limit}: {text}"
        return f"{yours} raised {text}"

    def grade_all(self, paths, jobs=1, progress=None):
        """Grade every file of ``paths``, ``jobs`` at a time; the Graded in the order of ``paths``.

        ``progress()`` is called once per finished submission."""
        paths = list(paths)
        with ThreadPoolExecutor(max_workers=max(1, min(jobs, len(paths) or 1))) as pool:
            futures = [pool.submit(self.grade, path) for path in paths]
            try:
                for future in as_completed(futures):
                    future.result()
                    if progress is not None:
                        progress()
            except BaseException:
                self.stop()
                for future in futures:
                    future.cancel()
                raise
        return [future.result() for future in futures]
