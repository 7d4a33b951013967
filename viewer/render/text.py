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
    """A line of words, as Pillow draws it: one line height, the ink's width, one pixel of padding."""
    from PIL import ImageFont

    font = _font(size_px)
    if font.layout_engine == ImageFont.Layout.BASIC and text and all(" " <= c for c in text):
        return _composed_mask(text, size_px)  # the same pixels, from glyphs drawn once
    return _drawn_mask(text, size_px)


def _drawn_mask(text, size_px):
    from PIL import Image, ImageDraw

    font = _font(size_px)
    left, top, right, bottom = font.getbbox(text or " ")
    ascent, descent = font.getmetrics()
    width, height = max(right - left, 1) + 2, ascent + descent + 2  # one line height for every text
    image = Image.new("L", (width, height), 0)
    ImageDraw.Draw(image).text((1 - left, 1), text, fill=255, font=font)
    return np.asarray(image, dtype=np.uint8)


@lru_cache(maxsize=4096)
def _glyph(char, size_px):
    """(coverage (h, w) as int32, x offset, y offset) of one character, as Pillow places it on its own."""
    from PIL import Image, ImageDraw

    font = _font(size_px)
    mask, (dx, dy) = font.getmask2(char, "L")
    image = Image.new("L", mask.size, 0)
    ImageDraw.Draw(image).text((-dx, -dy), char, fill=255, font=font)
    return np.asarray(image, dtype=np.int32), dx, dy


@lru_cache(maxsize=65536)
def _advance_64(chars, size_px):
    """The advance of one character, or of a pair with its kerning, in 1/64 pixel (FreeType's units)."""
    return round(_font(size_px).getlength(chars) * 64)


def _composed_mask(text, size_px):
    """:func:`_drawn_mask`'s pixels, composed from cached glyphs: a label whose numbers change every frame
    is not laid out and rasterised again each time.  As Pillow's basic layout does it: each glyph at
    its pen position rounded to a whole pixel, the pen moved by the advances and the pairs' kerning
    (in 1/64 pixel), overlapping coverage composed as a + b - ab/255 (rounded).  Tests compare the
    two on thousands of strings."""
    ascent, descent = _font(size_px).getmetrics()
    placed, pen = [], 0
    for n, char in enumerate(text):
        glyph, dx, dy = _glyph(char, size_px)
        placed.append((glyph, ((pen + 32) >> 6) + dx, dy))
        pen += _advance_64(char, size_px)
        if n + 1 < len(text):
            pair = char + text[n + 1]
            pen += _advance_64(pair, size_px) - _advance_64(char, size_px) - _advance_64(text[n + 1], size_px)
    inked = [(g, x, y) for g, x, y in placed if g.size]
    left = min([x for _, x, _ in inked] + [0])  # Pillow's bounding box: the ink and the advance
    right = max([x + g.shape[1] for g, x, _ in inked] + [(pen + 32) >> 6])
    width, height = max(right - left, 1) + 2, ascent + descent + 2
    out = np.zeros((height, width), np.int32)
    for glyph, x, y in inked:
        x0, y0 = 1 - left + x, 1 + y
        xs, ys = max(x0, 0), max(y0, 0)
        xe, ye = min(x0 + glyph.shape[1], width), min(y0 + glyph.shape[0], height)
        if xe > xs and ye > ys:
            under, ink = out[ys:ye, xs:xe], glyph[ys - y0 : ye - y0, xs - x0 : xe - x0]
            out[ys:ye, xs:xe] = under + ink - (under * ink + 127) // 255
    return out.astype(np.uint8)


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
