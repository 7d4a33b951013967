"""End to end: the real interactive window under Xvfb, driven with xdotool like a user.

Each test starts ``python -m viewer --status-file status.json ...`` in its own
``tmp_path`` on one Xvfb server of this module, sends X input (keys, mouse
drags, wheel, typing into the imgui panels) and checks the viewer's per-frame
status file and its pictures against the math in viewer.orbit, viewer.camera
and viewer.rotations.  Nothing sleeps and hopes: every wait is "until the
frame counter has moved on by a few frames and the expected change is there"
(see tests/window_driver.py).

Xvfb, xdotool and ImageMagick are required: if one is missing the tests FAIL
with a message saying what to install; they never skip.
"""

import json
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from PIL import Image

import window_driver as wd
from subprocess_env import REPO_ROOT, viewer_env
from viewer import orbit
from viewer import rotations as rot
from viewer.antialiasing import is_software_renderer
from viewer.modes.explore import ExploreSettings
from viewer.session import session_at
from viewer.state import Camera, ViewerState
from viewer.state_file import load_state, save_state, state_from_dict

ANGLE_TOL = 1e-3  # degrees: the View panel's sliders hand the camera back as float32
MATRIX_TOL = 1e-6  # the Euler sliders hand the angles back as float32
SILHOUETTE_TOL = 1.0  # px: a cube's pixel centroid vs the centroid of its projected silhouette
CENTRE_TOL = 6.0  # px: ... vs the projected centre (perspective moves the centroid by up to ~5 px)


xserver = wd.xserver  # the module's Xvfb (a pytest fixture)
running_viewer = wd.running_viewer  # a started, focused viewer, killed at the end


# The camera these tests' orientations were chosen for (each keeps three cubes unoccluded).
TEST_CAMERA = {"azimuth_deg": 35.0, "elevation_deg": 20.0}


def state_file(path, euler_deg=None, cubes_only=True, camera=TEST_CAMERA):
    """Write a state with the ZYX Euler orientation ``euler_deg`` (only the cubes drawn)."""
    state = ViewerState()
    if euler_deg is not None:
        state.orientation = rot.euler_to_matrix(np.radians(euler_deg), "ZYX")
    if cubes_only:
        state.display.show_global_axes = state.display.show_local_axes = state.display.show_grid = False
        state.settings(ExploreSettings).show_rotation_axis = False
    if camera:
        for name, value in camera.items():
            setattr(state.camera, name, value)
    save_state(state, path)
    return path


def changed(before, key="orientation"):
    """A predicate: the status's orientation (or camera) differs from ``before``'s."""
    if key == "orientation":
        return lambda s: not np.allclose(wd.orientation(s), wd.orientation(before), atol=1e-9)
    return lambda s: s["state"]["camera"] != before["state"]["camera"]


def assert_cubes_where_the_math_puts_them(image, status, what, at_least=3):
    """Each unoccluded coloured cube: its pixels lie in its projected box, their centroid is the
    centroid of its projected silhouette (< 1 px) and a few pixels from its projected centre."""
    checks = wd.cube_checks(image, status)
    assert len(checks) >= at_least, (
        f"{what}: only {[c[0] for c in checks]} of the coloured cubes are unoccluded; pick another orientation"
    )
    for name, found, centre, silhouette, outside in checks:
        assert found is not None, f"{what}: no {name} pixels in the 3D view at all"
        assert outside == 0, f"{what}: {outside} {name} pixels lie outside the cube's projected box"
        off_silhouette = float(np.linalg.norm(found - silhouette))
        assert off_silhouette < SILHOUETTE_TOL, (
            f"{what}: the {name} cube's pixels have their centroid at {found.round(1)} in the 3D view; "
            f"its projected silhouette has it at {silhouette.round(1)} ({off_silhouette:.1f} px off)"
        )
        off_centre = float(np.linalg.norm(found - centre))
        assert off_centre < CENTRE_TOL, (
            f"{what}: the {name} cube is drawn around {found.round(1)}, but R (0.25 offset) projects to "
            f"{centre.round(1)} ({off_centre:.1f} px off)"
        )


move_pointer_to_view = wd.pointer_to_view


def euler_section(viewer, status):
    """The Euler panel's frames: [order combo, yaw, pitch, roll, typed row] as (top, bottom, left, right)."""
    move_pointer_to_view(viewer, status)  # no hover highlight on the panel
    sections = wd.panel_layout(viewer.capture(), status["panel_width"])
    if sections:  # the "unwrapped angles" checkbox is a frame too: a small square, not one of the five
        top, bottom, frames = sections[0]
        sections[0] = (top, bottom, [f for f in frames if f[3] - f[2] > 40])
    assert len(sections) >= 4 and len(sections[0][2]) == 5, (
        f"cannot find the panel layout in the window picture: {sections}"
    )
    return sections


# --------------------------------------------------------------------------
# (1) open and quit
# --------------------------------------------------------------------------


def test_window_opens_at_its_default_size_and_quits_cleanly_on_escape(xserver, tmp_path):
    viewer = wd.Viewer(xserver, tmp_path)
    try:
        first = viewer.start()
        assert first["window_size"] == [1280, 800], first["window_size"]
        assert first["framebuffer_size"] == [1280, 800], first["framebuffer_size"]  # Xvfb: no HiDPI scaling
        geometry = viewer.geometry()
        assert (geometry["WIDTH"], geometry["HEIGHT"]) == (1280, 800), geometry
        assert first["panel_width"] == 460.0, first["panel_width"]
        assert first["scene_viewport"] == [460, 0, 1280 - 460, 800], first["scene_viewport"]
        assert first["frame_error"] == "" and first["errors"] == {}, wd.Viewer.brief(first)
        later = viewer.wait_frames(5)
        assert later["seconds_since_start"] > first["seconds_since_start"]
        assert viewer.proc.poll() is None
        viewer.assert_clean_exit()
    finally:
        viewer.kill()
    assert viewer.proc.returncode == 0


def test_ctrl_c_in_the_terminal_closes_the_window_with_one_line_and_exit_code_130(xserver, tmp_path):
    with running_viewer(xserver, tmp_path) as viewer:
        viewer.proc.send_signal(signal.SIGINT)
        code = viewer.proc.wait(wd.TIMEOUT)
    stderr = viewer.stderr()
    assert code == 130, stderr
    assert stderr.strip().splitlines()[-1] == "error: interrupted (Ctrl+C)" and "Traceback" not in stderr, stderr


def test_ctrl_c_while_the_pointer_moves_still_closes_the_window(xserver, tmp_path):
    """The pointer's events run Python inside GLFW's callbacks, where a KeyboardInterrupt would be swallowed
    (ctypes prints it and goes on): Ctrl+C only raises a flag, which the frame loop reads between frames."""
    with running_viewer(xserver, tmp_path) as viewer:
        for i in range(40):  # the pointer across the view, one event after another, Ctrl+C among them
            if i == 10:
                viewer.proc.send_signal(signal.SIGINT)
            try:
                viewer.move(500 + 7 * (i % 20), 300 + 5 * (i % 10))
            except AssertionError:  # xdotool: no such window any more
                assert i >= 10 and viewer.proc.wait(wd.TIMEOUT) is not None
                break
        code = viewer.proc.wait(wd.TIMEOUT)
    stderr = viewer.stderr()
    assert code == 130, stderr
    assert stderr.strip().splitlines()[-1] == "error: interrupted (Ctrl+C)" and "Traceback" not in stderr, stderr


# --------------------------------------------------------------------------
# (2) orbit by dragging, (3) zoom by the wheel
# --------------------------------------------------------------------------


def test_left_drag_in_the_view_orbits_the_camera_as_orbit_orbit_says(xserver, tmp_path):
    with running_viewer(xserver, tmp_path) as viewer:
        before = move_pointer_to_view(viewer, viewer.status())
        cx, cy = wd.scene_view_center(before)
        dx, dy = 100, 25
        viewer.drag((cx, cy), (cx + dx, cy + dy), steps=5)
        expected = Camera(**{**before["state"]["camera"], "target": tuple(before["state"]["camera"]["target"])})
        orbit.orbit(expected, dx, dy)
        after = viewer.wait_until(changed(before, "camera"), after=viewer.frame(), what="the camera to orbit")
        camera = after["state"]["camera"]
        # drag right = scene turns right = the camera's azimuth decreases; drag down raises it
        assert camera["azimuth_deg"] < before["state"]["camera"]["azimuth_deg"] - 30, camera
        assert camera["elevation_deg"] > before["state"]["camera"]["elevation_deg"] + 5, camera
        assert camera["azimuth_deg"] == pytest.approx(expected.azimuth_deg, abs=ANGLE_TOL), (camera, expected)
        assert camera["elevation_deg"] == pytest.approx(expected.elevation_deg, abs=ANGLE_TOL), (camera, expected)
        assert camera["distance"] == pytest.approx(before["state"]["camera"]["distance"], abs=1e-6)
        np.testing.assert_allclose(
            wd.orientation(after),
            wd.orientation(before),
            atol=1e-12,
            err_msg="orbiting the camera changed the object's orientation",
        )

        # A drag that starts on the panel (its title bar) is imgui's: the camera stays.
        viewer.drag((after["panel_width"] * 0.5, 10), (after["panel_width"] * 0.5 + dx, 10 + dy), steps=5)
        s = viewer.wait_frames(3)
        assert s["state"]["camera"] == camera, "a drag that started on the panel orbited the camera"
        viewer.assert_clean_exit()


def test_a_fast_drag_within_one_frame_still_orbits(xserver, tmp_path):
    """Press, move and release in one xdotool call: the events reach one frame together."""
    with running_viewer(xserver, tmp_path) as viewer:
        before = move_pointer_to_view(viewer, viewer.status())
        cx, cy = wd.scene_view_center(before)
        viewer.move(cx, cy)
        viewer.wait_frames(2)
        viewer.x.xdotool("mousedown", 1, "mousemove", "--window", viewer.window, int(cx + 50), int(cy), "mouseup", 1)
        after = viewer.wait_until(changed(before, "camera"), after=viewer.frame(), what="the camera to orbit")
        expected = before["state"]["camera"]["azimuth_deg"] - orbit.ORBIT_DEG_PER_PIXEL * 50
        assert after["state"]["camera"]["azimuth_deg"] == pytest.approx(expected, abs=ANGLE_TOL)
        viewer.assert_clean_exit()


def test_resizing_the_window_resizes_the_scene_viewport_and_keeps_drawing(xserver, tmp_path):
    with running_viewer(xserver, tmp_path) as viewer:
        start = viewer.status()
        viewer.x.xdotool("windowsize", viewer.window, 900, 600)
        after = viewer.wait_until(
            lambda s: s["window_size"] == [900, 600], after=start["frame"], what="the window to become 900x600"
        )
        assert after["framebuffer_size"] == [900, 600]
        panel = 405  # the column never takes more than 45 % of the window (460 px would at 1280)
        assert after["panel_width"] == panel and after["scene_viewport"] == [panel, 0, 900 - panel, 600], after
        later = viewer.wait_frames(5)
        assert later["frame_error"] == "", later["frame_error"]  # the new offscreen target works
        viewer.assert_clean_exit()


def test_wheel_zooms_over_the_view_but_not_over_the_panel(xserver, tmp_path):
    with running_viewer(xserver, tmp_path) as viewer:
        start = move_pointer_to_view(viewer, viewer.status())
        d0 = start["state"]["camera"]["distance"]

        viewer.button("click", 4)  # wheel up: 10% closer
        s = viewer.wait_until(changed(start, "camera"), after=start["frame"], what="wheel up to zoom in")
        d1 = s["state"]["camera"]["distance"]
        assert d1 == pytest.approx(d0 * orbit.ZOOM_PER_WHEEL_STEP, rel=1e-5), (d0, d1)

        viewer.button("click", 5)
        viewer.button("click", 5)  # two steps down: farther than at the start
        s = viewer.wait_until(
            lambda s: s["state"]["camera"]["distance"] > d0 * 1.05,
            after=s["frame"],
            what="wheel down twice to zoom out",
        )
        d2 = s["state"]["camera"]["distance"]
        assert d2 == pytest.approx(d1 / orbit.ZOOM_PER_WHEEL_STEP**2, rel=1e-5), (d1, d2)

        # Over the panel (its title bar, not a widget) the wheel is imgui's, not the camera's.
        viewer.move(start["panel_width"] * 0.7, 20)
        s = viewer.wait_until(
            lambda s: s["want_capture_mouse"],
            after=viewer.frame(),
            what="the pointer over the panel (want_capture_mouse true)",
        )
        viewer.button("click", 4)
        viewer.button("click", 4)
        s = viewer.wait_frames(6)
        assert s["state"]["camera"]["distance"] == d2, "the wheel over the panel zoomed the 3D view"

        # ... and back over the view it zooms again (so the events above were delivered).
        s = move_pointer_to_view(viewer, s)
        viewer.button("click", 4)
        s = viewer.wait_until(
            lambda s: s["state"]["camera"]["distance"] != d2, after=s["frame"], what="wheel up over the view again"
        )
        assert s["state"]["camera"]["distance"] == pytest.approx(d2 * orbit.ZOOM_PER_WHEEL_STEP, rel=1e-5)
        viewer.assert_clean_exit()


# --------------------------------------------------------------------------
# (4) the Euler yaw slider
# --------------------------------------------------------------------------


def test_typing_and_dragging_the_euler_yaw_slider_turns_the_object(xserver, tmp_path):
    start_angles = (-75.0, -30.0, 45.0)
    path = state_file(tmp_path / "start.json", start_angles)
    with running_viewer(xserver, tmp_path, "--state", path) as viewer:
        status = viewer.status()
        np.testing.assert_allclose(status["euler_deg"], start_angles, atol=1e-9)
        sections = euler_section(viewer, status)
        top, bottom, left, right = sections[0][2][1]  # the yaw slider
        before_image = viewer.capture()
        assert_cubes_where_the_math_puts_them(before_image, status, "before the yaw edit")

        # ctrl+click makes the slider a text field: type 60 and Return.
        before = viewer.type_into_field((left + right) / 2, (top + bottom) / 2, "60", ctrl=True)
        after = viewer.wait_until(
            lambda s: abs(s["euler_deg"][0] - 60.0) < 1e-3,
            after=before,
            what="yaw to become 60 after typing into the yaw slider",
        )
        move_pointer_to_view(viewer, after)
        after = viewer.wait_frames(3)
        np.testing.assert_allclose(
            after["euler_deg"][1:], start_angles[1:], atol=1e-4, err_msg="typing a yaw changed pitch or roll"
        )
        R = wd.orientation(after)
        np.testing.assert_allclose(
            R,
            rot.euler_to_matrix(np.radians(after["euler_deg"]), "ZYX"),
            atol=MATRIX_TOL,
            err_msg="the orientation is not the matrix of the Euler angles shown",
        )
        # ZYX intrinsic: a new yaw is a turn about the global z axis, R_new = Rz(60 - (-75)) R_old
        np.testing.assert_allclose(R, rot.rot_z(np.radians(135.0)) @ wd.orientation(status), atol=MATRIX_TOL)
        image = viewer.capture()
        moved = np.abs(wd.scene_crop(image, after).astype(int) - wd.scene_crop(before_image, status)).max(axis=2)
        assert np.count_nonzero(moved > 40) > 2000, "the picture did not change after the yaw edit"
        assert_cubes_where_the_math_puts_them(image, after, "after typing yaw 60")

        # Dragging the slider to the right increases yaw.
        y = (top + bottom) / 2
        x0 = left + 0.3 * (right - left)
        viewer.move(x0, y)
        viewer.wait_frames(2)
        viewer.button("mousedown")
        try:
            pressed = viewer.wait_until(
                lambda s: abs(s["euler_deg"][0] - 60.0) > 1.0,
                after=viewer.frame(),
                what="a press on the yaw slider to set yaw from the pointer",
            )
            for step in range(1, 5):
                viewer.move(x0 + 20 * step, y)
                viewer.wait_frames(1)
            dragged = viewer.wait_until(
                lambda s: s["euler_deg"][0] > pressed["euler_deg"][0] + 20,
                after=pressed["frame"],
                what="dragging right to increase yaw",
            )
        finally:
            viewer.button("mouseup")
        viewer.wait_frames(3)  # keys go to imgui while its slider is active: let the release land first
        assert pressed["euler_deg"][0] < 0, f"a press at 30% of the slider gave yaw {pressed['euler_deg'][0]}"
        np.testing.assert_allclose(
            wd.orientation(dragged), rot.euler_to_matrix(np.radians(dragged["euler_deg"]), "ZYX"), atol=MATRIX_TOL
        )
        viewer.assert_clean_exit()


# --------------------------------------------------------------------------
# (5) the picture against the camera math
# --------------------------------------------------------------------------


def test_window_picture_shows_the_cubes_where_the_camera_math_projects_them(xserver, tmp_path):
    angles = (-150.0, 45.0, 120.0)
    camera = {"azimuth_deg": -120.0, "elevation_deg": 25.0, "distance": 4.0}
    path = state_file(tmp_path / "known.json", angles, camera=camera)
    with running_viewer(xserver, tmp_path, "--state", path) as viewer:
        status = move_pointer_to_view(viewer, viewer.status())
        np.testing.assert_allclose(wd.orientation(status), rot.euler_to_matrix(np.radians(angles), "ZYX"), atol=1e-12)
        for name, value in camera.items():
            assert status["state"]["camera"][name] == pytest.approx(value, abs=ANGLE_TOL), name
        geometry = viewer.geometry()
        assert [geometry["WIDTH"], geometry["HEIGHT"]] == status["window_size"], geometry
        image = viewer.capture()  # import -window: the window's own pixels, top-left at (0, 0)
        assert image.shape == (800, 1280, 3), image.shape
        assert_cubes_where_the_math_puts_them(image, status, "the window with a known state")
        viewer.assert_clean_exit()


# --------------------------------------------------------------------------
# (6) keys and files
# --------------------------------------------------------------------------


def test_number_keys_turn_about_global_and_local_axes(xserver, tmp_path):
    step = np.radians(15.0)
    with running_viewer(xserver, tmp_path) as viewer:
        s0 = move_pointer_to_view(viewer, viewer.status())
        R0 = wd.orientation(s0)
        # the two answers must differ, or the test could not tell global from local
        assert not np.allclose(rot.rot_x(step) @ R0, R0 @ rot.rot_x(step), atol=1e-3)

        viewer.key("1")
        s1 = viewer.wait_until(changed(s0), after=s0["frame"], what="key 1 to turn the object")
        np.testing.assert_allclose(
            wd.orientation(s1),
            rot.rot_x(step) @ R0,
            atol=1e-12,
            err_msg="key 1 is not +15 deg about the global x axis (R <- Rx R)",
        )

        viewer.key("4")
        s2 = viewer.wait_until(changed(s1), after=s1["frame"], what="key 4 to turn the object")
        np.testing.assert_allclose(
            wd.orientation(s2),
            wd.orientation(s1) @ rot.rot_x(step),
            atol=1e-12,
            err_msg="key 4 is not +15 deg about the local x axis (R <- R Rx)",
        )

        viewer.key("shift+3")
        s3 = viewer.wait_until(changed(s2), after=s2["frame"], what="shift+3 to turn the object")
        np.testing.assert_allclose(
            wd.orientation(s3),
            rot.rot_z(-step) @ wd.orientation(s2),
            atol=1e-12,
            err_msg="shift+3 is not -15 deg about the global z axis",
        )
        assert s3["state"]["camera"] == s0["state"]["camera"], "turning the object moved the camera"
        viewer.assert_clean_exit()


def test_ctrl_s_saves_a_state_that_snapshot_and_the_window_reload(xserver, tmp_path):
    saved = tmp_path / "viewer-state.json"  # the default state path, in the viewer's cwd
    with running_viewer(xserver, tmp_path) as viewer:
        s0 = viewer.status()
        viewer.key("2")  # a non-default orientation, so the file cannot hold just the defaults
        s1 = viewer.wait_until(changed(s0), after=s0["frame"], what="key 2 to turn the object")
        assert not saved.exists()
        viewer.key("ctrl+s")
        s2 = viewer.wait_until(
            lambda s: s["message"].startswith("saved the state"), after=s1["frame"], what="ctrl+S to save the state"
        )
        assert s2["message"] == "saved the state to viewer-state.json", s2["message"]
        assert saved.is_file()
        np.testing.assert_allclose(wd.orientation(s2), wd.orientation(s1), atol=0)
        viewer.assert_clean_exit()

    loaded = load_state(saved)
    np.testing.assert_allclose(loaded.orientation, wd.orientation(s2), atol=1e-15)
    assert loaded.camera.azimuth_deg == pytest.approx(s2["state"]["camera"]["azimuth_deg"], abs=1e-12)

    out = tmp_path / "x.png"
    result = subprocess.run(
        [sys.executable, "-m", "viewer", "snapshot", "--state", str(saved), "--out", str(out)],
        cwd=tmp_path,
        env=viewer_env(),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 0, f"snapshot refused the saved state:\n{result.stderr}"
    with Image.open(out) as image:
        assert image.format == "PNG" and image.size == (640, 480)

    reopened = wd.Viewer(xserver, tmp_path, "--state", saved, "--exit-after-frames", "8")
    try:
        reopened.wait_until(lambda s: True, after=0, min_frames=1, what="the reopened window's first frame")
        code = reopened.proc.wait(wd.TIMEOUT)
        last = reopened.status()
        assert code == 0, reopened.stderr()
        assert not reopened.unexpected_stderr(), reopened.stderr()
    finally:
        reopened.kill()
    assert last["frame"] == 8
    np.testing.assert_allclose(
        wd.orientation(last),
        wd.orientation(s2),
        atol=1e-12,
        err_msg="the window reopened the saved state with another orientation",
    )


def test_f12_saves_a_png_of_the_scene_and_the_window_keeps_drawing_cleanly(xserver, tmp_path):
    shots = tmp_path / "shots"
    shots.mkdir()
    path = state_file(tmp_path / "known.json", (30.0, 0.0, 60.0))
    with running_viewer(xserver, tmp_path, "--state", path, "--screenshot-dir", shots) as viewer:
        s0 = move_pointer_to_view(viewer, viewer.status())
        viewer.key("F12")
        s1 = viewer.wait_until(
            lambda s: s["message"].startswith("saved screenshot"), after=s0["frame"], what="F12 to save a screenshot"
        )
        pngs = sorted(shots.glob("*.png"))
        assert len(pngs) == 1, pngs
        assert pngs[0].name in s1["message"], (pngs, s1["message"])
        with Image.open(pngs[0]) as png:
            assert png.format == "PNG" and png.size == (1280, 800), (png.format, png.size)
            picture = np.asarray(png.convert("RGB"))
        assert_cubes_where_the_math_puts_them(picture, s1, "the F12 screenshot")
        s2 = viewer.wait_frames(5)
        assert s2["frame_error"] == "", (
            f"a frame failed after the screenshot: {' '.join(s2['frame_error'].split())[:200]}"
        )
        viewer.assert_clean_exit()


def edge_pixels(image):
    """Partly red pixels: the blended edges of the red cube when anti-aliasing is on."""
    red = image[..., 0].astype(int) - np.maximum(image[..., 1], image[..., 2])
    return int(np.count_nonzero((red > 5) & (red < 35)))


def test_screenshot_key_saves_what_the_window_shows(xserver, tmp_path):
    """P (like F12) saves the window's picture: the same pixels X shows, anti-aliased edges included."""
    path = state_file(tmp_path / "known.json", (30.0, 0.0, 60.0))
    with running_viewer(xserver, tmp_path, "--state", path) as viewer:  # default --screenshot-dir: the cwd
        moved = move_pointer_to_view(viewer, viewer.status())
        # The still picture, once its smooth (MSAA) frame is made and kept: before that the window may show
        # a moving frame drawn without MSAA (software GL), which a screenshot never saves.
        s0 = viewer.wait_until(
            lambda s: s["scene_drawn"] == "kept", after=moved["frame"], what="the still picture kept"
        )
        shown = viewer.capture()  # the scene does not move; this is before the key (and its message)
        viewer.key("p")
        s1 = viewer.wait_until(
            lambda s: s["message"].startswith("saved screenshot"), after=s0["frame"], what="P to save a screenshot"
        )
        pngs = sorted(tmp_path.glob("screenshot-*.png"))
        assert len(pngs) == 1, pngs
        with Image.open(pngs[0]) as png:
            picture = np.asarray(png.convert("RGB"))
        assert picture.shape == shown.shape, (picture.shape, shown.shape)
        diff = np.abs(wd.scene_crop(shown, s1).astype(int) - wd.scene_crop(picture, s1)).max(axis=2)
        differing = int(np.count_nonzero(diff > 8))
        assert differing < 50, (
            f"{differing} pixels of the 3D view in the screenshot differ from the window by more than 8 levels "
            f"(max {diff.max()}); e.g. at (x, y) {np.argwhere(diff > 8)[:5, ::-1].tolist()}; partly red "
            f"(anti-aliased) edge pixels: {edge_pixels(wd.scene_crop(shown, s1))} in the window, "
            f"{edge_pixels(wd.scene_crop(picture, s1))} in the screenshot"
        )
        assert viewer.quit_with_escape() == 0, viewer.stderr()


# --------------------------------------------------------------------------
# (7) bad input in the panels
# --------------------------------------------------------------------------

BAD_INPUTS = (  # (panel, header index, frame index under it, text)
    ("quaternion", 3, 0, "nan"),  # the w field of (w, x, y, z)
    ("axis_angle", 1, 0, "inf"),  # the x field of the axis
    ("euler", 0, 4, "nan"),  # the first field of "type (deg)"
)


def test_bad_numbers_in_the_panels_are_refused_and_the_window_keeps_running(xserver, tmp_path):
    with running_viewer(xserver, tmp_path) as viewer:
        s0 = viewer.status()
        for panel, section, field, text in BAD_INPUTS:
            R0 = wd.orientation(s0)
            sections = euler_section(viewer, s0)
            top, bottom, left, _ = sections[section][2][field]
            before = viewer.type_into_field(left + 15, (top + bottom) / 2, text)
            s1 = viewer.wait_until(
                lambda s, panel=panel: panel in s["errors"], after=before, what=f"the {panel} panel to refuse {text!r}"
            )
            assert "finite" in s1["errors"][panel], s1["errors"]
            assert set(s1["errors"]) == {panel}, s1["errors"]
            np.testing.assert_array_equal(
                wd.orientation(s1), R0, err_msg=f"{text!r} in the {panel} panel changed the orientation"
            )
            assert s1["frame_error"] == "", " ".join(s1["frame_error"].split())[:200]
            # still running: frames advance, the orientation stays, and keys still work
            s2 = viewer.wait_frames(3)
            assert viewer.proc.poll() is None
            np.testing.assert_array_equal(wd.orientation(s2), R0)
            assert panel in s2["errors"], "the error message went away by itself"
            move_pointer_to_view(viewer, s2)
            viewer.key("3")
            s0 = viewer.wait_until(changed(s2), after=s2["frame"], what=f"key 3 after {text!r} was refused")
            np.testing.assert_allclose(wd.orientation(s0), rot.rot_z(np.radians(15.0)) @ R0, atol=1e-12)
            assert s0["errors"] == {}, f"a valid edit should clear the old error: {s0['errors']}"
        viewer.assert_clean_exit()


# --------------------------------------------------------------------------
# (8) soak
# --------------------------------------------------------------------------

SOAK_SECONDS = 12.0  # 8 s after the warm-up: long enough for a leak to show (4 samples), short for the budget
WARM_UP_SECONDS = 4.0
SAMPLE_SECONDS = 2.0
MAX_GROWTH_KB = 5 * 1024


def test_soak_animation_for_12_seconds_without_memory_growth(xserver, tmp_path, headless):
    with running_viewer(xserver, tmp_path) as viewer:
        s0 = move_pointer_to_view(viewer, viewer.status())
        viewer.key("space")
        roll0 = s0["euler_deg"][2]
        viewer.wait_until(
            lambda s: abs(s["euler_deg"][2] - roll0) > 1.0, after=s0["frame"], what="space to start the animation"
        )
        started = time.monotonic()
        samples = []  # (seconds, frame, roll, rss kB, the session's clock)
        drawn = []  # how each sampled frame's scene was drawn
        next_sample = 0.0
        while True:
            elapsed = time.monotonic() - started
            if elapsed >= next_sample:
                s = viewer.status()
                assert viewer.proc.poll() is None, f"the viewer died during the soak:\n{viewer.stderr()}"
                samples.append((s["seconds_since_start"], s["frame"], s["euler_deg"][2], viewer.rss_kb(), s["time"]))
                drawn.append(s["scene_drawn"])
                assert s["frame_error"] == "", (
                    f"a frame failed at {elapsed:.0f} s: {' '.join(s['frame_error'].split())[:200]}"
                )
                next_sample += SAMPLE_SECONDS
                if elapsed >= SOAK_SECONDS:
                    break
            time.sleep(0.1)
        last = viewer.status()
        # Software GL (llvmpipe in CI): "auto" anti-aliases the still picture only. While the animation
        # plays, frames go straight to the window without MSAA; paused, one MSAA frame is kept.  On a
        # GPU every frame has MSAA, and a paused picture is kept too.
        software = is_software_renderer(last["gl_renderer"])
        assert last["antialiasing"] == ("when still" if software else "every frame"), last["gl_renderer"]
        assert set(drawn) == ({"direct"} if software else {"msaa"}), drawn
        viewer.key("space")
        settled = viewer.wait_until(
            lambda s: s["scene_drawn"] == "kept",
            after=last["frame"],
            what="the paused picture to settle with anti-aliasing",
        )
        shown = wd.scene_crop(viewer.capture(), settled).astype(int)
        viewer.assert_clean_exit()
    # The settled window is the headless picture of its state with MSAA, not the one without.
    paused = state_from_dict(settled["state"])
    size = (shown.shape[1], shown.shape[0])
    smooth, plain = (
        headless.render_scene(session_at(paused, 0.0).scene(), size, samples).astype(int) for samples in (4, 0)
    )
    off_smooth, off_plain = (np.count_nonzero(np.abs(shown - image).max(axis=2) > 8) for image in (smooth, plain))
    assert off_smooth < 0.2 * off_plain and off_smooth < 200, (off_smooth, off_plain)

    table = "\n".join(
        f"  {t - samples[0][0]:5.1f} s  clock {c - samples[0][4]:5.1f} s  frame {f:6d}  "
        f"roll {r:8.2f}  RSS {kb / 1024:7.1f} MB"
        for t, f, r, kb, c in samples
    )
    speed = ExploreSettings().speed_deg_per_s  # the lecture's xang = t: one radian per second
    for (t0, f0, r0, _, c0), (t1, f1, r1, _, c1) in zip(samples, samples[1:]):
        assert f1 >= f0 + 10, f"frames stalled between {t0:.0f} s and {t1:.0f} s:\n{table}"
        # The roll follows the session's clock exactly (modulo 360), and the clock follows the wall
        # clock to within a slow frame or two (a status is written a frame after its clock was read).
        lag = (r1 - r0 - speed * (c1 - c0) + 180.0) % 360.0 - 180.0
        assert abs(lag) < 1e-6, (
            f"between {t0:.0f} s and {t1:.0f} s the animated roll moved "
            f"{r1 - r0:.1f} deg (mod 360), not {speed:.1f} deg/s of the clock:\n{table}"
        )
        assert abs((c1 - c0) - (t1 - t0)) < 1.0, f"the clock drifted from the wall clock:\n{table}"
    t_start = samples[0][0]
    warm = next(kb for t, _, _, kb, _ in samples if t - t_start >= WARM_UP_SECONDS)
    growth = samples[-1][3] - warm
    assert growth < MAX_GROWTH_KB, f"resident memory grew by {growth / 1024:.1f} MB after the warm-up:\n{table}"
    np.testing.assert_allclose(
        wd.orientation(last), rot.euler_to_matrix(np.radians(last["euler_deg"]), "ZYX"), atol=MATRIX_TOL
    )
    print(
        f"soak: {samples[-1][1] - samples[0][1]} frames in {samples[-1][0] - t_start:.0f} s, "
        f"RSS growth after warm-up {growth / 1024:.2f} MB\n{table}"
    )


def test_gimbal_mode_key_m_then_l_locks_the_rig_and_the_meter_says_so(xserver, tmp_path):
    """The lecture's exercise in the real window: switch mode, press the lock control, read the meter."""
    with running_viewer(xserver, tmp_path) as viewer:
        s0 = move_pointer_to_view(viewer, viewer.status())
        assert s0["state"]["mode"] == "explore" and s0["mode_status"] == {}
        viewer.key("m")
        s1 = viewer.wait_until(lambda s: s["state"]["mode"] == "gimbal", after=s0["frame"], what="M to switch mode")
        meter = s1["mode_status"]
        assert not meter["locked"] and not meter["warning"] and meter["sigma_min"] > 0.4
        assert meter["distance_deg"] == pytest.approx(60.0, abs=1e-6)  # the lecture's pitch 30: 60 from the lock
        viewer.key("l")
        s2 = viewer.wait_until(lambda s: s["mode_status"]["locked"], after=s1["frame"], what="L to lock the rig")
        meter = s2["mode_status"]
        assert meter["sigma_min"] < 1e-9 and meter["distance_deg"] < 1e-9 and meter["warning"]
        assert s2["euler_deg"] == pytest.approx([30.0, 90.0, 0.0])
        np.testing.assert_allclose(wd.orientation(s2), rot.euler_to_matrix(np.radians([30, 90, 0]), "ZYX"), atol=1e-12)
        J = rot.euler_rate_matrix(np.radians(s2["euler_deg"]), "ZYX")
        np.testing.assert_allclose(np.array(meter["lost_direction"]) @ J, 0.0, atol=1e-9)
        assert s2["state"]["camera"] != s1["state"]["camera"], "L did not turn to the camera that shows all cubes"
        image = viewer.capture()
        assert (wd.colour_mask(wd.scene_crop(image, s2), "red")).sum() > 200, "the red cube is hidden"
        viewer.key("t")
        s3 = viewer.wait_until(
            lambda s: s["mode_status"]["motion"] == "lost" and not s["mode_status"]["locked"],
            after=s2["frame"],
            min_frames=10,
            what="T to turn about the lost direction",
        )
        assert s3["frame_error"] == ""
        # What the class reads while the turn passes the lock: pitch turns back short of 90, yaw swings round.
        readings, status = [s3["euler_deg"]], s3
        while status["state"]["gimbal"]["motion_time"] < 2.6:  # 25 deg before the pass to 27 after, at 20 deg/s
            status = viewer.wait_frames(1)
            readings.append(status["euler_deg"])
        readings = np.array(readings)
        assert np.all(np.abs(readings[:, 1]) <= 90.0) and readings[:, 1].max() > 80.0, readings[:, 1]
        assert np.ptp(np.unwrap(readings[:, 0], period=360.0)) > 120.0, readings[:, 0]
        viewer.assert_clean_exit()


def test_interpolation_lab_plays_t_and_the_frames_keep_coming(xserver, tmp_path):
    """M twice reaches the lab; space plays t at its speed; the view shows one labelled view per method."""
    with running_viewer(xserver, tmp_path) as viewer:
        s0 = move_pointer_to_view(viewer, viewer.status())
        viewer.key("m", "m")
        s1 = viewer.wait_until(
            lambda s: s["state"]["mode"] == "interpolate", after=s0["frame"], what="M M to reach the interpolation lab"
        )
        assert s1["mode_status"]["t"] == 0.5 and not s1["mode_status"]["playing"]
        assert s1["mode_status"]["methods"] == [
            "slerp",
            "nlerp",
            "quat_lerp",
            "matrix_lerp",
            "euler_lerp",
            "rotvec_lerp",
        ]
        viewer.key("space")
        s2 = viewer.wait_until(
            lambda s: s["mode_status"]["playing"] and s["mode_status"]["t"] != 0.5,
            after=s1["frame"],
            what="space to play t",
        )
        s3 = viewer.wait_until(lambda s: s["frame"] >= s2["frame"] + 10, after=s2["frame"], what="more frames")
        speed = s3["state"]["interpolate"]["speed_per_s"]
        dt = s3["time"] - s2["time"]
        moved = (s3["mode_status"]["t"] - s2["mode_status"]["t"]) % 1.0
        assert moved == pytest.approx(speed * dt, abs=1e-6)
        assert s3["frame_error"] == ""
        viewer.assert_clean_exit()


def test_rotation_spaces_play_a_turn_through_pi_and_n_shows_minus_q(xserver, tmp_path):
    """--mode space: space plays the steady turn; the ball's point leaves near +pi n and comes back near
    -pi n; N shows -q (the same matrix); the picture has the point's purple in it."""
    state = tmp_path / "turn.json"
    state.write_text(
        json.dumps(
            {
                "format": "rotation-viewer-state",
                "version": 1,
                "orientation": {"quaternion_wxyz": [1, 0, 0, 0]},
                "mode": "space",
                "space": {"turn_axis": [0, 1, 0], "turn_speed_deg_per_s": 180.0},
            }
        )
    )
    with running_viewer(xserver, tmp_path, "--state", str(state)) as viewer:
        s0 = move_pointer_to_view(viewer, viewer.status())
        assert s0["state"]["mode"] == "space" and s0["mode_status"]["rotvec"] == [0.0, 0.0, 0.0]
        viewer.key("space")
        sides, status = [], s0
        while len(sides) < 400 and not (sides and max(sides) > 2.5 and sides[-1] < -2.5):
            status = viewer.wait_frames(1)
            sides.append(status["mode_status"]["rotvec"][1])
        assert max(sides) > 2.5 and sides[-1] < -2.5, "the point did not pass the half-turn"
        jump = int(np.argmax(np.abs(np.diff(sides))))
        assert sides[jump] > 2.5 and sides[jump + 1] < -2.5, "it left at +pi n and came back at -pi n"
        viewer.key("space")
        paused = viewer.wait_until(lambda s: not s["mode_status"]["playing"], after=status["frame"], what="pause")
        q = np.array(paused["mode_status"]["quaternion"])
        viewer.key("n")
        flipped = viewer.wait_until(
            lambda s: s["mode_status"]["quaternion"] != paused["mode_status"]["quaternion"],
            after=paused["frame"],
            what="N to show -q",
        )
        np.testing.assert_allclose(flipped["mode_status"]["quaternion"], -q, atol=1e-12)
        assert flipped["mode_status"]["rotvec"] == paused["mode_status"]["rotvec"]
        crop = wd.scene_crop(viewer.capture(), flipped).astype(int)
        purple = (crop[..., 2] - crop[..., 1] > 60) & (crop[..., 0] - crop[..., 1] > 40)
        assert purple.sum() > 30, "the orientation's purple point is not in the picture"
        assert flipped["frame_error"] == ""
        viewer.assert_clean_exit()


def test_c_copies_the_orientation_as_scipy_code_that_rebuilds_it(xserver, tmp_path):
    assert shutil.which("xclip"), "xclip is not installed: apt-get install xclip (python3 dev.py test installs it)"
    state = state_file(tmp_path / "state.json", euler_deg=(40.0, 20.0, 10.0))
    with running_viewer(xserver, tmp_path, "--state", state) as viewer:
        s0 = move_pointer_to_view(viewer, viewer.status())
        viewer.key("c")
        status = viewer.wait_until(
            lambda s: s["message"].startswith("copied the scipy code"), after=s0["frame"], what="C to copy the code"
        )
        pasted = subprocess.run(
            ["xclip", "-o", "-selection", "clipboard"],
            env={**os.environ, **xserver.env},
            capture_output=True,
            text=True,
            timeout=30,
        )
        assert pasted.returncode == 0 and pasted.stdout.startswith("from scipy.spatial.transform import Rotation")
        ran = subprocess.run([sys.executable, "-c", pasted.stdout], capture_output=True, text=True, timeout=60)
        assert ran.returncode == 0, ran.stderr
        printed = np.array([float(v) for v in ran.stdout.replace("[", " ").replace("]", " ").split()]).reshape(3, 3)
        np.testing.assert_allclose(printed, wd.orientation(status), atol=1e-6)
        viewer.assert_clean_exit()


# --------------------------------------------------------------------------
# A mode that draws the clock is never shown stale (the registry's uses_time, through the real window)
# --------------------------------------------------------------------------

CLOCK_MODE = '''
"""Registers a test mode at start-up: a red cube that turns a quarter turn a second (it draws the clock)."""
import numpy as np

from viewer import modes, rotations as rot, scene as sd
from viewer.modes import parts


def clock_scene(state, settings, t):
    cube = sd.MeshItem("cube", parts.model_matrix(rot.rot_y(0.5 * np.pi * t), scale=0.9), (0.9, 0.15, 0.15))
    return sd.Scene([sd.View(sd.ViewCamera.orbit(state.camera), [cube])])


modes.REGISTRY["clock"] = modes.Mode("clock", "Clock", "a test mode that draws the clock", clock_scene,
                                     panel=modes.REGISTRY["explore"].panel, uses_time=True)
'''


def test_a_mode_that_draws_the_clock_moves_in_the_window(xserver, tmp_path):
    plugin = tmp_path / "plugin"
    plugin.mkdir()
    (plugin / "sitecustomize.py").write_text(CLOCK_MODE, encoding="utf-8")
    env = {"PYTHONPATH": os.pathsep.join([str(plugin), str(REPO_ROOT)])}
    with running_viewer(xserver, tmp_path, "--mode", "clock", "--size", "640x400", env=env) as viewer:
        first = viewer.wait_frames(3)
        assert first["state"]["mode"] == "clock", wd.Viewer.brief(first)
        before = wd.scene_crop(viewer.capture(), first)
        later = viewer.wait_until(
            lambda s: s["time"] > first["time"] + 0.5, after=first["frame"], what="half a second of frames"
        )
        after = wd.scene_crop(viewer.capture(), later)
        red = [wd.colour_mask(image, "red") for image in (before, after)]
        assert min(m.sum() for m in red) > 500, "the red cube is not in the picture"
        # Half a second is 45 degrees: about a fifth of the cube's pixels change (10,000 of 47,000 at 640x400;
        # a stale scene changes only its anti-aliased edge, 160, when the "when still" path settles).
        assert (red[0] ^ red[1]).sum() > 0.1 * red[0].sum(), "the cube did not turn: the scene was served stale"
        viewer.assert_clean_exit()
