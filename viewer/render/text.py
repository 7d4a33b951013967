"""Text as pixels: a label's coverage mask, rasterised with Pillow (no GL here).

The same font and size give the same pixels in the window and headless, so
labels look alike in both (the renderer draws the mask, one texel per pixel).
Mathematics between dollars is typeset (:mod:`viewer.typeset`) and set
on the text's baseline; a line that is one ``$$...$$`` formula is display math.
"""

import math
import re
from functools import lru_cache

import numpy as np

from .. import typeset


@lru_cache(maxsize=16)
def _font(size_px):
    from PIL import ImageFont

    return ImageFont.load_default(size=size_px)  # Pillow's own scalable font (FreeType)


def text_mask(text, size_px):
    """(H, W) uint8 coverage of ``text`` at ``size_px`` (a whole number) pixels high, top row first.

    One pixel of padding on every side keeps anti-aliased edges whole.  Text
    with ``$...$`` in it is set as runs of words and formulas (:func:`rich_mask`).
    """
    if "$" in text and typeset.has_math(text):
        return rich_mask(text, size_px)
    return _plain_mask(text, size_px)


def _plain_mask(text, size_px):
    from PIL import Image, ImageDraw

    font = _font(size_px)
    left, top, right, bottom = font.getbbox(text or " ")
    ascent, descent = font.getmetrics()
    width, height = max(right - left, 1) + 2, ascent + descent + 2  # one line height for every text
    image = Image.new("L", (width, height), 0)
    ImageDraw.Draw(image).text((1 - left, 1), text, fill=255, font=font)
    return np.asarray(image, dtype=np.uint8)


def _runs(text, size_px):
    """The runs of ``text`` to draw: each formula typeset (a Formula), or, where it cannot be, its plain text
    joined to the words around it (so a line of plain fallback is drawn exactly as that text would be)."""
    runs = []
    for kind, content in typeset.split_math(text):
        formula = typeset.formula(content, size_px, kind == "display") if kind != "text" else None
        if formula is not None:
            runs.append(formula)
            continue
        words = content if kind == "text" else typeset.plain(content)
        if runs and isinstance(runs[-1], str):
            runs[-1] += words
        else:
            runs.append(words)
    return [run for run in runs if not isinstance(run, str) or run]


def _run_piece(words, size_px):
    """(coverage, baseline row) of a run of words, drawn with Pillow at their advance width."""
    from PIL import Image, ImageDraw

    font = _font(size_px)
    ascent, descent = font.getmetrics()
    width = max(int(math.ceil(font.getlength(words))), 1) + 2  # the advance: spaces at the ends count
    image = Image.new("L", (width, ascent + descent + 2), 0)
    ImageDraw.Draw(image).text((1, 1), words, fill=255, font=font)
    return np.asarray(image, dtype=np.uint8), 1 + ascent


def rich_mask(text, size_px):
    """The coverage of a line of words and formulas: each run's picture on one baseline, left to right."""
    runs = _runs(text, size_px)
    if all(isinstance(run, str) for run in runs):  # nothing typeset: the words as any text is drawn
        return _plain_mask("".join(runs), size_px)
    pieces = [(run.mask, run.baseline) if not isinstance(run, str) else _run_piece(run, size_px) for run in runs]
    above = max(baseline for _, baseline in pieces)
    below = max(mask.shape[0] - baseline for mask, baseline in pieces)
    out = np.zeros((above + below, sum(mask.shape[1] for mask, _ in pieces)), dtype=np.uint8)
    x = 0
    for mask, baseline in pieces:
        top = above - baseline
        region = out[top : top + mask.shape[0], x : x + mask.shape[1]]
        np.maximum(region, mask, out=region)
        x += mask.shape[1]
    return out


@lru_cache(maxsize=4096)
def word_width(word, size_px):
    """The width in pixels of one word (or a space) drawn at ``size_px``; a word with a formula in it
    measures the formula typeset."""
    if "$" in word and typeset.has_math(word):
        return float(rich_mask(word, size_px).shape[1])
    return float(_font(size_px).getlength(word))


_SPACE_IN_MATH = (
    "\x00"  # stands for a space inside a formula while a paragraph is cut into words (not whitespace to split())
)


def _words(paragraph):
    """The paragraph's words, a formula (``$...$``) with its spaces one word (or part of one)."""
    protected = re.sub(r"(?<!\\)\$(.+?)(?<!\\)\$", lambda m: m.group(0).replace(" ", _SPACE_IN_MATH), paragraph)
    return [word.replace(_SPACE_IN_MATH, " ") for word in protected.split()]


@lru_cache(maxsize=512)
def wrap_lines(text, size_px, max_width):
    """``text`` broken into lines no wider than ``max_width`` pixels at ``size_px`` (a tuple of lines).

    A newline always breaks; a blank line stays as an empty line (between
    paragraphs); a single word wider than the line gets a line of its own.
    Widths add up word by word (measuring each word once), with two pixels
    to spare for the kerning between them.
    """
    space = word_width(" ", size_px)
    lines = []
    for paragraph in _display_on_own_lines(text).split("\n"):
        if typeset.is_display(paragraph):  # display math: a line of its own, never cut
            lines.append(paragraph.strip())
            continue
        words = _words(paragraph)
        if not words:
            lines.append("")
            continue
        line, width = words[0], word_width(words[0], size_px)
        for word in words[1:]:
            extra = space + word_width(word, size_px)
            if width + extra <= max_width - 2:
                line, width = line + " " + word, width + extra
            else:
                lines.append(line)
                line, width = word, word_width(word, size_px)
        lines.append(line)
    return tuple(lines)


def _display_on_own_lines(text):
    """Display formulas (``$$...$$``) moved onto lines of their own, their inner newlines joined."""
    return re.sub(
        r"\s*(?<!\\)\$\$(.+?)(?<!\\)\$\$\s*",
        lambda m: "\n$$" + " ".join(m.group(1).split()) + "$$\n",
        text,
        flags=re.DOTALL,
    )
