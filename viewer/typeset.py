"""Typeset mathematics: LaTeX to a coverage mask with MicroTeX, cached; readable plain text where it cannot run.

Captions and labels write mathematics between dollars (see :func:`split_math`):
``$R = R_z(\\psi)\\,R_y(\\theta)$`` inline, a paragraph of its own ``$$ ... $$`` for
display math (a matrix, a product).  :func:`formula` turns one formula into
pixels with imgui-bundle's MicroTeX and its Latin Modern Math font; no GL
context is needed, so the window and headless pictures get the same pixels.

MicroTeX's C++ runtime asks for the ``en_US.UTF-8`` locale when it sets an
operator name such as ``\\cos``.  Where that locale is not installed (a bare
Debian), :func:`available` finds a private folder in which ``en_US.UTF-8`` is
the C library's own ``C.utf8`` (always installed with glibc) and tries again
with ``LOCPATH`` pointed there; it stays so only while MicroTeX runs.  Where typesetting still cannot run, every formula
falls back to :func:`plain` text (``\\theta`` -> theta), with one warning.
"""

import os
import re
import sys
import tempfile
from contextlib import contextmanager
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

#: Where the C library keeps its built-in UTF-8 locale, by system layout.
_C_UTF8 = ("/usr/lib/locale/C.utf8", "/usr/lib/locale/C.UTF-8", "/usr/lib64/locale/C.utf8")
_PROBE = r"\cos\theta"  # an operator name: the construct that needs the locale
_state = {"ready": None, "why": "", "locpath": None}  # ready None: not tried yet; True / False after the first try


@dataclass(frozen=True)
class Formula:
    """A typeset formula: ``mask`` (H, W) uint8 coverage, top row first; ``baseline`` pixels from its top."""

    mask: np.ndarray
    baseline: int

    @property
    def width(self):
        return int(self.mask.shape[1])


# -- the text: where the mathematics is ----------------------------------------------------------

_MATH = re.compile(r"(?<!\\)\$\$(.+?)(?<!\\)\$\$|(?<!\\)\$(.+?)(?<!\\)\$", re.DOTALL)


def split_math(text):
    """``text`` as runs ``(kind, content)``: kind "text", "math" (``$...$``) or "display" (``$$...$$``).

    ``\\$`` is a dollar sign in the text.  An unmatched ``$`` stays text.
    """
    runs, at = [], 0
    for match in _MATH.finditer(text):
        if match.start() > at:
            runs.append(("text", _dollars(text[at : match.start()])))
        display, inline = match.group(1), match.group(2)
        runs.append(("display", display.strip()) if display is not None else ("math", inline.strip()))
        at = match.end()
    if at < len(text):
        runs.append(("text", _dollars(text[at:])))
    return runs


def _dollars(text):
    return text.replace(r"\$", "$")


def has_math(text):
    return any(kind != "text" for kind, _ in split_math(text))


def is_display(line):
    """True for a line that is one display formula (``$$...$$`` and nothing else)."""
    runs = split_math(line.strip())
    return len(runs) == 1 and runs[0][0] == "display"


# -- plain text: the fallback, and what tests compare the ink with -------------------------------

_SYMBOLS = {
    "alpha": "alpha",
    "beta": "beta",
    "gamma": "gamma",
    "delta": "delta",
    "epsilon": "eps",
    "theta": "theta",
    "phi": "phi",
    "psi": "psi",
    "omega": "omega",
    "pi": "pi",
    "sigma": "sigma",
    "lambda": "lambda",
    "mu": "mu",
    "Omega": "Omega",
    "Theta": "Theta",
    "Phi": "Phi",
    "Psi": "Psi",
    "Delta": "Delta",
    "times": "\u00d7",
    "cdot": "\u00b7",
    "circ": "\u00b0",
    "oplus": "(+)",
    "approx": "~",
    "neq": "!=",
    "ne": "!=",
    "leq": "<=",
    "le": "<=",
    "geq": ">=",
    "ge": ">=",
    "pm": "\u00b1",
    "to": "->",
    "rightarrow": "->",
    "mapsto": "->",
    "in": "in",
    "infty": "inf",
    "sqrt": "sqrt",
    "cos": "cos",
    "sin": "sin",
    "tan": "tan",
    "arccos": "arccos",
    "arctan": "arctan",
    "atan2": "atan2",
    "log": "log",
    "exp": "exp",
    "det": "det",
    "tr": "tr",
    "operatorname": "",
    "mathrm": "",
    "mathbf": "",
    "mathsf": "",
    "text": "",
    "boldsymbol": "",
    "left": "",
    "right": "",
    "quad": "  ",
    "qquad": "    ",
    "lVert": "|",
    "rVert": "|",
    "Vert": "|",
    "lvert": "|",
    "rvert": "|",
    "langle": "<",
    "rangle": ">",
    "ldots": "...",
    "cdots": "...",
    "dots": "...",
    "top": "T",
    "intercal": "T",
    "prime": "'",
    "partial": "d",
    "sum": "sum",
    "prod": "prod",
}


def plain(latex):
    """A readable Latin-1 rendering of ``latex``: what a formula shows where it cannot be typeset.

    Greek letters and operators by name (theta, pi; \u00d7 for times, \u00b7, \u00b1, \u00b0), ``\\hat{u}``
    as u^, ``\\frac{a}{b}`` as (a)/(b), a matrix as [a, b; c, d], braces and
    spacing commands dropped.
    """
    s = latex
    s = re.sub(
        r"\\begin\{[bpv]?matrix\}(.*?)\\end\{[bpv]?matrix\}",
        lambda m: (
            "[" + "; ".join(", ".join(c.strip() for c in row.split("&")) for row in m.group(1).split(r"\\")) + "]"
        ),
        s,
        flags=re.DOTALL,
    )
    s = re.sub(r"\\frac\s*\{([^{}]*)\}\s*\{([^{}]*)\}", r"(\1)/(\2)", s)
    s = re.sub(r"\\hat\s*\{([^{}]*)\}", r"\1^", s)
    s = re.sub(r"\\hat\s*(\\?[A-Za-z])", r"\1^", s)
    s = re.sub(r"\\(?:vec|mathbf|bar|tilde)\s*\{([^{}]*)\}", r"\1", s)
    s = re.sub(r"\\([,;:!> ])", " ", s)
    s = re.sub(r"\^\\circ", "\u00b0", s)
    s = re.sub(
        r"\\([A-Za-z]+)\s*(?=([A-Za-z0-9\\]?))",  # a word after a name keeps a space: cos theta
        lambda m: (
            _SYMBOLS.get(m.group(1), m.group(1)) + (" " if m.group(2) and _SYMBOLS.get(m.group(1), m.group(1)) else "")
        ),
        s,
    )
    s = s.replace("{", "").replace("}", "").replace("\\", "")
    return re.sub(r"[ \t]+", " ", s).strip()


def plain_text(text):
    """Captions and labels with every formula as :func:`plain` text (what the fallback draws)."""
    return "".join(content if kind == "text" else plain(content) for kind, content in split_math(text))


# -- MicroTeX ----------------------------------------------------------------------------------------


def _warn(why):
    print(f"warning: formulas are shown as plain text: {why}", file=sys.stderr)


def _private_locale_folder():
    """A folder in which en_US.UTF-8 is the C library's C.utf8 (None where there is no C.utf8)."""
    source = next((path for path in _C_UTF8 if os.path.isdir(path)), None)
    if source is None:
        return None
    folder = os.path.join(
        tempfile.gettempdir(), f"rotation-viewer-locale-{os.getuid() if hasattr(os, 'getuid') else 0}"
    )
    os.makedirs(folder, exist_ok=True)
    link = os.path.join(folder, "en_US.UTF-8")
    if not os.path.exists(link):
        try:
            os.symlink(source, link)
        except FileExistsError:
            pass  # another process made it first
    return folder


@contextmanager
def _microtex_locale():
    """LOCPATH pointed at the private locale folder while MicroTeX runs (if one is needed), and put back
    after: programs this process starts, and its own locale calls, see the environment as it was."""
    folder = _state["locpath"]
    if folder is None:
        yield
        return
    before = os.environ.get("LOCPATH")
    os.environ["LOCPATH"] = folder
    try:
        yield
    finally:
        if before is None:
            os.environ.pop("LOCPATH", None)
        else:
            os.environ["LOCPATH"] = before


def _microtex():
    import imgui_bundle
    from imgui_bundle import imgui_microtex

    if not imgui_microtex.is_initialized():
        fonts = os.path.join(os.path.dirname(imgui_bundle.__file__), "assets", "fonts", "latex")
        imgui_microtex.init(os.path.join(fonts, "latinmodern-math.clm1"), os.path.join(fonts, "latinmodern-math.otf"))
    return imgui_microtex


def available():
    """True when formulas can be typeset here (tried once; the locale made available if it can be)."""
    if _state["ready"] is None:
        _state["ready"], _state["why"] = _try_microtex()
        if not _state["ready"]:
            _warn(_state["why"])
    return _state["ready"]


def _try_microtex():
    if os.environ.get("ROTATION_VIEWER_PLAIN_MATH"):
        return False, "ROTATION_VIEWER_PLAIN_MATH is set"
    try:
        microtex = _microtex()
    except Exception as exc:  # no MicroTeX in this imgui-bundle, or its fonts are missing
        return False, f"MicroTeX could not start ({type(exc).__name__}: {exc})"
    try:
        microtex.render(_PROBE, 16.0)
        return True, ""
    except RuntimeError as exc:
        if "locale" not in str(exc):
            return False, f"MicroTeX failed ({exc})"
    folder = _private_locale_folder()
    if folder is None:
        return False, "the en_US.UTF-8 locale MicroTeX needs is not installed (and there is no C.utf8 to stand in)"
    _state["locpath"] = folder
    try:
        with _microtex_locale():
            microtex.render(_PROBE, 16.0)
        return True, ""
    except RuntimeError as exc:
        _state["locpath"] = None
        return False, f"the en_US.UTF-8 locale MicroTeX needs is not installed ({exc})"


@lru_cache(maxsize=128)
def formula(latex, size_px, display=False):
    """The :class:`Formula` of ``latex`` at ``size_px`` (its em), or None where it cannot be typeset.

    A formula MicroTeX refuses or marks as an error (a typo: ``\foo``, drawn in colour) is None too:
    the caller shows it as :func:`plain` text.
    """
    if not available():
        return None
    microtex = _microtex()
    style = microtex.TexStyle.display if display else microtex.TexStyle.text
    try:
        with _microtex_locale():
            rendered = microtex.render(latex, float(size_px), None, style)
    except RuntimeError:
        return None
    if rendered.width <= 0 or rendered.height <= 0:
        return None
    rgba = rendered.pixels_as_array()
    if rgba[..., :3].max() > 0:  # asked for black: MicroTeX draws what it cannot parse (\foo) in colour
        return None
    mask = np.ascontiguousarray(rgba[..., 3], dtype=np.uint8)  # drawn black: its coverage is the alpha
    mask.flags.writeable = False
    return Formula(mask, int(round(rendered.baseline_y)))
