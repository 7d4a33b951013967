"""The GL side of a frame with panels, shared by the window (viewer.app) and headless pictures with
panels (viewer.headless.PanelFrames), so that both give the same picture, pixel for pixel.

:class:`WindowFrame` composes one frame: the scene right of the panel column
(drawn by a viewer.render.SceneCompositor, as the anti-aliasing policy says),
then the panels' imgui draw data on top, without MSAA (imgui smooths its own
shapes and text, so the window's framebuffer needs no multisampling).
:class:`NearestSampling` makes imgui's own renderers sample its textures NEAREST.
The panels themselves are viewer/ui/.
"""

import time

from imgui_bundle import imgui

from .render.compositor import SceneCompositor
from .ui.host import scene_viewport

PANEL_GAP_COLOR = (0.5, 0.5, 0.5, 1.0)  # the window behind the panels, where no panel is


def column_color():
    """The panel column's background: imgui's window colour over :data:`PANEL_GAP_COLOR`, as imgui's own
    blended quad would leave it (in 8-bit steps, as imgui packs its colours), fully opaque.

    The column's windows are drawn without imgui's background (viewer.ui.panels.COLUMN_BACKGROUND_BY_HOST)
    and :meth:`WindowFrame.draw` clears their rectangle in this colour instead.
    """
    if imgui.get_current_context() is None:  # no panels at all (tests of the scene's part)
        return PANEL_GAP_COLOR
    bg = imgui.get_style().color_(imgui.Col_.window_bg)
    alpha = round(bg.w * 255.0)
    return tuple(
        (round(c * 255.0) * alpha + round(gap * 255.0) * (255 - alpha)) / (255.0 * 255.0)
        for c, gap in zip((bg.x, bg.y, bg.z), PANEL_GAP_COLOR)
    ) + (1.0,)


class WindowFrame:
    """One window frame: the scene beside the panel column, then the panels (see the module).

    ``interactive=False`` (headless pictures): the full MSAA on every frame.
    ``clock``: seconds, for tests.
    """

    def __init__(self, ctx, renderer, interactive=True, clock=time.perf_counter):
        self.ctx = ctx
        self.scene = SceneCompositor(ctx, renderer, interactive, clock)

    @property
    def software(self):
        """True on a software renderer (llvmpipe ...): "auto" anti-aliasing is then "when still"."""
        return self.scene.software

    @property
    def last_path(self):
        """How the last frame's scene was drawn: "direct", "msaa", "plain" or "kept" (SceneCompositor)."""
        return self.scene.last_path

    def policy(self, display):
        """ "every frame" or "when still" for the state's ``display`` on this renderer."""
        return self.scene.policy(display.antialiasing)

    def settle_in(self, display):
        """Seconds until the still, anti-aliased frame is due (0: now), or None when none is waited for."""
        return self.scene.settle_in(display.msaa_samples, display.antialiasing)

    def draw(
        self, ui, scene, framebuffer, framebuffer_size, display_size, draw_data, imgui_renderer, picture_taken=False
    ):
        """Draw ``scene`` (the session's, ``ui.session.scene()``) and the panels into ``framebuffer``.

        Returns the scene viewport (x, y, w, h).  ``picture_taken``: this
        frame is saved (a screenshot): anti-aliased whatever the policy.
        """
        viewport = scene_viewport(ui, framebuffer_size, display_size)
        display = ui.state.display
        full = (0, 0, *framebuffer_size)
        self.scene.draw(
            scene, framebuffer, framebuffer_size, viewport, display.msaa_samples, display.antialiasing, picture_taken
        )
        framebuffer.use()
        self.ctx.viewport = full
        if viewport[0] > 0:  # the column left of the scene: its background, which imgui does not draw
            framebuffer.clear(*column_color(), viewport=(0, 0, viewport[0], full[3]))
        imgui_renderer.render(draw_data)
        return viewport

    def release(self):
        self.scene.release()


class NearestSampling:
    """Mixin for imgui-bundle's PyOpenGL renderers: imgui's textures are sampled NEAREST, not LINEAR.

    imgui places its glyphs on whole pixels, one texel per pixel, so both
    give the same picture once lines are not baked into the font texture
    (viewer.ui.host.create_imgui turns that off, as imgui's backends advise
    for point sampling); a software renderer then reads one texel a pixel
    instead of four, about a fifth of the panels' drawing time on llvmpipe.
    """

    def _update_texture(self, tex):
        super()._update_texture(tex)  # type: ignore[misc]  # a mixin: the renderer it is mixed into has it
        if tex.status == imgui.ImTextureStatus.ok and tex.tex_id:
            import OpenGL.GL as gl  # here, not at import: viewer.gl_platform chooses PyOpenGL's platform first

            last = gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)
            gl.glBindTexture(gl.GL_TEXTURE_2D, tex.tex_id)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
            gl.glBindTexture(gl.GL_TEXTURE_2D, last)
