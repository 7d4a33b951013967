"""Typeset mathematics: where the formulas are, their pixels, the plain-text fallback, the missing locale."""

import json
import re
import subprocess
import sys

import numpy as np
import pytest

from subprocess_env import REPO_ROOT, viewer_env
from viewer import scene as sd
from viewer import typeset
from viewer.lesson_player import load_lesson
from viewer.render import text

LESSONS = sorted((REPO_ROOT / "lessons").glob("[0-9][0-9]_*.py"))


def test_split_math_finds_inline_and_display_formulas_and_keeps_escaped_dollars():
    assert typeset.split_math(r"a $x^2$ b $$\frac{1}{2}$$ c \$5 $") == [
        ("text", "a "),
        ("math", "x^2"),
        ("text", " b "),
        ("display", r"\frac{1}{2}"),
        ("text", " c $5 $"),
    ]
    assert typeset.split_math("no math, 5 $") == [("text", "no math, 5 $")]
    assert typeset.is_display(r"  $$R = I$$ ") and not typeset.is_display(r"$$R$$ and more")


@pytest.mark.parametrize(
    "latex, shown",
    [
        (r"R_x(\theta) = \begin{bmatrix} 1 & 0 \\ 0 & \cos\theta \end{bmatrix}", "R_x(theta) = [1, 0; 0, cos theta]"),
        (r"\hat{u} \times v", "u^ \u00d7 v"),
        (r"R^\mathsf{T} R = I", "R^T R = I"),
        (r"\frac{\theta}{2}", "(theta)/(2)"),
        (r"30^\circ", "30\u00b0"),
    ],
)
def test_plain_text_reads_as_a_person_would_write_the_formula(latex, shown):
    assert typeset.plain(latex) == shown
    typeset.plain(latex).encode("latin-1")  # the words' font draws it


def test_a_formula_is_typeset_with_its_ink_and_a_typo_falls_back_to_plain_text():
    assert typeset.available()
    theta = typeset.formula(r"\theta", 24)
    assert theta is not None and theta.mask.max() == 255 and 0 < theta.baseline < theta.mask.shape[0]
    matrix = typeset.formula(r"\begin{bmatrix} a & b \\ c & d \end{bmatrix}", 24, True)
    assert matrix.mask.shape[0] > 2.5 * theta.mask.shape[0], "a two-row matrix stands taller than a letter"
    assert typeset.formula(r"\notacommand x", 24) is None
    # ... and the text around a typo shows its plain text instead
    np.testing.assert_array_equal(text.text_mask(r"see $\notacommand x$", 20), text.text_mask(r"see notacommand x", 20))


def _formulas(source):
    return [(kind, latex) for kind, latex in typeset.split_math(source) if kind != "text"]


def _every_caption_formula():
    found = []
    for path in LESSONS:
        lesson = load_lesson(path)
        for step in lesson.steps:
            for kind, latex in _formulas(step.title) + _formulas(step.text):
                found.append(pytest.param(kind, latex, id=f"{path.stem}:{step.name}:{latex[:30]}"))
    return found


CAPTION_FORMULAS = _every_caption_formula()


@pytest.mark.skipif(not CAPTION_FORMULAS, reason="no lesson writes a formula yet")
@pytest.mark.parametrize("kind, latex", CAPTION_FORMULAS)
def test_every_formula_in_the_lessons_is_typeset_with_no_glyph_missing(kind, latex):
    """Each caption formula: MicroTeX takes it (no error mark), and its ink is comparable with the ink of
    its plain text at the same size (a missing glyph draws nothing: a formula with much less ink lost one)."""
    formula = typeset.formula(latex, 24, kind == "display")
    assert formula is not None, f"MicroTeX cannot typeset {latex!r}"
    ink = formula.mask.astype(float).sum() / 255
    glyphs = _glyph_proxy(latex)
    proxy_ink = text.text_mask(glyphs, 24).astype(float).sum() / 255
    assert ink > 0.3 * proxy_ink, f"{latex!r}: {ink:.0f} px of ink against {proxy_ink:.0f} for {glyphs!r}"


def _glyph_proxy(latex):
    """Letters standing for the glyphs ``latex`` should draw: each symbol command one letter (\\theta -> o),
    layout commands nothing, so a formula's ink can be weighed against the same number of letters."""
    s = re.sub(r"\\(begin|end)\{[a-z]*\}", " ", latex)
    s = re.sub(r"\\(frac|mathsf|mathrm|mathbf|operatorname|text|left|right|hat|bar|vec|sqrt|quad|qquad)\b", "", s)
    s = re.sub(r"\\[,;:! ]|&|\\\\", " ", s)
    s = re.sub(r"\\[A-Za-z]+", "o", s)
    return re.sub(r"[{}^_]", "", s)


def test_a_caption_sets_display_math_centred_on_a_line_of_its_own(draw):
    caption = sd.Caption(
        title=r"The turn $R_x(\theta)$",
        text=r"Its matrix: $$\begin{bmatrix} 1 & 0 \\ 0 & \cos\theta \end{bmatrix}$$ and so on.",
    )
    lines = text.wrap_lines(caption.text, 24, 600)
    assert lines[0] == "Its matrix:" and typeset.is_display(lines[1]) and lines[2] == "and so on."
    image = draw(sd.Scene([], background=(1.0, 1.0, 1.0), caption=caption), size=(640, 480))
    ink = image.min(axis=2) < 128
    band = np.nonzero(ink.any(axis=1))[0]
    rows = [r for r in range(band[0], band[-1] + 1)]
    # the display formula is the tallest block of ink; its columns centre on the frame's middle
    blocks, start = [], None
    for r in rows + [rows[-1] + 1]:
        if r <= rows[-1] and ink[r].any():
            start = r if start is None else start
        elif start is not None:
            blocks.append((start, r))
            start = None
    top, bottom = max(blocks, key=lambda b: b[1] - b[0])
    columns = np.nonzero(ink[top:bottom].any(axis=0))[0]
    assert abs((columns[0] + columns[-1]) / 2 - 320) < 3, columns


def _python(code, **env):
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO_ROOT, env=viewer_env(**env), timeout=120
    )
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.strip().splitlines()[-1]), result.stderr


_PROBE = """
import json, locale, os
try:
    locale.setlocale(locale.LC_ALL, "en_US.UTF-8"); installed = True
except locale.Error:
    installed = False
locale.setlocale(locale.LC_ALL, "C")
from viewer import typeset
from viewer.render import text
{patch}
ready = typeset.available()
mask = text.text_mask(r"so $\\cos\\theta$", 20)
plain = text.text_mask("so cos theta", 20)
print(json.dumps({{"installed": installed, "ready": ready, "locpath": os.environ.get("LOCPATH"),
                  "plain": bool(mask.shape == plain.shape and (mask == plain).all())}}))
"""


def test_without_the_en_us_locale_formulas_are_typeset_through_a_private_c_utf8():
    """MicroTeX's runtime asks for en_US.UTF-8 (for \\cos); where it is missing the viewer stands C.utf8 in,
    and only while MicroTeX runs: the process's environment is as it was after (its children inherit no LOCPATH)."""
    found, stderr = _python(
        _PROBE.format(patch="") + "\nprint(json.dumps({'private': typeset._state['locpath']}))", LOCPATH=""
    )
    first = found
    found, _ = _python(_PROBE.format(patch=""), LOCPATH="")
    if not found["installed"]:  # this machine lacks it (a bare Debian, and this project's own): the stand-in ran
        assert first["private"] and "rotation-viewer-locale" in first["private"], first
    assert found["ready"] and not found["plain"], found
    assert found["locpath"] == "", "LOCPATH is put back after MicroTeX ran"
    assert "warning" not in stderr


def test_where_no_locale_can_be_had_formulas_are_plain_text_with_one_warning():
    found, stderr = _python(_PROBE.format(patch="typeset._C_UTF8 = ('/nonexistent',)"), LOCPATH="")
    if found["installed"]:
        pytest.skip("en_US.UTF-8 is installed here: MicroTeX needs no stand-in")
    assert not found["ready"] and found["plain"], found
    warnings = [line for line in stderr.splitlines() if line.startswith("warning:")]
    assert len(warnings) == 1 and "plain text" in warnings[0] and "locale" in warnings[0], stderr


def test_plain_math_can_be_asked_for_and_a_lesson_still_renders(tmp_path):
    found, stderr = _python(_PROBE.format(patch=""), ROTATION_VIEWER_PLAIN_MATH="1", LOCPATH="")
    assert not found["ready"] and found["plain"], found
    assert stderr.count("warning: formulas are shown as plain text") == 1
    lesson = tmp_path / "m.py"
    lesson.write_text(
        'from viewer.lesson import Lesson\nlesson = Lesson("m")\n\n@lesson.step\ndef a(s):\n'
        '    r"""Title $\\theta$\n\n    Text $$\\begin{bmatrix} 1 \\\\ 2 \\end{bmatrix}$$ end."""\n\n'
        'if __name__ == "__main__":\n    lesson.main()\n',
        encoding="utf-8",
    )
    result = subprocess.run(
        [sys.executable, "-m", "viewer", "lesson", lesson, "--snapshot", tmp_path / "out", "--size", "160x120"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=viewer_env(ROTATION_VIEWER_PLAIN_MATH="1", LOCPATH=""),
        timeout=120,
    )
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "out" / "01-a.png").exists()


def test_the_panels_show_the_euler_product_typeset_as_the_captions_set_it(headless):
    """The Euler panel's R = R_z(30°) R_y(30°) R_x(0°): a texture of the very MicroTeX pixels, at the panel's
    text size, made while the panels are drawn."""
    from viewer.state import ViewerState
    from viewer.ui import formulas

    formulas._textures.clear()
    headless.render(ViewerState(), (1024, 640), panels=True)
    keys = [key for key in formulas._textures if key[1].startswith("R = R_{z}(30.0^\\circ)")]
    assert len(keys) == 1, list(formulas._textures)
    _, latex, size_px, _ = keys[0]
    _, w, h = formulas._textures[keys[0]]
    assert (h, w) == typeset.formula(latex, size_px).mask.shape


def test_display_math_wider_than_the_frame_is_set_smaller_to_fit(draw):
    matrix = r"\begin{bmatrix} \cos\theta & -\sin\theta & 0 \\ \sin\theta & \cos\theta & 0 \\ 0 & 0 & 1 \end{bmatrix}"
    caption = sd.Caption(text=f"Three: $$R_x = {matrix} \\quad R_y = {matrix} \\quad R_z = {matrix}$$")
    image = draw(sd.Scene([], background=(1.0, 1.0, 1.0), caption=caption), size=(320, 240))
    ink = np.nonzero((image.min(axis=2) < 128).any(axis=0))[0]
    assert ink[0] > 4 and ink[-1] < 315, (ink[0], ink[-1])  # whole, inside the band's margins


def test_a_label_composed_from_cached_glyphs_has_the_pixels_pillow_draws():
    """Labels whose numbers change every frame are composed from glyphs drawn once
    (viewer.render.text._composed_mask); Pillow's own drawing of the whole string is the oracle:
    the same array, on random strings of the characters labels use, at sizes from 6 to 63 px."""
    import random

    alphabet = [chr(c) for c in range(32, 127) if chr(c) != "$"] + list("°−θπψφ·×±²³éüÄ…")  # $: mathematics
    chosen = random.Random(27)
    samples = ["x", "y'", "42.2 deg", "pitch 30.0°", "q = (0.707, 0.000, 0.707, 0.000)", "AVAWAToffi", " "]
    samples += ["".join(chosen.choice(alphabet) for _ in range(chosen.randint(1, 30))) for _ in range(400)]
    for n, label in enumerate(samples):
        size = 6 + n % 58
        # the composition itself, and what a label gets (drawn whole where Pillow lays out with raqm)
        drawn = text._drawn_mask(label, size)
        for mask in (text._composed_mask(label, size), text.text_mask(label, size)):
            assert mask.shape == drawn.shape and np.array_equal(mask, drawn), (label, size)
    assert np.array_equal(text.text_mask("", 17), text._drawn_mask("", 17))  # nothing to compose: drawn
