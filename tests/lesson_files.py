"""The lesson files by number, and a lesson file as a module (its constants and helpers, as a student reads them)."""

import functools
import importlib.util

from subprocess_env import REPO_ROOT

LESSONS = REPO_ROOT / "lessons"


def lesson_file(prefix):
    """lessons/NN_*.py for ``prefix`` "NN"."""
    return next(LESSONS.glob(f"{prefix}_*.py"))


def lesson_module(prefix):
    """The lesson file run as a module (its ``if __name__`` block does not run)."""
    spec = importlib.util.spec_from_file_location(f"lesson_{prefix}", lesson_file(prefix))
    loaded = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(loaded)
    return loaded


@functools.cache
def shared_worker(path):
    """One loaded worker process (viewer.lesson_worker) per lesson file for the whole test run: starting
    one costs its imports and the file's load; the players of one file share it, as they may."""
    from viewer.lesson_worker import LessonWorker

    worker = LessonWorker(path)
    worker.load()
    return worker


def shared_player(path):
    """A new LessonPlayer on the lesson file ``path`` (a Path), on its :func:`shared_worker`."""
    from viewer.lesson_player import LessonPlayer

    return LessonPlayer(path, worker=shared_worker(path.resolve()))


def on_step(prefix, name, t=None):
    """(session, player, step): a session showing the step called ``name`` of lesson ``prefix``, ``t``
    seconds in (default: the step's snapshot moment), the player's errors checked."""
    from viewer.session import Session

    player = shared_player(lesson_file(prefix))
    assert player.error is None, player.error
    index = [step.name for step in player.steps].index(name)
    step = player.steps[index]
    session = Session()
    session.lesson = player
    player.begin(session, index, camera="step")
    t = step.snapshot if t is None else t
    if t:
        session.advance(t)
    assert player.error is None, player.error
    return session, player, step
