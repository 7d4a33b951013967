"""The command line against careless and hostile input: every failure one line and exit code 2.

Property tests run ``viewer.cli.main`` in this process (the snapshot command
with the session's shared headless renderer, at small sizes); the rest run
the real command in a subprocess, where a signal, a closed stdout or a memory
limit can be applied.
"""

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from subprocess_env import REPO_ROOT, viewer_env
from viewer import cli, files
from viewer.commands import convert, snapshot
from viewer.state import StateError
from viewer.state_file import load_state

POSIX = os.name == "posix"
pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")  # no numpy warning may leak on any input


def run_viewer(*args, cwd, stdout=subprocess.PIPE, preexec_fn=None):
    return subprocess.run(
        [sys.executable, "-m", "viewer", *map(str, args)],
        cwd=cwd,
        env=viewer_env(),
        stdout=stdout,
        stderr=subprocess.PIPE,
        text=True,
        timeout=120,
        preexec_fn=preexec_fn,
    )


def one_error_line(stderr):
    lines = stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), f"want one error line, got:\n{stderr}"
    assert "Traceback" not in stderr
    return lines[0]


def leftovers(folder):
    return sorted(p.name for p in Path(folder).iterdir() if p.name.startswith(".tmp-"))


# --------------------------------------------------------------------------
# In this process: main() with the shared renderer
# --------------------------------------------------------------------------


class SharedRenderer:
    """The session's renderer behind the CLI's back: a second context in one process is not safe."""

    def __init__(self, renderer):
        self.renderer = renderer

    def render(self, *args, **kwargs):
        return self.renderer.render(*args, **kwargs)

    def release(self):
        pass


@pytest.fixture
def main(headless, monkeypatch, capsys):
    """main(*argv) -> (exit code, stdout, stderr), in this process."""
    monkeypatch.setattr(snapshot, "headless_renderer", lambda: SharedRenderer(headless))  # main() runs snapshot here

    def run(*argv):
        code = cli.main([str(a) for a in argv])
        out, err = capsys.readouterr()
        return code, out, err

    return run


NUMBER_TEXT = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**30), 10**30).map(str),
    st.sampled_from(
        [
            "-1e1",
            "-.5",
            "-0",
            "1e400",
            "-1e-400",
            "-inf",
            "nan",
            "+3",
            "0x10",
            "1_000",
            "",
            "-",
            "--",
            "-e",
            "1e",
            "٣",
            "x" * 200,
        ]
    ),
)
TOKEN = st.one_of(
    NUMBER_TEXT,
    st.sampled_from(
        [
            "--euler",
            "--quat",
            "--axis-angle",
            "--rotvec",
            "--extrinsic",
            "--order",
            "--to",
            "--json",
            "ZYX",
            "zyx",
            "XXY",
            "ZXZ",
            "numpy",
            "scipy",
            "--azimuth",
            "--elevation",
            "--distance",
            "--fov",
            "--samples",
            "--size",
            "16x12",
            "0x0",
            "--mode",
            "gimbal",
            "interpolate",
            "--time",
            "--background",
            "dark",
            "--no-grid",
            "--help-me",
            "-h2",
            "--t",
            "--state",
        ]
    ),
)


@settings(max_examples=60, suppress_health_check=[HealthCheck.function_scoped_fixture], deadline=None)
@given(command=st.sampled_from(["convert", "snapshot"]), tokens=st.lists(TOKEN, max_size=9))
def test_any_arguments_give_exit_code_0_or_2_and_at_most_one_line_and_no_partial_file(main, tmp_path, command, tokens):
    out = tmp_path / "out.png"
    out.write_bytes(b"the old picture")
    argv = [command, *tokens]
    if command == "snapshot":  # small frames: the property is about the arguments, not the pixels
        argv = [command, "--out", out, *tokens, "--size", "16x12"]
    code, stdout, stderr = main(*argv)
    assert code in (0, 2), (argv, code, stderr)
    if code == 2:
        one_error_line(stderr)
        assert out.read_bytes() == b"the old picture", "a failed run changed its output"
    else:
        assert stderr.strip() == "", stderr
        if command == "snapshot":
            assert out.read_bytes().startswith(b"\x89PNG")
    assert leftovers(tmp_path) == []


@pytest.mark.parametrize("value", ["-1e1", "-.5e-3", "-2E+1", "-10"])
def test_negative_numbers_in_any_notation_are_values(main, value):
    code, stdout, stderr = main("convert", "--rotvec", value, value, value, "--json")
    assert code == 0, stderr
    assert json.loads(stdout)["representations"]["rotvec_deg"] == pytest.approx([float(value)] * 3)


def test_a_save_state_that_fails_leaves_no_new_png(main, tmp_path, monkeypatch):
    real_replace, calls = os.replace, []

    def replace(src, dst):  # the second rename (the state file) fails as a full disk would
        calls.append(dst)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        return real_replace(src, dst)

    monkeypatch.setattr(files.os, "replace", replace)
    code, stdout, stderr = main(
        "snapshot", "--out", tmp_path / "a.png", "--save-state", tmp_path / "a.json", "--size", "16x12"
    )
    assert code == 2 and "No space left" in one_error_line(stderr) and "a.json" in stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == [], "a new PNG was left behind"


def test_ctrl_c_in_a_command_is_one_line_and_exit_code_130(main, monkeypatch):
    def interrupted(*args, **kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr(convert, "run", interrupted)  # build_parser() looks it up when main() runs
    code, _, stderr = main("convert")
    assert code == 130 and "interrupted" in one_error_line(stderr)


@pytest.mark.parametrize(
    "argv, needle",
    [
        (("snapshot", "--out", "a.png", "--euler"), "--euler ORDER A B C"),
        (("snapshot", "--out", "a.png", "--samples", "3"), "choose from 0, 2, 4, 8, 16"),
        (("snapshot",), "--out"),
        (("convert", "--quat", "1", "2"), "--quat W X Y Z"),
        (("frobnicate",), "invalid choice"),
        (("snapshot", "--out", "a.png", "--mode", "x" * 100_000), "invalid choice"),
    ],
)
def test_argparse_errors_are_one_line_naming_the_option_and_the_help(main, tmp_path, monkeypatch, argv, needle):
    monkeypatch.chdir(tmp_path)
    code, stdout, stderr = main(*argv)
    line = one_error_line(stderr)
    assert code == 2 and needle in line and line.endswith("--help") and len(line) < 400, line
    assert stdout == "" and list(tmp_path.iterdir()) == []


def test_a_huge_bad_value_is_echoed_at_most_about_60_characters(main, tmp_path):
    for argv in (
        ("convert", "--euler", "ZYX", "y" * 100_000, "0", "0"),
        ("convert", "--to", "z" * 100_000),
        ("snapshot", "--out", tmp_path / "a.png", "--size", "w" * 100_000),
    ):
        code, _, stderr = main(*argv)
        line = one_error_line(stderr)
        longest = max(len(word) for word in line.split())
        assert code == 2 and longest <= 64, line


# --------------------------------------------------------------------------
# State files, as the loader meets them
# --------------------------------------------------------------------------

JSON_VALUE = st.recursive(
    st.none() | st.booleans() | st.integers(-(10**50), 10**50) | st.floats() | st.text(max_size=8),
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=6), children, max_size=4),
    max_leaves=12,
)
PLACES = [
    ("orientation", "quaternion_wxyz"),
    ("orientation", "matrix"),
    ("orientation",),
    ("camera",),
    ("camera", "distance"),
    ("camera", "target"),
    ("display", "msaa_samples"),
    ("display",),
    ("euler", "angles_deg"),
    ("euler", "order"),
    ("mode",),
    ("version",),
    ("explore", "speed_deg_per_s"),
    ("gimbal", "lost_axis"),
    ("interpolate", "start_wxyz"),
    ("interpolate", "methods"),
    ("format",),
]


@given(place=st.sampled_from(PLACES), value=JSON_VALUE)
def test_any_json_value_anywhere_in_a_state_is_loaded_as_a_rotation_or_refused(tmp_path_factory, place, value):
    data = {"version": 1, "orientation": {"quaternion_wxyz": [1, 0, 0, 0]}}
    section = data
    for key in place[:-1]:
        section = section.setdefault(key, {})
        if not isinstance(section, dict):
            return
    section[place[-1]] = value
    path = tmp_path_factory.mktemp("state") / "s.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    try:
        state = load_state(path)
    except StateError as exc:
        assert "\n" not in str(exc) and len(str(exc)) < 600, str(exc)
        return
    from viewer import rotations as rot

    assert rot.is_rotation_matrix(state.orientation)


@given(raw=st.binary(max_size=200) | st.text(alphabet='{}[]",:0123456789.eE-+ truefalsnNIiy\\u', max_size=200))
def test_any_bytes_are_loaded_or_refused_with_a_state_error(tmp_path_factory, raw):
    path = tmp_path_factory.mktemp("state") / "s.json"
    path.write_bytes(raw if isinstance(raw, bytes) else raw.encode("utf-8"))
    try:
        load_state(path)
    except StateError:
        pass


HOSTILE_STATES = [
    pytest.param("[" * 100_000 + "]" * 100_000, "nests 100,000 levels deep", id="deep-nesting"),
    pytest.param('{"version": 1, "camera": {"distance": ' + "1" * 400 + "}}", "has 400 characters", id="400-digits"),
    pytest.param(
        '{"version": 1, "orientation": {"quaternion_wxyz": ["1", "0", "0", "0"]}}',
        "quaternion_wxyz[0]' must be a finite number, got '1'",
        id="strings",
    ),
    pytest.param(
        '{"version": 1, "orientation": {"quaternion_wxyz": [true, false, false, false]}}',
        "must be a finite number, got True",
        id="booleans",
    ),
    pytest.param(
        '{"version": 1, "orientation": {"quaternion_wxyz": [[1, 0, 0, 0], [0, 1, 0, 0]]}}',
        "must be a list of 4 numbers",
        id="two-quaternions",
    ),
    pytest.param(
        '{"version": 1, "orientation": {"matrix": [[1, 0, 0], [0, 1, 0]]}}',
        "must be a list of 3 lists of 3 numbers",
        id="2x3-matrix",
    ),
    pytest.param('{"version": 1, "version": 2}', "'version' appears twice", id="duplicate-key"),
    pytest.param('{"version": 1, "mode": "' + "m" * 500_000 + '"}', "got 'mmmmm", id="long-string"),
    pytest.param('{"version": 1, "camera": {"target": [1e308, 0, 0]}}', "camera.target[0]", id="far-target"),
    pytest.param(" " * (1 << 20) + "{}", "a state file has at most 1,048,576", id="over-1MB"),
]


@pytest.mark.parametrize("text, needle", HOSTILE_STATES)
def test_hostile_state_files_are_one_clear_error(tmp_path, text, needle):
    path = tmp_path / "s.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(StateError) as caught:
        load_state(path)
    message = str(caught.value)
    assert needle in message and len(message) < 400, message


def test_a_byte_order_mark_is_accepted(tmp_path):
    path = tmp_path / "notepad.json"
    path.write_bytes(b"\xef\xbb\xbf" + b'{"version": 1}')
    load_state(path)


# --------------------------------------------------------------------------
# In a subprocess: signals, stdout, memory, special files
# --------------------------------------------------------------------------


@pytest.mark.skipif(not POSIX, reason="SIGINT to a child is POSIX")
def test_ctrl_c_while_recording_exits_130_with_one_line_and_leaves_nothing(tmp_path):
    out = tmp_path / "step.gif"
    command = [
        sys.executable,
        "-m",
        "viewer",
        "lesson",
        REPO_ROOT / "lessons" / "09_interpolation.py",
        "--record",
        out,
        "--step",
        "2",
        "--seconds",
        "60",
        "--fps",
        "10",
        "--size",
        "64x48",
    ]
    child = subprocess.Popen(command, cwd=tmp_path, env=viewer_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    # Into the recording: wait for its progress bar (a fast machine records 600 small frames in 3 s,
    # so a fixed sleep may find it done), then Ctrl+C.
    seen = b""
    while b"recording step" not in seen:
        chunk = os.read(child.stderr.fileno(), 4096)
        assert chunk, f"the recording never started: {seen.decode(errors='replace')}"
        seen += chunk
    child.send_signal(signal.SIGINT)
    stdout, rest = child.communicate(timeout=60)
    stderr = (seen + rest).decode(errors="replace")
    assert child.returncode == 130, stderr
    last = stderr.strip().splitlines()[-1]
    assert last == "error: interrupted (Ctrl+C)" and "Traceback" not in stderr, stderr
    assert list(tmp_path.iterdir()) == []


_INTERRUPTED_FIRST_DRAW = """
import sys, tqdm
class Interrupted:
    def __init__(self, *args, file=None, **kwargs):
        file.write("recording step 2:   0%|          | 0/600")  # drawn, and then Ctrl+C
        raise KeyboardInterrupt
tqdm.tqdm = Interrupted
from viewer import cli
sys.exit(cli.main(sys.argv[1:]))
"""


def test_ctrl_c_as_the_progress_bar_appears_still_leaves_the_error_on_a_line_of_its_own(tmp_path):
    """The race the test above can meet on a loaded machine: the interrupt lands while tqdm draws its first
    bar, before the recording holds it to close, and the bar's line has no newline.  (In a process of its
    own: the recording makes an EGL context, which must not replace the test session's.)"""
    result = subprocess.run(
        [
            sys.executable,
            "-c",
            _INTERRUPTED_FIRST_DRAW,
            "lesson",
            REPO_ROOT / "lessons" / "09_interpolation.py",
            "--record",
            tmp_path / "step.gif",
            "--step",
            "2",
            "--seconds",
            "2",
            "--fps",
            "10",
            "--size",
            "64x48",
        ],
        cwd=tmp_path,
        env=viewer_env(),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert result.returncode == 130 and result.stderr.splitlines()[-1] == "error: interrupted (Ctrl+C)", result.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="no /dev/full")
def test_a_full_stdout_does_not_fail_a_written_png_but_fails_convert(tmp_path):
    with open("/dev/full", "w") as full:
        result = run_viewer("snapshot", "--out", tmp_path / "a.png", "--size", "16x12", cwd=tmp_path, stdout=full)
        assert result.returncode == 0 and result.stderr == "", result.stderr
        assert (tmp_path / "a.png").read_bytes().startswith(b"\x89PNG")
        result = run_viewer("convert", cwd=tmp_path, stdout=full)
    assert result.returncode == 2 and "No space left" in one_error_line(result.stderr)


def test_a_closed_stdout_does_not_fail_a_written_png(tmp_path):
    command = [sys.executable, "-m", "viewer", "snapshot", "--out", tmp_path / "a.png", "--size", "16x12"]
    child = subprocess.Popen(command, cwd=tmp_path, env=viewer_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    child.stdout.close()  # `| head -0`: the reader is gone before the message
    stderr = child.stderr.read().decode()
    assert child.wait(timeout=120) == 0 and stderr == "", stderr
    assert (tmp_path / "a.png").read_bytes().startswith(b"\x89PNG")


@pytest.mark.skipif(not POSIX, reason="FIFOs are POSIX")
def test_state_naming_a_fifo_or_dev_zero_fails_at_once(tmp_path):
    os.mkfifo(tmp_path / "pipe.json")
    for state in (tmp_path / "pipe.json", "/dev/zero"):
        result = run_viewer("snapshot", "--out", tmp_path / "a.png", "--state", state, cwd=tmp_path)
        assert result.returncode == 2 and "not a regular file" in one_error_line(result.stderr)


@pytest.mark.skipif(sys.platform != "linux", reason="RLIMIT_AS and llvmpipe's allocation failure: Linux")
def test_a_frame_the_driver_cannot_allocate_says_which_size_and_what_to_try(tmp_path):
    import resource

    def limit_memory():
        resource.setrlimit(resource.RLIMIT_AS, (1500 << 20, 1500 << 20))

    for samples in ("4", "0"):
        result = run_viewer(
            "snapshot",
            "--out",
            tmp_path / "a.png",
            "--size",
            "8192x8192",
            "--samples",
            samples,
            cwd=tmp_path,
            preexec_fn=limit_memory,
        )
        line = one_error_line(result.stderr)
        assert result.returncode == 2 and "8192x8192" in line and "try a smaller --size" in line, line
        assert ("--samples 0" in line) == (samples != "0"), line
        assert list(tmp_path.iterdir()) == []


@pytest.mark.skipif(not POSIX, reason="symlinks and permission bits")
def test_snapshot_writes_through_a_symlink_and_keeps_the_mode(tmp_path):
    real = tmp_path / "slides" / "figure.png"
    real.parent.mkdir()
    real.write_bytes(b"old")
    os.chmod(real, 0o604)
    (tmp_path / "figure.png").symlink_to(real)
    result = run_viewer("snapshot", "--out", "figure.png", "--size", "16x12", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "figure.png").is_symlink() and real.read_bytes().startswith(b"\x89PNG")
    assert os.stat(real).st_mode & 0o777 == 0o604


def test_an_unterminated_string_is_refused_at_once_not_after_hours(tmp_path):
    """A string that never closes, full of escaped quotes: a backtracking scan would take minutes here."""
    path = tmp_path / "s.json"
    path.write_text('{"version": 1, "mode": "' + '\\\\"' * 100_000, encoding="utf-8")
    with pytest.raises(StateError, match="not valid JSON"):
        load_state(path)


def test_convert_never_prints_minus_zero(main):
    code, stdout, _ = main("convert", "--euler", "ZYX", "90", "0", "0")
    assert code == 0 and "-0.000000" not in stdout and "(-0" not in stdout and "[-0," not in stdout, stdout


@pytest.mark.skipif(not POSIX, reason="closing fd 1 for the child is POSIX")
def test_a_snapshot_started_with_stdout_closed_still_writes_its_png(tmp_path):
    result = run_viewer(
        "snapshot",
        "--out",
        tmp_path / "a.png",
        "--size",
        "16x12",
        cwd=tmp_path,
        stdout=None,
        preexec_fn=lambda: os.close(1),
    )
    assert result.returncode == 0 and "Traceback" not in result.stderr, result.stderr
    assert (tmp_path / "a.png").read_bytes().startswith(b"\x89PNG")
