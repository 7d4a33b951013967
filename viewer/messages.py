"""How values and errors are shown to the user: one line, of bounded length.

An error message quotes what was wrong, but a hostile or careless input may
be megabytes long or hold newlines; ``shown`` quotes at most ``VALUE_CHARS``
characters of it, and ``one_line`` makes any message a single line of at
most ``LINE_CHARS`` characters; ``message_line`` cuts what a lesson's code
raised to ``MESSAGE_CHARS`` (``--traceback`` prints it whole).
"""

import re

VALUE_CHARS = 60  # a quoted value is cut to this many characters, "..." included
LINE_CHARS = 1500  # an error line is never longer than this (a useful one may name two paths and a hint)
WORD_CHARS = 160  # the last resort for a value nobody quoted with shown(): paths stay whole
MESSAGE_CHARS = 300  # a lesson's or an exercise's own error message on the error line (--traceback: all of it)


def shorten(text, limit=VALUE_CHARS):
    """``text`` itself, or its first ``limit - 3`` characters and "..."."""
    return text if len(text) <= limit else text[: limit - 3] + "..."


def shown(value, limit=VALUE_CHARS):
    """``repr(value)``, cut to ``limit`` characters (newlines are escaped by repr)."""
    if isinstance(value, str) and len(value) > 4 * limit:
        value = value[: 4 * limit]  # repr of a 10 MB string would take a while; its tail is cut anyway
    if isinstance(value, (list, tuple)) and len(value) > limit:
        value = type(value)(value[:limit])
    return shorten(repr(value), limit)


_LONG_WORD = re.compile(r"\S{%d,}" % (WORD_CHARS + 1))


def one_line(message):
    """``message`` as one line: control characters become spaces, long words and the line are cut."""
    text = "".join(" " if ch < " " or ch == "\x7f" else ch for ch in str(message)[: 4 * LINE_CHARS])
    text = _LONG_WORD.sub(lambda m: shorten(m.group(), WORD_CHARS), text)
    return shorten(" ".join(text.split()), LINE_CHARS)


def message_line(message, limit=MESSAGE_CHARS):
    """``message`` (what a lesson's code raised) as one line of at most ``limit`` characters; a cut one
    ends in "… (--traceback shows all)"."""
    text = one_line(message)
    if len(text) <= limit and len(str(message)) <= 4 * LINE_CHARS:
        return text
    more = "\u2026 (--traceback shows all)"
    return text[: limit - len(more)].rstrip() + more


def no_minus_zero(value, decimals):
    """``value``, or 0.0 where it would print as -0.0 with ``decimals`` places (-0.04 at 1 place)."""
    value = float(value)
    return 0.0 if round(value, decimals) == 0.0 else value


def fixed(value, decimals, width=0):
    """``value`` with ``decimals`` places (right-aligned in ``width``), never "-0.0": -0.04 is "0.0"."""
    return f"{no_minus_zero(value, decimals):{width}.{decimals}f}"
