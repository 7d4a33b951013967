"""UI scale 2 in the real window (Xvfb): a lesson's label and caption as tall as in the headless pictures.

The window and ``lesson --snapshot --ui-scale 2`` draw the same session through
the same renderer, so at the same scene size their label boxes and caption
bands must measure the same; both are about twice those at UI scale 1
(tests/test_lecture_scale.py measures that headless).
"""

import sys

import numpy as np
import pytest

import window_driver as wd
from test_lecture_scale import LABEL_LESSON, _band, _label_box
from viewer.lesson_export import render_steps

pytestmark = pytest.mark.skipif(sys.platform != "linux", reason="the window tests drive Xvfb: Linux only")

xserver = wd.xserver  # the module's Xvfb (a pytest fixture)
running_viewer = wd.running_viewer


def test_at_ui_scale_2_the_windows_lesson_label_and_caption_measure_as_headless(xserver, tmp_path, headless):
    path = tmp_path / "label_lesson.py"
    path.write_text(LABEL_LESSON)
    with running_viewer(xserver, tmp_path, "lesson", path, "--ui-scale", "2", "--hide-panels") as viewer:
        status = viewer.wait_frames(4)
        assert status["state"]["display"]["ui_scale"] == 2.0 and status["panel_width"] == 0, status
        window = wd.scene_crop(viewer.capture(), status)
        viewer.assert_clean_exit()
    size = tuple(status["window_size"])
    _, pictures = render_steps(headless, path, size, ui_scale=2.0)
    picture = pictures[0][1]
    assert window.shape == picture.shape, (window.shape, picture.shape)
    (box, cap), (box_h, cap_h) = _label_box(window), _label_box(picture)
    assert box >= 40 and abs(box - box_h) <= 1 and abs(cap - cap_h) <= 1, (box, box_h, cap, cap_h)
    assert abs(int(_band(window).sum()) - int(_band(picture).sum())) <= 1
    assert np.count_nonzero(np.abs(window.astype(int) - picture).max(axis=-1) > 40) < 0.002 * window[..., 0].size
