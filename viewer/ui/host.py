"""What the window and headless mode share around the panels.

Each host makes its own imgui renderer (GlfwRenderer in the window,
ProgrammablePipelineRenderer headless); both call :func:`create_imgui`,
:func:`draw_frame_ui` and :class:`WindowFrame`, so a headless snapshot with
panels is the window's picture, pixel for pixel.
"""

import time

from imgui_bundle import imgui, implot

from ..antialiasing import effective_policy, is_software_renderer
from ..render import OffscreenTarget
from .panels import draw_panels
from .style import apply_style, route_chart_wheel

BASE_FONT_SIZE = 17.0
PANEL_GAP_COLOR = (0.5, 0.5, 0.5, 1.0)  # the window behind the panels, where no panel is
SETTLE_SECONDS = 0.15  # "when still": how long the picture must rest before its anti-aliased frame


def create_imgui(display):
    """A fresh imgui context (and implot's, for the panels' plots), a scalable font, our style; no imgui.ini."""
    imgui.create_context()
    implot.create_context()
    io = imgui.get_io()
    io.set_ini_filename(None)
    io.fonts.flags |= imgui.ImFontAtlasFlags_.no_baked_lines  # lines drawn as shapes: see NearestSampling
    io.fonts.add_font_default_vector()
    imgui.get_style().font_size_base = BASE_FONT_SIZE
    apply_style(display.ui_scale, display.background)
    route_chart_wheel()  # the wheel over a chart scrolls the column; Ctrl + wheel zooms the chart


class NearestSampling:
    """Mixin for imgui-bundle's PyOpenGL renderers: imgui's textures are sampled NEAREST, not LINEAR.

    imgui places its glyphs on whole pixels, one texel per pixel, so both
    give the same picture once lines are not baked into the font texture
    (``create_imgui`` turns that off, as imgui's backends advise for point
    sampling); a software renderer then reads one texel a pixel instead of
    four, about a fifth of the panels' drawing time on llvmpipe.
    """

    def _update_texture(self, tex):
        super()._update_texture(tex)
        if tex.status == imgui.ImTextureStatus.ok and tex.tex_id:
            import OpenGL.GL as gl  # here, not at import: viewer.gl_platform chooses PyOpenGL's platform first

            last = gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)
            gl.glBindTexture(gl.GL_TEXTURE_2D, tex.tex_id)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
            gl.glBindTexture(gl.GL_TEXTURE_2D, last)


def destroy_imgui():
    """The end of :func:`create_imgui`'s contexts."""
    implot.destroy_context()
    imgui.destroy_context()


def draw_frame_ui(ui, display_size, dt):
    """One imgui frame of panels for a window of ``display_size`` (logical pixels).

    The theme and text size follow the state: when a panel, a key or a
    loaded file changed them, they are applied here, before the frame.
    """
    display = ui.state.display
    if ui.applied_style != (ui.text_scale, display.background):
        apply_style(ui.text_scale, display.background)
        ui.applied_style = (ui.text_scale, display.background)
    io = imgui.get_io()
    io.display_size = imgui.ImVec2(*display_size)
    io.delta_time = max(dt, 1e-4)
    ui.display_width = float(display_size[0])
    imgui.new_frame()
    draw_panels(ui, display_size[1])
    imgui.render()
    return imgui.get_draw_data()


def scene_viewport(ui, framebuffer_size, display_size, panels=True):
    """(x, y, w, h) in framebuffer pixels: the area right of the panel column.

    The panel width is in logical pixels; on a high-DPI screen the framebuffer
    has more pixels than the window, so it is scaled by their ratio.
    """
    fb_w, fb_h = framebuffer_size
    if not panels:
        return 0, 0, fb_w, fb_h
    ratio = fb_w / max(display_size[0], 1)
    left = min(int(round(ui.panel_width(display_size[0]) * ratio)), fb_w - 1)
    return left, 0, fb_w - left, fb_h


class WindowFrame:
    """Composes one window frame: the scene right of the panel column, then the panels.

    How the scene gets there follows the anti-aliasing policy
    (viewer.antialiasing):

    * drawn into an offscreen target of the window's size (with MSAA if it
      has samples), resolved there and copied into the window (a blit).  The
      target is kept: while the picture does not change, it is copied again
      and not drawn again ("kept");
    * drawn straight into the window without MSAA ("direct"), when the
      picture moves under the "when still" policy, or has no samples at all.
      Under "when still", once the picture has not changed for
      :data:`SETTLE_SECONDS`, it is drawn once into the target with MSAA
      and kept from then on.  (Waiting a moment, not one frame, keeps a
      slow drag, whose frames do not all move, from paying for MSAA between
      its steps; :meth:`settle_in` tells the window when to draw that frame.)

    The picture has not changed when the session hands out the same scene
    description (``Session.scene`` keeps it while the state is the same) for
    the same viewport and samples.  The panels are drawn on top without MSAA
    (imgui smooths its own shapes and text), so the window's framebuffer
    needs no multisampling.  ``interactive=False`` (headless pictures): the
    full MSAA on every frame.  ``clock``: seconds, for tests.
    """

    def __init__(self, ctx, renderer, interactive=True, clock=time.perf_counter):
        self.ctx = ctx
        self.renderer = renderer  # a viewer.render.SceneRenderer
        self.software = is_software_renderer(ctx.info.get("GL_RENDERER", ""))
        self.interactive = interactive
        self.clock = clock
        self._target = None
        self._shown = None       # (scene, viewport, samples) the target holds, resolved
        self._last = None        # (scene, viewport, samples) of the last frame, however it was drawn
        self._changed_at = None  # clock time of the last frame whose picture changed
        #: how the last frame's scene was drawn: "direct", "msaa" or "plain" (into the target, with or
        #: without samples) or "kept" (the target copied again); tests and benchmarks read it
        self.last_path = None

    def policy(self, display):
        """"every frame" or "when still" for the state's ``display`` on this renderer."""
        if not self.interactive:
            return "every frame"
        return effective_policy(display.antialiasing, self.software)

    def settle_in(self, display):
        """Seconds until the still, anti-aliased frame is due (0: now), or None when none is waited for."""
        if self.last_path != "direct" or not display.msaa_samples or self.policy(display) != "when still":
            return None
        return max(0.0, SETTLE_SECONDS - (self.clock() - self._changed_at))

    def draw(self, ui, scene, framebuffer, framebuffer_size, display_size, draw_data, imgui_renderer,
             picture_taken=False):
        """Draw ``scene`` (the session's, ``ui.session.scene()``) and the panels into ``framebuffer``.

        Returns the scene viewport (x, y, w, h).  ``picture_taken``: this
        frame is saved (a screenshot): anti-aliased whatever the policy.
        """
        viewport = scene_viewport(ui, framebuffer_size, display_size)
        display = ui.state.display
        picture = (scene, viewport, display.msaa_samples)
        now = self.clock()
        moved = self._last is None or not self._same(self._last, picture)
        if moved:
            self._changed_at = now
        self._last = picture
        if not display.msaa_samples:
            still = not moved  # drawn once more into the target, then kept
        elif picture_taken:
            still = True
        elif self.policy(display) == "when still":
            still = now - self._changed_at >= SETTLE_SECONDS
        else:
            still = True
        full = (0, 0, *framebuffer_size)
        framebuffer.use()
        self.ctx.viewport = full
        if viewport[0] > 0:  # the strip left of the scene, under the panels
            framebuffer.clear(*PANEL_GAP_COLOR, viewport=(0, 0, viewport[0], full[3]))
        if still:
            self._draw_through_target(picture, framebuffer, framebuffer_size)
        else:
            self.renderer.render(picture[0], framebuffer, viewport)  # it clears its viewport itself
            self.last_path = "direct"
        framebuffer.use()
        self.ctx.viewport = full
        imgui_renderer.render(draw_data)
        return viewport

    @staticmethod
    def _same(a, b):
        return a[0] is b[0] and a[1:] == b[1:]

    def _draw_through_target(self, picture, framebuffer, framebuffer_size):
        scene, viewport, samples = picture
        target = self._scene_target(framebuffer_size, samples)  # the window's size: no offsets to copy with
        if self._shown is None or not self._same(self._shown, picture):
            self.renderer.render(scene, target.framebuffer, viewport)
            target.resolve(viewport)
            self._shown = picture
            self.last_path = "msaa" if target.samples else "plain"
        else:
            self.last_path = "kept"
        target.copy_to(framebuffer, viewport)

    def _scene_target(self, size, samples):
        target = self._target
        if target is None or target.size != tuple(size) or target.samples != min(samples, self.ctx.max_samples):
            if target is not None:
                target.release()
            self._shown = None
            target = self._target = OffscreenTarget(self.ctx, size, samples)
        return target

    def release(self):
        if self._target is not None:
            self._target.release()
            self._target = None
        self._shown = self._last = None
