"""The command modules (viewer/commands/): one path from options to a state, args left as they were,
and the window's probe (viewer/window_probe.py) without a window."""

import copy

import pytest

from viewer.commands import build_parser
from viewer.commands.common import CommandError
from viewer.commands.options import state_from_args
from viewer.commands.window import _save_path
from viewer.state_file import EXAMPLES_DIR, load_state, state_to_dict
from viewer.window_probe import FRAME_TIMES_HEADER, WindowProbe

SHARED = ["--state", "gimbal-lock", "--mode", "gimbal", "--samples", "0", "--ui-scale", "2"]


def parsed(*argv):
    return build_parser().parse_args([str(a) for a in argv])


def test_the_window_and_snapshot_turn_the_same_options_into_the_same_state():
    window = state_from_args(parsed("window", *SHARED), new_file_ok=True)
    snapshot = state_from_args(parsed("snapshot", "--out", "x.png", *SHARED))
    assert state_to_dict(window) == state_to_dict(snapshot)
    expected = load_state(EXAMPLES_DIR / "gimbal-lock.json")
    expected.mode, expected.display.msaa_samples, expected.display.ui_scale = "gimbal", 0, 2.0
    assert state_to_dict(window) == state_to_dict(expected)


@pytest.mark.parametrize(
    "argv",
    [
        ["window", *SHARED, "--antialiasing", "when still", "--hide-panels"],
        [
            "snapshot",
            "--out",
            "x.png",
            *SHARED,
            "--euler",
            "ZXZ",
            "10",
            "20",
            "30",
            "--extrinsic",
            "--azimuth",
            "15",
            "--no-grid",
            "--background",
            "dark",
        ],
        ["snapshot", "--out", "x.png", "--preset", "near-half-turn", "--t", "0.25"],
        ["lesson", "lessons/02_euler_angles.py", "--ui-scale", "1.5", "--samples", "2"],
    ],
)
def test_making_the_state_leaves_the_options_as_they_were(argv):
    args = parsed(*argv)
    before = copy.deepcopy(vars(args))
    state_from_args(args, new_file_ok=argv[0] == "window")
    assert vars(args) == before


def test_the_options_a_command_has_are_the_ones_taken():
    args = parsed("snapshot", "--out", "x.png", "--euler", "ZYX", "90", "45", "0", "--fov", "30", "--no-cubes")
    state = state_from_args(args)
    assert state.euler.angles_deg == (90.0, 45.0, 0.0) and state.camera.fovy_deg == 30.0
    assert not state.display.show_cubes
    lesson = state_from_args(parsed("lesson", "lessons/02_euler_angles.py", "--ui-scale", "1.5"))
    assert lesson.display.ui_scale == 1.5 and lesson.mode == "explore"  # no --mode, --state or camera there


def test_a_bad_value_names_the_option_and_a_missing_state_file_is_new_only_for_the_window(tmp_path):
    with pytest.raises(CommandError, match=r"^--fov must be"):
        state_from_args(parsed("snapshot", "--out", "x.png", "--fov", "500"))
    new = tmp_path / "new.json"
    assert state_to_dict(state_from_args(parsed("window", "--state", new), new_file_ok=True)) == state_to_dict(
        state_from_args(parsed("window"))
    )
    with pytest.raises(CommandError, match="cannot read state file"):
        state_from_args(parsed("snapshot", "--out", "x.png", "--state", new))


def test_ctrl_s_saves_a_shipped_example_as_a_copy_here_and_a_named_file_where_it_is(tmp_path):
    assert _save_path("gimbal-lock") == "gimbal-lock.json"
    assert _save_path(str(EXAMPLES_DIR / "gimbal-lock.json")) == "gimbal-lock.json"
    mine = str(tmp_path / "mine.json")
    assert _save_path(mine) == mine and _save_path(None) is None


class FakeFrame:
    last_path = "kept"

    class panels:  # noqa: N801  (stands in for the frame's PanelLayer)
        last_path = "drawn"


class FakeWindow:
    """What the probe reads of a window for the frame times and the exit (no GL, no glfw)."""

    def __init__(self):
        self.frame, self.window_frame, self.quit_at = 0, FakeFrame(), None

    def quit(self):
        self.quit_at = self.frame


def test_the_probe_closes_the_window_after_n_frames_and_writes_a_line_a_frame(tmp_path):
    path = tmp_path / "times.txt"
    probe, window = WindowProbe(exit_after_frames=3, frame_times_file=str(path)), FakeWindow()
    for _ in range(3):
        window.frame += 1
        probe.after_frame(window, started=0.0, python_done=None)
        assert window.quit_at == (3 if window.frame >= 3 else None)
    probe.close()
    lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
    assert lines[0] == FRAME_TIMES_HEADER and len(lines) == 4
    for line in lines[1:]:
        total, python, gl, scene, panels = line.split()
        assert float(total) == float(python) > 0 and float(gl) == 0.0  # a failed frame: all of it is Python
        assert (scene, panels) == ("2", "0")  # the scene "kept", the panels "drawn"


def test_without_a_probe_file_nothing_is_written(tmp_path):
    probe, window = WindowProbe(exit_after_frames=1), FakeWindow()
    window.frame = 1
    probe.after_frame(window, started=0.0, python_done=None)
    probe.close()
    assert window.quit_at == 1 and list(tmp_path.iterdir()) == []
