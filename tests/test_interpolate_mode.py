"""The interpolation lab mode: presets, charts, trails, pictures, the ends' editing, the command line."""

import json

import numpy as np
import pytest

from pixel_checks import centroid
from scene_states import interpolate_state
from subprocess_env import viewer_env
from viewer import interpolation as interp
from viewer import rotations as rot
from viewer.modes import interpolate
from viewer.modes.interpolate import InterpolateSettings
from viewer.session import Session
from viewer.state import StateError
from viewer.state_file import state_from_dict


@pytest.mark.parametrize("preset", sorted(interpolate.PRESETS))
def test_presets_set_the_two_ends(preset):
    state = interpolate_state(preset)
    settings = state.settings(InterpolateSettings)
    R0, R1 = settings.ends()
    P0, P1, note, focus = interpolate.PRESETS[preset]
    np.testing.assert_allclose(R0, P0, atol=1e-12)
    np.testing.assert_allclose(R1, P1, atol=1e-12)
    assert note and settings.focus == focus in interp.METHODS
    assert interpolate.current_preset(settings) == preset
    settings.end_wxyz = (1.0, 0.0, 0.0, 0.0)
    assert interpolate.current_preset(settings) is None


def _measured(method, R0, R1, samples=2001):
    """The path's length and its speed, measured here from samples of the path (finer than the lab's)."""
    t = np.linspace(0.0, 1.0, samples)
    path = interp.interpolate(method, R0, R1, t)
    steps = rot.geodesic_angle(path[:-1], path[1:])
    speed = steps / np.diff(t)
    return steps.sum() / rot.geodesic_angle(R0, R1), speed.max() / speed.min(), t[1:][np.argmin(speed)]


def test_the_euler_lerp_preset_detours_and_jerks_as_its_text_says():
    """near-gimbal-lock: Euler lerp's path is at least 1.5x the direct turn and its speed varies at least 1.5x,
    slowest near the lock; its cube leaves slerp's by tens of degrees; the text says the measured numbers."""
    R0, R1, note, focus = interpolate.PRESETS["near-gimbal-lock"]
    ratio, speeds, slowest_at = _measured("euler_lerp", R0, R1)
    assert ratio >= 1.5 and speeds >= 1.5, (ratio, speeds)
    t = np.linspace(0, 1, 101)
    pitch = np.degrees(rot.matrix_to_euler(interp.interpolate("euler_lerp", R0, R1, slowest_at), "ZYX")[1])
    assert abs(pitch) > 75  # slowest near the lock (pitch 90)
    apart = rot.geodesic_angle(interp.interpolate("euler_lerp", R0, R1, t), interp.interpolate("slerp", R0, R1, t))
    assert np.degrees(apart.max()) > 45  # its cube swings visibly away from slerp's
    assert f"path {ratio:.2f}x the {np.degrees(rot.geodesic_angle(R0, R1)):.0f} deg turn" in note
    assert f"speed varies {speeds:.1f}x" in note
    assert "(180, 80, 180)" in note and np.allclose(np.degrees(rot.matrix_to_euler(R1, "ZYX")), [180, 80, 180])
    assert focus == "euler_lerp"


def test_the_rotation_vector_preset_takes_a_visibly_longer_path_than_the_turn():
    R0, R1, note, focus = interpolate.PRESETS["equal-rotvecs"]
    v0, v1 = rot.matrix_to_rotvec(R0), rot.matrix_to_rotvec(R1)
    assert np.linalg.norm(v0) == pytest.approx(np.linalg.norm(v1))  # of equal length, as the lecture's
    ratio, _, _ = _measured("rotvec_lerp", R0, R1)
    assert ratio >= 1.5, ratio
    t = np.linspace(0, 1, 101)
    apart = rot.geodesic_angle(interp.interpolate("rotvec_lerp", R0, R1, t), interp.interpolate("slerp", R0, R1, t))
    assert np.degrees(apart.max()) > 45
    assert f"path {ratio:.2f}x the {np.degrees(rot.geodesic_angle(R0, R1)):.0f} deg turn" in note
    assert "unevenly" not in note  # its speed is even to 1 %: no claim


@pytest.mark.parametrize("preset", sorted(interpolate.PRESETS))
def test_the_numbers_in_the_captions_are_the_paths_measured(preset):
    state = interpolate_state(preset)
    R0, R1 = state.settings(InterpolateSettings).ends()
    labels = {
        v.label.split()[0]: v.label
        for v in interpolate.build_scene(state, state.settings(interpolate.InterpolateSettings), 0.0).views
    }
    for method in ("euler_lerp", "rotvec_lerp"):
        ratio, _, _ = _measured(method, R0, R1)
        assert labels[method] == f"{method}   path {ratio:.2f}x"


def test_each_view_is_at_least_400_px_wide_beside_the_panels_at_1600x1000():
    """The scene right of the panel column (viewer.ui.host.scene_viewport), cut into the lab's views."""
    from viewer.ui.host import scene_viewport
    from viewer.ui.panels import UIContext

    for preset in ("identity-to-x90", None):  # a big view and its column; the grid of equal views
        state = interpolate_state(preset or "identity-to-x90")
        if preset is None:
            state.settings(InterpolateSettings).focus = ""
        ui = UIContext(session=Session(state))
        _, _, width, height = scene_viewport(ui, (1600, 1000), (1600, 1000))
        assert width < 1600 - 300  # the panels take their part of the window
        views = interpolate.build_scene(state, state.settings(interpolate.InterpolateSettings), 0.0).views
        assert len(views) == 6
        widths = [v.pixel_rect(width, height)[2] for v in views]
        assert min(widths) >= 400, widths


def test_the_lectures_matrix_example_is_what_the_lab_draws_at_t_half():
    state = interpolate_state("identity-to-x90")
    R0, R1 = state.settings(InterpolateSettings).ends()
    np.testing.assert_allclose(
        interp.interpolate("matrix_lerp", R0, R1, 0.5), [[1, 0, 0], [0, 0.5, -0.5], [0, 0.5, 0.5]], atol=1e-15
    )
    scene = interpolate.build_scene(state, state.settings(interpolate.InterpolateSettings), 0.0)
    caption = [v.label for v in scene.views if v.label.startswith("matrix_lerp")]
    assert caption == ["matrix_lerp   det 0.50"]


@pytest.mark.parametrize("preset", sorted(interpolate.PRESETS))
def test_the_charted_values_are_what_viewer_interpolation_computes(preset):
    state = interpolate_state(preset)
    R0, R1 = state.settings(InterpolateSettings).ends()
    data = interpolate.session_curves(state)
    t = np.linspace(0, 1, interpolate.SAMPLES)
    for method in interp.METHODS:
        M = interp.interpolate(method, R0, R1, t)
        np.testing.assert_allclose(data[method]["matrices"], M, atol=0)
        np.testing.assert_allclose(data[method]["det"], np.linalg.det(M), atol=1e-12)
        speed_t, speed = interp.angular_speed(M, t)
        np.testing.assert_allclose(data[method]["speed"][1], speed, atol=0)
        np.testing.assert_allclose(data[method]["to_end"][-1], 0.0, atol=1e-6)
    np.testing.assert_allclose(data["slerp"]["speed"][1], rot.geodesic_angle(R0, R1), atol=1e-9)  # the flat line
    q0, q1 = rot.matrix_to_quat(R0), rot.matrix_to_quat(R1)
    if np.dot(q0, q1) < 0:
        q1 = -q1
    np.testing.assert_allclose(
        data["quat_lerp"]["q_norm"], np.linalg.norm((1 - t)[:, None] * q0 + t[:, None] * q1, axis=1), atol=1e-12
    )


@pytest.mark.parametrize("preset", sorted(interpolate.PRESETS))
def test_slerps_trail_lies_on_a_circle_about_its_axis(preset):
    state = interpolate_state(preset)
    R0, R1 = state.settings(InterpolateSettings).ends()
    trail = interpolate.session_curves(state)["slerp"]["trail"]
    axis, _ = rot.matrix_to_axis_angle(R0.T @ R1)
    world_axis = R0 @ axis
    along = trail @ world_axis
    radial = np.linalg.norm(trail - along[:, None] * world_axis, axis=1)
    assert np.ptp(along) < 1e-12 and np.ptp(radial) < 1e-12 and radial.min() > 0.2
    if preset != "identity-to-x90":
        matrix = interpolate.session_curves(state)["matrix_lerp"]["trail"]
        assert np.ptp(np.linalg.norm(matrix - (matrix @ world_axis)[:, None] * world_axis, axis=1)) > 0.05


def test_each_shown_method_has_a_labelled_view_and_its_trail():
    state = interpolate_state("near-gimbal-lock", methods=("slerp", "euler_lerp", "matrix_lerp"))
    scene = interpolate.build_scene(state, state.settings(interpolate.InterpolateSettings), 0.0)
    assert [v.label.split()[0] for v in scene.views] == ["slerp", "matrix_lerp", "euler_lerp"]
    assert len({v.viewport for v in scene.views}) == 3
    big = max(scene.views, key=lambda v: v.viewport[2] * v.viewport[3])
    assert big.label.startswith("euler_lerp")  # the preset's view is drawn big
    for view in scene.views:
        trails = [
            i
            for i in view.items
            if type(i).__name__ == "Polyline" and i.color[:3] == interpolate.COLORS[view.label.split()[0]]
        ]
        assert len(trails) == 1 and len(trails[0].points) == interpolate.SAMPLES


def test_t_moves_at_the_set_speed_and_loops_or_stops():
    session = Session(interpolate_state("identity-to-x90"))
    settings = session.state.settings(InterpolateSettings)
    settings.t, settings.playing, settings.speed_per_s = 0.9, True, 0.5
    session.advance(0.1)
    assert settings.t == pytest.approx(0.95)
    session.advance(0.2)
    assert settings.t == pytest.approx(0.05) and settings.playing  # looped
    settings.loop, settings.t = False, 0.9
    session.advance(0.5)
    assert settings.t == 1.0 and not settings.playing  # stopped at the end
    assert not session.animating


def test_the_ends_are_edited_through_the_same_sync_model():
    from viewer.sync import OrientationSync
    from viewer.ui.interpolate_panel import _End

    state = interpolate_state("identity-to-x90")
    settings = state.settings(InterpolateSettings)
    end = _End(settings, "end_wxyz", state.euler)
    sync = OrientationSync(end)
    np.testing.assert_allclose(sync.euler_deg, [0, 0, 90], atol=1e-12)
    sync.set_euler([10, 20, 30])
    np.testing.assert_allclose(settings.ends()[1], rot.euler_to_matrix(np.radians([10, 20, 30]), "ZYX"), atol=1e-12)
    assert not sync.set_quaternion([0, 0, 0, 0]) and sync.errors["quaternion"]  # refused, end unchanged
    np.testing.assert_allclose(settings.ends()[1], rot.euler_to_matrix(np.radians([10, 20, 30]), "ZYX"), atol=1e-12)


def test_the_mode_section_is_saved_and_checked():
    with pytest.raises(StateError, match="'interpolate.t'"):
        state_from_dict({"version": 1, "interpolate": {"t": 1.5}})
    with pytest.raises(StateError, match="'interpolate.start_wxyz'"):
        state_from_dict({"version": 1, "interpolate": {"start_wxyz": [0, 0, 0, 0]}})
    with pytest.raises(StateError, match="'interpolate.matrix_lerp'"):
        state_from_dict({"version": 1, "interpolate": {"matrix_lerp": "yes"}})


# --------------------------------------------------------------------------
# Pictures
# --------------------------------------------------------------------------


def _side_view(state):
    state.camera.azimuth_deg, state.camera.elevation_deg, state.camera.distance = 90.0, 0.0, 5.0  # along -x
    state.display.show_global_axes = state.display.show_grid = False
    return state


def test_matrix_lerp_shrinks_the_cubes_by_what_its_determinant_says(headless):
    """identity-to-x90 at t = 0.5, seen along x: matrix lerp scales the y-z plane by sqrt(det) = 0.707."""
    size = (320, 320)
    slerp = headless.render(_side_view(interpolate_state("identity-to-x90", methods=("slerp",))), size)
    lerp = headless.render(_side_view(interpolate_state("identity-to-x90", methods=("matrix_lerp",))), size)
    det = 0.5

    # The gray cube stays at the centre; the green cube's distance from it shrinks by sqrt(det).
    def solid_green(image):  # not the faint ghost of slerp's cubes
        r, g, b = (image[..., c].astype(int) for c in range(3))
        return (g - np.maximum(r, b)) > 110

    centre = np.array(size) / 2
    d_slerp = np.linalg.norm(centroid(solid_green(slerp)) - centre)
    mask = solid_green(lerp)
    d_lerp = np.linalg.norm(centroid(mask) - centre)
    assert d_lerp / d_slerp == pytest.approx(np.sqrt(det), rel=0.04)
    area_ratio = mask.sum() / solid_green(slerp).sum()
    assert area_ratio < 0.8  # visibly smaller (the face shrinks in both directions, the ghost stays full size)


def test_a_matrix_lerp_through_a_singular_matrix_renders(draw):
    state = interpolate_state("identity-to-x90", methods=("matrix_lerp",))
    settings = state.settings(InterpolateSettings)
    settings.end_wxyz = tuple(rot.matrix_to_quat(rot.axis_angle_to_matrix([1, 1, 0], np.pi)))
    R0, R1 = settings.ends()
    assert abs(np.linalg.det(interp.interpolate("matrix_lerp", R0, R1, 0.5))) < 1e-12
    image = draw(interpolate.build_scene(state, state.settings(interpolate.InterpolateSettings), 0.0), (160, 120))
    assert image.std() > 1.0  # something is drawn, and no GL error (checked by the fixture)


# --------------------------------------------------------------------------
# The command line
# --------------------------------------------------------------------------


def _run(tmp_path, *args):
    import subprocess
    import sys

    return subprocess.run(
        [sys.executable, "-m", "viewer", "snapshot", *map(str, args)],
        cwd=tmp_path,
        env=viewer_env(),
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_the_readme_command_writes_the_lab_picture(tmp_path):
    result = _run(
        tmp_path,
        "--mode",
        "interpolate",
        "--preset",
        "identity-to-x90",
        "--t",
        "0.5",
        "--out",
        tmp_path / "lerp.png",
        "--save-state",
        tmp_path / "lerp.json",
        "--size",
        "480x320",
    )
    assert result.returncode == 0, result.stderr
    saved = json.loads((tmp_path / "lerp.json").read_text())
    assert saved["mode"] == "interpolate" and saved["interpolate"]["t"] == 0.5
    np.testing.assert_allclose(rot.quat_to_matrix(saved["interpolate"]["end_wxyz"]), rot.rot_x(np.pi / 2), atol=1e-12)
    result = _run(
        tmp_path,
        "--preset",
        "dot-below-zero",
        "--methods",
        "slerp,nlerp",
        "--out",
        tmp_path / "two.png",
        "--save-state",
        tmp_path / "two.json",
    )
    assert result.returncode == 0, result.stderr
    saved = json.loads((tmp_path / "two.json").read_text())["interpolate"]
    assert [m for m in interp.METHODS if saved[m]] == ["slerp", "nlerp"]


@pytest.mark.parametrize(
    "args, needle",
    [
        (("--preset", "x-to-y"), "--preset"),
        (("--methods", "slerp,squad"), "squad"),
        (("--t", "1.5"), "--t"),
        (("--t", "nan"), "--t"),
        (("--methods", ","), "methods"),
    ],
)
def test_bad_presets_methods_and_t_are_one_line_errors(tmp_path, args, needle):
    out = tmp_path / "out.png"
    result = _run(tmp_path, "--out", out, *args)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    last = result.stderr.strip().splitlines()[-1]
    assert "error:" in last and needle in last, result.stderr
    assert not out.exists()
    if args[0] == "--methods" and args[1] != ",":
        assert "slerp, nlerp, quat_lerp, matrix_lerp, euler_lerp, rotvec_lerp" in last
    if args[0] == "--preset":
        assert "identity-to-x90" in last


def test_a_convention_changed_anywhere_re_expresses_both_ends():
    from viewer.ui.interpolate_panel import _ends, follow_convention
    from viewer.ui.panels import UIContext

    ui = UIContext(session=Session(interpolate_state("near-gimbal-lock")))
    ends = _ends(ui)
    R0, R1 = ui.state.settings(InterpolateSettings).ends()
    ui.sync.set_convention(order="XYZ")  # changed in another panel
    follow_convention(ui, ends)
    for name, R in (("start", R0), ("end", R1)):
        end, sync = ends[name]
        assert end.euler.order == "XYZ"
        np.testing.assert_allclose(rot.euler_to_matrix(np.radians(sync.euler_deg), "XYZ"), R, atol=1e-9)
        sync.set_euler(list(sync.euler_deg))  # re-typing the shown angles changes nothing
        np.testing.assert_allclose(end.orientation, R, atol=1e-9)
    end, sync = ends["end"]
    sync.set_convention(order="ZXZ", intrinsic=False)  # chosen in the end's own Euler panel
    follow_convention(ui, ends, edited=end)
    assert (ui.state.euler.order, ui.state.euler.intrinsic) == ("ZXZ", False)
    assert ends["start"][0].euler.order == "ZXZ"
    np.testing.assert_allclose(ends["start"][0].orientation, R0, atol=1e-9)


def test_play_starts_again_from_zero_when_it_stopped_at_the_end():
    state = interpolate_state("identity-to-x90", t=1.0)
    settings = state.settings(InterpolateSettings)
    settings.loop = False
    interpolate.play(state.settings(interpolate.InterpolateSettings))
    assert settings.playing and settings.t == 0.0


# --------------------------------------------------------------------------
# Lesson 09: its detour and its slerp-against-nlerp moment
# --------------------------------------------------------------------------


def _lesson_09_step(name):
    """A session on lesson 09's step ``name`` at its snapshot moment, and the lab's settings there."""
    from lesson_files import shared_player
    from subprocess_env import REPO_ROOT

    player = shared_player(REPO_ROOT / "lessons" / "09_interpolation.py")
    assert player.error is None, player.error
    index = [step.name for step in player.steps].index(name)
    session = Session()
    session.lesson = player
    player.begin(session, index, camera="step")
    session.advance(player.steps[index].snapshot)
    assert player.error is None, player.error
    return session, session.state.settings(InterpolateSettings)


def test_lesson_09s_detour_step_detours_and_says_by_how_much():
    session, settings = _lesson_09_step("near_gimbal_lock")
    R0, R1 = settings.ends()
    ratio, speeds, _ = _measured("euler_lerp", R0, R1)
    turn = np.degrees(rot.geodesic_angle(R0, R1))
    assert ratio >= 1.5 and speeds >= 1.5, (ratio, speeds)
    text = session.scene().caption.text
    assert f"turns {turn * ratio:.0f} deg for the {turn:.0f} deg turn ({ratio:.2f}x)" in text
    assert f"speed varies {speeds:.1f}x" in text
    yaw, pitch, roll = np.degrees(rot.matrix_to_euler(R1, "ZYX"))
    assert f"yaw {yaw:.0f}, pitch {pitch:.0f}, roll {roll:.0f} deg" in text
    # at the picture's moment the Euler-lerp cube is far from slerp's
    apart = rot.geodesic_angle(
        interp.interpolate("euler_lerp", R0, R1, settings.t), interp.interpolate("slerp", R0, R1, settings.t)
    )
    assert np.degrees(apart) > 45, (settings.t, np.degrees(apart))


def test_lesson_09s_constant_speed_picture_is_taken_where_nlerp_and_slerp_differ():
    session, settings = _lesson_09_step("constant_speed")
    R0, R1 = settings.ends()
    t = np.linspace(0, 1, 401)
    gap = np.degrees(rot.geodesic_angle(interp.interpolate("nlerp", R0, R1, t), interp.interpolate("slerp", R0, R1, t)))
    now = np.degrees(
        rot.geodesic_angle(
            interp.interpolate("nlerp", R0, R1, settings.t), interp.interpolate("slerp", R0, R1, settings.t)
        )
    )
    assert now > 0.9 * gap.max() and now > 5.0, (settings.t, now, gap.max())  # not t = 0.5, where they meet
    slerp_turned = np.degrees(rot.geodesic_angle(R0, interp.interpolate("slerp", R0, R1, settings.t)))
    assert f"slerp has turned {slerp_turned:.1f} deg" in session.scene().caption.text


def test_the_charts_legend_shows_every_method_at_ui_scale_2(headless):
    """Each shown method's colour square in the legend, inside the panel column, at UI scale 2 in a 1280-wide window.

    A square is found as a block of 9x9 pixels of the method's colour: the chart lines (4 px wide at
    scale 2), the check marks and the coloured text are thinner, so only a legend square counts.
    """
    from scipy.ndimage import binary_erosion

    from viewer.ui.panels import UIContext

    state = interpolate_state("near-gimbal-lock")
    state.display.ui_scale = 2.0
    image = headless.render(state, (1280, 3600), panels=True)  # tall: the whole column, charts included
    panel_width = int(UIContext(session=Session(state)).panel_width(1280))
    panel = image[:, :panel_width].astype(int)
    for method, colour in interpolate.COLORS.items():
        near = np.abs(panel - np.array(colour) * 255).max(axis=-1) < 30
        assert binary_erosion(near, np.ones((9, 9), bool)).any(), f"{method} is missing from the legend"


def test_the_docs_numbers_for_the_presets_and_lesson_09_are_the_measured_ones():
    from subprocess_env import REPO_ROOT

    readme = " ".join(
        " ".join((REPO_ROOT / "docs" / name).read_text(encoding="utf-8").split())
        for name in ("teaching.md", "lessons.md")
    )
    R0, R1, _, _ = interpolate.PRESETS["near-gimbal-lock"]
    euler = interp.measure("euler_lerp", R0, R1, samples=interpolate.SAMPLES)
    assert (
        f"the end's ZYX angles are {interpolate.zyx(R1)}, so `euler_lerp`'s path is {euler.ratio:.2f}x the "
        f"{np.degrees(euler.turn):.0f} deg turn and its speed varies {euler.speed_ratio:.1f}x"
    ) in readme
    assert f"Euler lerp past the lock: {euler.ratio:.2f}x the turn" in readme  # lesson 09's, the same ends
    R0, R1, _, _ = interpolate.PRESETS["equal-rotvecs"]
    rotvec = interp.measure("rotvec_lerp", R0, R1, samples=interpolate.SAMPLES)
    assert f"`rotvec_lerp`'s path is {rotvec.ratio:.2f}x the {np.degrees(rotvec.turn):.0f} deg turn" in readme
    session, settings = _lesson_09_step("near_gimbal_lock")
    np.testing.assert_allclose(settings.ends()[1], interpolate.PRESETS["near-gimbal-lock"].R1, atol=1e-12)


@pytest.mark.parametrize("window, ui_scale", [((1600, 1000), 1.0), ((1280, 800), 2.0)])
@pytest.mark.parametrize("preset", sorted(interpolate.PRESETS))
def test_every_views_caption_fits_in_its_view_beside_the_panels(preset, window, ui_scale):
    """The caption's width in the font the renderer draws it with (viewer.render.text), plus its margin."""
    from viewer.render.text import word_width
    from viewer.ui.host import scene_viewport
    from viewer.ui.panels import UIContext

    state = interpolate_state(preset)
    state.display.ui_scale = ui_scale
    _, _, width, height = scene_viewport(UIContext(session=Session(state)), window, window)
    for view in interpolate.build_scene(state, state.settings(interpolate.InterpolateSettings), 0.0).views:
        text_width = word_width(view.label, max(int(round(view.label_size)), 6))
        assert view.label_size >= 12.0 * ui_scale  # readable: it grows with the UI scale
        assert text_width + 2 * 8 <= view.pixel_rect(width, height)[2], (view.label, view.label_size)
