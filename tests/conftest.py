import os
import sys
import tempfile

import pytest
from hypothesis import settings

from subprocess_env import REPO_ROOT

# The tests import this checkout's viewer, installed (editable) or not.
sys.path.insert(0, str(REPO_ROOT))

# The tests start the viewer as a subprocess about a thousand times (the CLI, lesson and grading workers,
# the window).  Where the environment forbids bytecode files (PYTHONDONTWRITEBYTECODE, as on the project's
# VM), each start would compile every module again (0.2 s a start here); as on a user's machine, the
# subprocesses keep their bytecode instead, in a folder of their own outside the checkout.
if os.environ.pop("PYTHONDONTWRITEBYTECODE", None) is not None:
    os.environ.setdefault(
        "PYTHONPYCACHEPREFIX",
        os.path.join(tempfile.gettempdir(), f"rotation-viewer-pycache-{os.getuid() if hasattr(os, 'getuid') else 0}"),
    )

from viewer import gl_platform  # noqa: E402

# "ci" (the default) is reproducible: the same examples every run, no example database.
# HYPOTHESIS_PROFILE=dev runs more random examples while you work on the code.
settings.register_profile("ci", max_examples=150, deadline=None, derandomize=True, database=None)
settings.register_profile("dev", max_examples=1000, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


# The window tests drive an X server (Xvfb, xdotool, ImageMagick), which exists on Linux only.  On
# macOS and Windows they are left out, and the run's header says so; on Linux they never are
# (without Xvfb they fail, saying what to install).
X_SERVER_TESTS = [
    "test_window_e2e.py",
    "test_lesson_window.py",
    "test_window_frame_errors.py",
    "test_window_classroom.py",
    "test_docs.py",
]
collect_ignore = [] if gl_platform.current().system == "linux" else X_SERVER_TESTS


def pytest_report_header(config):
    if collect_ignore:
        return f"left out on {sys.platform}: {', '.join(collect_ignore)} (they need an X server: Linux only)"


#: The fast lane (``python3 dev.py test --fast``, under a minute here): the math, the state and its sync,
#: the scene description and renderer basics, the layers, the modes' contract, the lesson API, the map, ruff's
#: lint and format checks (a second; the type check, test_type_check.py, runs in the whole suite only).
FAST_LANE = (
    "test_rotations_*.py",
    "test_state.py",
    "test_sync.py",
    "test_scene_render.py",
    "test_layering.py",
    "test_modes.py",
    "test_lesson_player.py",
    "test_lecture_map.py",
    "test_interpolation_methods.py",
    "test_orbit.py",
    "test_code_style.py",
)


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: a file the fast lane leaves out (it is not in FAST_LANE either)")


def pytest_addoption(parser):
    parser.addoption(
        "--update-snapshots",
        action="store_true",
        help="rewrite the golden images in tests/snapshots/ from the current renderer",
    )
    parser.addoption("--fast", action="store_true", help="the fast lane only: " + ", ".join(FAST_LANE))


def pytest_ignore_collect(collection_path, config):
    if config.getoption("--fast") and collection_path.suffix == ".py" and collection_path.name.startswith("test_"):
        return not any(collection_path.match(pattern) for pattern in FAST_LANE)
    return None


@pytest.fixture(scope="session")
def headless():
    """One headless EGL renderer for the whole session (as moderngl's own tests do)."""
    from viewer.headless import HeadlessRenderer

    renderer = HeadlessRenderer()
    yield renderer
    renderer.release()


@pytest.fixture(autouse=True)
def _headless_context_current(request):
    """A test that uses the session's renderer gets its context current: a test before it (an export run in
    this process) may have made another renderer's context current."""
    if "headless" in request.fixturenames:
        request.getfixturevalue("headless").use()


@pytest.fixture
def render(headless):
    """render(state, size) -> (H, W, 3) uint8, with the GL error state checked around it."""
    assert headless.ctx.error == "GL_NO_ERROR"

    def _render(state, size=(256, 192)):
        image = headless.render(state, size)
        error = headless.ctx.error
        assert error == "GL_NO_ERROR", f"OpenGL error while rendering: {error}"
        return image

    yield _render
    assert headless.ctx.error == "GL_NO_ERROR"


@pytest.fixture
def draw(headless):
    """draw(scene, size, samples, lighting) -> (H, W, 3) uint8 of a viewer.scene.Scene, GL errors checked."""
    assert headless.ctx.error == "GL_NO_ERROR"

    def _draw(scene, size=(256, 192), samples=4, lighting="per pixel"):
        image = headless.render_scene(scene, size, samples, lighting)
        error = headless.ctx.error
        assert error == "GL_NO_ERROR", f"OpenGL error while rendering: {error}"
        return image

    yield _draw
    assert headless.ctx.error == "GL_NO_ERROR"
