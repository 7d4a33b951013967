"""The per-frame cost of running lesson steps in their worker process (viewer.lesson_worker).

    .venv/bin/python benchmarks/bench_lesson_worker.py [--frames 120]

An animated step is called every frame.  For every lesson in lessons/,
every animated step is shown for ``--frames`` frames at 60 frames a second
(``session.advance(1/60)``: what the window does per frame, the drawing
left out), three ways:

* **worker**: as the player runs it, in the lesson's worker process, the
  state sent only when the viewer changed it and sent back only when the
  step changed it;
* **state every frame**: the same with the viewer's state sent every frame
  (what sending it only when changed saves);
* **in process**: the step function called directly on a Stage (what the
  viewer did before the worker; the step's own work).

Printed: the median and p95 milliseconds a frame, and the bytes a frame
crossing the pipes both ways.  Plus what a reload costs: a fresh worker
loading lesson 02, started then, or the spare process started in advance.
"""

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from viewer import lesson_worker  # noqa: E402
from viewer.lesson import Stage  # noqa: E402
from viewer.lesson_player import LessonPlayer, load_lesson, step_state  # noqa: E402
from viewer.lesson_worker import LessonWorker  # noqa: E402
from viewer.session import Session  # noqa: E402

DT = 1.0 / 60.0


def lesson_player(path):
    """A player on the lesson file, on its one worker for every step (as the window runs a lesson)."""
    player = LessonPlayer(path)
    time.sleep(0.5)  # the spare worker this may have started does its imports now, not while we measure
    return player


def frames_through_worker(player, index, frames, full_state):
    """(ms per frame, bytes per frame) of the animated step ``index`` run by ``player``."""
    session = Session()
    session.lesson = player
    player.begin(session, index, camera="step")
    worker = player.worker
    times, sent, received = [], worker.bytes_sent, worker.bytes_received
    for _ in range(frames):
        if full_state:
            worker._last_state = None  # as if the class had changed the state: the whole state goes over
        start = time.perf_counter()
        session.advance(DT)
        times.append((time.perf_counter() - start) * 1e3)
        if player.step.seconds is not None and player.step_time >= player.step.seconds:
            player.step_time = 0.0  # keep it animating: loop the step's clock
    assert player.error is None, player.error
    return times, (worker.bytes_sent - sent + worker.bytes_received - received) / frames


def frames_in_process(path, index, frames):
    """ms per frame of the same step called directly (the step's own work)."""
    step = load_lesson(path).steps[index]
    state, times, t = step_state(), [], 0.0
    step.function(Stage(state, 0.0), 0.0)
    for _ in range(frames):
        t += DT
        if step.seconds is not None and t > step.seconds:
            t = DT
        start = time.perf_counter()
        step.function(Stage(state, t), t)
        times.append((time.perf_counter() - start) * 1e3)
    return times


def p95(values):
    values = sorted(values)
    return values[int(len(values) * 0.95)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=120, help="frames per animated step (default 120)")
    args = parser.parse_args()
    print("| lesson | animated steps | worker: median / p95 ms | state every frame: median / p95 ms "
          "| in process: median ms | bytes a frame (worker / state every frame) |")  # fmt: skip
    print("|---|---|---|---|---|---|")
    totals = {"worker": [], "full": [], "direct": []}
    for path in sorted((ROOT / "lessons").glob("[0-9][0-9]_*.py")):
        animated = [i for i, step in enumerate(load_lesson(path).steps) if step.animated]
        if not animated:
            print(f"| {path.stem} | 0 | | | | |")
            continue
        worker, full, direct, worker_bytes, full_bytes = [], [], [], [], []
        player = lesson_player(path)
        for index in animated:
            times, crossed = frames_through_worker(player, index, args.frames, full_state=False)
            worker += times
            worker_bytes.append(crossed)
            times, crossed = frames_through_worker(player, index, args.frames, full_state=True)
            full += times
            full_bytes.append(crossed)
            direct += frames_in_process(path, index, args.frames)
        player.close()
        totals["worker"] += worker
        totals["full"] += full
        totals["direct"] += direct
        print(
            f"| {path.stem} | {len(animated)} | {statistics.median(worker):.2f} / {p95(worker):.2f} "
            f"| {statistics.median(full):.2f} / {p95(full):.2f} | {statistics.median(direct):.2f} "
            f"| {statistics.mean(worker_bytes):,.0f} / {statistics.mean(full_bytes):,.0f} |"
        )
    print(
        f"| all | | {statistics.median(totals['worker']):.2f} / {p95(totals['worker']):.2f} "
        f"| {statistics.median(totals['full']):.2f} / {p95(totals['full']):.2f} "
        f"| {statistics.median(totals['direct']):.2f} | |"
    )
    path = ROOT / "lessons" / "02_euler_angles.py"
    for name, wait in (("a new worker each time", None), ("the spare started while the last was in use", 1.0)):
        starts = []
        for _ in range(5):
            if wait is None:
                lesson_worker._SPARE.clear()  # its process ends with it
            else:
                time.sleep(wait)  # a class between two saves: the spare has done its imports
            start = time.perf_counter()
            worker = LessonWorker(path)
            worker.load()
            starts.append((time.perf_counter() - start) * 1e3)
            worker.close()
        print(
            f"loading lesson 02 in a fresh worker (a reload), {name}: median {statistics.median(starts):.0f} ms (5 runs)"
        )


if __name__ == "__main__":
    main()
