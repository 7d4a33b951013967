"""The exercises: a reference solution passes, typical wrong ones fail with the hint that names the mistake.

Each answer is written into a copy of the exercise's lesson file, as a student would.
"""

import re
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from subprocess_env import REPO_ROOT, viewer_env
from viewer import rotations as rot
from viewer.commands.check import check_file
from viewer.exercises import EXERCISES, Case, judge, judge_plain
from viewer.lesson_player import LessonPlayer
from viewer.session import Session

FILES = {
    "rodrigues": "lessons/11_exercise_rodrigues.py",
    "matrix_log": "lessons/12_exercise_matrix_log.py",
    "slerp": "lessons/13_exercise_slerp.py",
    "euler_zyx": "lessons/14_exercise_euler_angles.py",
}

SOLUTIONS = {
    "rodrigues": """
        K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
        return np.cos(angle) * np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * np.outer(u, u)
    """,
    "matrix_log": """
        cos_theta = (np.trace(R) - 1) / 2
        if cos_theta >= 1:
            return np.zeros(3)
        if cos_theta <= -1 + 1e-12:
            i = int(np.argmax(np.diag(R)))
            omega = (R[:, i] + np.eye(3)[:, i]) / np.sqrt(2 * (1 + R[i, i]))
            return np.pi * omega
        theta = np.arccos(cos_theta)
        return theta * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * np.sin(theta))
    """,
    "slerp": """
        q0, q1 = q0 / np.linalg.norm(q0), q1 / np.linalg.norm(q1)
        if q0 @ q1 < 0:
            q1 = -q1
        W = np.arccos(min(q0 @ q1, 1.0))
        if W < 1e-6:
            q = (1 - t) * q0 + t * q1
            return q / np.linalg.norm(q)
        return (np.sin((1 - t) * W) * q0 + np.sin(t * W) * q1) / np.sin(W)
    """,
    "euler_zyx": """
        pitch = -np.arcsin(np.clip(R[2, 0], -1, 1))
        if abs(R[2, 0]) < 1 - 1e-12:
            return np.array([np.arctan2(R[1, 0], R[0, 0]), pitch, np.arctan2(R[2, 1], R[2, 2])])
        return np.array([np.arctan2(-R[0, 1], R[1, 1]), pitch, 0.0])  # the lock: roll = 0
    """,
}

#: (exercise, the student's body, a case name that fails, words the hint must contain)
WRONG = [
    (
        "rodrigues",
        SOLUTIONS["rodrigues"].replace(
            "[[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]]",
            "[[0, u[2], -u[1]], [-u[2], 0, u[0]], [u[1], -u[0], 0]]",
        ),
        "a quarter turn about z",
        "transpose of the expected one",
    ),
    (
        "rodrigues",
        "angle = np.radians(angle)\n" + textwrap.dedent(SOLUTIONS["rodrigues"]).strip(),
        "a quarter turn about z",
        "treated as degrees",
    ),
    (
        "rodrigues",
        SOLUTIONS["rodrigues"].replace("(1 - np.cos(angle)) * np.outer(u, u)", "np.outer(u, u)"),
        "30 deg about (1, 2, 2)/3",
        "needs its factor (1 - cos theta)",
    ),  # at 90 deg 1 - cos = 1 hides it
    ("rodrigues", "return np.eye(4)", "a quarter turn about z", "expected a 3x3 matrix"),
    ("rodrigues", "return 2 * np.eye(3)", "a quarter turn about z", "not a rotation"),
    (
        "matrix_log",
        """
        theta = np.arccos((np.trace(R) - 1) / 2)
        return theta * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * np.sin(theta))
     """,
        "the identity (case i: theta = 0)",
        "the lecture's case i",
    ),
    (
        "matrix_log",
        """
        theta = np.arccos((np.trace(R) - 1) / 2)
        if theta == 0:
            return np.zeros(3)
        return theta * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2 * np.sin(theta))
     """,
        "a half-turn about x (case ii)",
        "case ii",
    ),
    (
        "matrix_log",
        SOLUTIONS["matrix_log"]
        .replace("theta = np.arccos(cos_theta)", "theta = np.degrees(np.arccos(cos_theta))")
        .replace("/ (2 * np.sin(theta))", "/ (2 * np.sin(np.radians(theta)))"),
        "a quarter turn about z",
        "in degrees",
    ),
    (
        "matrix_log",
        SOLUTIONS["matrix_log"].replace(
            "R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]",
            "R[1, 2] - R[2, 1], R[2, 0] - R[0, 2], R[0, 1] - R[1, 0]",
        ),
        "a quarter turn about z",
        "points the wrong way",
    ),
    (
        "matrix_log",
        SOLUTIONS["matrix_log"]
        .replace("return theta * np.array", "return np.array")
        .replace("/ (2 * np.sin(theta))", "/ (2 * np.sin(theta)) * 1.0 / 1.0"),
        "a quarter turn about z",
        "unit axis",
    ),
    (
        "matrix_log",
        "return np.array([0.0, 0.0, 1.0]), np.pi / 2",
        "a quarter turn about z",
        "expected a rotation vector",
    ),
    (
        "slerp",
        """
        q0, q1 = q0 / np.linalg.norm(q0), q1 / np.linalg.norm(q1)
        if q0 @ q1 < 0:
            q1 = -q1
        q = (1 - t) * q0 + t * q1
        return q / np.linalg.norm(q)
     """,
        "a big turn, 160 deg about z, t = 0.3",
        "that is nlerp",
    ),
    (
        "slerp",
        SOLUTIONS["slerp"].replace("if q0 @ q1 < 0:\n            q1 = -q1", "pass"),
        "q0 . q1 < 0: the short way, t = 0.3",
        "long way round",
    ),
    (
        "slerp",
        """
        W = np.arccos(q0 @ q1)
        return (np.sin((1 - t) * W) * q0 + np.sin(t * W) * q1) / np.sin(W)
     """,
        "almost equal ends (1e-9 rad apart), t = 0.5",
        "fall back to (normalised) lerp",
    ),
    ("slerp", "return (1 - t) * q0 + t * q1", "a big turn, 160 deg about z, t = 0.3", "plain lerp"),
    (
        "euler_zyx",
        """
        return np.array([np.arctan2(R[1, 0], R[0, 0]), -np.arcsin(R[2, 0]), np.arctan2(R[2, 1], R[2, 2])])
     """,
        "gimbal lock: pitch 90 (any yaw and roll with the same yaw - roll)",
        "choose roll = 0",
    ),
    (
        "euler_zyx",
        SOLUTIONS["euler_zyx"].replace(
            "return np.array([np.arctan2(R[1, 0], R[0, 0]), pitch, np.arctan2(R[2, 1], R[2, 2])])",
            "return np.degrees([np.arctan2(R[1, 0], R[0, 0]), pitch, np.arctan2(R[2, 1], R[2, 2])])",
        ),
        "(40, -20, 75) deg",
        "in degrees",
    ),
    (
        "euler_zyx",
        SOLUTIONS["euler_zyx"].replace(
            "return np.array([np.arctan2(R[1, 0], R[0, 0]), pitch, np.arctan2(R[2, 1], R[2, 2])])",
            "return np.array([np.arctan2(R[2, 1], R[2, 2]), pitch, np.arctan2(R[1, 0], R[0, 0])])",
        ),
        "(40, -20, 75) deg",
        "order (roll, pitch, yaw)",
    ),
    (
        "slerp",
        SOLUTIONS["slerp"].replace(
            "np.sin((1 - t) * W) * q0 + np.sin(t * W) * q1", "np.sin(t * W) * q0 + np.sin((1 - t) * W) * q1"
        ),
        "t = 0 gives q0",
        "t runs backwards",
    ),
]


def student_copy(tmp_path, name, body):
    """The exercise file with its NotImplementedError line replaced by ``body``."""
    text = (REPO_ROOT / FILES[name]).read_text(encoding="utf-8")
    body = textwrap.indent(textwrap.dedent(body).strip("\n"), "    ") + "\n"
    solved, count = re.subn(r"    raise NotImplementedError\(.*\)\n", lambda m: body, text)
    assert count == 1
    path = tmp_path / f"my_{name}.py"
    path.write_text(solved, encoding="utf-8")
    return path


def check(path):
    lines = []
    code = check_file(path, out=lines.append)
    return code, lines


@pytest.mark.parametrize("name", sorted(FILES))
def test_the_reference_solution_passes_every_case(tmp_path, name):
    code, lines = check(student_copy(tmp_path, name, SOLUTIONS[name]))
    assert code == 0, "\n".join(lines)
    assert sum(line.startswith("  PASS") for line in lines) == len(EXERCISES[name].cases)


@pytest.mark.parametrize("name", sorted(FILES))
def test_the_unsolved_exercise_fails_every_case_and_says_why(name):
    code, lines = check(REPO_ROOT / FILES[name])
    assert code == 1
    fails = [line for line in lines if line.startswith("  FAIL")]
    assert len(fails) == len(EXERCISES[name].cases) and all("NotImplementedError" in line for line in fails)


@pytest.mark.parametrize("name, body, case, hint", WRONG, ids=[f"{w[0]}-{w[3][:24]}" for w in WRONG])
def test_a_typical_wrong_answer_fails_with_the_hint_that_names_it(tmp_path, name, body, case, hint):
    code, lines = check(student_copy(tmp_path, name, body))
    assert code == 1
    failed = [line for line in lines if line.startswith(f"  FAIL  {case}")]
    assert failed and hint in failed[0], "\n".join(lines)


def test_an_answer_that_changes_its_input_in_place_is_judged_on_its_own(tmp_path):
    body = "R += np.eye(3)\nR /= 2\nR = 2 * R - np.eye(3)\n" + textwrap.dedent(SOLUTIONS["matrix_log"]).strip()
    code, lines = check(student_copy(tmp_path, "matrix_log", body))
    assert code == 0, "\n".join(lines)


def test_check_is_a_command_that_exits_1_on_a_failure_and_0_when_solved(tmp_path):
    def run(path):
        return subprocess.run(
            [sys.executable, "-m", "viewer", "check", str(path)],
            env=viewer_env(),
            capture_output=True,
            text=True,
            timeout=120,
        )

    result = run(student_copy(tmp_path, "slerp", SOLUTIONS["slerp"]))
    assert result.returncode == 0 and "6 of 6 cases pass" in result.stdout, result.stdout + result.stderr
    result = run(student_copy(tmp_path, "slerp", "return (1 - t) * q0 + t * q1"))
    assert result.returncode == 1 and "FAIL" in result.stdout and "Hint:" in result.stdout
    result = run(REPO_ROOT / "lessons" / "01_orientation_vs_rotation.py")
    assert result.returncode == 2 and "has no exercises" in result.stderr
    broken = tmp_path / "broken.py"
    broken.write_text("from viewer.lesson import Lesson\nlesson = Lesson('x'\n")
    result = run(broken)
    assert (
        result.returncode == 2
        and result.stderr.startswith(f"error: {broken}, line ")
        and "Traceback" not in result.stderr
    )
    assert (
        subprocess.run(
            [sys.executable, "-m", "viewer", "check"], env=viewer_env(), capture_output=True, text=True, timeout=120
        ).returncode
        == 0
    )  # without PATH: the self-check, as before


def test_answers_are_compared_as_rotations():
    rodrigues = EXERCISES["rodrigues"]
    case = Case("a half-turn", ((0.0, 0.6, 0.8), np.pi))
    R = rot.axis_angle_to_matrix((0.0, 0.6, 0.8), np.pi)
    assert judge(rodrigues, case, R + 3e-8).passed  # the geodesic angle is within tolerance
    assert not judge(rodrigues, case, rot.orthonormalize(R @ rot.rot_x(1e-5))).passed
    log = EXERCISES["matrix_log"]
    half = Case("half-turn", (rot.rot_x(np.pi),))
    assert judge(log, half, [np.pi, 0, 0]).passed and judge(log, half, [-np.pi, 0, 0]).passed  # v and -v
    quarter = Case("quarter", (rot.rot_z(np.pi / 2),))
    result = judge(log, quarter, [0, 0, np.pi / 2 - 2 * np.pi])  # the same rotation, but not the principal log
    assert not result.passed and "[0, pi]" in result.message
    slerp = EXERCISES["slerp"]
    q = rot.axis_angle_to_quat((0, 0, 1), 0.3)
    ends = Case("ends", ((1.0, 0.0, 0.0, 0.0), q, 1.0))
    assert judge(slerp, ends, -q).passed  # q and -q: one orientation
    assert "not unit" in judge(slerp, ends, 2 * q).message
    assert "(x, y, z, w) order" in judge(slerp, ends, np.roll(q, -1)).message
    euler = EXERCISES["euler_zyx"]
    lock = Case("lock", (rot.euler_to_matrix(np.radians([40, 90, 25]), "ZYX"),))
    for angles in ([40, 90, 25], [15, 90, 0], [-5, 90, -20]):  # one matrix: every split of yaw - roll is right
        assert judge(euler, lock, np.radians(angles)).passed, angles
    assert not judge(euler, lock, np.radians([40, 90, 0])).passed


def test_the_exercise_step_draws_the_students_answer_beside_the_reference(tmp_path, headless):
    path = student_copy(tmp_path, "rodrigues", SOLUTIONS["rodrigues"].replace("-u[2], u[1]]", "u[2], -u[1]]"))
    player = LessonPlayer(path)
    session = Session()
    session.lesson = player
    player.begin(session, 0, camera="step")
    assert player.error is None
    views = session.scene().views  # side by side: yours (left), the reference (right)
    bodies = [[item for item in view.items if getattr(item, "mesh", "") == "cube"] for view in views]
    assert [len(cubes) for cubes in bodies] == [1, 1]
    assert views[0].viewport[0] < views[1].viewport[0]
    assert "yours: " in session.scene().caption.text and "Hint:" in session.scene().caption.text
    image = headless.render_session(session, (160, 120))
    assert image.std() > 5


class _ArrayRaises:
    def __array__(self, *args, **kwargs):
        raise ValueError("no array here")


class _ArrayIsNoArray:
    def __array__(self, *args, **kwargs):
        return "not an array"


_R = rot.axis_angle_to_matrix((0.0, 0.0, 1.0), np.pi / 2)

#: answers to rodrigues' first case (a quarter turn about z) that are no finite real 3x3 array, and their hints
NO_ARRAY = [
    (_R + 1e-3j, "complex entries"),
    (_R + 0j, "complex entries"),  # a zero imaginary part too: a rotation is real
    (_R.astype(object), "array of Python objects"),
    ([[10**400, 0, 0], [0, 1, 0], [0, 0, 1]], "integer of about 10**400"),
    (10**400, "the answer is a single number"),
    (_R * np.nan, "NaN or inf"),
    (_R.astype(np.longdouble) * np.longdouble("1e4000"), "NaN or inf"),  # beyond float64 (inf where longdouble is it)
    ("R", "got str 'R'"),
    (None, "got NoneType None"),
    ({"R": 1}, "got dict"),
    (_R == 1, "True/False entries"),
    (np.ones((3, 4)), "the answer is 3x4, expected a 3x3 matrix"),
    (np.zeros(10**6), "the answer is 1000000 numbers"),
    (_ArrayRaises(), "raised ValueError: no array here"),
    (_ArrayIsNoArray(), "raised ValueError: object __array__ method not producing an array"),
    ((np.zeros(3), 1.0), "got tuple"),
]


@pytest.mark.parametrize("answer, words", NO_ARRAY, ids=[w for _, w in NO_ARRAY])
def test_an_answer_that_is_no_finite_real_array_is_a_wrong_answer_with_a_hint(answer, words):
    exercise = EXERCISES["rodrigues"]
    result = judge(exercise, exercise.cases[0], answer)
    assert not result.passed and words in result.message, result.message


def test_a_plain_answer_is_checked_again_by_the_grader():
    """What a worker sends is judged only if it is a finite real array of the right shape, whatever it claims."""
    exercise = EXERCISES["rodrigues"]
    case = exercise.cases[0]
    assert judge_plain(exercise, case, {"shape": [3, 3], "values": _R.tolist()}).passed
    for forged in (
        {"shape": [3, 3], "values": [[1, 0, 0], [0, 1, 0]]},  # two rows
        {"shape": [3, 3], "values": [[True, 0, 0], [0, 1, 0], [0, 0, 1]]},
        {"shape": [3, 3], "values": [["1", 0, 0], [0, 1, 0], [0, 0, 1]]},
        {"shape": [3, 3], "values": [[float("inf"), 0, 0], [0, 1, 0], [0, 0, 1]]},
        {"passed": True},
        "pass",
        None,
    ):
        assert not judge_plain(exercise, case, forged).passed, forged
