"""The real window: frame time with all panels open, and cold start to the first frame.

    python benchmarks/bench_window.py [--frames 300] [--starts 5] [--mode explore|gimbal]

Runs ``python -m viewer`` in a real GLFW window at 1280x720 with every panel
open and the animation playing, under the current DISPLAY or, if there is
none, under an Xvfb it starts itself.
* frame time: each frame's time from the start of the frame (after event
  polling) to the end of the buffer swap, as written by --frame-times; the
  swap is included because llvmpipe rasterises the queued draw calls there;
* cold start: wall time from launching the process to the first presented
  frame (the status file reports frame >= 1).
Not a test: run by hand and copy the numbers into README.md.
"""

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np


def start_xvfb():
    """Use DISPLAY if set, else start Xvfb on a display number nobody holds."""
    if os.environ.get("DISPLAY"):
        return None, os.environ["DISPLAY"]
    if not shutil.which("Xvfb"):
        sys.exit("no DISPLAY and no Xvfb: install xvfb (Debian: apt-get install xvfb)")
    for number in range(90 + os.getpid() % 100, 400):
        if os.path.exists(f"/tmp/.X{number}-lock") or os.path.exists(f"/tmp/.X11-unix/X{number}"):
            continue
        process = subprocess.Popen(["Xvfb", f":{number}", "-screen", "0", "1600x1000x24", "-nolisten", "tcp"],
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(500):
            if process.poll() is not None:
                break  # lost a race for this number: try the next
            if os.path.exists(f"/tmp/.X11-unix/X{number}"):
                return process, f":{number}"
            time.sleep(0.01)
        process.kill()
    sys.exit("could not start Xvfb")


def wait_for_frame(status_path, frame, timeout=60):
    deadline = time.perf_counter() + timeout
    while time.perf_counter() < deadline:
        try:
            with open(status_path) as f:
                status = json.load(f)
            if status["frame"] >= frame:
                return status
        except (OSError, ValueError):
            pass
        time.sleep(0.002)
    raise TimeoutError(f"the viewer did not reach frame {frame} in {timeout} s")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--starts", type=int, default=5)
    parser.add_argument("--mode", default="explore", help="the teaching mode (its animation plays)")
    args = parser.parse_args()
    xvfb, display = start_xvfb()
    env = dict(os.environ, DISPLAY=display)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            status, times_file = os.path.join(tmp, "status.json"), os.path.join(tmp, "times.txt")
            warmup = 30
            command = [sys.executable, "-m", "viewer", "--mode", args.mode, "--size", "1280x720", "--play",
                       "--status-file", status,
                       "--frame-times", times_file, "--exit-after-frames", str(args.frames + warmup)]
            start = time.perf_counter()
            run = subprocess.run(command, env=env, cwd=tmp, capture_output=True, text=True)
            if run.returncode:
                sys.exit(f"the viewer failed (exit {run.returncode}):\n{run.stderr}")
            wall = time.perf_counter() - start
            times = np.loadtxt(times_file)[warmup:]
            print(f"frame time, {args.mode} mode, 1280x720, all panels, animation playing, {len(times)} frames: "
                  f"median {statistics.median(times):.2f} ms, p95 {np.percentile(times, 95):.2f} ms")
            print(f"  ({args.frames + warmup} frames in {wall:.1f} s of process wall time, start-up included)")

            starts = []
            for _ in range(args.starts):
                os.path.exists(status) and os.remove(status)
                begin = time.perf_counter()
                process = subprocess.Popen(command[:5] + ["--size", "1280x720", "--status-file", status],
                                           env=env, cwd=tmp, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                try:
                    wait_for_frame(status, 1)
                    starts.append(time.perf_counter() - begin)
                finally:
                    process.terminate()
                    process.wait(timeout=30)
            print(f"cold start to the first presented frame, {len(starts)} runs: "
                  f"median {statistics.median(starts):.3f} s, best {min(starts):.3f} s, worst {max(starts):.3f} s")
    finally:
        if xvfb:
            xvfb.terminate()
            xvfb.wait()


if __name__ == "__main__":
    main()
