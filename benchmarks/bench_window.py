"""The real window against the lecture's own practice code, in one run, at 1280x720.

    python benchmarks/bench_window.py [--frames 240] [--starts 5]

Everything runs under the same X server (the current DISPLAY, or an Xvfb
this script starts) at the same size, one after the other:

* the anchor: ``benchmarks/lecture_practice.py``, the lecture's practice code
  (legacy glBegin / glMultMatrixf drawing, no anti-aliasing, no panels);
* the viewer's window (``python -m viewer``) with every panel open:
  - the animation playing (the explore mode, then the gimbal and the
    interpolation modes);
  - the camera dragged with the mouse (xdotool: real X pointer events);
  - still: the pointer moving over the panels, so that frames keep coming
    while the scene does not change;
* the scene alone: panels hidden (--hide-panels), no anti-aliasing
  (--samples 0), the animation playing: the same job as the anchor's;
* cold start: launching the viewer to its first presented frame;
* ``python -m viewer snapshot --size 640x480``, the whole process.

A frame's time runs from the end of event polling to the end of the buffer
swap (llvmpipe rasterises there), for the viewer and the anchor alike.  The
viewer's --frame-times file splits it into Python (the mode's advance, the
panels' imgui frame, the scene description) and GL (drawing the scene and
the panels, the swap), and says how the scene was drawn (without MSAA while
it moves, with MSAA once it settled, or copied again).  Not a test: run by
hand and copy the table into docs/benchmarks.md (replacing the old one).
"""

import argparse
import json
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SIZE = "1280x720"
WARMUP = 30  # frames dropped from the start of each run: shader compilation, first allocations
MOVING, SETTLED, KEPT = 0, 1, 2  # the --frame-times file's last column
ROWS = (
    "explore",
    "drag",
    "still",
    "scene",
    "gimbal",
    "interpolate",
    "space-lab",
    "space-turn",
    "starts",
    "snapshots",
)


def start_xvfb():
    """Use DISPLAY if set, else start Xvfb on a display number nobody holds."""
    if os.environ.get("DISPLAY"):
        return None, os.environ["DISPLAY"]
    if not shutil.which("Xvfb"):
        sys.exit("no DISPLAY and no Xvfb: install xvfb (Debian: apt-get install xvfb)")
    for number in range(90 + os.getpid() % 100, 400):
        if os.path.exists(f"/tmp/.X{number}-lock") or os.path.exists(f"/tmp/.X11-unix/X{number}"):
            continue
        process = subprocess.Popen(
            ["Xvfb", f":{number}", "-screen", "0", "1600x1000x24", "-nolisten", "tcp"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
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


class Bench:
    def __init__(self, env, tmp, frames):
        self.env, self.tmp, self.frames = env, tmp, frames
        self.rows = []
        self.anchor = None

    def _viewer(self, *args, frames=None, env=None):
        """``python -m viewer`` at 1280x720 for ``frames`` frames (+ warm-up); returns the Popen and its files."""
        times, status = os.path.join(self.tmp, "times.txt"), os.path.join(self.tmp, "status.json")
        for path in (times, status):
            os.path.exists(path) and os.remove(path)
        command = [
            sys.executable,
            "-m",
            "viewer",
            "--size",
            SIZE,
            "--frame-times",
            times,
            "--status-file",
            status,
            "--exit-after-frames",
            str((frames or self.frames) + WARMUP),
            *args,
        ]
        process = subprocess.Popen(
            command, env=env or self.env, cwd=self.tmp, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True
        )
        return process, times, status

    @staticmethod
    def _finish(process, what):
        _, stderr = process.communicate(timeout=600)
        if process.returncode:
            sys.exit(f"{what}: the viewer failed (exit {process.returncode}):\n{stderr}")

    def _row(self, what, times, python=None, note=""):
        times = np.asarray(times)
        row = {
            "what": what,
            "frames": len(times),
            "median": float(np.median(times)),
            "p95": float(np.percentile(times, 95)),
            "note": note,
            "python": None if python is None else float(np.median(python)),
        }
        self.rows.append(row)
        print(
            f"  {what}: median {row['median']:.2f} ms, p95 {row['p95']:.2f} ms"
            + (f", Python {row['python']:.2f} ms" if python is not None else "")
            + f" ({len(times)} frames)",
            flush=True,
        )
        return row

    def anchor_run(self):
        times = os.path.join(self.tmp, "practice.txt")
        run = subprocess.run(
            [
                sys.executable,
                os.path.join(HERE, "lecture_practice.py"),
                "--size",
                SIZE,
                "--frames",
                str(self.frames + WARMUP),
                "--frame-times",
                times,
            ],
            env=self.env,
            cwd=self.tmp,
            capture_output=True,
            text=True,
        )
        if run.returncode:
            sys.exit(f"the lecture's practice code failed (exit {run.returncode}):\n{run.stderr}")
        self.anchor = self._row("lecture practice code (legacy GL, no AA, no panels)", np.loadtxt(times)[WARMUP:])

    def playing(self, mode, *args, what=None):
        process, times, _ = self._viewer("--mode", mode, "--play", *args)
        self._finish(process, mode)
        data = np.loadtxt(times)[WARMUP:]
        moving = data[data[:, 3] == MOVING]
        return self._row(
            what or f"{mode}, all panels, animation playing", moving[:, 0], moving[:, 1], note=_paths(data)
        )

    def with_pointer(self, what, gesture, *args):
        """The explore mode, not playing, while xdotool moves the pointer (``gesture``: "drag" or "hover")."""
        process, times, status = self._viewer(*args, frames=self.frames)
        try:
            wait_for_frame(status, 3)
            window = _xdotool(self.env, "search", "--sync", "--onlyvisible", "--name", "Rotation viewer$").split()[0]
            # Scene pixels for the drag (right of the panel column), panel pixels for the hover.
            start = (900, 400) if gesture == "drag" else (200, 300)
            _xdotool(self.env, "mousemove", "--window", window, *start)
            chain = ["mousedown", "1"] if gesture == "drag" else []
            step = 4 if gesture == "drag" else 3
            for n in range(4000):  # back and forth, about 80 pointer events a second
                chain += [
                    "mousemove_relative",
                    "--",
                    str(step if (n // 60) % 2 == 0 else -step),
                    "0" if gesture == "drag" else str(1 if (n // 60) % 2 == 0 else -1),
                    "sleep",
                    "0.012",
                ]
            mover = subprocess.Popen(
                ["xdotool", *chain], env=self.env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
            )
            try:
                self._finish(process, what)
            finally:
                mover.kill()
                mover.wait()
                subprocess.run(["xdotool", "mouseup", "1"], env=self.env, capture_output=True)
        finally:
            if process.poll() is None:
                process.kill()
        data = np.loadtxt(times)[WARMUP:]
        path = MOVING if gesture == "drag" else KEPT
        chosen = data[data[:, 3] == path]
        return self._row(what, chosen[:, 0], chosen[:, 1], note=_paths(data))

    def bytecode_envs(self):
        """{"cached": env, "compiled": env}: Python's bytecode cache warm (in a folder of this run, filled
        by a first, unmeasured run: what a user's Python has from the second start on) and none at all
        (PYTHONDONTWRITEBYTECODE=1: every run compiles the project's modules, as on this build VM)."""
        cached = {k: v for k, v in self.env.items() if k != "PYTHONDONTWRITEBYTECODE"}
        cached["PYTHONPYCACHEPREFIX"] = os.path.join(self.tmp, "pycache")
        return {"cached": cached, "compiled": dict(self.env, PYTHONDONTWRITEBYTECODE="1")}

    def cold_starts(self, runs):
        return {kind: self._cold_starts(runs, env) for kind, env in self.bytecode_envs().items()}

    def snapshots(self, runs):
        return {kind: self._snapshots(runs, env) for kind, env in self.bytecode_envs().items()}

    def _cold_starts(self, runs, env):
        starts = []
        for n in range(runs + 1):  # the first fills the bytecode cache (if there is one): not measured
            process, _, status = self._viewer(env=env)
            begin = time.perf_counter()
            try:
                wait_for_frame(status, 1)
                if n:
                    starts.append(time.perf_counter() - begin)
            finally:
                process.terminate()
                process.communicate(timeout=60)
        return starts

    def _snapshots(self, runs, env):
        out = os.path.join(self.tmp, "x.png")
        times = []
        for n in range(runs + 1):  # the first fills the bytecode cache: not measured
            begin = time.perf_counter()
            subprocess.run(
                [sys.executable, "-m", "viewer", "snapshot", "--out", out, "--size", "640x480"],
                env=env,
                cwd=self.tmp,
                check=True,
                capture_output=True,
            )
            if n:
                times.append(time.perf_counter() - begin)
        return times


def _paths(data):
    counts = np.bincount(data[:, 3].astype(int).clip(0), minlength=3)
    panels = int(data[:, 4].sum()) if data.shape[1] > 4 else 0
    return (
        f"scene: {counts[MOVING]} moving, {counts[SETTLED]} settled (MSAA), {counts[KEPT]} kept; "
        f"panels: {len(data) - panels} drawn, {panels} kept"
    )


def _xdotool(env, *args):
    return subprocess.run(["xdotool", *map(str, args)], env=env, check=True, capture_output=True, text=True).stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=240, help="frames measured per run (after 30 of warm-up)")
    parser.add_argument("--starts", type=int, default=5, help="cold starts and snapshot runs")
    parser.add_argument(
        "--only",
        default="",
        help="a quick look while working: comma-separated rows to run of " + ",".join(ROWS) + " (the table "
        "on the benchmarks page is always a full run)",
    )
    args = parser.parse_args()
    only = set(filter(None, args.only.split(",")))
    if only - set(ROWS):
        parser.error(f"--only: unknown rows {sorted(only - set(ROWS))}; choose from {','.join(ROWS)}")
    wanted = (lambda row: row in only) if only else (lambda row: True)
    if not shutil.which("xdotool"):
        sys.exit("xdotool is needed for the drag (Debian: apt-get install xdotool)")
    xvfb, display = start_xvfb()
    env = dict(os.environ, DISPLAY=display)
    env["PYTHONPATH"] = os.path.dirname(HERE) + os.pathsep + env.get("PYTHONPATH", "")
    print(
        f"{platform.node()}: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
        f"Python {platform.python_version()}, {time.strftime('%Y-%m-%d %H:%M')}",
        flush=True,
    )
    try:
        with tempfile.TemporaryDirectory() as tmp:
            bench = Bench(env, tmp, args.frames)
            bench.anchor_run()
            lab_state = os.path.join(tmp, "space-lab.json")
            with open(lab_state, "w") as f:
                json.dump({"format": "rotation-viewer-state", "version": 1, "space": {"paths": "lab"}}, f)
            runs = {
                "explore": lambda: bench.playing("explore"),
                "drag": lambda: bench.with_pointer("explore, all panels, dragging the camera", "drag"),
                "still": lambda: bench.with_pointer("explore, all panels, still (pointer over the panels)", "hover"),
                "scene": lambda: bench.playing(
                    "explore",
                    "--hide-panels",
                    "--samples",
                    "0",
                    what="explore, scene only (panels hidden, no AA), playing",
                ),
                "gimbal": lambda: bench.playing("gimbal"),
                "interpolate": lambda: bench.playing("interpolate"),
                "space-lab": lambda: bench.playing(
                    "space", "--state", lab_state, what="rotation spaces (the lab's paths), t playing"
                ),
                "space-turn": lambda: bench.playing("space", what="rotation spaces, a steady turn playing"),
                "starts": lambda: bench.cold_starts(args.starts),
                "snapshots": lambda: bench.snapshots(args.starts),
            }
            assert tuple(runs) == ROWS
            results = {row: run() for row, run in runs.items() if wanted(row)}
            status = os.path.join(tmp, "status.json")
            renderer = json.load(open(status)).get("gl_renderer", "?") if os.path.exists(status) else "?"
    finally:
        if xvfb:
            xvfb.terminate()
            xvfb.wait()

    anchor = bench.anchor["median"]
    print_table(bench, results, renderer, anchor)


def print_table(bench, results, renderer, anchor):
    """The one-run table (markdown, for the benchmarks page) and the goals, for the rows that ran."""
    print(f"\nGL renderer: {renderer}; frame times in ms at {SIZE}; ratio = median / the practice code's median\n")
    print("| what | median | p95 | Python (median) | ratio to the practice code | how the frames were drawn |")
    print("|---|---|---|---|---|---|")
    for row in bench.rows:
        python = "" if row["python"] is None else f"{row['python']:.1f}"
        print(
            f"| {row['what']} | {row['median']:.1f} | {row['p95']:.1f} | {python} | "
            f"{row['median'] / anchor:.2f} | {row['note']} |"
        )
    print("\ngoals (issue 27), this run:")
    for row, goal, key in (
        ("explore", 16.7, "p95"),
        ("drag", 16.7, "p95"),
        ("still", 16.7, "p95"),
        ("gimbal", 25.0, "p95"),
        ("interpolate", 25.0, "p95"),
        ("space-lab", 25.0, "p95"),
        ("space-turn", 25.0, "p95"),
    ):
        if row in results:
            value = results[row][key]
            print(f"  {row}: p95 {value:.1f} ms (goal <= {goal} ms): {'met' if value <= goal else 'missed'}")
    if "explore" in results:
        ratio = results["explore"]["median"] / anchor
        print(
            f"  explore playing: {ratio:.2f}x the practice code (goal <= 1.5x): {'met' if ratio <= 1.5 else 'missed'}"
        )
        print(f"  explore playing: Python {results['explore']['python']:.1f} ms a frame (goal <= 3 ms)")
    for row, what, goal in (("starts", "cold start to the first frame", 1.0), ("snapshots", "snapshot 640x480", 0.5)):
        for kind, times in results.get(row, {}).items():
            label = {"cached": "bytecode cached", "compiled": "no bytecode cache, every module compiled"}[kind]
            print(
                f"  {what} ({label}), {len(times)} runs: median {statistics.median(times):.3f} s, "
                f"worst {max(times):.3f} s (goal <= {goal} s, bytecode cached)"
            )


if __name__ == "__main__":
    main()
