"""Text as pixels: a label's coverage mask, rasterised with Pillow (no GL here).

The same font and size give the same pixels in the window and headless, so
labels look alike in both (the renderer draws the mask, one texel per pixel).
"""

from functools import lru_cache

import numpy as np


@lru_cache(maxsize=16)
def _font(size_px):
    from PIL import ImageFont

    return ImageFont.load_default(size=size_px)  # Pillow's own scalable font (FreeType)


def text_mask(text, size_px):
    """(H, W) uint8 coverage of ``text`` at ``size_px`` (a whole number) pixels high, top row first.

    One pixel of padding on every side keeps anti-aliased edges whole.
    """
    from PIL import Image, ImageDraw

    font = _font(size_px)
    left, top, right, bottom = font.getbbox(text or " ")
    ascent, descent = font.getmetrics()
    width, height = max(right - left, 1) + 2, ascent + descent + 2  # one line height for every text
    image = Image.new("L", (width, height), 0)
    ImageDraw.Draw(image).text((1 - left, 1), text, fill=255, font=font)
    return np.asarray(image, dtype=np.uint8)


@lru_cache(maxsize=4096)
def word_width(word, size_px):
    """The width in pixels of one word (or a space) drawn at ``size_px``."""
    return float(_font(size_px).getlength(word))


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
    for paragraph in text.split("\n"):
        words = paragraph.split()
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
