"""docs/lecture-map.md stays true: every lecture item has a row, and every step, state, preset and test it
names exists."""

import re

import pytest

from subprocess_env import REPO_ROOT
from viewer.lesson_player import load_lesson
from viewer.modes.interpolate import PRESETS
from viewer.state_file import example_names

MAP = REPO_ROOT / "docs" / "lecture-map.md"
LECTURE = REPO_ROOT.parent / "shared" / "lecture" / "09-orientation-rotation.txt"
#: Headings with nothing to show: the title, the topics list, the quizzes (a poll site) and the closing page.
NO_CONTENT = re.compile(r"Computer Graphics|9 - Orientation|Topics Covered|Quiz #|Next Time")


def rows():
    found = []
    for line in MAP.read_text(encoding="utf-8").splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 5 and re.fullmatch(r"\d+–\d+", cells[0]):
            first, last = (int(n) for n in cells[0].split("–"))
            found.append((first, last, *cells[1:]))
    return found


ROWS = rows()


def test_the_map_has_its_rows_in_the_lectures_order():
    assert len(ROWS) >= 40
    starts = [first for first, *_ in ROWS]
    assert starts == sorted(starts) and all(first <= last for first, last, *_ in ROWS)


@pytest.mark.skipif(not LECTURE.exists(), reason="the lecture is in shared/, beside the project checkout")
def test_every_content_heading_of_the_lecture_falls_in_a_row():
    lines = LECTURE.read_text(encoding="utf-8").splitlines()
    headings = [
        (n, text) for n, text in enumerate(lines, start=1) if text.startswith("#") and not NO_CONTENT.search(text)
    ]
    missing = [(n, text) for n, text in headings if not any(first <= n <= last for first, last, *_ in ROWS)]
    assert not missing, f"lecture headings with no row in docs/lecture-map.md: {missing}"


def _steps(cell):
    """[(lesson prefix, step name)] of a cell like "03 `pitch_ninety`, `sweep_through`; 11 `thirty_degrees`"."""
    found = []
    for part in cell.split(";"):
        match = re.match(r"\s*(\d\d)\s+(.*)", part)
        if match:
            found += [(match.group(1), name) for name in re.findall(r"`([a-z0-9_]+)`", match.group(2))]
    return found


@pytest.mark.parametrize("row", ROWS, ids=lambda r: f"{r[0]}-{r[1]}")
def test_every_step_state_preset_and_test_a_row_names_exists(row):
    first, last, item, steps, where, test = row
    lessons = {path.name[:2]: path for path in (REPO_ROOT / "lessons").glob("[0-9][0-9]_*.py")}
    for prefix, name in _steps(steps):
        assert name in [s.name for s in load_lesson(lessons[prefix]).steps], f"lesson {prefix} has no step {name}"
    for state in re.findall(r"--state ([a-z-]+)", where):
        assert state in example_names(), state
    for preset in re.findall(r"--preset ([a-z0-9-]+)", where):
        assert preset in PRESETS, preset
    ((file, function),) = re.findall(r"`([a-z0-9_]+\.py)::([a-z0-9_]+)`", test)
    source = (REPO_ROOT / "tests" / file).read_text(encoding="utf-8")
    assert re.search(rf"^def {function}\(", source, re.MULTILINE), f"no test {file}::{function}"
