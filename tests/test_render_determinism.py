"""The same state gives the same bytes: twice in one process, and in two processes."""

import hashlib
import subprocess
import sys

import numpy as np
from PIL import Image

from scene_states import NAMED_STATES
from subprocess_env import REPO_ROOT, viewer_env
from viewer.render.gl_matrix import matrix_bytes


def test_same_state_twice_in_one_process_is_identical(render):
    state = NAMED_STATES["lecture_zyx_30_30_0"]()
    first = render(state, (320, 240))
    render(NAMED_STATES["half_turn_axis_110"](), (320, 240))  # something else in between
    second = render(state, (320, 240))
    assert first.tobytes() == second.tobytes()


def _snapshot_in_subprocess(path):
    env = viewer_env()
    subprocess.run(
        [
            sys.executable,
            "-m",
            "viewer",
            "snapshot",
            "--out",
            str(path),
            "--size",
            "320x240",
            "--euler",
            "ZYX",
            "30",
            "30",
            "0",
        ],
        check=True,
        env=env,
        cwd=REPO_ROOT,
        capture_output=True,
        timeout=120,
    )
    return path.read_bytes()


def test_two_processes_write_identical_png_bytes(tmp_path, render):
    a = _snapshot_in_subprocess(tmp_path / "a.png")
    b = _snapshot_in_subprocess(tmp_path / "b.png")
    assert hashlib.sha256(a).hexdigest() == hashlib.sha256(b).hexdigest()
    # ... and they are the picture this process renders for the same state.
    in_process = render(NAMED_STATES["lecture_zyx_30_30_0"](), (320, 240))
    assert np.array_equal(np.asarray(Image.open(tmp_path / "a.png").convert("RGB")), in_process)


def test_matrix_bytes_are_column_major():
    """GLSL reads mat4 column by column: the first four floats are M's first column."""
    M = np.arange(16, dtype=float).reshape(4, 4)
    floats = np.frombuffer(matrix_bytes(M), dtype="f4")
    np.testing.assert_array_equal(floats[:4], M[:, 0])
    np.testing.assert_array_equal(floats.reshape(4, 4).T, M)
