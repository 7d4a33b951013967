"""Lessons headless: a lesson step against a plain snapshot of the same state, and recording a GIF.

    .venv/bin/python benchmarks/bench_lessons.py

1. Every step of lessons/02_euler_angles.py at 640x480, 30 rounds, three
   ways in turn: as a lesson step (the step run, its scene decorated and
   drawn: what --snapshot does per step); the same picture as a plain scene
   snapshot (HeadlessRenderer.render_scene of that scene: the lesson
   machinery left out); and a snapshot of the state alone (no drawings, no
   caption), for scale.
2. ``python lessons/02_euler_angles.py --record zxz.gif --step 4 --seconds 3
   --fps 20`` (640x480, 60 frames): the whole process, 3 runs.
"""

import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from viewer.headless import HeadlessRenderer  # noqa: E402
from viewer.lesson_player import LessonPlayer  # noqa: E402
from viewer.session import Session  # noqa: E402

LESSON = ROOT / "lessons" / "02_euler_angles.py"
SIZE = (640, 480)


def step_sessions():
    player = LessonPlayer(LESSON)
    sessions = []
    for index, _step in enumerate(player.steps):
        session = Session()
        session.lesson = player
        player.begin(session, index, camera="step")
        sessions.append((index, session))
    return player, sessions


def main():
    renderer = HeadlessRenderer()
    player, sessions = step_sessions()
    lesson_ms, scene_ms, state_ms = [], [], []
    for _ in range(30):
        for index, session in sessions:
            start = time.perf_counter()
            player.begin(session, index, camera="step")
            renderer.render_session(session, SIZE)
            lesson_ms.append((time.perf_counter() - start) * 1e3)
            scene = session.scene()
            start = time.perf_counter()
            renderer.render_scene(scene, SIZE)
            scene_ms.append((time.perf_counter() - start) * 1e3)
            start = time.perf_counter()
            renderer.render(session.state, SIZE)
            state_ms.append((time.perf_counter() - start) * 1e3)
    renderer.release()
    for name, values in (
        ("lesson step", lesson_ms),
        ("the same scene, snapshot", scene_ms),
        ("the state alone, snapshot", state_ms),
    ):
        values.sort()
        print(
            f"{name:26s} 640x480: median {statistics.median(values):.1f} ms, "
            f"p95 {values[int(len(values) * 0.95)]:.1f} ms ({len(values)} frames)"
        )
    runs = []
    with tempfile.TemporaryDirectory() as folder:
        for _ in range(3):
            start = time.perf_counter()
            subprocess.run(
                [
                    sys.executable,
                    str(LESSON),
                    "--record",
                    f"{folder}/zxz.gif",
                    "--step",
                    "4",
                    "--seconds",
                    "3",
                    "--fps",
                    "20",
                ],
                check=True,
                capture_output=True,
            )
            runs.append(time.perf_counter() - start)
    print(
        f"3 s GIF, 640x480, 20 fps (60 frames), whole process: "
        f"{', '.join(f'{r:.1f}' for r in runs)} s (median {statistics.median(runs):.1f} s)"
    )


if __name__ == "__main__":
    main()
