"""Bounded work, safe files and one-line errors in lessons and their exports (issue 24, items 3 to 5).

The Stage's limits cut text with a visible "…" or refuse with one line; the
caption's cut draws only the lines that fit; ``--record`` refuses a budget
it cannot keep before a frame is drawn; ``--snapshot`` and ``--handout``
hold one picture at a time; no export overwrites its lesson; every error
is one line, exit code 2, the whole text with ``--traceback``.  The
command line runs in subprocesses, as a user runs it.
"""

import gc
import os
import subprocess
import sys
import textwrap
import weakref
from pathlib import Path

import numpy as np
import pytest

from subprocess_env import viewer_env
from viewer import lesson as api
from viewer import scene as sd
from viewer.lesson import ELLIPSIS, Lesson, Stage
from viewer.lesson_export import MAX_RECORD_FRAMES, step_file_name, write_steps
from viewer.lesson_player import LessonPlayer, step_state
from viewer.messages import MESSAGE_CHARS

# -- helpers ---------------------------------------------------------------------------------------


def lesson_file(folder, body, name="my.py"):
    """A lesson file ``folder/name`` made of ``body`` (its steps), runnable as a script."""
    path = folder / name
    path.write_text(
        "import os\nimport numpy as np\nfrom viewer.lesson import Lesson\n"
        'lesson = Lesson("test")\n' + textwrap.dedent(body) + '\nif __name__ == "__main__":\n    lesson.main()\n',
        encoding="utf-8",
    )
    return path


ONE_STEP = '''
@lesson.step
def one(s):
    """One: the lecture's scene"""
    s.euler("ZYX", 30, 20, 10)
'''


def run(*args, cwd):
    """The command line, run from ``cwd`` as a user runs it: (exit code, stdout, stderr)."""
    args = [os.path.relpath(arg, cwd) if isinstance(arg, Path) else str(arg) for arg in args]  # as typed
    result = subprocess.run(
        [sys.executable, *args],
        cwd=cwd,
        env=viewer_env(),
        capture_output=True,
        text=True,
        errors="replace",
        timeout=120,
    )
    return result.returncode, result.stdout, result.stderr


def one_error_line(stderr):
    """The single line of ``stderr`` (asserted to be one line that starts with "error: ")."""
    lines = [line for line in stderr.splitlines() if line.strip() and not line.startswith("warning:")]
    assert len(lines) == 1, stderr[:2000]
    assert lines[0].startswith("error: "), lines[0]
    return lines[0]


def stage():
    return Stage(step_state())


def tree(folder):
    """Every path under ``folder`` (relative), hidden ones too."""
    return sorted(
        os.path.relpath(os.path.join(root, name), folder)
        for root, dirs, files in os.walk(folder)
        for name in dirs + files
    )


# -- item 3: the Stage's limits --------------------------------------------------------------------


def test_a_one_megabyte_caption_is_cut_with_an_ellipsis():
    lesson = Lesson("big")

    def big(s):
        pass

    big.__doc__ = "Title " + "t" * 10 + "\n\n" + "word " * 200_000  # 1 MB
    lesson.step(big)
    step = lesson.steps[0]
    assert len(step.text) <= api.MAX_TEXT_CHARS
    assert step.text.endswith(ELLIPSIS)
    assert step.text.startswith("word word")


def test_a_long_title_and_a_long_word_are_cut_with_an_ellipsis():
    lesson = Lesson("x" * 5000, intro="y" * 50_000)
    assert len(lesson.title) == api.MAX_TITLE_CHARS and lesson.title.endswith(ELLIPSIS)
    assert len(lesson.intro) <= api.MAX_TEXT_CHARS and lesson.intro.endswith(ELLIPSIS)

    def one(s):
        pass

    one.__doc__ = "T" * 1000 + "\n\n" + "a" * 1000 + " short"
    lesson.step(one)
    title, text = lesson.steps[0].title, lesson.steps[0].text
    assert len(title) == api.MAX_TITLE_CHARS and title.endswith(ELLIPSIS)
    first_word = text.split()[0]
    assert len(first_word) == api.MAX_WORD_CHARS and first_word.endswith(ELLIPSIS)
    assert text.endswith(" short")


def test_a_thousand_say_lines_keep_the_limit_and_say_how_many_were_cut():
    s = stage()
    for i in range(1000):
        s.say(f"line {i}")
    assert len(s.notes) == api.MAX_SAY_LINES
    assert s.notes[: api.MAX_SAY_LINES - 1] == [f"line {i}" for i in range(api.MAX_SAY_LINES - 1)]
    assert s.notes[-1].startswith(ELLIPSIS)
    assert f"{1000 - api.MAX_SAY_LINES + 1} more lines" in s.notes[-1]


def test_a_long_say_line_and_a_long_label_are_cut_and_labels_are_one_line():
    s = stage()
    s.say("z" * 100 + " " + "w" * 10_000)
    assert len(s.notes[0]) <= api.MAX_SAY_CHARS and s.notes[0].endswith(ELLIPSIS)
    s.label("a\nb " + "c" * 10_000, (0, 0, 0))
    (label,) = [item for item in s.drawings if isinstance(item, sd.Label)]
    assert "\n" not in label.text and label.text.startswith("a b ")
    assert len(label.text) <= api.MAX_LABEL_CHARS and label.text.endswith(ELLIPSIS)


def test_a_lone_surrogate_becomes_the_replacement_character():
    s = stage()
    s.say("caf\udce9")
    s.label("\ud800", (0, 0, 0))
    assert s.notes == ["caf\ufffd"]
    assert s.drawings[-1].text == "\ufffd"
    "".join(s.notes).encode("utf-8")  # writable as UTF-8


def test_a_huge_arc_is_refused_and_the_largest_has_a_bounded_number_of_points():
    s = stage()
    with pytest.raises(ValueError, match="angle_deg must be from") as caught:
        s.arc((0, 0, 1), 1e9, (1, 0, 0))
    assert "\n" not in str(caught.value)
    s.arc((0, 0, 1), api.MAX_ARC_DEG, (1, 0, 0))
    (line,) = [item for item in s.drawings if isinstance(item, sd.Polyline)]
    assert len(line.points) <= api.MAX_ARC_DEG / 3
    # and it is the arc asked for: ten turns of the unit circle
    assert np.allclose(np.linalg.norm(line.points, axis=1), 1.0)
    assert np.allclose(line.points[-1], (1, 0, 0), atol=1e-9)


NAN = float("nan")
REFUSED = [
    ("size", lambda s: s.label("x", (0, 0, 0), size=NAN)),
    ("size", lambda s: s.label("x", (0, 0, 0), size=1e6)),
    ("color", lambda s: s.label("x", (0, 0, 0), color=(NAN, 0, 0))),
    ("color", lambda s: s.point((0, 0, 0), color=(1, 0))),
    ("alpha", lambda s: s.ghost(np.eye(3), alpha=NAN)),
    ("alpha", lambda s: s.body(np.eye(3), alpha=float("inf"))),
    ("size", lambda s: s.body(np.eye(3), size=NAN)),
    ("color", lambda s: s.body(np.eye(3), color=(2, 0, 0))),
    ("radius", lambda s: s.arrow((1, 0, 0), radius=NAN)),
    ("width", lambda s: s.line([(0, 0, 0), (1, 0, 0)], width=NAN)),
    ("width", lambda s: s.axis((1, 0, 0), width=float("inf"))),
    ("length", lambda s: s.axis((1, 0, 0), length=NAN)),
    ("radius", lambda s: s.point((0, 0, 0), radius=-1)),
    ("angle_deg", lambda s: s.arc((0, 0, 1), NAN, (1, 0, 0))),
    ("radius", lambda s: s.arc((0, 0, 1), 90, (1, 0, 0), radius=NAN)),
    ("align", lambda s: s.label("x", (0, 0, 0), align="middle")),
]


@pytest.mark.parametrize("name, call", REFUSED, ids=[f"{i}-{name}" for i, (name, _) in enumerate(REFUSED)])
def test_a_bad_size_colour_or_alpha_is_refused_in_one_line_naming_it(name, call):
    s = stage()
    with pytest.raises(ValueError) as caught:
        call(s)
    message = str(caught.value)
    assert name in message and "\n" not in message and len(message) < 200
    assert s.drawings == []  # nothing half-drawn


def test_counts_past_the_limits_are_refused():
    s = stage()
    for _ in range(api.MAX_LABELS):
        s.label("x", (0, 0, 0))
    with pytest.raises(ValueError, match="MAX_LABELS"):
        s.label("one too many", (0, 0, 0))
    s = stage()
    s.line(np.zeros((api.MAX_LINE_POINTS, 3)))
    with pytest.raises(ValueError, match="MAX_LINE_POINTS"):
        s.line(np.zeros((2, 3)))
    s = stage()
    with pytest.raises(ValueError, match="MAX_DRAWINGS"):
        for _ in range(api.MAX_DRAWINGS + 1):
            s.point((0, 0, 0))
    lesson = Lesson("many")
    for _ in range(api.MAX_STEPS):
        lesson.step(lambda s: None)
    with pytest.raises(ValueError, match="MAX_STEPS"):
        lesson.step(lambda s: None)


def test_the_shipped_lessons_stay_within_the_limits():
    """Every shipped step loads and runs under the limits (else a limit would break the lecture)."""
    from viewer.lesson_player import load_lesson

    for path in sorted(Path(__file__).resolve().parents[1].glob("lessons/*.py")):
        for step in load_lesson(path).steps:
            s = Stage(step_state(), step.snapshot)
            step.function(s, step.snapshot) if step.animated else step.function(s)
            assert not any(note.endswith(ELLIPSIS) for note in s.notes), (path.name, step.name)
            assert not step.text.endswith(ELLIPSIS), (path.name, step.name)


def test_the_caption_cut_draws_only_the_lines_that_fit(headless):
    """A 1 MB caption straight to the renderer: the lines made into text are a few per size tried, not all."""
    renderer = headless.renderer
    before = set(renderer._texts.items)
    caption = sd.Caption(title="big", text="word " * 200_000, size=1 / 30)
    rows = renderer._caption_layout(caption, 1280, 720)
    made = set(renderer._texts.items) - before
    assert rows[-1][0].endswith(ELLIPSIS)
    band = sum(renderer._texts.get((line, px)).size[1] for line, px, _ in rows)
    assert band <= 0.4 * 720
    tries = 12  # sizes from 1/30 of 720 down to min_size, 0.85 at a time
    assert len(made) <= tries * (len(rows) + 2), len(made)  # the old cut made every line: thousands


def test_a_one_megabyte_caption_and_a_thousand_say_lines_render_the_lines_that_fit(tmp_path, headless):
    path = lesson_file(
        tmp_path,
        """
        def big(s):
            for i in range(1000):
                s.say(f"line {i}")
        big.__doc__ = "Big\\n\\n" + "word " * 200_000
        lesson.step(big)
        """,
    )
    player = LessonPlayer(path)
    from viewer.session import Session

    session = Session()
    session.lesson = player
    player.begin(session, 0, camera="step")
    caption = player.caption()
    assert len(caption.text) <= api.MAX_TEXT_CHARS + api.MAX_SAY_LINES * (api.MAX_SAY_CHARS + 1)
    rows = headless.renderer._caption_layout(caption, 1280, 720)
    assert 2 <= len(rows) <= 0.4 * 720 / 12
    image = headless.render_session(session, (1280, 720))
    assert image.shape == (720, 1280, 3)


# -- item 3: --record's budget, pictures one at a time ---------------------------------------------


MARKED = '''
@lesson.step(seconds=3600)
def long(s, t):
    """A long animation"""
    open(os.path.join(os.path.dirname(__file__), "ran"), "a").write(f"{t}\\n")
'''


def test_record_refuses_a_budget_it_cannot_keep_before_the_lesson_runs(tmp_path):
    path = lesson_file(tmp_path, MARKED)
    code, out, err = run(
        path, "--record", "out.gif", "--step", 1, "--seconds", 600, "--fps", 50, "--size", "1920x1080", cwd=tmp_path
    )
    line = one_error_line(err)
    assert code == 2
    assert f"{MAX_RECORD_FRAMES:,} frames" in line and "30,000 frames" in line and "--fps" in line
    assert not (tmp_path / "ran").exists() and not (tmp_path / "out.gif").exists()


def test_record_refuses_the_steps_own_length_past_the_budget_before_the_first_frame(tmp_path):
    path = lesson_file(tmp_path, MARKED)
    code, out, err = run(path, "--record", "out.gif", "--step", 1, cwd=tmp_path)
    line = one_error_line(err)
    assert code == 2 and "72,000 frames" in line
    assert not (tmp_path / "ran").exists()  # the step never ran: no frame was drawn
    assert sorted(os.listdir(tmp_path)) == ["my.py"]


def test_snapshot_holds_one_picture_at_a_time(tmp_path, headless, monkeypatch):
    steps = 12
    path = lesson_file(
        tmp_path,
        "".join(f"\n@lesson.step\ndef step_{i}(s):\n    s.euler('ZYX', {i}, 0, 0)\n" for i in range(steps)),
    )
    alive, most = [], [0]
    render = headless.render_session

    def counted(session, size, panels=False):
        gc.collect()
        most[0] = max(most[0], sum(ref() is not None for ref in alive))
        image = render(session, size)
        alive.append(weakref.ref(image))
        return image

    monkeypatch.setattr(headless, "render_session", counted)
    for handout in (False, True):
        alive.clear()
        paths = write_steps(headless, path, tmp_path / f"out-{handout}", (64, 48), handout=handout)
        assert len(paths) == steps + handout
        assert len(alive) == steps
        assert most[0] <= 2  # the picture being written and the next one being drawn; never all 12


def test_a_failing_step_leaves_no_folder_and_no_temporary(tmp_path):
    path = lesson_file(tmp_path, ONE_STEP + "\n@lesson.step\ndef two(s):\n    raise ValueError('broken')\n")
    code, out, err = run(path, "--snapshot", "slides", "--size", "64x48", cwd=tmp_path)
    assert code == 2 and "broken" in one_error_line(err)
    assert sorted(os.listdir(tmp_path)) == ["my.py"]
    (tmp_path / "slides").mkdir()
    (tmp_path / "slides" / "01-one.png").write_bytes(b"old")
    code, out, err = run(path, "--handout", "slides", "--size", "64x48", cwd=tmp_path)
    assert code == 2
    assert os.listdir(tmp_path / "slides") == ["01-one.png"]
    assert (tmp_path / "slides" / "01-one.png").read_bytes() == b"old"


# -- item 4: files -----------------------------------------------------------------------------------


def assert_refused_unchanged(tmp_path, path, code, err, before):
    assert code == 2, err
    line = one_error_line(err)
    assert "an input of this command" in line
    assert path.read_bytes() == before


@pytest.mark.parametrize("target", ["my.py", "./sub/../my.py", "link.gif", "{abs}"])
def test_record_never_overwrites_its_lesson(tmp_path, target):
    path = lesson_file(tmp_path, ONE_STEP)
    (tmp_path / "sub").mkdir()
    (tmp_path / "link.gif").symlink_to("my.py")
    before = path.read_bytes()
    code, out, err = run(path, "--record", target.format(abs=path), "--step", 1, "--size", "64x48", cwd=tmp_path)
    assert_refused_unchanged(tmp_path, path, code, err, before)
    assert (tmp_path / "link.gif").is_symlink()


def test_snapshot_never_overwrites_a_lesson_whose_name_would_clash(tmp_path):
    path = lesson_file(tmp_path, ONE_STEP, name="01-one.png")  # the name step 1's picture gets
    before = path.read_bytes()
    code, out, err = run("-m", "viewer", "lesson", path.name, "--snapshot", ".", "--size", "64x48", cwd=tmp_path)
    assert_refused_unchanged(tmp_path, path, code, err, before)
    assert sorted(os.listdir(tmp_path)) == ["01-one.png"]


def test_handout_never_overwrites_its_lesson(tmp_path):
    path = lesson_file(tmp_path, ONE_STEP, name="handout.md")
    before = path.read_bytes()
    code, out, err = run("-m", "viewer", "lesson", "handout.md", "--handout", ".", "--size", "64x48", cwd=tmp_path)
    assert_refused_unchanged(tmp_path, path, code, err, before)


def test_a_symlink_in_the_output_folder_to_the_lesson_is_refused(tmp_path):
    path = lesson_file(tmp_path, ONE_STEP)
    before = path.read_bytes()
    (tmp_path / "slides").mkdir()
    (tmp_path / "slides" / "01-one.png").symlink_to("../my.py")
    code, out, err = run(path, "--snapshot", "slides", "--size", "64x48", cwd=tmp_path)
    assert_refused_unchanged(tmp_path, path, code, err, before)


def test_step_names_become_safe_file_names_inside_the_folder(tmp_path):
    path = lesson_file(
        tmp_path,
        """
        def two(s):
            pass
        two.__name__ = "../../escape"
        lesson.step(two)
        def three(s):
            pass
        three.__name__ = 'a b/c\\\\d:*?"<>|..' + "x" * 500
        lesson.step(three)
        """,
    )
    (tmp_path / "deep").mkdir()
    code, out, err = run(path, "--snapshot", "deep/slides", "--size", "64x48", cwd=tmp_path)
    assert code == 0, err
    names = os.listdir(tmp_path / "deep" / "slides")
    assert sorted(names) == ["01-escape.png", "02-" + "a-b-c-d-" + "x" * (60 - 8) + ".png"]
    assert sorted(os.listdir(tmp_path)) == ["deep", "my.py"]
    assert sorted(os.listdir(tmp_path / "deep")) == ["slides"]


def test_step_file_name_is_letters_digits_and_dashes():
    class Named:
        def __init__(self, name):
            self.name = name

    assert step_file_name(0, Named("basic_rotations")) == "01-basic-rotations.png"
    assert step_file_name(9, Named("..")) == "10-step.png"
    assert step_file_name(2, Named("Ärger_mit_Ψ")) == "03-Ärger-mit-Ψ.png"


@pytest.mark.parametrize("how", ["script", "lesson command"])
def test_outputs_go_where_the_command_was_started_even_if_the_lesson_changes_folder(tmp_path, how):
    (tmp_path / "elsewhere").mkdir()
    path = lesson_file(tmp_path, 'os.chdir(os.path.join(os.path.dirname(__file__), "elsewhere"))\n' + ONE_STEP)
    command = [path] if how == "script" else ["-m", "viewer", "lesson", path]
    code, out, err = run(*command, "--snapshot", "slides", "--size", "64x48", cwd=tmp_path)
    assert code == 0, err
    assert os.listdir(tmp_path / "slides") == ["01-one.png"]
    assert os.listdir(tmp_path / "elsewhere") == []


# -- item 5: one line and exit 2, --traceback for the whole text -----------------------------------


@pytest.mark.parametrize(
    "body, expected",
    [
        ('    s.mode("gimbl")\n', "unknown mode 'gimbl'"),
        ('    s.label("x", (0, 0, 0), size=float("nan"))\n', "size must be from"),
        ("    s.arc((0, 0, 1), 1e9, (1, 0, 0))\n", "angle_deg must be from"),
        ('    raise ValueError("line\\n" * 1000)\n', "ValueError: line line"),
    ],
    ids=["mode-typo", "nan-size", "huge-arc", "newlines"],
)
def test_an_error_in_a_step_is_one_line_cut_at_the_stated_length(tmp_path, body, expected):
    path = lesson_file(tmp_path, '@lesson.step\ndef one(s):\n    """One"""\n' + body)
    code, out, err = run(path, "--snapshot", "slides", "--size", "64x48", cwd=tmp_path)
    line = one_error_line(err)
    assert code == 2 and expected in line
    where = "my.py, line 8: "  # the file (as the script's __file__: absolute) and the step's line
    assert line.startswith("error: ") and where in line
    assert len(line) <= line.index(where) + len(where) + MESSAGE_CHARS
    assert not (tmp_path / "slides").exists()


def test_traceback_gives_the_whole_message(tmp_path):
    path = lesson_file(
        tmp_path, '@lesson.step\ndef one(s):\n    """One"""\n    raise ValueError("line\\n" * 1000 + "end")\n'
    )
    code, out, err = run(path, "--snapshot", "slides", "--size", "64x48", cwd=tmp_path)
    line = one_error_line(err)
    assert line.endswith("(--traceback shows all)") and "end" not in line
    code, out, err = run(path, "--snapshot", "slides", "--size", "64x48", "--traceback", cwd=tmp_path)
    assert code == 2
    assert "Traceback (most recent call last)" in err and err.count("line\n") >= 1000 and "end" in err
    assert err.splitlines()[-1].startswith("error: ") and "my.py, line 8: " in err.splitlines()[-1]


def test_check_cuts_a_lessons_error_to_one_line_too(tmp_path):
    path = lesson_file(tmp_path, 'raise RuntimeError("x\\n" * 3000)\n')
    code, out, err = run("-m", "viewer", "check", path, cwd=tmp_path)
    line = one_error_line(err)
    assert code == 2 and "RuntimeError: x x x" in line and len(line) <= 40 + len(str(path)) + MESSAGE_CHARS
    code, out, err = run("-m", "viewer", "check", path, "--traceback", cwd=tmp_path)
    assert code == 2 and err.count("x\n") >= 3000


def test_a_lone_surrogate_in_a_caption_makes_a_handout(tmp_path):
    path = lesson_file(
        tmp_path,
        '''
        @lesson.step
        def one(s):
            """Caf\\udce9: the title

            The text, caf\\udce9."""
            s.say("note \\udce9")
        ''',
    )
    code, out, err = run(path, "--handout", "handout", "--size", "64x48", cwd=tmp_path)
    assert code == 0, err
    page = (tmp_path / "handout" / "handout.md").read_text(encoding="utf-8")
    assert "Caf\ufffd: the title" in page and "caf\ufffd." in page and "note \ufffd" in page


# -- item 5: every option an export takes changes its output, or is refused --------------------------


def picture(folder):
    from PIL import Image

    return np.asarray(Image.open(folder / "01-one.png").convert("RGB"), dtype=int)


def test_ui_scale_and_samples_change_the_snapshot(tmp_path):
    path = lesson_file(tmp_path, ONE_STEP)
    for name, extra in (("plain", ()), ("big", ("--ui-scale", 3)), ("aliased", ("--samples", 0))):
        code, out, err = run(path, "--snapshot", name, "--size", "160x120", *extra, cwd=tmp_path)
        assert code == 0, err
    plain = picture(tmp_path / "plain")
    for name in ("big", "aliased"):
        changed = (np.abs(picture(tmp_path / name) - plain).sum(axis=2) > 0).mean()
        assert changed > 0.005, (name, changed)
    # no MSAA: fewer in-between shades along the edges than with the default 4 samples
    shades = {name: len(np.unique(picture(tmp_path / name).reshape(-1, 3), axis=0)) for name in ("plain", "aliased")}
    assert shades["aliased"] < shades["plain"], shades


@pytest.mark.parametrize(
    "option",
    [
        ["--fullscreen"],
        ["--hide-panels"],
        ["--antialiasing", "when still"],
        ["--screenshot-dir", "shots"],
        ["--status-file", "status.json"],
        ["--exit-after-frames", "3"],
        ["--frame-times", "frames.txt"],
    ],
    ids=lambda option: option[0],
)
def test_a_window_option_with_an_export_is_refused(tmp_path, option):
    path = lesson_file(tmp_path, ONE_STEP)
    code, out, err = run(path, "--snapshot", "slides", *option, cwd=tmp_path)
    line = one_error_line(err)
    assert code == 2 and option[0] in line and "for the window" in line
    assert sorted(os.listdir(tmp_path)) == ["my.py"]


# -- the docs state the limits the code keeps ------------------------------------------------------


def test_the_lessons_page_states_the_limits_the_code_keeps():
    import re

    from viewer import lesson_export, messages

    page = (Path(__file__).resolve().parents[1] / "docs" / "lessons.md").read_text(encoding="utf-8")
    rows = dict(re.findall(r"^\| `([A-Z_]+)` \| ([^|]+) \|", page, flags=re.MULTILINE))
    names = [name for name in dir(api) if name.startswith("MAX_") or name.endswith("_RANGE")]
    assert sorted(rows) == sorted(names)
    for name in names:
        value = getattr(api, name)
        shown = f"{value[0]:g} to {value[1]:g}" if isinstance(value, tuple) else f"{value:g}"
        assert rows[name].strip() == shown, name
    assert f"cut at {messages.MESSAGE_CHARS}" in " ".join(page.split())
    budget = f"more than {lesson_export.MAX_RECORD_FRAMES:,} frames or {lesson_export.MAX_RECORD_BYTES / 1024**3:g} GiB"
    assert budget in " ".join(page.split())


def test_record_writes_only_a_file_named_gif(tmp_path):
    path = lesson_file(tmp_path, ONE_STEP)
    (tmp_path / "notes.txt").write_text("mine")
    code, out, err = run(path, "--record", "notes.txt", "--step", 1, "--size", "64x48", cwd=tmp_path)
    assert code == 2 and "ends in .gif" in one_error_line(err)
    assert (tmp_path / "notes.txt").read_text() == "mine"


def test_a_drawing_the_renderer_cannot_draw_is_one_line_too(tmp_path):
    """A step may touch ``s.drawings`` itself; what the export then fails on is still one line."""
    path = lesson_file(tmp_path, '@lesson.step\ndef one(s):\n    """One"""\n    s.drawings.append("not a drawing")\n')
    code, out, err = run(path, "--snapshot", "slides", "--size", "64x48", cwd=tmp_path)
    assert code == 2 and "my.py" in one_error_line(err)
    code, out, err = run(path, "--snapshot", "slides", "--size", "64x48", "--traceback", cwd=tmp_path)
    assert code == 2 and "Traceback (most recent call last)" in err
    assert sorted(os.listdir(tmp_path)) == ["my.py"]


# -- viewer.files.FolderWriter: one file at a time, all or nothing -----------------------------------


def test_a_new_folder_appears_only_when_the_last_file_is_written(tmp_path):
    from viewer.files import FolderWriter

    target = tmp_path / "slides"
    with FolderWriter(target) as out:
        out.add("a.png", b"a")
        assert not target.exists()  # the files wait in a temporary folder beside it
        (hidden,) = os.listdir(tmp_path)
        assert hidden.startswith(".tmp-rotation-viewer-")
        out.add("b.png", b"b")
        out.commit()
    assert sorted(os.listdir(target)) == ["a.png", "b.png"]
    assert os.listdir(tmp_path) == ["slides"]
    assert (target / "b.png").read_bytes() == b"b"


def test_a_folder_writer_that_fails_leaves_everything_as_it_was(tmp_path):
    from viewer.files import FolderWriter

    with pytest.raises(RuntimeError):
        with FolderWriter(tmp_path / "new") as out:
            out.add("a.png", b"a")
            raise RuntimeError("a step failed")
    assert os.listdir(tmp_path) == []
    (tmp_path / "old").mkdir()
    (tmp_path / "old" / "a.png").write_bytes(b"old")
    with pytest.raises(RuntimeError):
        with FolderWriter(tmp_path / "old") as out:
            out.add("a.png", b"new")
            out.add("b.png", b"new")
            raise RuntimeError("a step failed")
    assert os.listdir(tmp_path / "old") == ["a.png"] and (tmp_path / "old" / "a.png").read_bytes() == b"old"
    with FolderWriter(tmp_path / "old") as out:
        for name in ("../x.png", "..", "a/b.png", ""):
            with pytest.raises(ValueError, match="plain file name"):
                out.add(name, b"x")
        out.add("a.png", b"new")
        out.commit()
    assert (tmp_path / "old" / "a.png").read_bytes() == b"new" and not (tmp_path / "x.png").exists()


def test_a_killed_writers_temporary_folder_is_removed_by_the_next(tmp_path):
    from viewer.files import TEMP_PREFIX, FolderWriter

    pid = 2**22 - 7  # above Linux's default pid_max: no process has it
    stale = tmp_path / f"{TEMP_PREFIX}{pid}-slides-abc"
    stale.mkdir()
    (stale / "01-one.png").write_bytes(b"half")
    with FolderWriter(tmp_path / "slides") as out:
        out.add("01-one.png", b"png")
        out.commit()
    assert os.listdir(tmp_path) == ["slides"]
