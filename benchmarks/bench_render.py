"""Headless rendering speed: frame time at 1280x720 with MSAA, and the snapshot CLI.

    python benchmarks/bench_render.py [--frames 300] [--runs 10]

* frame, for each mode: its scene description of a state whose orientation
  changes every frame, and one SceneRenderer.render() of it into a 4x MSAA
  framebuffer, plus the MSAA resolve, finished with ctx.finish() so the
  (software) GPU work is inside the time;
* description: building the scene description alone (Python, no GL);
* frame + read-back: the same plus reading the pixels into numpy;
* snapshot CLI: the wall time of the whole process
  ``python -m viewer snapshot --out x.png --size 640x480``.
Not a test: run by hand and copy the numbers into docs/benchmarks.md (replacing the old table).
"""

import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

from viewer import modes
from viewer import rotations as rot
from viewer.headless import create_headless_context
from viewer.render import OffscreenTarget, SceneRenderer
from viewer.state import ViewerState


def percentile(values, p):
    return float(np.percentile(values, p))


def _moving_state(mode, i):
    state = ViewerState()
    state.mode = mode.name
    state.orientation = rot.euler_to_matrix([0.01 * i, 0.5 + 0.005 * i, 0.02 * i], "ZYX")
    return state


def frame_times(frames, readback, mode):
    ctx = create_headless_context()
    scene = SceneRenderer(ctx)
    target = OffscreenTarget(ctx, (1280, 720), samples=4)
    times = []
    for i in range(frames + 20):
        state = _moving_state(mode, i)
        start = time.perf_counter()
        scene.render(mode.build_scene(state, mode.settings_of(state), 0.0), target.framebuffer)
        if readback:
            target.read_rgb()
        else:
            target.resolve()
            ctx.finish()
        if i >= 20:  # warm-up frames: shader compilation, first allocations
            times.append(time.perf_counter() - start)
    info = ctx.info["GL_RENDERER"], target.samples
    target.release()
    scene.release()
    ctx.release()
    return times, info


def description_times(frames, mode):
    times = []
    for i in range(frames):
        state = _moving_state(mode, i)
        start = time.perf_counter()
        mode.build_scene(state, mode.settings_of(state), 0.0)
        times.append(time.perf_counter() - start)
    return times


def playing_description_times(frames, paths):
    """The rotation spaces' scene description while their motion plays (a session advanced 1/60 s a frame):
    the issue's goal is at most 5 ms a frame with t playing (paths = lab)."""
    from viewer.modes.space import SpaceSettings
    from viewer.session import Session

    state = ViewerState()
    state.mode = "space"
    settings = state.settings(SpaceSettings)
    settings.paths, settings.playing = paths, True
    session = Session(state)
    times = []
    for i in range(frames + 20):
        start = time.perf_counter()
        session.advance(1.0 / 60.0)
        session.scene()
        if i >= 20:
            times.append(time.perf_counter() - start)
    return times


def cli_times(runs):
    times = []
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(runs):
            start = time.perf_counter()
            subprocess.run(
                [sys.executable, "-m", "viewer", "snapshot", "--out", os.path.join(tmp, "x.png"), "--size", "640x480"],
                check=True,
                capture_output=True,
            )
            times.append(time.perf_counter() - start)
    return times


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--runs", type=int, default=10)
    args = parser.parse_args()
    print(f"Python {platform.python_version()}, {platform.machine()}, {os.cpu_count()} cores")
    for mode in modes.REGISTRY.values():
        for readback in (False, True):
            times, (renderer, samples) = frame_times(args.frames, readback, mode)
            label = "frame + read-back" if readback else "frame"
            print(
                f"{mode.name:<8} {label:<18} 1280x720 {samples}x MSAA, {len(times)} frames on {renderer}: "
                f"median {statistics.median(times) * 1e3:.2f} ms, p95 {percentile(times, 95) * 1e3:.2f} ms"
            )
        times = description_times(args.frames, mode)
        print(
            f"{mode.name:<8} {'description':<18} {len(times)} frames: median "
            f"{statistics.median(times) * 1e3:.3f} ms, p95 {percentile(times, 95) * 1e3:.3f} ms"
        )
    for paths in ("lab", "turn", "gimbal"):
        times = playing_description_times(args.frames, paths)
        print(
            f"space    {'playing ' + paths:<18} {len(times)} frames (advance + description): median "
            f"{statistics.median(times) * 1e3:.3f} ms, p95 {percentile(times, 95) * 1e3:.3f} ms"
        )
    times = cli_times(args.runs)
    print(
        f"snapshot CLI 640x480, {len(times)} runs: median {statistics.median(times):.3f} s, "
        f"p95 {percentile(times, 95):.3f} s, best {min(times):.3f} s"
    )


if __name__ == "__main__":
    main()
