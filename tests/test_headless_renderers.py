"""Several HeadlessRenderers in one process, made, used and released in any order, never break another.

OpenGL sends every call to the thread's current context, and the context
made last is the current one: before the fix, renderer A drew into B's
context after B was made (wrong pictures) and into a destroyed one after B
was released.  Each scenario runs in a child process of its own (a second
EGL context inside the pytest process would disturb the session's shared
renderer), which saves every picture it renders; each picture must equal
the *reference*: the same picture drawn by a lone renderer in another
process.  The renderers draw different pictures (states, sizes, panels),
so that one renderer's GL objects standing in for another's would show.
"""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

from subprocess_env import viewer_env

# Child code: PICTURES names the pictures; render(renderer, name) draws one and keeps it; at the end all are saved.
PRELUDE = """
import sys
import numpy as np
from viewer.headless import HeadlessRenderer
from viewer.state_file import EXAMPLES_DIR, load_state

PICTURES = {  # name: (state, size, panels)
    "practice": ("practice", (96, 72), False),
    "lock": ("gimbal-lock", (80, 60), False),
    "half": ("half-turn", (64, 64), False),
    "panels": ("double-cover", (320, 200), True),
}
made = {}

def render(renderer, name, key=None):
    state, size, panels = PICTURES[name]
    image = renderer.render(load_state(EXAMPLES_DIR / f"{state}.json"), size, panels=panels)
    error = renderer.ctx.error  # reading it clears it
    assert error == "GL_NO_ERROR", f"{name}: {error}"
    made[key or f"{name}-{len(made)}"] = image
    return image
"""
SAVE = "\nnp.savez(sys.argv[1], **made)\nprint('exit 0')\n"

REFERENCE = """
for name in PICTURES:  # each picture by a renderer alone in the process
    renderer = HeadlessRenderer()
    render(renderer, name, key=name)
    renderer.release()
"""

SCENARIOS = {
    "release the second, keep the first": """
a = HeadlessRenderer()
render(a, "practice")
b = HeadlessRenderer()
render(b, "panels")
b.release()
render(a, "practice")
render(a, "lock")
c = HeadlessRenderer()
a.release()
render(c, "half")
render(c, "panels")
c.release()
""",
    "interleaved A, B, A": """
a = HeadlessRenderer()
b = HeadlessRenderer()  # made before A drew anything: now current
render(a, "lock")
render(b, "practice")
render(a, "lock")
render(b, "panels")
render(a, "half")
render(b, "practice")
a.release()
b.release()
""",
    "used after another was released": """
a = HeadlessRenderer()
b = HeadlessRenderer()
c = HeadlessRenderer()
render(b, "panels")
a.release()  # not the current one
render(c, "half")
c.release()  # the current one
render(b, "lock")
render(b, "panels")
d = HeadlessRenderer()
render(d, "practice")
b.release()
render(d, "practice")
d.release()
""",
    "many made and released in turn": """
alive = []
for i in range(6):
    renderer = HeadlessRenderer()
    alive.append(renderer)
    render(renderer, ("practice", "lock", "half")[i % 3])
    if i % 2:
        alive.pop(0).release()  # the oldest
for i, renderer in enumerate(alive):
    render(renderer, "lock" if i % 2 else "practice")
for renderer in reversed(alive):
    renderer.release()
    renderer.release()  # twice is harmless
try:
    renderer.use()
except RuntimeError as exc:
    assert "released" in str(exc), exc
else:
    raise AssertionError("a released renderer rendered")
""",
}


def run_child(body, out):
    code = PRELUDE + textwrap.dedent(body) + SAVE
    result = subprocess.run(
        [sys.executable, "-c", code, str(out)], env=viewer_env(), capture_output=True, text=True, timeout=300
    )
    assert result.returncode == 0 and result.stdout.strip() == "exit 0", (
        f"child exited {result.returncode}\n{result.stdout}\n{result.stderr[-3000:]}"
    )
    with np.load(out) as saved:
        return {key: saved[key] for key in saved.files}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    pictures = run_child(REFERENCE, tmp_path_factory.mktemp("reference") / "reference.npz")
    for name, image in pictures.items():
        assert image.std() > 5, f"the reference {name} shows nothing"  # a picture worth comparing
    assert not np.array_equal(pictures["practice"][:60, :80], pictures["lock"]), "two references are the same"
    return pictures


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_renderers_made_and_released_in_any_order_draw_the_right_pictures(scenario, reference, tmp_path):
    pictures = run_child(SCENARIOS[scenario], tmp_path / "pictures.npz")
    assert len(pictures) >= 6
    for key, image in pictures.items():
        expected = reference[key.rsplit("-", 1)[0]]
        assert image.shape == expected.shape, key
        differing = np.any(image != expected, axis=-1).mean()
        assert differing == 0, f"{scenario}: picture {key} differs from the lone renderer's in {differing:.1%} pixels"
