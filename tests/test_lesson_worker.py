"""Lesson code in its own process (viewer.lesson_worker): time limits, exits, crashes, patches, chdir, reuse.

The window's side (an endless step, the frame counter running on, the fix
reloading) is in tests/test_lesson_window.py, under Xvfb.
"""

import os
import sys

import numpy as np
import pytest

from subprocess_env import run_viewer
from viewer import rotations as rot
from viewer.lesson_player import LessonPlayer
from viewer.lesson_worker import STEP_TIME_LIMIT, LessonError, LessonWorker
from viewer.session import Session

HEAD = '''
import os
import signal
import sys

import numpy as np
from viewer import rotations as rot
from viewer.lesson import Lesson

lesson = Lesson("Worker lesson")


@lesson.step
def fine(s):
    """A good step"""
    s.euler("ZYX", 10, 0, 0)
'''

BAD_STEPS = {
    "loop": "while True:\n        pass",
    "sys.exit": "sys.exit(0)",
    "os._exit": "os._exit(0)",
    "segfault": "os.kill(os.getpid(), signal.SIGSEGV)",
    "KeyboardInterrupt": "raise KeyboardInterrupt",
}


def lesson_with(body, animated=False):
    """The lesson HEAD plus a second step running ``body``."""
    arguments = "s, t" if animated else "s"
    return HEAD + f'\n\n@lesson.step\ndef bad({arguments}):\n    """The bad step"""\n    {body}\n'


def line_of(text, body):
    return text.splitlines().index(f"    {body}") + 1


def write(path, text):
    """Write ``text`` and make sure the modification stamp moves (coarse file-system clocks)."""
    before = os.stat(path).st_mtime_ns if os.path.exists(path) else None
    path.write_text(text, encoding="utf-8")
    if before is not None and os.stat(path).st_mtime_ns == before:
        os.utime(path, ns=(before + 10_000_000, before + 10_000_000))
    return path


def on(path, index=0, **options):
    player = LessonPlayer(path, **options)
    session = Session()
    session.lesson = player
    player.begin(session, index, camera="step")
    return session, player


# --------------------------------------------------------------------------
# Headless: the export stops with one line, exit code 2, nothing written
# --------------------------------------------------------------------------


def test_an_endless_step_stops_the_snapshot_at_the_time_limit_with_one_line(tmp_path):
    write(tmp_path / "loop.py", lesson_with(BAD_STEPS["loop"]))
    result = run_viewer("lesson", "loop.py", "--snapshot", "slides", "--size", "64x48", cwd=tmp_path)
    assert result.returncode == 2
    assert result.stderr == f"error: loop.py: step 2 ran longer than {STEP_TIME_LIMIT:g} s\n"
    assert not (tmp_path / "slides").exists()


def test_the_step_time_limit_is_an_option_and_checked(tmp_path):
    write(tmp_path / "loop.py", lesson_with(BAD_STEPS["loop"], animated=True).replace("while True", "while t > 0"))
    gif = tmp_path / "bad.gif"
    result = run_viewer(
        "lesson", "loop.py", "--record", gif, "--step", 2, "--fps", 10, "--size", "64x48", "--step-time-limit", 0.5,
        cwd=tmp_path,
    )  # fmt: skip
    assert result.returncode == 2  # after the progress bar's first frame, one line
    assert result.stderr.splitlines()[-1] == "error: loop.py: step 2 ran longer than 0.5 s"
    assert not gif.exists()
    for bad in ("0", "-1", "nan", "inf", "soon"):
        result = run_viewer("lesson", "loop.py", "--snapshot", "out", "--step-time-limit", bad, cwd=tmp_path)
        assert result.returncode == 2 and "--step-time-limit" in result.stderr and result.stderr.count("\n") == 1
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    "kind, message",
    [
        ("sys.exit", "line {line}: SystemExit: 0"),
        ("os._exit", "step 2 ended the lesson's process (it exited with code 0: a lesson cannot end the viewer)"),
        ("segfault", "step 2 ended the lesson's process (it crashed: SIGSEGV)"),
        ("KeyboardInterrupt", "line {line}: KeyboardInterrupt"),
    ],
)
def test_a_step_that_exits_or_crashes_is_its_error_exit_2_nothing_written(tmp_path, kind, message):
    if kind == "segfault" and sys.platform == "win32":
        pytest.skip("no SIGSEGV to send on Windows")  # pragma: no cover
    text = lesson_with(BAD_STEPS[kind])
    write(tmp_path / "bad.py", text)
    message = message.format(line=line_of(text, BAD_STEPS[kind]))
    result = run_viewer("lesson", "bad.py", "--snapshot", "slides", "--size", "64x48", cwd=tmp_path)
    assert result.returncode == 2, result.stderr
    assert result.stderr.startswith(f"error: bad.py{',' if 'line' in message else ':'} ") and message in result.stderr
    assert result.stderr.count("\n") == 1, result.stderr
    assert not (tmp_path / "slides").exists()


def test_a_lesson_that_changes_folder_writes_where_the_command_started(tmp_path):
    (tmp_path / "elsewhere").mkdir()
    write(tmp_path / "moving.py", HEAD.replace("import os\n", "import os\nos.chdir('elsewhere')\n"))
    result = run_viewer("lesson", "moving.py", "--snapshot", "slides", "--size", "64x48", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert os.listdir(tmp_path / "slides") == ["01-fine.png"]
    assert not os.listdir(tmp_path / "elsewhere")


# --------------------------------------------------------------------------
# The player: the worker's errors, recovering, reloads as fresh workers
# --------------------------------------------------------------------------

PATCHING = (
    HEAD
    + '''
ORIGINAL = rot.rot_x
rot.rot_x = lambda angle: np.eye(3)  # a lesson that "fixes" the library
os.chdir(FOLDER)


@lesson.step
def report(s):
    """What the library is here"""
    os.chdir(FOLDER)
    s.say(f"rot_x patched: {rot.rot_x(np.pi / 2)[1, 1] == 1.0}")
'''
)


def test_a_patch_and_a_chdir_in_a_lesson_stay_in_its_process_and_go_with_the_reload(tmp_path, monkeypatch):
    (tmp_path / "sub").mkdir()
    monkeypatch.chdir(tmp_path)
    original = rot.rot_x
    path = write(tmp_path / "patching.py", PATCHING.replace("FOLDER", repr(str(tmp_path / "sub"))))
    session, player = on("patching.py", 1)  # relative: as the command line names it
    assert player.error is None and player.notes == ["rot_x patched: True"]  # the patch works in its process
    assert rot.rot_x is original and os.getcwd() == str(tmp_path)  # and in its process only
    first = player.worker
    write(
        path, path.read_text().replace('rot.rot_x = lambda angle: np.eye(3)  # a lesson that "fixes" the library', "")
    )
    assert player.reload_if_changed(session), "a chdir in the lesson must not stop the reload"
    assert player.error is None and player.notes == ["rot_x patched: False"]  # a fresh process: the patch is gone
    assert player.worker is not first and not first.alive
    assert os.getcwd() == str(tmp_path)


def test_an_endless_step_in_the_player_is_its_error_and_the_other_steps_still_run(tmp_path):
    path = write(tmp_path / "loop.py", lesson_with(BAD_STEPS["loop"]))
    session, player = on(path, 0, time_limit=0.5)
    assert player.error is None and player.worker.starts == 1
    player.next(session)
    assert player.index == 1 and str(player.error) == f"{path}: step 2 ran longer than 0.5 s"
    np.testing.assert_allclose(session.sync.euler_deg, [10, 0, 0], atol=1e-9)  # the last good state stays
    assert session.scene().caption.title.startswith("Error in")
    player.previous(session)  # a fresh worker runs step 1 again
    assert player.error is None and player.index == 0 and player.worker.starts == 2
    write(path, lesson_with('s.euler("ZYX", 40, 0, 0)'))
    assert player.reload_if_changed(session) and player.index == 0
    player.next(session)
    assert player.error is None
    np.testing.assert_allclose(session.sync.euler_deg, [40, 0, 0], atol=1e-9)


def test_an_endless_load_is_the_files_error(tmp_path):
    path = write(tmp_path / "slow.py", "while True:\n    pass\n")
    worker = LessonWorker(path, time_limit=0.5, load_time_limit=0.5)
    with pytest.raises(LessonError, match=r"loading the file ran longer than 0\.5 s"):
        worker.load()
    assert not worker.alive


def test_one_worker_serves_every_frame_and_step_of_a_load_and_the_class_changes_reach_it(tmp_path):
    text = lesson_with('s.say(f"azimuth {s.state.camera.azimuth_deg:g} at {t:g}")', animated=True)
    path = write(tmp_path / "frames.py", text.replace('"""The bad step"""', '"""Frames"""'))
    session, player = on(path, 1)
    for _ in range(20):
        session.advance(0.05)
    assert player.notes == ["azimuth 65 at 1"] and player.worker.starts == 1
    session.state.camera.azimuth_deg = 30.0  # the class orbits during the animation: the step sees it
    session.advance(0.05)
    assert player.notes == ["azimuth 30 at 1.05"] and player.worker.starts == 1
    player.previous(session)
    player.next(session)
    assert player.worker.starts == 1 and player.error is None


def test_a_state_the_step_changed_past_the_stages_checks_is_its_error(tmp_path):
    path = write(tmp_path / "bad_state.py", lesson_with("s.state.camera.distance = -5.0"))
    session, player = on(path, 1)
    assert player.error is not None and "camera.distance" in str(player.error)
    assert session.state.camera.distance > 0


def test_the_pages_state_the_time_limits_the_worker_keeps():
    from subprocess_env import REPO_ROOT
    from viewer.lesson_worker import LOAD_TIME_FACTOR, LOAD_TIME_LIMIT

    def page(name):
        return " ".join((REPO_ROOT / "docs" / name).read_text(encoding="utf-8").split())

    assert f"runs longer than {STEP_TIME_LIMIT:g} seconds" in page("lessons.md")
    assert f"loading the file may take {LOAD_TIME_LIMIT:g})" in page("lessons.md")
    assert (
        f"(default {STEP_TIME_LIMIT:g}; loading the file may take {LOAD_TIME_FACTOR:g} times as long, "
        f"{LOAD_TIME_LIMIT:g} s at least)" in page("command-line.md")
    )
    assert LOAD_TIME_LIMIT >= LOAD_TIME_FACTOR * STEP_TIME_LIMIT  # so "may take 10" holds at the default
