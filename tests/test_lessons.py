"""The lessons in lessons/: each loads, each step renders headless, one golden step each, the math they show.

Golden images: regenerate with ``python3 dev.py test tests/test_lessons.py --update-snapshots``
and look at every changed PNG before committing it.
"""

import ast
from pathlib import Path

import numpy as np
import pytest

from image_compare import check_against_baseline
from lesson_files import shared_player
from scene_states import LESSON_GOLDENS
from subprocess_env import REPO_ROOT
from viewer import rotations as rot
from viewer import scene as sd
from viewer.lesson_player import load_lesson
from viewer.modes.interpolate import InterpolateSettings
from viewer.session import Session

LESSONS = sorted((REPO_ROOT / "lessons").glob("[0-9][0-9]_*.py"))
SMALL = (160, 120)
GOLDEN_SIZE = (400, 300)  # big enough that the caption leaves most of the frame to the scene
#: The modules a lesson may import: the lesson API, the public math, numpy.
# viewer.modes.gimbal: the gimbal's own numbers (best_view, motion_path, race), numpy only, so that
# lesson 03 states the race the window plays, computed the same way; viewer.modes.space: the rotation
# spaces' maps (numpy only), so that a caption states the points the spaces draw.
PUBLIC = {
    "numpy",
    "viewer.lesson",
    "viewer.rotations",
    "viewer.interpolation",
    "viewer",
    "viewer.modes.gimbal",
    "viewer.modes.space",
}


def on_step(path, index, t=0.0):
    """A session showing step ``index`` of the lesson file at ``path``, ``t`` seconds in."""
    player = shared_player(path)
    assert player.error is None, player.error
    session = Session()
    session.lesson = player
    player.begin(session, index, camera="step")
    if t:
        session.advance(t)
    assert player.error is None, player.error
    return session, player


def test_the_lessons_follow_the_lecture_and_include_three_exercises():
    names = [path.stem for path in LESSONS]
    assert len(names) >= 13, names
    for topic in (
        "orientation_vs_rotation",
        "euler_angles",
        "gimbal_lock",
        "rotation_vectors",
        "rotation_matrix_properties",
        "arbitrary_axis",
        "quaternions",
        "conversions",
        "interpolation",
        "exp_and_log",
    ):
        assert any(topic in name for name in names), f"no lesson about {topic}: {names}"
    assert sum("exercise" in name for name in names) >= 3


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.stem)
def test_a_lesson_uses_only_the_lesson_api_and_the_public_math(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            modules = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            modules = [node.module] if node.level == 0 else ["(relative)"]
            if node.module == "viewer":
                modules = [f"viewer.{alias.name}" for alias in node.names]
        else:
            continue
        for module in modules:
            assert module in PUBLIC, f"{path.name} imports {module}; lessons use only {sorted(PUBLIC)}"
    assert 'if __name__ == "__main__":' in path.read_text(encoding="utf-8"), "python lessons/NN.py must run it"


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.stem)
def test_every_step_of_a_lesson_renders_headless_with_its_caption(path, headless):
    lesson = load_lesson(path)
    assert lesson.title and lesson.steps
    for index, step in enumerate(lesson.steps):
        assert step.title and step.text, f"{path.name} step {index + 1} needs a docstring: a title and text"
        for text in (step.title, step.text, lesson.intro):
            text.encode("latin-1")  # the caption font draws Latin-1: formulas in plain text
        session, player = on_step(path, index, step.snapshot)
        scene = session.scene()
        assert scene.caption.title.startswith(f"{index + 1}/{len(lesson.steps)}")
        image = headless.render_session(session, SMALL)
        assert headless.ctx.error == "GL_NO_ERROR"
        assert image.shape == (SMALL[1], SMALL[0], 3) and image.std() > 5, f"{path.name} step {index + 1} is blank"


@pytest.mark.parametrize("name", sorted(LESSON_GOLDENS))
def test_one_step_of_each_lesson_matches_its_golden_image(name, headless, request):
    path, index = LESSON_GOLDENS[name]
    session, player = on_step(REPO_ROOT / path, index, load_lesson(REPO_ROOT / path).steps[index].snapshot)
    actual = headless.render_session(session, GOLDEN_SIZE)
    assert headless.ctx.error == "GL_NO_ERROR"
    check_against_baseline(name, actual, headless.ctx, request.config.getoption("--update-snapshots"))


def test_every_lesson_has_a_golden_step():
    assert sorted({Path(path).name for path, _ in LESSON_GOLDENS.values()}) == [p.name for p in LESSONS]


# --------------------------------------------------------------------------
# The math the lessons show, checked against the oracle
# --------------------------------------------------------------------------


def lesson_path(prefix):
    return next(p for p in LESSONS if p.name.startswith(prefix))


def test_orientation_minus_orientation_ends_at_the_second_orientation():
    path = lesson_path("01")
    session, player = on_step(path, 2, 3.0)  # the rotation between, at its end
    B = rot.euler_to_matrix(np.radians([60.0, 25.0, 0.0]), "ZYX")
    np.testing.assert_allclose(session.state.orientation, B, atol=1e-12)
    assert r"$R_A^\mathsf{T} R_B$" in player.notes[0]


def test_the_euler_build_up_ends_at_rz_ry_rx_and_the_panels_show_its_angles():
    from scipy.spatial.transform import Rotation

    session, player = on_step(lesson_path("02"), 3, 2.0)  # roll, at its end
    expected = Rotation.from_euler("ZYX", [30, 30, 40], degrees=True).as_matrix()  # scipy: upper = intrinsic
    np.testing.assert_allclose(session.state.orientation, expected, atol=1e-12)
    np.testing.assert_allclose(session.sync.euler_deg, [30, 30, 40], atol=1e-9)


def test_the_practice_scene_turns_xang_one_radian_a_second():
    session, _ = on_step(lesson_path("02"), 7, 1.0)
    expected = rot.rot_z(np.radians(30)) @ rot.rot_y(np.radians(30)) @ rot.rot_x(1.0)
    np.testing.assert_allclose(session.state.orientation, expected, atol=1e-9)


def test_the_gimbal_lesson_locks_the_rig():
    from viewer.modes import gimbal

    session, _ = on_step(lesson_path("03"), 2)
    assert session.state.mode == "gimbal"
    assert gimbal.status(session.state, session.settings)["locked"]


def test_the_flip_at_pi_jumps_to_the_opposite_side():
    before, _ = on_step(lesson_path("04"), 3, 1.9)  # 178.5 deg about x
    after, _ = on_step(lesson_path("04"), 3, 2.1)  # 181.5 deg about x: 178.5 about -x
    v0, v1 = (rot.matrix_to_rotvec(s.state.orientation) for s in (before, after))
    assert v0[0] > 3.1 and v1[0] < -3.1


def test_the_three_step_method_ends_where_rodrigues_does():
    import importlib.util

    spec = importlib.util.spec_from_file_location("arbitrary_axis", lesson_path("06"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    R = rot.axis_angle_to_matrix(module.U, module.THETA)
    np.testing.assert_allclose(module.naive(6.0), R, atol=1e-12)
    np.testing.assert_allclose(module.rodrigues(module.U, module.THETA), R, atol=1e-12)
    np.testing.assert_allclose(module.naive(0.0), np.eye(3), atol=1e-12)


def test_q_and_minus_q_after_a_full_turn():
    session, _ = on_step(lesson_path("07"), 4, 4.0)  # 360 deg about z
    np.testing.assert_allclose(session.state.orientation, np.eye(3), atol=1e-12)


def test_the_spline_lesson_interpolates_the_lectures_table():
    import importlib.util

    from scipy.interpolate import CubicSpline

    spec = importlib.util.spec_from_file_location("interpolation", lesson_path("09"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    np.testing.assert_allclose(module.F, [0, 0.8415, 0.9093, 0.1411, -0.7568, -0.9589, -0.2794], atol=1e-4)
    x = np.linspace(0, 6, 61)
    np.testing.assert_allclose(
        module.natural_cubic_spline(module.X, module.F, x),
        CubicSpline(module.X, module.F, bc_type="natural")(x),
        atol=1e-12,
    )


def test_the_interpolation_steps_open_the_lab_between_the_right_ends():
    session, _ = on_step(lesson_path("09"), 4)
    settings = session.state.settings(InterpolateSettings)
    assert session.state.mode == "interpolate" and settings.playing
    np.testing.assert_allclose(rot.quat_to_matrix(settings.end_wxyz), rot.rot_x(np.pi / 2), atol=1e-12)


def test_the_lesson_of_the_lessons_page_runs_as_shown(tmp_path, headless):
    page = (REPO_ROOT / "docs" / "lessons.md").read_text(encoding="utf-8")
    fence = '```python title="yaw_pitch.py"\n'
    start = page.index(fence) + len(fence)
    code = page[start : page.index("```", start)]
    assert len(code.strip().splitlines()) <= 25, "the page's lesson stays short"
    path = tmp_path / "readme_lesson.py"
    path.write_text(code, encoding="utf-8")
    lesson = load_lesson(path)
    assert [step.title for step in lesson.steps] == ["Yaw: a turn about z", "Pitch: then about the new y axis"]
    session, player = on_step(path, 1, 2.0)
    np.testing.assert_allclose(session.sync.euler_deg, [30, 30, 0], atol=1e-9)
    assert player.notes == ["pitch = 30.0 deg"]
    assert headless.render_session(session, SMALL).std() > 5


# --------------------------------------------------------------------------
# What the class sees: the key vectors of lessons 04, 10 and 12 (they were inside the bodies)
# --------------------------------------------------------------------------

HALL = (1280, 800)


def arrow_shown_along(headless, session, color):
    """For each arrow drawn in ``color``: the fraction of its shaft that shows (the picture with the
    arrows minus the picture without them, at 1280x800 and UI scale 2, the caption left out)."""
    from key_vectors import coloured, pixels, shown_along, visible_mask

    shown = session.scene()
    scene = sd.Scene(shown.views, shown.background, None)  # the views then fill the frame
    is_key = coloured(color)
    mask = visible_mask(headless, scene, is_key, HALL)
    fractions = []
    for view in scene.views:
        x0, y0, w, h = view.pixel_rect(*HALL)
        for item in view.items:
            if isinstance(item, sd.MeshItem) and item.mesh == "cylinder" and is_key(item):
                start = item.model[:3, 3]
                ends = pixels([start, start + item.model[:3, 2]], view.camera, (w, h)) + (x0, y0)
                fractions.append(shown_along(mask, *ends))
    return fractions


KEY_ARROWS = [
    ("04", 0, "PURPLE"),
    ("04", 3, "PURPLE"),
    ("04", 4, "PURPLE"),
    ("10", 0, "PURPLE"),
    ("10", 2, "PURPLE"),
    ("10", 2, "ORANGE"),
    ("10", 3, "PURPLE"),
    ("12", 0, "PURPLE"),
    ("12", 2, "PURPLE"),
]


@pytest.mark.parametrize("prefix, index, color", KEY_ARROWS, ids=lambda v: str(v))
def test_a_lessons_rotation_vector_shows_along_its_whole_shaft(prefix, index, color, headless):
    from viewer import lesson as api

    path = lesson_path(prefix)
    session, _ = on_step(path, index, load_lesson(path).steps[index].snapshot)
    session.state.display.ui_scale = 2.0
    fractions = arrow_shown_along(headless, session, getattr(api, color))
    assert fractions, "the step draws no such arrow"
    assert min(fractions) >= 0.9, f"lesson {prefix} step {index + 1}: a vector shows along {min(fractions):.0%}"
