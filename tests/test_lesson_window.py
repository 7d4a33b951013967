"""A lesson in the real window under Xvfb: the presenter's keys, a broken save, the fix, the same step and camera."""

import numpy as np
import pytest

import window_driver as wd

LESSON = '''
from viewer.lesson import Lesson

lesson = Lesson("Window lesson")


@lesson.step
def first(s):
    """First step

    The cubes at yaw 10."""
    s.euler("ZYX", 10, 0, 0)


@lesson.step
def second(s):
    """Second step

    The cubes at yaw 20."""
    s.euler("ZYX", 20, 0, 0)


@lesson.step
def third(s):
    """Third step"""
    s.euler("ZYX", 30, 0, 0)


if __name__ == "__main__":
    lesson.main()
'''


xserver = wd.xserver  # the module's Xvfb (a pytest fixture)
lesson_window = wd.running_viewer  # a started, focused viewer, killed at the end


def step_of(status):
    return status["lesson"]["step"]


def red_caption_pixels(image, status):
    """How many strongly red pixels the bottom quarter of the scene view holds (an error's title)."""
    x, y, w, h = status["scene_viewport"]
    ratio = status["framebuffer_size"][0] / status["window_size"][0]
    x0, top = int(x / ratio), int((status["framebuffer_size"][1] - y - h * 0.25) / ratio)
    band = image[top:, x0:].astype(int)
    return int(np.count_nonzero((band[..., 0] > 150) & (band[..., 1] < 70) & (band[..., 2] < 70)))


def test_presenter_keys_step_through_and_a_broken_save_is_shown_then_fixed_at_the_same_step(xserver, tmp_path):
    path = tmp_path / "lesson.py"
    path.write_text(LESSON, encoding="utf-8")
    with lesson_window(xserver, tmp_path, "lesson", "lesson.py", "--size", "900x600") as viewer:
        status = viewer.wait_until(lambda s: s["lesson"]["title"] == "Window lesson", after=0, what="the lesson")
        assert step_of(status) == 0 and status["euler_deg"][0] == pytest.approx(10)
        # space, page down, page up, left, right: what a presenter's clicker sends
        for key, step in (("space", 1), ("Next", 2), ("Prior", 1), ("Left", 0), ("Right", 1)):
            frame = viewer.frame()
            viewer.key(key)
            status = viewer.wait_until(
                lambda s, step=step: step_of(s) == step, after=frame, what=f"step {step} after {key}"
            )
        assert status["euler_deg"][0] == pytest.approx(20)
        frame = viewer.frame()
        viewer.key("Up")  # the class moves the camera
        status = viewer.wait_until(
            lambda s: s["state"]["camera"]["elevation_deg"] != 20.0, after=frame, what="the camera to move"
        )
        camera = status["state"]["camera"]

        path.write_text(LESSON.replace('s.euler("ZYX", 20, 0, 0)', 's.euler("ZYX", 20, 0, 0'), encoding="utf-8")
        status = viewer.wait_until(
            lambda s: "SyntaxError" in s["lesson"]["error"], after=viewer.frame(), what="the syntax error to show"
        )
        assert status["lesson"]["error"].startswith("lesson.py, line ")
        assert step_of(status) == 1 and status["state"]["camera"] == camera  # the last good lesson runs on
        assert red_caption_pixels(viewer.capture(), status) > 200, "the error's title is drawn in red"

        path.write_text(LESSON.replace('s.euler("ZYX", 20, 0, 0)', 's.euler("ZYX", 25, 0, 0)'), encoding="utf-8")
        status = viewer.wait_until(
            lambda s: s["lesson"]["error"] == "" and s["lesson"]["message"].startswith("reloaded"),
            after=viewer.frame(),
            what="the fixed file to reload",
        )
        assert step_of(status) == 1 and status["state"]["camera"] == camera
        assert status["euler_deg"][0] == pytest.approx(25)
        assert red_caption_pixels(viewer.capture(), status) < 20

        # A step that raises: its error shows, the window runs on, the step before still works.
        path.write_text(LESSON.replace('s.euler("ZYX", 30, 0, 0)', "s.euler('ZYX', 30, 0, 0) / 0"), encoding="utf-8")
        reloads = status["lesson"]["reloads"]
        viewer.wait_until(
            lambda s: s["lesson"]["reloads"] > reloads, after=viewer.frame(), what="the second save to reload"
        )  # (its message may read the same second)
        frame = viewer.frame()
        viewer.key("Right")
        status = viewer.wait_until(lambda s: "TypeError" in s["lesson"]["error"], after=frame, what="the step's error")
        line = LESSON.splitlines().index('    s.euler("ZYX", 30, 0, 0)') + 1
        assert step_of(status) == 2 and status["lesson"]["error"].startswith(f"lesson.py, line {line}: ")
        frame = viewer.frame()
        viewer.key("Left")
        viewer.wait_until(
            lambda s: step_of(s) == 1 and not s["lesson"]["error"], after=frame, what="the step before to show"
        )
        viewer.assert_clean_exit()


def test_a_lesson_window_opens_at_the_step_asked_for(xserver, tmp_path):
    (tmp_path / "lesson.py").write_text(LESSON, encoding="utf-8")
    with lesson_window(
        xserver, tmp_path, "lesson", "lesson.py", "--step", "3", "--size", "640x400", "--exit-after-frames", "8"
    ) as viewer:
        status = viewer.wait_until(lambda s: True, after=0, min_frames=1, what="a frame")
        assert step_of(status) == 2 and status["euler_deg"][0] == pytest.approx(30)
        assert viewer.proc.wait(30) == 0


ENDLESS = '''
from viewer.lesson import Lesson

lesson = Lesson("Endless lesson")


@lesson.step
def first(s):
    """First step"""
    s.euler("ZYX", 10, 0, 0)


@lesson.step
def spin(s, t):
    """A step that never returns after its first frame"""
    s.euler("ZYX", 20, 0, 0)
    while t > 0:
        pass
'''


def test_an_endless_step_is_stopped_the_window_runs_on_and_the_fixed_file_reloads(xserver, tmp_path):
    path = tmp_path / "endless.py"
    path.write_text(ENDLESS, encoding="utf-8")
    args = ("lesson", "endless.py", "--size", "480x320", "--step-time-limit", "1")
    with lesson_window(xserver, tmp_path, *args) as viewer:
        viewer.wait_until(lambda s: s["lesson"]["title"] == "Endless lesson", after=0, what="the lesson")
        frame = viewer.frame()
        viewer.key("Right")  # step 2 begins well (t = 0), then its next frame loops
        status = viewer.wait_until(
            lambda s: s["lesson"]["error"] == "endless.py: step 2 ran longer than 1 s",
            after=frame,
            what="the endless step to be stopped",
        )
        assert step_of(status) == 1 and status["euler_deg"][0] == pytest.approx(20)  # its last good frame
        viewer.wait_frames(5, after=status["frame"])  # the window's frame counter runs on
        assert red_caption_pixels(viewer.capture(), viewer.status()) > 100, "the error's title is drawn in red"

        path.write_text(ENDLESS.replace("while t > 0:\n        pass", 's.say("fixed")').replace(", 20,", ", 25,"))
        status = viewer.wait_until(
            lambda s: s["lesson"]["error"] == "" and s["lesson"]["reloads"] == 1,
            after=viewer.frame(),
            what="the fixed file to reload",
        )
        assert step_of(status) == 1 and status["euler_deg"][0] == pytest.approx(25)
        viewer.assert_clean_exit()
