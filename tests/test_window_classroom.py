"""The window as an instructor uses it in front of a class (Xvfb, real X input through xdotool).

Typing works as in any form (Tab and a click elsewhere commit, a row is
applied as a row), Esc never quits by surprise, the orientation resets with
a key, Tab hides the panels, and the wheel goes to what the pointer is over.
"""

import numpy as np
import pytest

import window_driver as wd
from viewer import rotations as rot
from viewer.state import lecture_orientation

xserver = wd.xserver  # the module's Xvfb (a pytest fixture)
running_viewer = wd.running_viewer


pointer_to_view = wd.pointer_to_view


def layout(viewer, status):
    pointer_to_view(viewer, status)  # no hover highlight in the panel
    sections = wd.panel_layout(viewer.capture(), status["panel_width"])
    assert len(sections) >= 3, f"cannot find the panel sections in the window picture: {sections}"
    return sections


def axis_of(status):
    return rot.matrix_to_axis_angle(wd.orientation(status))


def test_a_row_is_typed_field_by_field_with_tab_and_applied_once_as_a_row(xserver, tmp_path):
    """Typing the axis (1, 1, 1) with Tab between the fields gives (0.577, 0.577, 0.577): the row is
    normalised once, when Tab leaves it, not after each component."""
    with running_viewer(xserver, tmp_path) as viewer:
        s0 = viewer.status()
        u0, angle0 = axis_of(s0)
        top, bottom, left, right = layout(viewer, s0)[1][2][0]  # Axis-angle: the axis row
        third = (right - left) / 3.0
        viewer.move(left + third / 2, (top + bottom) / 2)
        viewer.wait_frames(2)
        viewer.button("click")
        viewer.wait_frames(2)
        viewer.key("ctrl+a")
        viewer.type_text("1")
        for _ in range(2):
            before = viewer.frame()
            viewer.key("Tab")  # the next field of the row, its text selected; the row keeps a draft
            typing = viewer.wait_until(
                lambda s: s["drafts"] == ["axis"],
                after=before,
                what="Tab to keep the typed component in the row's draft",
            )
            typing = viewer.wait_frames(15)  # longer than a row waits for its next field
            assert typing["drafts"] == ["axis"], typing["drafts"]
            np.testing.assert_array_equal(
                wd.orientation(typing), wd.orientation(s0), err_msg="a component was applied before the row was left"
            )
            viewer.type_text("1")
        before = viewer.frame()
        viewer.key("Tab")  # out of the row: it is committed
        s1 = viewer.wait_until(
            lambda s: not s["drafts"] and not np.allclose(wd.orientation(s), wd.orientation(s0)),
            after=before,
            what="the axis row to be applied when Tab left it",
        )
        u1, angle1 = axis_of(s1)
        np.testing.assert_allclose(u1, np.ones(3) / np.sqrt(3.0), atol=1e-6)
        assert angle1 == pytest.approx(angle0, abs=1e-6), "the angle changed with the axis"
        assert s1["errors"] == {}, s1["errors"]

        # A typed field is committed by a click elsewhere too (here: in the 3D view).
        top, bottom, left, right = layout(viewer, s1)[2][2][0]  # Rotation vector: the v row
        viewer.move(left + (right - left) / 6, (top + bottom) / 2)
        viewer.wait_frames(2)
        viewer.button("click")
        viewer.wait_frames(2)
        viewer.key("ctrl+a")
        viewer.type_text("0")
        viewer.wait_frames(3)
        np.testing.assert_array_equal(
            wd.orientation(viewer.status()),
            wd.orientation(s1),
            err_msg="typing applied the value before the field was left",
        )
        before = viewer.frame()
        viewer.move(*wd.scene_view_center(s1))
        viewer.button("click")
        s2 = viewer.wait_until(
            lambda s: not s["drafts"] and not np.allclose(wd.orientation(s), wd.orientation(s1)),
            after=before,
            what="the rotation vector row to be applied by a click in the view",
        )
        v1 = np.degrees(rot.matrix_to_rotvec(wd.orientation(s1)))
        # x typed as 0; y and z as they were (imgui's fields hold single precision)
        expected = rot.rotvec_to_matrix(np.radians([0.0, *v1[1:].astype(np.float32)]))
        np.testing.assert_allclose(wd.orientation(s2), expected, atol=1e-6)

        # The reset key and the reset button bring back the lecture's orientation.
        viewer.key("3")
        s3 = viewer.wait_until(
            lambda s: not np.allclose(wd.orientation(s), wd.orientation(s2)), after=s2["frame"], what="key 3 to turn"
        )
        viewer.key("0")
        s4 = viewer.wait_until(
            lambda s: np.allclose(wd.orientation(s), lecture_orientation(), atol=1e-12),
            after=s3["frame"],
            what="key 0 to reset the orientation",
        )
        np.testing.assert_allclose(s4["euler_deg"], [30.0, 30.0, 0.0], atol=1e-9)
        viewer.assert_clean_exit()


def test_tab_hides_the_panels_and_the_wheel_over_them_never_zooms(xserver, tmp_path):
    with running_viewer(xserver, tmp_path) as viewer:
        s0 = pointer_to_view(viewer, viewer.status())
        width = s0["window_size"][0]
        viewer.key("Tab")
        s1 = viewer.wait_until(lambda s: not s["panels_shown"], after=s0["frame"], what="Tab to hide the panels")
        s1 = viewer.wait_frames(3)
        assert s1["panel_width"] == 0 and s1["scene_viewport"] == [0, 0, *s1["framebuffer_size"]], s1
        viewer.key("Tab")
        s2 = viewer.wait_until(
            lambda s: s["panels_shown"] and s["scene_viewport"][0] == 460,
            after=s1["frame"],
            what="Tab to show the panels again",
        )
        distance = s2["state"]["camera"]["distance"]

        # Every cube of the default view shows, right of the panel, where the camera math puts it.
        image = wd.scene_crop(viewer.capture(), s2)
        for name, (_centre, _, lo, hi, _) in wd.expected_cubes(s2).items():
            if name == "gray":
                continue
            box = image[max(int(lo[1]), 0) : int(hi[1]) + 1, max(int(lo[0]), 0) : int(hi[0]) + 1]
            assert wd.colour_mask(box, name).sum() > 200, f"the {name} cube does not show in the default view"

        # << collapse folds the column to a strip, > opens it; dragging its right edge resizes it.
        viewer.move(40, 40)
        viewer.wait_frames(2)
        viewer.button("click")
        s_strip = viewer.wait_until(lambda s: s["panels_collapsed"], after=s2["frame"], what="<< collapse")
        s_strip = viewer.wait_frames(3)
        assert s_strip["panel_width"] == 34 and s_strip["scene_viewport"][0] == 34, s_strip["scene_viewport"]
        viewer.move(16, 14)
        viewer.wait_frames(2)
        viewer.button("click")
        s_open = viewer.wait_until(lambda s: not s["panels_collapsed"], after=s_strip["frame"], what="> to open")
        viewer.drag((454, 794), (554, 794), steps=5)  # the resize grip in the column's bottom-right corner
        s_wide = viewer.wait_until(
            lambda s: s["panel_width"] > 500, after=s_open["frame"], what="dragging the edge to widen the panel"
        )
        assert 540 <= s_wide["panel_width"] <= 576 and s_wide["scene_viewport"][0] == s_wide["panel_width"], s_wide
        assert s_wide["state"]["camera"] == s2["state"]["camera"], "dragging the panel's edge moved the camera"

        # From the view into the panel and the wheel at once, in one xdotool call: no frame in between,
        # so imgui's want_capture_mouse is still the view's.  The position decides: the panel scrolls.
        s2 = viewer.wait_frames(3)
        x, y = s2["panel_width"] * 0.5, 400
        viewer.x.xdotool("mousemove", "--window", viewer.window, str(int(x)), str(y), "click", "5", "click", "5")
        s3 = viewer.wait_frames(6)
        assert s3["state"]["camera"]["distance"] == distance, "the wheel over the panel zoomed the camera"
        # ... and back over the view it zooms.
        cx, cy = wd.scene_view_center(s3)
        viewer.x.xdotool("mousemove", "--window", viewer.window, str(int(cx)), str(int(cy)), "click", "4")
        viewer.wait_until(
            lambda s: s["state"]["camera"]["distance"] < distance,
            after=s3["frame"],
            what="the wheel over the view to zoom",
        )
        assert width == 1280
        viewer.assert_clean_exit()


def test_esc_leaves_fullscreen_first_and_quits_only_when_pressed_twice(xserver, tmp_path):
    """Also: a shipped example opens by name, and ctrl+S saves a copy beside the class, not over it."""
    from viewer.state_file import EXAMPLES_DIR

    shipped = (EXAMPLES_DIR / "arbitrary-axis.json").read_bytes()
    with running_viewer(xserver, tmp_path, "--fullscreen", "--state", "arbitrary-axis") as viewer:
        s0 = viewer.wait_until(lambda s: s["fullscreen"], after=0, what="the window to open fullscreen")
        u, angle = axis_of(s0)
        np.testing.assert_allclose(u, np.ones(3) / np.sqrt(3.0), atol=1e-12)
        assert np.degrees(angle) == pytest.approx(120.0, abs=1e-9)
        viewer.key("ctrl+s")
        s0 = viewer.wait_until(lambda s: "saved" in s["message"], after=s0["frame"], what="ctrl+S to save")
        viewer.key("h")
        s1 = viewer.wait_until(lambda s: True, after=s0["frame"])
        viewer.key("Escape")  # 1: closes the help
        viewer.wait_frames(3)
        viewer.key("Escape")  # 2: leaves fullscreen
        s2 = viewer.wait_until(lambda s: not s["fullscreen"], after=s1["frame"], what="Esc to leave fullscreen")
        assert viewer.proc.poll() is None and not s2["quit_pending"], "Esc in fullscreen did more than leave it"
        s2 = viewer.wait_frames(3)
        viewer.key("Escape")  # 3: asks
        s3 = viewer.wait_until(lambda s: s["quit_pending"], after=s2["frame"], what="Esc to ask before quitting")
        viewer.key("r")  # any other key: the class stays
        s4 = viewer.wait_until(lambda s: not s["quit_pending"], after=s3["frame"], what="another key to cancel")
        viewer.wait_frames(3)
        assert viewer.proc.poll() is None, "the viewer quit on a single Esc"
        assert s4["frame_error"] == ""
        viewer.assert_clean_exit()  # Esc, Esc
    assert (tmp_path / "arbitrary-axis.json").is_file(), "ctrl+S did not save beside the class"
    assert (EXAMPLES_DIR / "arbitrary-axis.json").read_bytes() == shipped, "the shipped example was overwritten"
