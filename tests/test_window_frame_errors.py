"""No exception escapes the frame loop: a failing frame is shown and logged, and the window runs on.

The real window under Xvfb, in a subprocess, with one frame made to fail on
purpose: once in the scene renderer, once inside a panel (between imgui's
begin and end, which imgui must recover from).
"""

import json
import subprocess
import sys
import textwrap

import pytest

from subprocess_env import viewer_env
from window_driver import start_xserver

SCRIPT = textwrap.dedent("""
    import json, sys
    from viewer import app
    from viewer.state import ViewerState
    from viewer.ui import explore_panel
    from viewer.window_probe import WindowProbe

    where = sys.argv[1]
    window = app.ViewerWindow(ViewerState(), app.WindowOptions(size=(800, 600)), WindowProbe(exit_after_frames=20))
    window.session.play()  # keep frames coming without input
    calls = {"n": 0}

    def fail_once(original):
        def wrapper(*args, **kwargs):
            calls["n"] += 1
            if calls["n"] == 5:
                raise RuntimeError("deliberate failure in " + where)
            return original(*args, **kwargs)
        return wrapper

    if where == "scene":
        window.renderer.render = fail_once(window.renderer.render)
    else:
        explore_panel.SECTIONS = tuple((title, fail_once(fn) if title == "Euler angles" else fn)
                                       for title, fn in explore_panel.SECTIONS)
    code = window.run()
    result = {"code": code, "frames": window.frame, "frame_error": window.ui.frame_error,
              "calls": calls["n"]}
    window.close()
    print("RESULT " + json.dumps(result))
""")


@pytest.fixture(scope="module")
def xserver():
    server = start_xserver()
    yield server
    server.stop()


@pytest.mark.parametrize("where", ["scene", "panel"])
def test_a_failing_frame_is_reported_and_the_window_keeps_running(xserver, where, tmp_path):
    if getattr(xserver, "reason", None):
        pytest.fail(xserver.reason)
    env = viewer_env(**xserver.env)
    run = subprocess.run(
        [sys.executable, "-c", SCRIPT, where], env=env, cwd=tmp_path, capture_output=True, text=True, timeout=120
    )
    assert run.returncode == 0, run.stderr
    result = json.loads(run.stdout.split("RESULT ", 1)[1])
    assert result["frames"] == 20  # it ran to the end
    assert result["calls"] > 5  # the failing function ran again after failing
    assert f"deliberate failure in {where}" in result["frame_error"]  # shown in the window
    assert "a frame failed; the viewer keeps running" in run.stderr  # and logged, with the traceback
    assert "RuntimeError: deliberate failure" in run.stderr
