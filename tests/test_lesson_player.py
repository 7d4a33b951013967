"""The lesson API and player: steps, keys, the camera rule, reloading, errors; the exports; the CLI."""

import os
import re
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from PIL import Image

from subprocess_env import REPO_ROOT, run_viewer, viewer_env
from viewer import keys
from viewer import rotations as rot
from viewer.lesson import Lesson, Stage
from viewer.lesson_player import LessonError, LessonPlayer, load_lesson
from viewer.modes.interpolate import InterpolateSettings
from viewer.session import Session
from viewer.state import ViewerState
from viewer.ui.panels import UIContext

GOOD = '''
import numpy as np
from viewer.lesson import Lesson

lesson = Lesson("A test lesson", intro="Two steps.")


@lesson.step
def first(s):
    """First: a yaw

    Turn 30 deg about z; this text
    flows onto one line.

    A second paragraph."""
    s.euler("ZYX", 30, 0, 0)
    s.ghost()


@lesson.step(seconds=2)
def second(s, t):
    """Second: a pitch that grows"""
    s.euler("ZYX", 30, 10 * t, 0)
    s.camera(azimuth=80)
    s.say(f"pitch = {10 * t:.1f}")


@lesson.step
def third(s):
    """Third"""
    s.mode("gimbal")
'''


def write(path, text):
    """Write ``text`` and make sure the modification stamp moves (coarse file-system clocks)."""
    before = os.stat(path).st_mtime_ns if os.path.exists(path) else None
    path.write_text(textwrap.dedent(text), encoding="utf-8")
    if before is not None and os.stat(path).st_mtime_ns == before:
        os.utime(path, ns=(before + 10_000_000, before + 10_000_000))
    return path


@pytest.fixture
def lesson_file(tmp_path):
    return write(tmp_path / "lesson.py", GOOD)


def session_on(path, index=0):
    player = LessonPlayer(path)
    session = Session()
    session.lesson = player
    player.begin(session, index, camera="step")
    return session, player


def test_a_step_takes_its_title_and_flowing_text_from_its_docstring(lesson_file):
    lesson = load_lesson(lesson_file)
    first, second, _ = lesson.steps
    assert first.title == "First: a yaw"
    assert first.text == "Turn 30 deg about z; this text flows onto one line.\n\nA second paragraph."
    assert not first.animated and first.snapshot == 0.0
    assert second.animated and second.seconds == 2.0 and second.snapshot == 2.0


@pytest.mark.parametrize(
    "bad, message",
    [
        ("def f(): pass", "takes (s) or (s, t)"),
        ("def f(s, t, u): pass", "takes (s) or (s, t)"),
    ],
)
def test_a_step_with_the_wrong_arguments_is_refused(bad, message):
    namespace = {}
    exec(bad, namespace)
    with pytest.raises(TypeError, match=re.escape(message)):
        Lesson("x").step(namespace["f"])


def test_seconds_need_an_animated_step():
    with pytest.raises(ValueError, match="does not animate"):
        Lesson("x").step(seconds=2)(lambda s: None)
    with pytest.raises(ValueError, match="from 0 to 3600"):
        Lesson("x").step(seconds=-1)(lambda s, t: None)


def test_the_stage_sets_the_state_in_the_panels_units():
    state = ViewerState()
    s = Stage(state)
    s.euler("ZXZ", 40, 60, 30, intrinsic=False)
    assert (state.euler.order, state.euler.intrinsic, state.euler.angles_deg) == ("ZXZ", False, (40.0, 60.0, 30.0))
    s.axis_angle([0, 0, 2], 90)
    np.testing.assert_allclose(state.orientation @ [1, 0, 0], [0, 1, 0], atol=1e-12)
    assert state.euler.angles_deg is None  # the panels re-derive them
    s.mode("interpolate", t=0.25, euler_lerp=False)
    assert state.mode == "interpolate" and state.settings(InterpolateSettings).t == 0.25
    with pytest.raises(ValueError, match="interpolate.t"):
        s.mode("interpolate", t=2.0)  # the state file's own check and message
    with pytest.raises(ValueError, match="unknown field 'gimbal.colour'"):
        s.mode("gimbal", colour="red")
    with pytest.raises(ValueError, match="unknown mode"):
        s.mode("nope")
    with pytest.raises(ValueError, match="not a rotation|rotation"):
        s.orientation = np.diag([1.0, 1.0, -1.0])
    s.camera(azimuth=10, distance=3)
    s.show(grid=False, background="dark")
    assert state.camera.azimuth_deg == 10 and state.camera.distance == 3 and not state.display.show_grid


def test_steps_move_with_next_and_previous_and_stop_at_the_ends(lesson_file):
    session, player = session_on(lesson_file)
    player.previous(session)
    assert player.index == 0
    player.next(session)
    player.next(session)
    player.next(session)
    assert player.index == 2 and session.state.mode == "gimbal"
    player.previous(session)
    assert player.index == 1 and session.state.mode == "explore"


def test_an_animated_step_runs_every_frame_and_stops_at_its_seconds(lesson_file):
    session, player = session_on(lesson_file, 1)
    assert session.animating
    session.advance(0.5)
    np.testing.assert_allclose(session.sync.euler_deg, [30, 5, 0], atol=1e-9)  # the panels follow
    assert session.scene().caption.text.endswith("pitch = 5.0")
    session.advance(5.0)
    assert player.step_time == 2.0 and not session.animating
    np.testing.assert_allclose(session.sync.euler_deg, [30, 20, 0], atol=1e-9)
    player.restart(session)
    assert player.step_time == 0.0


def test_the_class_keeps_its_camera_unless_the_step_sets_one(lesson_file):
    session, player = session_on(lesson_file, 0)
    session.state.camera.elevation_deg = 55.0  # the class orbited
    session.state.display.ui_scale = 2.0  # the instructor made the text big
    player.begin(session, 2)  # sets no camera
    assert session.state.camera.elevation_deg == 55.0 and session.state.display.ui_scale == 2.0
    player.begin(session, 1)  # sets azimuth 80: its view wins
    assert session.state.camera.azimuth_deg == 80.0


def test_the_drawings_and_caption_join_the_modes_scene(lesson_file):
    session, _ = session_on(lesson_file, 0)
    scene = session.scene()
    plain = session.mode.build_scene(session.state, session.settings, 0.0)
    assert len(scene.views[0].items) == len(plain.views[0].items) + 4  # the four ghost cubes
    assert scene.caption.title == "1/3  First: a yaw"
    assert "flows onto one line" in scene.caption.text


def test_the_caption_grows_with_the_instructors_text_size(lesson_file):
    session, _ = session_on(lesson_file, 0)
    small = session.scene().caption.size
    session.scale_text(2.0)  # the + key
    assert session.scene().caption.size == pytest.approx(small * session.state.display.ui_scale)


def test_lesson_keys_step_through_and_leave_the_rest_to_the_mode(lesson_file):
    session, player = session_on(lesson_file)
    ui = UIContext(session=session)
    for key, index in (("space", 1), ("page_down", 2), ("left", 1), ("page_up", 0), ("right", 1)):
        assert keys.press(ui, key)
        assert player.index == index, key
    assert keys.press(ui, "A") and player.paused
    elevation = session.state.camera.elevation_deg
    keys.press(ui, "up")  # still the camera's
    assert session.state.camera.elevation_deg != elevation
    rows = dict(keys.help_rows(session.mode, lesson=True))
    assert rows["space, right, page down"] == "next step of the lesson"
    assert "left/right arrows" not in rows  # the lesson took them: not listed twice
    assert "left/right arrows" in dict(keys.help_rows(session.mode))


def test_saving_the_file_reloads_it_at_the_same_step_and_camera(lesson_file):
    session, player = session_on(lesson_file, 1)
    session.state.camera.elevation_deg = 50.0
    assert not player.reload_if_changed(session)  # nothing changed
    write(lesson_file, GOOD.replace("10 * t", "20 * t"))
    assert player.reload_if_changed(session)
    assert player.index == 1 and session.state.camera.elevation_deg == 50.0
    session.advance(1.0)
    np.testing.assert_allclose(session.sync.euler_deg, [30, 20, 0], atol=1e-9)
    assert player.message.startswith("reloaded lesson.py")


def test_a_broken_save_keeps_the_last_good_lesson_and_says_where(lesson_file):
    session, player = session_on(lesson_file, 1)
    write(lesson_file, GOOD.replace("s.camera(azimuth=80)", "s.camera(azimuth=80"))
    assert not player.reload_if_changed(session)
    assert player.error.path == str(lesson_file) and player.error.line is not None
    assert "SyntaxError" in str(player.error)
    session.advance(0.5)  # the last good lesson runs on
    np.testing.assert_allclose(session.sync.euler_deg, [30, 5, 0], atol=1e-9)
    caption = session.scene().caption
    assert caption.title.startswith("Error in ") and "line" in caption.title
    write(lesson_file, GOOD)
    assert player.reload_if_changed(session) and player.error is None and player.index == 1


def test_an_exception_in_a_step_keeps_the_last_good_picture(lesson_file):
    write(lesson_file, GOOD.replace('s.say(f"pitch = {10 * t:.1f}")', 's.say(f"{1 / (t - 1.0):.1f}")'))
    session, player = session_on(lesson_file, 1)
    session.advance(0.5)
    drawn = session.sync.euler_deg.copy()
    session.advance(0.5)  # t = 1: ZeroDivisionError
    error = player.step_error
    assert error and "ZeroDivisionError" in error.message
    assert error.line == GOOD.splitlines().index('    s.say(f"pitch = {10 * t:.1f}")') + 1
    assert session.scene().caption.title.startswith("Error in")
    assert not session.animating  # a failing animation does not spin the CPU
    np.testing.assert_array_equal(session.sync.euler_deg, drawn)  # the state of t = 0.5, the last good one


def test_a_step_that_fails_as_it_begins_stays_failed_and_leaves_the_state_alone(lesson_file):
    write(lesson_file, GOOD.replace('s.euler("ZYX", 30, 10 * t, 0)', 's.euler("ZYX", 30, 10 * t, 0) if t else 1 / 0'))
    session, player = session_on(lesson_file, 0)
    player.next(session)
    assert player.index == 1 and "ZeroDivisionError" in str(player.error)
    session.advance(0.5)  # at t = 0.5 the step would succeed: it must not run on the first step's state
    assert "ZeroDivisionError" in str(player.error) and not session.animating
    np.testing.assert_allclose(session.sync.euler_deg, [30, 0, 0], atol=1e-9)


def test_a_failing_frame_leaves_the_state_as_the_last_good_frame_made_it(lesson_file):
    write(lesson_file, GOOD.replace("    s.camera(azimuth=80)\n", "    s.camera(azimuth=80)\n    assert t < 1\n"))
    session, player = session_on(lesson_file, 1)
    session.advance(0.5)
    session.advance(0.75)  # sets pitch 12.5, then fails
    assert "AssertionError" in str(player.error)
    np.testing.assert_allclose(
        session.state.orientation, rot.euler_to_matrix(np.radians([30, 5, 0]), "ZYX"), atol=1e-12
    )
    np.testing.assert_allclose(session.sync.euler_deg, [30, 5, 0], atol=1e-9)


def test_after_its_last_frame_or_paused_a_step_leaves_the_state_to_the_class(lesson_file):
    session, player = session_on(lesson_file, 1)
    session.advance(3.0)  # past seconds = 2: the last call was at t = 2
    session.sync.set_euler([60, 0, 0])
    session.advance(0.5)
    np.testing.assert_allclose(session.sync.euler_deg, [60, 0, 0], atol=1e-9)
    player.restart(session)
    player.paused = True
    session.sync.set_euler([70, 0, 0])
    session.advance(0.5)
    np.testing.assert_allclose(session.sync.euler_deg, [70, 0, 0], atol=1e-9)
    assert player.step_time == 0.0


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda s: s.axis((0, 0, 0)), "must not be the zero vector"),
        (lambda s: s.label("x", (np.nan, 0, 0)), "must be finite"),
        (lambda s: s.line([[0, 0, 0], [np.inf, 0, 0]]), "must be finite"),
        (lambda s: s.camera(distance=-1), "camera.distance"),
        (lambda s: s.camera(elevation=120), "camera.elevation_deg"),
        (lambda s: s.body(np.full((3, 3), np.nan)), "must be finite"),
    ],
)
def test_the_stage_refuses_what_the_renderer_could_not_draw(call, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        call(Stage(ViewerState()))


def test_an_unguarded_main_call_does_nothing_when_the_viewer_loads_the_file(tmp_path):
    path = write(tmp_path / "unguarded.py", GOOD + "\nlesson.main()\n")
    assert load_lesson(path).title == "A test lesson"


@pytest.mark.parametrize(
    "text, message",
    [
        ("x = 1\n", "defines no Lesson"),
        ("from viewer.lesson import Lesson\na = Lesson('a')\nb = Lesson('b')\n", "2 Lessons and none named 'lesson'"),
        ("from viewer.lesson import Lesson\nlesson = Lesson('a')\n", "has no steps"),
        ("import nope_not_a_module\n", "line 1: ModuleNotFoundError"),
        ("import sys\nsys.exit(3)\n", "line 2: SystemExit"),
    ],
)
def test_a_lesson_that_cannot_load_names_the_file_and_the_line(tmp_path, text, message):
    path = write(tmp_path / "broken.py", text)
    with pytest.raises(LessonError, match=message) as info:
        load_lesson(path)
    assert str(info.value).startswith(str(path))


def test_a_missing_lesson_file_is_a_lesson_error(tmp_path):
    with pytest.raises(LessonError, match="no such lesson file"):
        load_lesson(tmp_path / "nope.py")
    player = LessonPlayer(tmp_path / "nope.py")  # the window opens and waits for the file
    assert player.lesson is None and player.error
    session = Session()
    session.lesson = player
    assert session.scene().caption.title.startswith("Error in")
    write(tmp_path / "nope.py", GOOD)
    assert player.reload_if_changed(session) and player.index == 0 and player.lesson.title == "A test lesson"


# --------------------------------------------------------------------------
# Headless exports
# --------------------------------------------------------------------------


def test_snapshot_writes_one_png_per_step_and_handout_a_page_of_captions(lesson_file, tmp_path):
    result = run_viewer("lesson", lesson_file, "--snapshot", tmp_path / "slides", "--size", "160x120")
    assert result.returncode == 0, result.stderr
    names = sorted(os.listdir(tmp_path / "slides"))
    assert names == ["01-first.png", "02-second.png", "03-third.png"]
    assert Image.open(tmp_path / "slides" / names[0]).size == (160, 120)
    result = run_viewer("lesson", lesson_file, "--handout", tmp_path / "handout", "--size", "160x120")
    assert result.returncode == 0, result.stderr
    page = (tmp_path / "handout" / "handout.md").read_text()
    assert page.startswith("# A test lesson\n\nTwo steps.")
    for title, image in (("1. First: a yaw", "01-first.png"), ("2. Second: a pitch that grows", "02-second.png")):
        assert f"## {title}" in page and f"]({image})" in page
        assert (tmp_path / "handout" / image).exists()
    assert "pitch = 20.0" in page  # the notes of the step's picture (t = its seconds)


def test_record_writes_a_gif_of_the_steps_animation_with_its_frames_and_duration(lesson_file, tmp_path):
    gif = tmp_path / "pitch.gif"
    result = run_viewer(
        "lesson", lesson_file, "--record", gif, "--step", 2, "--seconds", 1.5, "--fps", 10, "--size", "96x72"
    )
    assert result.returncode == 0, result.stderr
    assert "wrote" in result.stdout and "15 frames" in result.stdout
    image = Image.open(gif)
    durations = []
    for index in range(image.n_frames):
        image.seek(index)
        durations.append(image.info["duration"])
    assert image.n_frames == 15 and sum(durations) == 1500 and image.size == (96, 72)
    assert image.info.get("loop") == 0


def test_gif_delays_keep_to_the_clock_at_any_fps():
    from viewer.lesson_export import gif_delays_ms

    for fps, frames in ((30, 90), (7, 21), (20, 60)):
        delays = gif_delays_ms(frames, fps)
        assert all(d % 10 == 0 and d >= 10 for d in delays)
        assert abs(sum(delays) - 1000 * frames / fps) <= 5


def test_a_broken_lesson_exits_2_with_file_line_and_message_on_one_line(lesson_file, tmp_path):
    write(lesson_file, GOOD.replace("s.ghost()", "s.ghost(undefined_name)"))
    out = tmp_path / "out"
    result = run_viewer("lesson", lesson_file, "--snapshot", out)
    assert result.returncode == 2
    line = GOOD.splitlines().index("    s.ghost()") + 1
    assert result.stderr == f"error: {lesson_file}, line {line}: NameError: name 'undefined_name' is not defined\n"
    assert not out.exists() or not os.listdir(out)  # nothing half-written
    result = run_viewer("lesson", lesson_file, "--snapshot", out, "--traceback")
    assert result.returncode == 2 and "Traceback (most recent call last)" in result.stderr


@pytest.mark.parametrize(
    "args, message",
    [
        (["--record", "x.gif"], "--record needs --step N"),
        (["--record", "x.gif", "--step", "1", "--fps", "80"], "--fps must be from 1 to 50"),
        (["--fps", "10"], "--seconds and --fps go with --record"),
        (["--snapshot", "out", "--step", "2"], "--step, --seconds and --fps go with --record"),
        (["--record", "/no/such/folder/x.gif", "--step", "1"], "the folder /no/such/folder does not exist"),
    ],
)
def test_bad_export_options_exit_2_with_one_line(lesson_file, tmp_path, args, message, capsys, monkeypatch):
    from viewer.cli import main

    # In-process: these fail before any GL context is made (a second EGL context made and
    # released in this process would take the tests' shared one down with it).
    monkeypatch.chdir(tmp_path)
    assert main(["lesson", str(lesson_file), *args]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1, err
    assert not (tmp_path / "x.gif").exists() and not (tmp_path / "out").exists()


def test_recording_a_step_the_lesson_does_not_have_exits_2(lesson_file, tmp_path):
    result = run_viewer("lesson", lesson_file, "--record", "x.gif", "--step", 9, cwd=tmp_path)
    assert result.returncode == 2 and result.stderr == f"error: {lesson_file}: --step must be from 1 to 3, got 9\n"
    assert not (tmp_path / "x.gif").exists()


def test_running_a_lesson_file_as_a_script_is_the_lesson_command(tmp_path):
    result = subprocess.run(
        [
            sys.executable,
            str(REPO_ROOT / "lessons" / "01_orientation_vs_rotation.py"),
            "--snapshot",
            tmp_path / "out",
            "--size",
            "96x72",
        ],
        env=viewer_env(),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    assert len(os.listdir(tmp_path / "out")) == len(
        load_lesson(REPO_ROOT / "lessons" / "01_orientation_vs_rotation.py").steps
    )


def test_the_lesson_window_without_a_display_says_what_to_do(lesson_file):
    env = viewer_env()
    for name in ("DISPLAY", "WAYLAND_DISPLAY"):
        env.pop(name, None)
    result = subprocess.run(
        [sys.executable, "-m", "viewer", "lesson", str(lesson_file)],
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert result.returncode == 2 and "--snapshot DIR" in result.stderr and "Traceback" not in result.stderr
