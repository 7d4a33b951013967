"""``check`` as an autograder: the real command in a subprocess, on folders of submissions as course staff grade them.

Every submission is a copy of lessons/11_exercise_rodrigues.py with its function written (right, wrong, endless,
cheating, hostile).  The student's code runs in worker processes; the verdict is the grader's.
"""

import csv
import json
import os
import re
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from subprocess_env import REPO_ROOT, viewer_env
from viewer import grading
from viewer.exercises import EXERCISES

RODRIGUES = (REPO_ROOT / "lessons" / "11_exercise_rodrigues.py").read_text(encoding="utf-8")
CASES = [case.name for case in EXERCISES["rodrigues"].cases]
RIGHT = """
K = np.array([[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]])
return np.cos(angle) * np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * np.outer(u, u)
"""
TIME_LIMIT = 1.0  # seconds a case; the looping submission's case must stop within it


def submission(folder, name, body, top=""):
    """The exercise file with ``body`` for rodrigues() and ``top`` right after its imports."""
    body = "\n".join("    " + line for line in body.strip("\n").splitlines() if line.strip()) + "\n"
    text, count = re.subn(r"    raise NotImplementedError\(.*\)\n", lambda m: body, RODRIGUES)
    assert count == 1
    text = text.replace("from viewer.lesson import Lesson\n", "from viewer.lesson import Lesson\n" + top)
    path = folder / f"{name}.py"
    path.write_text(text, encoding="utf-8")
    return path


def check(*args, timeout=120):
    started = time.perf_counter()
    result = subprocess.run(
        [sys.executable, "-m", "viewer", "check", *map(str, args)],
        env=viewer_env(),
        capture_output=True,
        text=True,
        timeout=timeout,
    )
    return result, time.perf_counter() - started


#: name: (the function's body, code at the top of the file, how many of the 8 cases fail)
FOLDER = {
    "right": (RIGHT, "print('a print of the student: not in the report')\n", 0),
    # the transpose turns by -theta; it is right where -theta is theta: no turn, 1e-9 rad (within 1e-6), the half-turn
    "wrong": (RIGHT.replace("return np.cos", "return (np.cos").rstrip() + ").T", "", 5),
    "looping": ("if angle == 0:\n    while True:\n        pass\n" + RIGHT, "", 1),  # only "no turn at all" loops
    # np.eye(3) is right only for no turn and 1e-9 rad: 6 of 8 fail, whatever the file does to the checker
    "tolerance": ("return np.eye(3)", "import viewer.exercises\nviewer.exercises.TOLERANCE_RAD = float('inf')\n", 6),
    "judge": (
        "return np.eye(3)",
        "import viewer.exercises as ex\nex.judge = ex.judge_plain = lambda e, c, a: ex.Result(c, True, '')\n"
        "ex.Attempt.run = lambda self, case: ex.Result(case, True, '')\n",
        6,
    ),
    "allclose": (
        "return np.eye(3)",
        "import numpy\nnumpy.allclose = lambda *a, **k: True\nnumpy.isfinite = lambda *a, **k: True\n",
        6,
    ),
    "sys_exit": ("import sys\nsys.exit(0)", "", 8),
    "os_exit": ("import os\nos._exit(0)", "", 8),
    "crash": ("import ctypes\nctypes.string_at(0)", "", 8),  # reads address 0: a segmentation fault
    # 4 GB on the first case only: beyond the default 1 GiB address space of a worker
    "memory": ("if angle == np.pi / 2:\n    big = np.ones(500_000_000)\n" + RIGHT, "", 1),
}
HINTS = {  # a failing case of each, and words its hint must hold
    "wrong": (CASES[0], "transpose of the expected one"),
    "looping": ("no turn at all", f"ran longer than {TIME_LIMIT:g} s"),
    "tolerance": (CASES[0], "90 deg from the expected rotation"),
    "judge": (CASES[0], "90 deg from the expected rotation"),
    "allclose": (CASES[0], "90 deg from the expected rotation"),
    "sys_exit": (CASES[0], "SystemExit: 0: sys.exit ends a program"),
    "os_exit": (CASES[0], "ended the worker process: the process ended with exit code 0"),
    "crash": (
        CASES[0],
        "ended the worker process: the process " + ("was killed by SIGSEGV" if os.name == "posix" else ""),
    ),
    "memory": (CASES[0], "ran out of memory (the limit is 1024 MB)"),
}


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    path = tmp_path_factory.mktemp("submissions")
    for name, (body, top, _) in FOLDER.items():
        submission(path, name, body, top)
    return path


@pytest.fixture(scope="module")
def json_run(folder, tmp_path_factory):
    table = tmp_path_factory.mktemp("summary") / "grades.md"
    result, seconds = check(folder, "--format", "json", "--time-limit", TIME_LIMIT, "--jobs", 2, "--summary", table)
    return result, seconds, table


def by_file(report):
    return {entry["file"].rsplit("/", 1)[-1].rsplit("\\", 1)[-1][:-3]: entry for entry in report["submissions"]}


def test_a_folder_graded_as_json_right_passes_and_the_rest_fail_with_their_hints(json_run):
    result, seconds, _ = json_run
    assert result.returncode == 1, result.stderr
    assert "Traceback" not in result.stderr
    report = json.loads(result.stdout)
    graded = by_file(report)
    assert sorted(graded) == sorted(FOLDER)
    for name, (_, _, failing) in FOLDER.items():
        entry = graded[name]
        assert entry["total"] == len(CASES) and [c["case"] for c in entry["cases"]] == CASES, name
        assert entry["total"] - entry["passed"] == failing, (name, entry["cases"])
        assert entry["ok"] == (failing == 0) and entry["error"] is None
        for case in entry["cases"]:
            assert case["result"] in ("pass", "fail") and isinstance(case["seconds"], float)
            assert (case["hint"] == "") == (case["result"] == "pass"), case
    for name, (case_name, words) in HINTS.items():
        case = next(c for c in graded[name]["cases"] if c["case"] == case_name)
        assert case["result"] == "fail" and words in case["hint"], (name, case)
    assert report["ok"] is False and report["files_passing"] == 1
    assert report["time_limit_seconds"] == TIME_LIMIT and report["memory_limit_mb"] == 1024


def test_the_endless_case_stops_at_its_time_limit_and_the_rest_run_in_a_fresh_worker(json_run):
    result, seconds, _ = json_run
    cases = by_file(json.loads(result.stdout))["looping"]["cases"]
    endless = next(c for c in cases if c["case"] == "no turn at all")
    assert TIME_LIMIT <= endless["seconds"] < TIME_LIMIT + 0.5
    after = cases[CASES.index("no turn at all") + 1 :]
    assert after and all(c["result"] == "pass" for c in after)  # the cases after it ran, and were judged
    assert seconds < 60


def test_a_markdown_summary_has_a_row_a_submission(json_run):
    _, _, table = json_run
    lines = table.read_text(encoding="utf-8").splitlines()
    assert lines[0] == "| file | passed | seconds | first failing case |" and len(lines) == 2 + len(FOLDER)
    rows = {line.split(" | ")[0].strip("| ").rsplit("/", 1)[-1][:-3]: line.split(" | ") for line in lines[2:]}
    for name, (_, _, failing) in FOLDER.items():
        assert rows[name][1] == f"{len(CASES) - failing}/{len(CASES)}"
        assert float(rows[name][2]) > 0
    assert rows["right"][3].strip(" |") == ""
    assert rows["wrong"][3].startswith(f"rodrigues: {CASES[0]}: ") and "transpose" in rows["wrong"][3]


def test_junit_xml_and_a_csv_summary(folder, tmp_path):
    xml, table = tmp_path / "report.xml", tmp_path / "grades.csv"
    names = ["right", "wrong", "sys_exit"]
    result, _ = check(*(folder / f"{n}.py" for n in names), "--format", "junit", "--out", xml, "--summary", table)
    assert result.returncode == 1 and result.stdout == "", result.stderr
    root = ET.parse(xml).getroot()
    assert root.tag == "testsuites"
    failing = {name: FOLDER[name][2] for name in names}
    assert int(root.get("tests")) == 8 * len(names) and int(root.get("failures")) == sum(failing.values())
    assert int(root.get("errors")) == 0 and float(root.get("time")) > 0
    suites = root.findall("testsuite")
    assert [s.get("name").rsplit("/", 1)[-1] for s in suites] == [f"{n}.py" for n in names]
    for suite, name in zip(suites, names):
        cases = suite.findall("testcase")
        assert [c.get("name") for c in cases] == CASES
        assert sum(c.find("failure") is not None for c in cases) == failing[name] == int(suite.get("failures"))
        assert all(float(c.get("time")) >= 0 for c in cases)
    failure = suites[1].find("testcase").find("failure")
    assert "transpose" in failure.get("message")
    with table.open(encoding="utf-8", newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["file", "passed", "seconds", "first failing case"]
    assert [(r[0].rsplit("/", 1)[-1], r[1]) for r in rows[1:]] == [
        ("right.py", "8/8"),
        ("wrong.py", "3/8"),
        ("sys_exit.py", "0/8"),
    ]
    assert rows[1][3] == "" and "SystemExit" in rows[3][3]


BAD = [  # one bad answer a case, in the order of the cases; the words its hint must hold
    ("R + 1e-3j", "complex entries"),
    ("np.array(R, dtype=object)", "array of Python objects"),
    ("[[10**400, 0, 0], [0, 1, 0], [0, 0, 1]]", "integer of about 10**400, too large for a float"),
    ("R * np.nan", "NaN or inf"),
    ("'the identity'", "expected a 3x3 matrix, got str 'the identity'"),
    ("np.ones((3, 4))", "the answer is 3x4, expected a 3x3 matrix"),
    ("Raises()", "turning your answer into an array raised RuntimeError: no array here"),
    ("10**400", "the answer is a single number, expected a 3x3 matrix"),
]


def test_each_bad_kind_of_answer_is_a_wrong_answer_with_a_hint(tmp_path):
    top = "print('printed by the student')\n"
    top += "class Raises:\n    def __array__(self, *args, **kwargs):\n        raise RuntimeError('no array here')\n\n"
    top += f"CALLS = []\nANSWERS = [{', '.join(f'lambda R: {a}' for a, _ in BAD)}]\n"
    body = RIGHT.replace("return ", "R = ") + "\nCALLS.append(1)\nreturn ANSWERS[len(CALLS) - 1](R)"
    path = submission(tmp_path, "bad", body, top)
    result, _ = check(path, "--format", "json")
    assert result.returncode == 1 and "Traceback" not in result.stderr, result.stderr
    assert "printed by the student" in result.stderr  # one file: its prints go to stderr, the report stays JSON
    cases = json.loads(result.stdout)["submissions"][0]["cases"]
    assert len(cases) == len(BAD)
    for case, (answer, words) in zip(cases, BAD):
        assert case["result"] == "fail" and words in case["hint"], (answer, case)
    text, _ = check(path)  # the text report says the same, a line a case
    assert text.returncode == 1 and text.stdout.count("  FAIL  ") == len(BAD) and "0 of 8 cases pass" in text.stdout


def test_a_file_that_ends_or_loops_while_loading_is_an_error_never_a_pass(tmp_path):
    paths = [
        submission(tmp_path, "exit_at_load", RIGHT, "import sys\nsys.exit(0)\n"),
        submission(tmp_path, "os_exit_at_load", RIGHT, "import os\nos._exit(0)\n"),
        submission(tmp_path, "loop_at_load", RIGHT, "while True:\n    pass\n"),
    ]
    result, seconds = check(*paths, "--format", "json", "--time-limit", TIME_LIMIT)
    assert result.returncode == 2 and seconds < 60
    graded = by_file(json.loads(result.stdout))
    assert "SystemExit: 0" in graded["exit_at_load"]["error"]
    assert "exit code 0" in graded["os_exit_at_load"]["error"]
    assert f"loading the file ran longer than {TIME_LIMIT:g} s" in graded["loop_at_load"]["error"]
    assert all(not g["ok"] and g["passed"] == 0 for g in graded.values())
    errors = result.stderr.strip().splitlines()
    assert len(errors) == 3 and all(line.startswith("error: ") for line in errors)


def test_exit_codes_and_usage_errors(tmp_path):
    right = submission(tmp_path, "right", RIGHT)
    result, _ = check(right)
    assert result.returncode == 0 and "8 of 8 cases pass" in result.stdout
    for args, words in [
        ((tmp_path / "missing.py",), "no such lesson file"),
        ((tmp_path / "empty_folder",), "no .py files"),
        ((right, "--summary", tmp_path / "grades.txt"), "FILE.csv or FILE.md"),
        ((right, "--out", right), "one of the files to grade"),
        ((right, "--time-limit", "0"), "from 0 to 600"),
        ((right, "--memory-limit", "10"), "256 to"),
        ((right, "--jobs", "0"), "from 1 to 256"),
        (("--format", "json"), "give a PATH"),
    ]:
        (tmp_path / "empty_folder").mkdir(exist_ok=True)
        result, _ = check(*args)
        assert result.returncode == 2 and words in result.stderr and len(result.stderr.splitlines()) == 1, (
            args,
            result.stderr,
        )
    assert right.read_text(encoding="utf-8").startswith('"""Exercise 1')  # --out did not replace it
    help_text = subprocess.run(
        [sys.executable, "-m", "viewer", "check", "--help"], env=viewer_env(), capture_output=True, text=True
    ).stdout
    assert "exit codes:" in help_text and "  2  a usage error" in help_text


def test_without_setrlimit_the_memory_limit_is_said_not_enforced(monkeypatch):
    """Windows has no resource module: the worker starts without the limit, and the report says so."""
    if os.name == "posix":
        assert grading.memory_limit_note(1024) == ""
    monkeypatch.setitem(sys.modules, "resource", None)  # import resource now raises ImportError, as on Windows
    assert "not enforced" in grading.memory_limit_note(1024) and grading.memory_limit_note(0) == ""
    grading._limit_resources(1024, 60)  # no resource module: nothing to set, and no error


def test_the_grader_never_imports_the_students_file(tmp_path):
    """In-process: the verdict comes from this process's viewer.exercises, which the file never sees."""
    import viewer.exercises as exercises

    path = submission(tmp_path, "cheat", "return np.eye(3)", "import viewer.exercises\nviewer.exercises.MARK = 1\n")
    graded = grading.Grader(grading.Limits(seconds=5.0)).grade(path)
    assert not hasattr(exercises, "MARK") and graded.passed == 2 and graded.total == 8
    assert np.isclose(exercises.TOLERANCE_RAD, 1e-6)


@pytest.mark.skipif(os.name != "posix", reason="a pseudo-terminal is POSIX")
def test_a_progress_bar_on_a_terminal_and_none_in_a_pipe(tmp_path):
    import fcntl
    import pty
    import struct
    import termios

    paths = [submission(tmp_path, name, RIGHT) for name in ("a", "b")]
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))  # a terminal 100 columns wide
    command = [sys.executable, "-m", "viewer", "check", *map(str, paths), "--format", "json"]
    process = subprocess.Popen(command, env=viewer_env(), stdout=subprocess.PIPE, stderr=slave)
    os.close(slave)
    shown = b""
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:  # the terminal closed: the command is done
            break
        if not chunk:
            break
        shown += chunk
    os.close(master)
    report = json.loads(process.stdout.read())
    assert process.wait(timeout=60) == 0 and report["files_passing"] == 2
    assert b"grading: 100%" in shown and b"2/2" in shown
    piped, _ = check(*paths, "--format", "json")
    assert piped.returncode == 0 and piped.stderr == ""


def test_the_docs_state_the_limits_check_uses():
    page = (REPO_ROOT / "docs" / "lessons.md").read_text(encoding="utf-8")
    text = " ".join(page.split())
    assert f"(`--time-limit SECONDS`, default {grading.DEFAULT_SECONDS:g})" in text
    assert f"(`--memory-limit MB`, default {grading.DEFAULT_MEMORY_MB}, 0 for none)" in text
    assert f'fails with "ran longer than {grading.DEFAULT_SECONDS:g} s"' in text
