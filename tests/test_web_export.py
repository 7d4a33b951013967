"""The HTML page of a lesson (``lesson --html DIR``, ``snapshot --html FILE``) in a real browser.

Headless Chromium (Debian's ``chromium``, SwiftShader's WebGL2; tests/browser_driver.py) opens the page of
a ten-step test lesson, exported once for the module: five still steps of the four cubes and five
animated ones (ZXZ built up over 6 s, with an arc, a label and a caption line that change every frame).
Each screenshot is compared semantically with the headless snapshot of the same step (the still picture
the page carries, the ``--snapshot`` one): every cube's colour where the viewer draws it, the caption's
text where the viewer sets it.  A drag must turn the view as the viewer's orbit camera does (the headless
picture at the azimuth the drag gives); the step keys move on; without WebGL2 the page shows the still
picture and says why.  One export and two browser launches for the whole module.
"""

import base64
import io
import json
import os
import re
import shutil
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from browser_driver import Browser, chromium_path
from pixel_checks import centroid, colour_mask
from subprocess_env import run_viewer

CUBES = ("red", "green", "blue", "gray")
STILL_ANGLES = [(0, 0, 0), (40, 0, 0), (0, 50, 0), (30, 30, 40), (90, 20, 0)]
AZIMUTH, ELEVATION = 35.0, 25.0
MAX_PAGE_MB = 5.0

LESSON = r'''"""Ten steps for the page's tests: five still, five animated."""

from viewer.lesson import ORANGE, Lesson, ease

lesson = Lesson("Web page test", intro="Five still steps, then five animated ones.")
CAMERA = dict(azimuth=@AZIMUTH@, elevation=@ELEVATION@, distance=5.5)


def still(n, angles):
    def step(s):
        s.euler("ZYX", *angles)
        s.camera(**CAMERA)

    step.__name__ = f"still_{n}"
    step.__doc__ = f"Still {n}: ZYX {angles}\n\nThe four cubes turned by yaw, pitch and roll {angles} degrees."
    return step


def moving(n):
    def step(s, t):
        a, b, c = 40 * ease(t, 0, 2), 60 * ease(t, 2, 2), 30 * ease(t, 4, 2)
        s.euler("ZXZ", a, b, c)
        s.camera(**CAMERA)
        s.arc((0, 0, 1), max(a, 1.0), start=(1, 0, 0), radius=1.2, color=ORANGE, width=5.0, label=f"${a:.0f}^\\circ$")
        s.say(f"t = {t:.2f} s: ZXZ $({a:.1f}^\\circ, {b:.1f}^\\circ, {c:.1f}^\\circ)$")

    step.__name__ = f"zxz_{n}"
    step.__doc__ = f"ZXZ built up ({n})\n\n$R = R_z(\\alpha)\\,R_x(\\beta)\\,R_z(\\gamma)$, one factor every two seconds."
    return step


for n, angles in enumerate(@STILL_ANGLES@, 1):
    lesson.step(still(n, angles))
for n in range(1, 6):
    lesson.step(seconds=6, snapshot=3)(moving(n))
'''
LESSON = LESSON.replace("@AZIMUTH@", str(AZIMUTH)).replace("@ELEVATION@", str(ELEVATION))
LESSON = LESSON.replace("@STILL_ANGLES@", repr(STILL_ANGLES))


def _debian_root():
    return sys.platform.startswith("linux") and shutil.which("dpkg-query") is not None and os.geteuid() == 0


@pytest.fixture(scope="module")
def chromium():
    if chromium_path() is None:
        if _debian_root():  # the test command installs it here: its absence is a failure, not a skip
            pytest.fail("chromium is not installed: python3 dev.py test installs it (apt-get install chromium)")
        pytest.skip("Debian's chromium is not installed (python3 dev.py test installs it on Debian as root)")
    return chromium_path()


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """(the lesson file, the page's path, its bytes, the export's seconds): the one export of the module."""
    folder = tmp_path_factory.mktemp("web")
    lesson = folder / "web_test_lesson.py"
    lesson.write_text(LESSON, encoding="utf-8")
    start = time.perf_counter()
    result = run_viewer("lesson", lesson, "--html", folder / "page", cwd=folder)
    seconds = time.perf_counter() - start
    assert result.returncode == 0, result.stderr
    page = folder / "page" / "index.html"
    assert result.stdout.startswith(f"wrote {Path('page') / 'index.html'}") or "index.html" in result.stdout
    print(f"\nexport of a 10-step lesson: {seconds:.1f} s, {page.stat().st_size / 1024**2:.2f} MB")
    return lesson, page, page.read_bytes(), seconds


@pytest.fixture(scope="module")
def stills(exported):
    """The still picture of every step that the page carries (the headless --snapshot picture), (H, W, 3)."""
    from PIL import Image

    text = exported[2].decode("utf-8")
    data = json.loads(re.search(r'<script id="stills" type="application/json">(.*?)</script>', text, re.S).group(1))
    return [
        np.asarray(Image.open(io.BytesIO(base64.b64decode(uri.split(",", 1)[1]))).convert("RGB"))
        for uri in data["stills"]
    ]


@pytest.fixture(scope="module")
def browser(chromium):
    browser = Browser(size=(1000, 720))
    yield browser
    browser.close()


def open_page(browser, page, hash_):
    """Show ``page`` with ``hash_`` until it has drawn: (canvas rect, lessonPage).  A page already open
    gets only the new hash (the page follows it, as a student's edited address): no second load."""
    url = page.as_uri()
    same = browser.evaluate(
        f"location.href.split('#')[0] === {json.dumps(url)} && window.lessonPage && lessonPage.webgl"
    )
    if same and "webgl=0" not in hash_:
        drawn = browser.evaluate("lessonPage.draws")
        if browser.evaluate("location.hash") == f"#{hash_}":
            browser.evaluate("lessonPage.replay()")  # the same address: the step from its start
        else:
            browser.evaluate(f"location.hash = {json.dumps('#' + hash_)}")
        status = redrawn(browser, drawn)
    else:
        browser.goto("about:blank")
        browser.goto(f"{url}#{hash_}")
        status = browser.wait_for("window.lessonPage && lessonPage.ready && JSON.stringify(lessonPage)")
    return canvas_rect(browser), json.loads(status)


def canvas_rect(browser, element="scene"):
    return browser.evaluate(
        f"(() => {{ const r = document.getElementById('{element}').getBoundingClientRect(); "
        "return [r.x, r.y, r.width, r.height]; })()"
    )


def redrawn(browser, before):
    return browser.wait_for(f"lessonPage.draws > {before} && JSON.stringify(lessonPage)")


def band_rows(image):
    """The first row of the caption band: the band is white (the scene's background is not), to the bottom."""
    white = (image.min(axis=2) > 248).mean(axis=1) > 0.5
    rows = np.nonzero(~white)[0]
    return rows.max() + 1 if len(rows) else 0


def assert_same_picture(shot, still, what):
    """``shot`` shows what ``still`` (the headless snapshot) shows: each cube's colour where the viewer
    draws it (its centroid within 2 px, 90 % of its pixels in common), the caption band's text where the
    viewer sets it, and at most 1 % of all pixels off by more than 24."""
    assert shot.shape == still.shape, what
    band = band_rows(still)
    for cube in CUBES:  # in the views, above the caption (whose title is blue)
        want, got = colour_mask(still[:band], cube), colour_mask(shot[:band], cube)
        if want.sum() < 30:
            continue  # hidden or off screen in the viewer's picture too: nothing to place
        assert got.sum() > 0, f"{what}: no {cube} cube on the page"
        distance = np.linalg.norm(centroid(got) - centroid(want))
        assert distance < 2.0, f"{what}: the {cube} cube's centre is {distance:.1f} px from the viewer's"
        common = (want & got).sum() / want.sum()
        assert common > 0.9, f"{what}: only {common:.0%} of the {cube} cube's pixels are where the viewer draws it"
    text_want = still[band:].max(axis=2) < 120
    text_got = shot[band:].max(axis=2) < 120
    assert text_want.sum() > 200, f"{what}: the snapshot has no caption text?"
    overlap = (text_want & text_got).sum() / text_want.sum()
    assert overlap > 0.9, f"{what}: {overlap:.0%} of the caption's text pixels are where the viewer sets them"
    off = (np.abs(shot.astype(int) - still.astype(int)).max(axis=2) > 24).mean()
    assert off < 0.01, f"{what}: {off:.2%} of the pixels differ from the viewer's picture"


# -- the page itself --------------------------------------------------------------------


def test_a_ten_step_page_is_one_small_file_with_nothing_to_fetch(exported, stills):
    _, page, data, _ = exported
    text = data.decode("utf-8")
    size_mb = len(data) / 1024**2
    assert size_mb <= MAX_PAGE_MB, f"the page is {size_mb:.2f} MB"
    assert len(stills) == 10
    assert os.listdir(page.parent) == ["index.html"]
    # offline: no address the browser would load (the only links are the page's own data)
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:|//)""", text), "the page loads something from the web"
    assert "fetch(" not in text and "XMLHttpRequest" not in text and "import(" not in text
    assert "#version 300 es" in text and "#version 330" not in text  # the shaders, converted


def test_steps_look_as_the_viewer_draws_them(browser, exported, stills):
    """Still steps and an animated one at its snapshot moment, against the headless snapshot."""
    for step, t in ((1, None), (4, None), (5, None), (7, "still")):
        hash_ = f"step={step}&fit=0" + (f"&t={t}" if t is not None else "")
        rect, status = open_page(browser, exported[1], hash_)
        assert status["webgl"] and status["step"] == step - 1, status
        assert_same_picture(browser.screenshot(rect), stills[step - 1], f"step {step}")


def test_first_step_shows_soon(browser, exported):
    """Measured (logged, not asserted on the wall clock): from navigation to the first step drawn."""
    browser.goto("about:blank")  # a fresh load
    _, status = open_page(browser, exported[1], "step=1")
    assert status["step"] == 0 and status["draws"] >= 1
    print(f"\nfirst step drawn {status['firstFrameMs']:.0f} ms after navigation (issue: within 2000)")


def test_the_step_keys_and_buttons_move_through_the_steps(browser, exported, stills):
    rect, status = open_page(browser, exported[1], "step=2&fit=0")
    for key, step in (("ArrowRight", 2), (" ", 3), ("PageDown", 4), ("PageUp", 3), ("ArrowLeft", 2)):
        browser.key(key)
        status = json.loads(redrawn(browser, status["draws"]))
        assert status["step"] == step, (key, status)
    assert_same_picture(browser.screenshot(rect), stills[2], "step 3 reached by keys")
    assert browser.evaluate("location.hash").startswith("#step=3")
    browser.evaluate("document.getElementById('next').click()")
    assert json.loads(redrawn(browser, status["draws"]))["step"] == 3


def test_a_drag_turns_the_view_as_the_orbit_camera(browser, exported, stills, headless):
    """A drag of 100 px to the right turns the camera by -40 degrees of azimuth (viewer.orbit); the
    page's picture then matches the viewer's at that azimuth, and so does one chosen by the hash."""
    from viewer.lesson_player import LessonPlayer
    from viewer.orbit import ORBIT_DEG_PER_PIXEL
    from viewer.session import Session

    lesson, page, _, _ = exported
    player = LessonPlayer(lesson)
    try:
        session = Session()
        session.lesson = player
        player.begin(session, 3, camera="step")
        size = (960, 600)

        def viewer_at(azimuth):
            session.state.camera.azimuth_deg = azimuth
            return headless.render_session(session, size)

        # the page's still picture is the headless snapshot of the step, drawn here on its own
        assert np.array_equal(viewer_at(AZIMUTH), stills[3])
        rect, status = open_page(browser, page, "step=4&fit=0")
        before = browser.screenshot(rect)
        x, y = rect[0] + 300, rect[1] + 200
        browser.drag((x, y), (x + 100, y))
        redrawn(browser, status["draws"])
        after = browser.screenshot(rect)
        moved = np.linalg.norm(centroid(colour_mask(after, "red")) - centroid(colour_mask(before, "red")))
        assert moved > 20, f"the drag moved the red cube by {moved:.0f} px only"
        assert_same_picture(after, viewer_at(AZIMUTH - ORBIT_DEG_PER_PIXEL * 100), "step 4 after a drag")

        rect, status = open_page(browser, page, "step=4&fit=0&azimuth=100")
        assert_same_picture(browser.screenshot(rect), viewer_at(100.0), "step 4 at #azimuth=100")

        browser.touch_drag([(x, y)], (-100, 0))  # a finger turns it back: -100 px is +40 degrees
        status = json.loads(redrawn(browser, status["draws"]))
        assert_same_picture(browser.screenshot(rect), viewer_at(100.0 + ORBIT_DEG_PER_PIXEL * 100), "a finger's drag")
        browser.touch_drag([(x, y), (x, y + 100)], (-120, 0))  # two fingers swiped to the left: the next step
        assert json.loads(redrawn(browser, status["draws"]))["step"] == 4
    finally:
        player.close()


def test_an_animated_step_plays(browser, exported):
    _, status = open_page(browser, exported[1], "step=6&fit=0")
    assert status["frames"] == 91, status  # 6 s at 15 frames a second, and t = 0
    later = json.loads(browser.wait_for("lessonPage.frame >= 8 && JSON.stringify(lessonPage)"))
    assert later["draws"] >= 3, later  # frame by frame, not one jump


def test_without_webgl2_the_page_shows_the_still_picture_and_says_why(browser, chromium, exported, stills):
    rect, status = open_page(browser, exported[1], "step=2&fit=0&webgl=0")
    assert not status["webgl"] and "WebGL2" in status["why"], status
    assert np.array_equal(browser.screenshot(canvas_rect(browser, "still")), stills[1])

    no_webgl = Browser(size=(1000, 720), flags=["--disable-webgl", "--disable-3d-apis"])
    try:
        rect, status = open_page(no_webgl, exported[1], "step=3&fit=0")
        assert not status["webgl"] and "no WebGL2" in status["why"], status
        assert no_webgl.evaluate("document.getElementById('status').textContent").startswith(status["why"])
        assert no_webgl.evaluate("document.getElementById('scene').hidden")
        assert np.array_equal(no_webgl.screenshot(canvas_rect(no_webgl, "still")), stills[2])
        drawn = no_webgl.evaluate("lessonPage.draws")
        no_webgl.key("ArrowRight")
        assert json.loads(redrawn(no_webgl, drawn))["step"] == 3
        assert np.array_equal(no_webgl.screenshot(canvas_rect(no_webgl, "still")), stills[3])
    finally:
        no_webgl.close()


def test_snapshot_html_is_the_state_live(browser, tmp_path):
    """``snapshot --html`` with ``--out``: the page shows what the PNG shows."""
    from PIL import Image

    result = run_viewer(
        "snapshot", "--out", "s.png", "--html", "s.html", "--euler", "ZYX", "30", "20", "0", cwd=tmp_path
    )
    assert result.returncode == 0, result.stderr
    rect, status = open_page(browser, tmp_path / "s.html", "fit=0")
    assert status["webgl"], status
    shot, png = browser.screenshot(rect), np.asarray(Image.open(tmp_path / "s.png").convert("RGB"))
    for cube in CUBES:
        distance = np.linalg.norm(centroid(colour_mask(shot, cube)) - centroid(colour_mask(png, cube)))
        assert distance < 2.0, f"the {cube} cube is {distance:.1f} px from the PNG's"


# -- bad input: one line, exit 2, nothing written ------------------------------------------


def test_bad_input_is_one_line_and_writes_nothing(exported, tmp_path, monkeypatch, capsys):
    """As the other exports: one line on stderr, exit code 2, nothing written (the command run in this
    process, as tests/test_cli_hostile.py runs it: a subprocess each would cost a second)."""
    from viewer.cli import main

    lesson = exported[0]
    failing = tmp_path / "failing.py"
    failing.write_text(
        "from viewer.lesson import Lesson\nlesson = Lesson('fails')\n\n\n@lesson.step\ndef one(s):\n    pass\n\n\n"
        "@lesson.step\ndef two(s):\n    raise ValueError('step two is broken')\n",
        encoding="utf-8",
    )
    (tmp_path / "a-file").write_text("x", encoding="utf-8")
    cases = [
        (["lesson", failing, "--html", "out", "--size", "160x120"], "step two is broken"),
        (["lesson", lesson, "--html", "a-file/out"], "a-file"),
        (["lesson", lesson, "--html", "missing/out"], "does not exist"),
        (["lesson", lesson, "--html", "out", "--record", "x.gif"], "not allowed with"),
        (["lesson", lesson, "--html", "out", "--step", "2"], "--record"),
        (["snapshot", "--html", "page.txt"], ".html"),
        (["snapshot", "--html", "page.html", "--panels"], "--panels"),
    ]
    if sys.platform.startswith("linux") and os.path.isdir("/proc"):  # no folder can be made there, root or not
        cases.append((["lesson", lesson, "--html", "/proc/no-page-here"], "/proc/no-page-here"))
    monkeypatch.chdir(tmp_path)
    for args, says in cases:
        before = sorted(os.listdir(tmp_path))
        capsys.readouterr()
        code = main([str(arg) for arg in args])
        stderr = capsys.readouterr().err
        assert code == 2, (args, stderr)
        lines = stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error:") and says in lines[0], (args, stderr)
        assert sorted(os.listdir(tmp_path)) == before, args  # no folder, no page, no temporary left
