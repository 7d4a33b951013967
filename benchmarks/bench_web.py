"""The lesson pages in a browser: how soon the first step shows (issue 26: within 2 s in headless Chromium).

    python benchmarks/bench_web.py            # [--runs 5] [--size 960x600]; needs Debian's chromium

Exports three lessons with ``lesson --html`` (each page's size printed), then opens each page ``--runs``
times in headless Chromium (software WebGL2, SwiftShader) and reads the page's own clock: the time from
navigation to the first step drawn (``lessonPage.firstFrameMs``, performance.now() at the first frame).
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))  # the tests' standard-library DevTools driver

from browser_driver import Browser, chromium_path  # noqa: E402

LESSONS = ("02_euler_angles.py", "03_gimbal_lock.py", "09_interpolation.py")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--size", default="960x600")
    args = parser.parse_args()
    if not chromium_path():
        sys.exit("chromium is needed (Debian: apt-get install chromium)")
    print(f"{os.uname().nodename}: {os.cpu_count()} cores, {time.strftime('%Y-%m-%d %H:%M')}, pages at {args.size}")
    with tempfile.TemporaryDirectory() as tmp:
        pages = []
        for name in LESSONS:
            folder = Path(tmp) / name.removesuffix(".py")
            subprocess.run(
                [sys.executable, "-m", "viewer", "lesson", str(HERE.parent / "lessons" / name), "--html", folder]
                + ["--size", args.size],
                check=True,
                capture_output=True,
            )
            pages.append((name, folder / "index.html"))
        browser = Browser()
        try:
            print("| lesson | page (MB) | first step drawn, median (ms) | worst (ms) |")
            print("|---|---|---|---|")
            for name, page in pages:
                times = []
                for _ in range(args.runs):
                    browser.goto("about:blank")
                    browser.goto(page.as_uri() + "#step=1")
                    browser.wait_for("window.lessonPage && lessonPage.firstFrameMs !== null", timeout=30.0)
                    times.append(browser.evaluate("lessonPage.firstFrameMs"))
                size = page.stat().st_size / 1024**2
                print(f"| {name} | {size:.2f} | {statistics.median(times):.0f} | {max(times):.0f} |")
        finally:
            browser.close()


if __name__ == "__main__":
    main()
