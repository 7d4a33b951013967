"""``python -m viewer snapshot``: the real command line in a subprocess, as a user runs it.

Every run is ``sys.executable -m viewer snapshot ...`` with its working
directory in ``tmp_path``, so nothing is written into the repository.  Pictures
are compared byte for byte: the headless renderer (Mesa llvmpipe through EGL)
is deterministic, so the same state gives the same PNG bytes, and rotations
that are equal in exact arithmetic but computed along different paths
(quaternion, Euler angles, axis-angle, rotation vector) give float32 vertex
positions on the GPU that rasterise to the same pixels.  If a future driver
ever makes them differ in a few edge pixels, the assertion message reports
the largest pixel difference to tell rounding from a real bug.
"""

import io
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from subprocess_env import viewer_env
from viewer import gl_platform

# The 12 valid Euler orders, written out here (not imported from viewer.rotations).
EULER_ORDERS = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ")
EGL_PACKAGES = ("libegl1", "libegl-mesa0", "libgl1-mesa-dri")
NO_EGL = {"ROTATION_VIEWER_LIBEGL": "/nonexistent/libEGL.so.1"}
# A missing EGL library can only be faked where EGL is the headless context (Linux; CI runs there).
EGL_ONLY = pytest.mark.skipif(
    gl_platform.current().headless_backend != "egl",
    reason="headless rendering here is not EGL (macOS: CGL, Windows: WGL)",
)
SMALL = "160x120"  # for comparisons: the context set-up, not the pixel count, costs the time
COS45 = repr(math.cos(math.radians(45)))
SIN45 = repr(math.sin(math.radians(45)))


# --------------------------------------------------------------------------
# Running the command
# --------------------------------------------------------------------------


def run_viewer(*args, cwd, extra_env=None):
    env = viewer_env(**(extra_env or {}))
    return subprocess.run(
        [sys.executable, "-m", "viewer", *map(str, args)], cwd=cwd, env=env, capture_output=True, text=True, timeout=120
    )


def snapshot(tmp_path, name, *args):
    """Run ``snapshot --out tmp_path/name *args``; it must succeed. Returns the PNG bytes."""
    out = tmp_path / name
    result = run_viewer("snapshot", "--out", out, *args, cwd=tmp_path)
    assert result.returncode == 0, f"snapshot {' '.join(map(str, args))} failed:\n{result.stderr}"
    assert "Traceback" not in result.stderr, result.stderr
    assert out.is_file(), f"exit code 0 but no {out}"
    assert f"wrote {out}" in result.stdout, result.stdout
    return out.read_bytes()


def decode(png):
    image = Image.open(io.BytesIO(png))
    assert image.format == "PNG"
    return image


def pixels(png):
    return np.asarray(decode(png).convert("RGB"), dtype=np.int16)


def assert_same_picture(a, b, what):
    if a != b:
        pa, pb = pixels(a), pixels(b)
        if pa.shape != pb.shape:
            pytest.fail(f"{what}: sizes differ, {pa.shape} vs {pb.shape}")
        diff = np.abs(pa - pb)
        pytest.fail(
            f"{what}: the PNGs differ; max pixel difference {diff.max()}, "
            f"{np.count_nonzero(diff.max(axis=2))} pixels differ"
        )


def temp_leftovers(folder):
    return sorted(p.name for p in Path(folder).glob(".tmp-*")) if Path(folder).is_dir() else []


def assert_clean_error(result, out, *needles, argparse_usage=False):
    """Exit code 2, one clear ``error:`` line naming the problem, no traceback, no output."""
    stderr = result.stderr
    assert result.returncode == 2, f"exit code {result.returncode}, want 2; stderr:\n{stderr}"
    assert "Traceback" not in stderr, stderr
    lines = stderr.strip().splitlines()
    assert lines, "no message on stderr"
    assert len(lines) == 1, f"want one line on stderr, got {len(lines)}:\n{stderr}"
    assert lines[0].startswith("error: "), stderr
    message = lines[-1]
    if argparse_usage:  # argparse's errors, made one line, point at the usage
        assert message.endswith("--help"), message
    for needle in needles:
        assert needle in message, f"{needle!r} not in the message {message!r}"
    assert not Path(out).exists(), f"{out} was created by a failed run"
    assert temp_leftovers(Path(out).parent) == [], "temporary files left behind"
    assert result.stdout == "", f"a failed run printed {result.stdout!r}"


@pytest.fixture(scope="module")
def pictures(tmp_path_factory):
    """Pictures several tests compare against, rendered once."""
    folder = tmp_path_factory.mktemp("reference")
    return {
        "default": snapshot(folder, "default.png"),
        "small": snapshot(folder, "small.png", "--size", SMALL),
    }


# --------------------------------------------------------------------------
# Success
# --------------------------------------------------------------------------


def test_default_snapshot_is_a_640x480_rgb_png_of_a_scene(pictures):
    image = decode(pictures["default"])
    assert image.size == (640, 480)
    assert image.mode == "RGB"
    colours = np.unique(pixels(pictures["default"]).reshape(-1, 3), axis=0)
    assert len(colours) > 50, f"only {len(colours)} colours: an empty or flat picture"


def test_size_is_honoured(tmp_path):
    image = decode(snapshot(tmp_path, "a.png", "--size", "320x200"))
    assert image.size == (320, 200)
    assert image.mode == "RGB"


def test_default_orientation_is_the_lectures_zyx_30_30_0(tmp_path, pictures):
    png = snapshot(tmp_path, "a.png", "--size", SMALL, "--euler", "ZYX", "30", "30", "0")
    assert_same_picture(png, pictures["small"], "--euler ZYX 30 30 0 vs the default state")


def test_identity_quaternion_differs_from_the_default_orientation(tmp_path, pictures):
    png = snapshot(tmp_path, "a.png", "--size", SMALL, "--quat", "1", "0", "0", "0")
    assert png != pictures["small"]


def test_the_four_ways_to_write_90_degrees_about_z_give_the_same_picture(tmp_path, pictures):
    ways = {
        "axis-angle": ("--axis-angle", "0", "0", "1", "90"),
        "quat": ("--quat", COS45, "0", "0", SIN45),
        "euler": ("--euler", "ZYX", "90", "0", "0"),
        "rotvec": ("--rotvec", "0", "0", "90"),
    }
    pngs = {name: snapshot(tmp_path, f"{name}.png", "--size", SMALL, *args) for name, args in ways.items()}
    for name, png in pngs.items():
        assert_same_picture(png, pngs["axis-angle"], f"--{name} vs --axis-angle 0 0 1 90")
    assert pngs["axis-angle"] != pictures["small"], "the rotation options were ignored"


def test_axis_and_quaternion_are_normalised(tmp_path):
    a = snapshot(tmp_path, "a.png", "--size", SMALL, "--axis-angle", "0", "0", "5", "90")
    b = snapshot(tmp_path, "b.png", "--size", SMALL, "--quat", "2", "0", "0", "2")
    assert_same_picture(a, b, "--axis-angle 0 0 5 90 vs --quat 2 0 0 2")


def test_intrinsic_euler_equals_extrinsic_in_reversed_order(tmp_path):
    intrinsic = snapshot(tmp_path, "i.png", "--size", SMALL, "--euler", "ZYX", "20", "30", "40")
    extrinsic = snapshot(tmp_path, "e.png", "--size", SMALL, "--euler", "XYZ", "40", "30", "20", "--extrinsic")
    assert_same_picture(intrinsic, extrinsic, "intrinsic ZYX 20 30 40 vs extrinsic XYZ 40 30 20")
    same_order = snapshot(tmp_path, "s.png", "--size", SMALL, "--euler", "ZYX", "20", "30", "40", "--extrinsic")
    assert same_order != intrinsic, "--extrinsic had no effect"


@pytest.mark.parametrize(
    "flags",
    [
        ("--azimuth", "80"),
        ("--elevation", "-30"),
        ("--distance", "8"),
        ("--fov", "70"),
        ("--no-global-axes",),
        ("--no-local-axes",),
        ("--no-grid",),
        ("--no-cubes",),
        ("--background", "dark"),
        ("--samples", "0"),
    ],
    ids=lambda flags: " ".join(flags),
)
def test_camera_and_display_flags_change_the_picture(tmp_path, pictures, flags):
    png = snapshot(tmp_path, "a.png", "--size", SMALL, *flags)
    assert png != pictures["small"], f"{' '.join(flags)} had no effect"
    if flags == ("--background", "dark"):
        assert pixels(png).mean() < pixels(pictures["small"]).mean() - 50


def test_save_state_then_state_gives_the_same_png(tmp_path):
    drawn = (
        "--size",
        "200x150",
        "--euler",
        "XZX",
        "10",
        "20",
        "30",
        "--extrinsic",
        "--azimuth",
        "60",
        "--elevation",
        "-10",
        "--distance",
        "6",
        "--fov",
        "50",
        "--no-grid",
        "--background",
        "dark",
        "--samples",
        "2",
    )
    first = snapshot(tmp_path, "first.png", *drawn, "--save-state", tmp_path / "state.json")
    saved = json.loads((tmp_path / "state.json").read_text(encoding="utf-8"))
    assert saved["format"] == "rotation-viewer-state" and saved["version"] == 1
    assert saved["euler"] == {"order": "XZX", "intrinsic": False, "angles_deg": [10.0, 20.0, 30.0], "unwrapped": False}
    assert saved["camera"]["azimuth_deg"] == 60 and saved["display"]["show_grid"] is False
    again = snapshot(tmp_path, "again.png", "--size", "200x150", "--state", tmp_path / "state.json")
    assert_same_picture(again, first, "--state of the saved state vs the original run")


def test_command_line_options_override_the_state_file(tmp_path):
    state = tmp_path / "state.json"
    state.write_text(json.dumps({"version": 1, "camera": {"azimuth_deg": 80}}), encoding="utf-8")
    from_file = snapshot(tmp_path, "a.png", "--size", SMALL, "--state", state)
    overridden = snapshot(tmp_path, "b.png", "--size", SMALL, "--state", state, "--azimuth", "35")
    plain = snapshot(tmp_path, "c.png", "--size", SMALL, "--azimuth", "80")
    assert_same_picture(from_file, plain, "azimuth 80 from the state file vs --azimuth 80")
    assert overridden != from_file


# --------------------------------------------------------------------------
# Bad input: exit code 2, one line, no traceback, no output file
# --------------------------------------------------------------------------

BAD_ARGUMENTS = [
    pytest.param(("--quat", "0", "0", "0", "0"), ("zero quaternion",), False, id="zero-quaternion"),
    pytest.param(("--quat", "nan", "0", "0", "0"), ("NaN",), False, id="nan-quaternion"),
    pytest.param(("--quat", "1", "0", "0", "x"), ("--quat", "numbers"), False, id="not-a-number"),
    pytest.param(("--euler", "zyx", "1", "2", "3"), ("'zyx'", *EULER_ORDERS), False, id="lower-case-order"),
    pytest.param(("--euler", "XXY", "1", "2", "3"), ("'XXY'", *EULER_ORDERS), False, id="repeated-axis-order"),
    pytest.param(("--axis-angle", "0", "0", "0", "90"), ("axis", "zero vector"), False, id="zero-axis"),
    pytest.param(("--size", "0x10"), ("--size", "0x10"), True, id="size-0x10"),
    pytest.param(("--size", "abc"), ("--size", "abc"), True, id="size-abc"),
    pytest.param(("--size", "10x"), ("--size", "10x"), True, id="size-10x"),
    pytest.param(("--elevation", "95"), ("--elevation",), False, id="elevation-95"),
    pytest.param(("--distance", "0"), ("--distance",), False, id="distance-0"),
    pytest.param(("--fov", "0"), ("--fov",), False, id="fov-0"),
]


@pytest.mark.parametrize("args, needles, argparse_usage", BAD_ARGUMENTS)
def test_bad_arguments(tmp_path, args, needles, argparse_usage):
    out = tmp_path / "out.png"
    result = run_viewer("snapshot", "--out", out, *args, cwd=tmp_path)
    assert_clean_error(result, out, *needles, argparse_usage=argparse_usage)


def test_zero_axis_with_zero_angle_is_the_identity(tmp_path):
    a = snapshot(tmp_path, "a.png", "--size", SMALL, "--axis-angle", "0", "0", "0", "0")
    b = snapshot(tmp_path, "b.png", "--size", SMALL, "--quat", "1", "0", "0", "0")
    assert_same_picture(a, b, "--axis-angle 0 0 0 0 vs the identity")


def test_output_folder_that_does_not_exist(tmp_path):
    out = tmp_path / "missing" / "out.png"
    result = run_viewer("snapshot", "--out", out, cwd=tmp_path)
    assert_clean_error(result, out, "cannot write", str(out), "does not exist")


def test_output_folder_is_a_regular_file(tmp_path):
    (tmp_path / "somefile.txt").write_text("not a folder\n")
    out = tmp_path / "somefile.txt" / "out.png"
    result = run_viewer("snapshot", "--out", out, cwd=tmp_path)
    assert_clean_error(result, out, "cannot write", str(out))
    assert (tmp_path / "somefile.txt").read_text() == "not a folder\n"


def test_output_folder_not_writable(tmp_path):
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o555)
    try:
        if os.access(locked, os.W_OK):
            # Running as root (as the test runs here do): mode bits do not stop
            # root from writing.  /proc is a folder that even root cannot
            # create files in.
            if not Path("/proc/self").is_dir():
                pytest.skip("running as root and no /proc to find an unwritable folder")
            out = Path("/proc/rotation-viewer-test-out.png")
            needles = ("cannot write", str(out))
        else:
            out = locked / "out.png"
            needles = ("cannot write", str(out), "not writable")
        result = run_viewer("snapshot", "--out", out, cwd=tmp_path)
        assert_clean_error(result, out, *needles)
    finally:
        locked.chmod(0o755)


def write_state(tmp_path, content):
    tmp_path.mkdir(exist_ok=True)
    path = tmp_path / "state.json"
    path.write_text(content if isinstance(content, str) else json.dumps(content), encoding="utf-8")
    return path


GOOD = {"format": "rotation-viewer-state", "version": 1}
BAD_STATES = [
    pytest.param('{"version": 1, "camera": {', ("state.json", "not valid JSON"), id="malformed-json"),
    pytest.param("[1, 2, 3]", ("JSON object",), id="not-an-object"),
    pytest.param({**GOOD, "version": 99}, ("'version'", "99"), id="unknown-version"),
    pytest.param({"format": "rotation-viewer-state"}, ("'version'", "missing"), id="missing-version"),
    pytest.param({**GOOD, "camera": {"distance": -1}}, ("'camera.distance'", "-1"), id="negative-distance"),
    pytest.param({**GOOD, "display": {"background": "blue"}}, ("'display.background'",), id="bad-background"),
    pytest.param({**GOOD, "colour": "red"}, ("'colour'",), id="unknown-field"),
    pytest.param({**GOOD, "camera": {"zoom": 2}}, ("'camera.zoom'",), id="unknown-camera-field"),
    pytest.param(
        {**GOOD, "orientation": {"matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 2]]}},
        ("'orientation.matrix'", "not a rotation matrix"),
        id="scaled-matrix",
    ),
    pytest.param(
        {**GOOD, "orientation": {"matrix": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}},
        ("'orientation.matrix'", "not a rotation matrix"),
        id="reflection-matrix",
    ),
]


@pytest.mark.parametrize("content, needles", BAD_STATES)
def test_bad_state_file(tmp_path, content, needles):
    state = write_state(tmp_path, content)
    out = tmp_path / "out.png"
    result = run_viewer("snapshot", "--out", out, "--state", state, cwd=tmp_path)
    assert_clean_error(result, out, *needles)


def test_state_file_that_does_not_exist(tmp_path):
    out = tmp_path / "out.png"
    result = run_viewer("snapshot", "--out", out, "--state", tmp_path / "nope.json", cwd=tmp_path)
    assert_clean_error(result, out, "nope.json")


def test_state_with_odd_msaa_samples_is_rejected_or_rendered(tmp_path):
    state = write_state(tmp_path, {**GOOD, "display": {"msaa_samples": 3}})
    out = tmp_path / "out.png"
    result = run_viewer("snapshot", "--out", out, "--size", SMALL, "--state", state, cwd=tmp_path)
    assert "Traceback" not in result.stderr, result.stderr
    if result.returncode == 0:
        assert decode(out.read_bytes()).size == (160, 120)
    else:
        assert_clean_error(result, out, "'display.msaa_samples'")


def test_unwritable_save_state_leaves_no_png(tmp_path):
    out = tmp_path / "out.png"
    result = run_viewer(
        "snapshot", "--out", out, "--size", SMALL, "--save-state", tmp_path / "missing" / "state.json", cwd=tmp_path
    )
    assert_clean_error(result, out, "cannot write", "state.json")


@EGL_ONLY
def test_no_egl_says_what_to_install(tmp_path):
    out = tmp_path / "out.png"
    result = run_viewer("snapshot", "--out", out, cwd=tmp_path, extra_env=NO_EGL)
    assert_clean_error(result, out, "EGL", *EGL_PACKAGES)


# --------------------------------------------------------------------------
# Atomic writes
# --------------------------------------------------------------------------


@pytest.mark.parametrize(
    "args, extra_env",
    [
        pytest.param((), NO_EGL, id="no-egl", marks=EGL_ONLY),
        pytest.param(("--state", "bad.json"), None, id="bad-state-file"),
        pytest.param(("--quat", "0", "0", "0", "0"), None, id="zero-quaternion"),
    ],
)
def test_failed_run_keeps_the_existing_png(tmp_path, pictures, args, extra_env):
    (tmp_path / "bad.json").write_text('{"version": 1, "camera": {"distance": -1}}', encoding="utf-8")
    out = tmp_path / "keep.png"
    out.write_bytes(pictures["default"])
    result = run_viewer("snapshot", "--out", out, *args, cwd=tmp_path, extra_env=extra_env)
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr, result.stderr
    assert out.read_bytes() == pictures["default"], "a failed run changed the existing PNG"
    assert temp_leftovers(tmp_path) == []


def test_successful_run_replaces_the_png_and_leaves_no_temporary_files(tmp_path, pictures):
    out = tmp_path / "a.png"
    out.write_bytes(b"old contents")
    png = snapshot(tmp_path, "a.png", "--size", SMALL)
    assert_same_picture(png, pictures["small"], "the replaced file vs the default picture")
    assert temp_leftovers(tmp_path) == []


# --------------------------------------------------------------------------
# Modes and time
# --------------------------------------------------------------------------


def test_mode_explore_is_the_default_picture(tmp_path, pictures):
    assert_same_picture(snapshot(tmp_path, "explore.png", "--mode", "explore"), pictures["default"], "--mode explore")


def test_time_moves_a_playing_animation_and_nothing_else(tmp_path):
    still = write_state(tmp_path / "still", {**GOOD, "explore": {"playing": False}})
    playing = write_state(tmp_path, {**GOOD, "explore": {"playing": True, "speed_deg_per_s": 90}})
    a = snapshot(tmp_path, "a.png", "--size", SMALL, "--state", playing)
    b = snapshot(tmp_path, "b.png", "--size", SMALL, "--state", playing, "--time", "1")
    assert a != b, "--time 1 drew the same frame as time 0 although the animation plays"
    assert_same_picture(
        snapshot(tmp_path, "c.png", "--size", SMALL, "--state", playing, "--time", "1"), b, "the same time twice"
    )
    # The frame at t = 1 is the lecture's orientation with the roll moved on by 90 degrees.
    assert_same_picture(
        snapshot(tmp_path, "d.png", "--size", SMALL, "--euler", "ZYX", "30", "30", "90"),
        b,
        "--time 1 against the roll turned by hand",
    )
    assert_same_picture(
        snapshot(tmp_path, "e.png", "--size", SMALL, "--state", still, "--time", "5"), a, "a still state at t = 5"
    )


@pytest.mark.parametrize(
    "args, needle",
    [
        pytest.param(("--mode", "gimbal-lock"), "--mode", id="unknown-mode"),
        pytest.param(("--time", "-1"), "--time", id="negative-time"),
        pytest.param(("--time", "nan"), "--time", id="nan-time"),
        pytest.param(("--time", "soon"), "--time", id="word-time"),
    ],
)
def test_bad_mode_or_time(tmp_path, args, needle):
    out = tmp_path / "out.png"
    result = run_viewer("snapshot", "--out", out, *args, cwd=tmp_path)
    assert_clean_error(result, out, needle, argparse_usage=True)


def test_help_lists_the_modes(tmp_path):
    result = run_viewer("snapshot", "--help", cwd=tmp_path)
    assert result.returncode == 0 and "--mode" in result.stdout and "explore" in result.stdout
    assert "--time" in result.stdout


def test_the_gimbal_lock_picture_of_the_readme(tmp_path):
    """python -m viewer snapshot --mode gimbal --euler ZYX 0 90 0 --out lock.png: the locked rig."""
    png = snapshot(
        tmp_path,
        "lock.png",
        "--mode",
        "gimbal",
        "--euler",
        "ZYX",
        "0",
        "90",
        "0",
        "--save-state",
        tmp_path / "lock.json",
    )
    saved = json.loads((tmp_path / "lock.json").read_text())
    assert saved["mode"] == "gimbal" and saved["euler"]["angles_deg"] == [0.0, 90.0, 0.0]
    image = pixels(png)
    orange = (image[..., 0] > 200) & (image[..., 1] > 110) & (image[..., 1] < 190) & (image[..., 2] < 60)
    magenta = (image[..., 0] > 150) & (image[..., 1] < 80) & (image[..., 2] > 150)
    assert orange.sum() > 200, "no highlight on the locked rings"
    assert magenta.sum() > 30, "no lost direction"
    free = pixels(snapshot(tmp_path, "free.png", "--mode", "gimbal", "--euler", "ZYX", "0", "40", "0"))
    free_orange = (free[..., 0] > 200) & (free[..., 1] > 110) & (free[..., 1] < 190) & (free[..., 2] < 60)
    assert free_orange.sum() == 0, "a highlight on rings far from the lock"
    # the weakest direction shows far from the lock too (labelled so): the direction the lock will take
    assert ((free[..., 0] > 150) & (free[..., 1] < 80) & (free[..., 2] > 150)).sum() > 30
