"""Typeset formulas in the panels: a formula's pixels (:mod:`viewer.typeset`) shown as an imgui image.

The same MicroTeX pixels as the captions, coloured with the panel's text
colour, in a texture made once per formula, text size and colour in the GL
context that draws the panels (the window's, or headless the EGL one), and
kept while that context lives (at most ``CACHE_SIZE``; the least used goes).
Where a formula cannot be typeset it is shown as :func:`viewer.typeset.plain` text.
"""

from collections import OrderedDict

import numpy as np
from imgui_bundle import imgui

from .. import typeset

CACHE_SIZE = 128
uploads = 0  # textures made so far: a kept picture of the panels (viewer.window_frame) is stale once it grows
_textures: OrderedDict = OrderedDict()  # (GL context, latex, size px, colour) -> (texture id, width, height)


def _gl():
    import OpenGL.GL as gl  # here, not at import: viewer.gl_platform chooses PyOpenGL's platform first

    return gl


def _current_context():
    from OpenGL import platform

    return platform.GetCurrentContext()


def _texture(latex, size_px, colour):
    """(id, w, h) of the formula's texture in the current GL context; None where it cannot be typeset."""
    key = (_current_context(), latex, size_px, colour)
    if key in _textures:
        _textures.move_to_end(key)
        return _textures[key]
    found = typeset.formula(latex, size_px)
    if found is None:
        return None
    h, w = found.mask.shape
    rgba = np.empty((h, w, 4), dtype=np.uint8)
    rgba[..., :3] = np.round(np.asarray(colour[:3]) * 255).astype(np.uint8)
    rgba[..., 3] = np.round(found.mask * colour[3]).astype(np.uint8)
    gl = _gl()
    last = gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)
    texture = int(gl.glGenTextures(1))
    gl.glBindTexture(gl.GL_TEXTURE_2D, texture)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)  # one texel a pixel
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, w, h, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, rgba.tobytes())
    gl.glBindTexture(gl.GL_TEXTURE_2D, last)
    _textures[key] = (texture, w, h)
    global uploads
    uploads += 1
    if len(_textures) > CACHE_SIZE:
        (context, *_), (old, _, _) = _textures.popitem(last=False)
        if context == key[0]:
            gl.glDeleteTextures([old])
    return _textures[key]


def formula(latex):
    """Show ``latex`` typeset at the panel's text size, in its text colour (plain text where it cannot be)."""
    size_px = max(int(round(imgui.get_font_size())), 6)
    c = imgui.get_style_color_vec4(imgui.Col_.text)
    entry = _texture(latex, size_px, (round(c.x, 3), round(c.y, 3), round(c.z, 3), round(c.w, 3)))
    if entry is None:
        imgui.text(typeset.plain(latex))
        return
    texture, w, h = entry
    imgui.image(imgui.ImTextureRef(texture), imgui.ImVec2(float(w), float(h)))


def matrix_latex(M, digits=3):
    """A matrix's entries as a LaTeX bmatrix, ``digits`` after the point (no -0)."""
    from ..messages import fixed

    rows = [" & ".join(fixed(float(v), digits) for v in row) for row in M]
    return r"\begin{bmatrix} " + r" \\ ".join(rows) + r" \end{bmatrix}"
