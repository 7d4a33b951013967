"""The GL side of a frame with panels, shared by the window (viewer.app) and headless pictures with
panels (viewer.headless.PanelFrames), so that both give the same picture, pixel for pixel.

:class:`WindowFrame` composes one frame: the scene right of the panel column
(drawn by a viewer.render.SceneCompositor, as the anti-aliasing policy says),
then the panels' imgui draw data on top, without MSAA (imgui smooths its own
shapes and text, so the window's framebuffer needs no multisampling): the
column's background as one clear (:func:`column_color`), and the panels drawn,
or copied from their last picture while they do not change (:class:`PanelLayer`).
:class:`NearestSampling` makes imgui's own renderers sample its textures NEAREST.
The panels themselves are viewer/ui/.
"""

import ctypes
import time
from typing import Any

import moderngl
import numpy as np
from imgui_bundle import imgui

from .render.compositor import SceneCompositor
from .render.target import OffscreenTarget
from .ui import formulas
from .ui.host import scene_viewport

PANEL_GAP_COLOR = (0.5, 0.5, 0.5, 1.0)  # the window behind the panels, where no panel is


def column_color():
    """The panel column's background: imgui's window colour over :data:`PANEL_GAP_COLOR`, as imgui's own
    blended quad would leave it (in 8-bit steps, as imgui packs its colours), fully opaque.

    The column's windows are drawn without imgui's background (viewer.ui.panels.HOST_PAINTS_COLUMN)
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
        self.panels = PanelLayer(ctx)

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
        if viewport[0] > 0:  # the column left of the scene (its background, which imgui does not draw)
            self.panels.draw(draw_data, imgui_renderer, framebuffer, framebuffer_size, (0, 0, viewport[0], full[3]))
        else:
            imgui_renderer.render(draw_data)
            self.panels.last_path = "drawn"
        return viewport

    def release(self):
        self.scene.release()
        self.panels.release()


class ModernglDrawing:
    """Mixin for imgui-bundle's PyOpenGL renderers: imgui's draw data drawn through moderngl.

    The same shader, blending, scissor rectangles and draws as the PyOpenGL renderer's ``render``
    (so the same pixels), without its two dozen PyOpenGL calls a frame to save and restore the GL
    state and a few a draw command, each of which costs tens of microseconds in PyOpenGL's wrappers.
    imgui's textures are still made and updated by the PyOpenGL renderer (only when they change).
    The host sets ``moderngl_context``, the moderngl context of the GL context it draws in.
    """

    moderngl_context: Any = None  # a moderngl.Context, set by the host
    _moderngl_made: Any = None  # (context, program, vertex array, vertex buffer, index buffer, texture handles)

    def render(self, draw_data):
        ctx = self.moderngl_context
        io = self.io  # type: ignore[attr-defined]  # a mixin: the renderer it is mixed into has it
        scale = io.display_framebuffer_scale
        fb_width, fb_height = int(io.display_size.x * scale.x), int(io.display_size.y * scale.y)
        self._update_textures()  # type: ignore[attr-defined]  # imgui 1.92's textures: PyOpenGL, when they change
        if fb_width == 0 or fb_height == 0:
            return
        draw_data.scale_clip_rects(scale)
        program, vao, vertices, indices = self._moderngl_objects(ctx)
        width, height = io.display_size.x, io.display_size.y
        projection = (2.0 / width, 0, 0, 0, 0, -2.0 / height, 0, 0, 0, 0, -1.0, 0, -1.0, 1.0, 0, 1.0)
        program["ProjMtx"].write(np.array(projection, dtype="f4").tobytes())
        ctx.enable(moderngl.BLEND)
        ctx.blend_equation = moderngl.FUNC_ADD
        ctx.blend_func = (moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA)
        ctx.disable(moderngl.CULL_FACE | moderngl.DEPTH_TEST)
        ctx.viewport = (0, 0, fb_width, fb_height)
        try:
            for commands in draw_data.cmd_lists:
                for buffer, data in ((vertices, _vertices(commands)), (indices, _indices(commands))):
                    if buffer.size < len(data):
                        buffer.orphan(max(len(data), 2 * buffer.size))
                    else:
                        buffer.orphan()  # fresh storage: the draws before may still read the old one
                    buffer.write(data)
                for command in commands.cmd_buffer:
                    x, y, z, w = command.clip_rect
                    if z <= x or w <= y:
                        continue  # an empty clip rectangle: nothing to draw (as imgui's own backends)
                    self._texture(ctx, command.tex_ref.get_tex_id()).use(0)
                    ctx.scissor = (int(x), int(fb_height - w), int(z - x), int(w - y))
                    vao.render(moderngl.TRIANGLES, vertices=command.elem_count, first=command.idx_offset)
        finally:
            ctx.scissor = None
            ctx.disable(moderngl.BLEND)

    def _moderngl_objects(self, ctx):
        made = self._moderngl_made
        if made is None or made[0] is not ctx:  # (another context's objects are its own to free)
            program = ctx.program(
                vertex_shader=self.VERTEX_SHADER_SRC,  # type: ignore[attr-defined]  # the renderer's own
                fragment_shader=self.FRAGMENT_SHADER_SRC,  # type: ignore[attr-defined]
            )
            program["Texture"].value = 0
            vertices, indices = ctx.buffer(reserve=1 << 16, dynamic=True), ctx.buffer(reserve=1 << 15, dynamic=True)
            vao = ctx.vertex_array(
                program,
                [(vertices, "2f 2f 4f1", "Position", "UV", "Color")],
                indices,
                index_element_size=imgui.INDEX_SIZE,
            )
            made = self._moderngl_made = (ctx, program, vao, vertices, indices, {})
        return made[1:5]

    def _texture(self, ctx, name):
        """A moderngl handle of imgui's (or a typeset formula's) texture ``name``, to bind it."""
        handles = self._moderngl_made[5]
        if name not in handles:
            if len(handles) > 512:  # formulas come and go: forget the handles, not the textures
                handles.clear()
            handles[name] = ctx.external_texture(name, (1, 1), 4, 0, "f1")
        return handles[name]

    def _release_moderngl(self):
        made = self._moderngl_made
        if made is not None:
            for obj in (made[2], made[1], made[3], made[4]):
                obj.release()
            self._moderngl_made = None

    def shutdown(self):
        self._release_moderngl()
        super().shutdown()  # type: ignore[misc]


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


def _vertices(commands):
    """An imgui draw list's vertices as bytes (ImDrawVert: position, uv, colour; imgui.VERTEX_SIZE each)."""
    return ctypes.string_at(commands.vtx_buffer.data_address(), commands.vtx_buffer.size() * imgui.VERTEX_SIZE)


def _indices(commands):
    """An imgui draw list's indices as bytes (imgui.INDEX_SIZE each)."""
    return ctypes.string_at(commands.idx_buffer.data_address(), commands.idx_buffer.size() * imgui.INDEX_SIZE)


class PanelLayer:
    """The panels' pixels, kept: while imgui draws the very same shapes as in the last frame, all inside
    the column, the column is copied back from a kept picture instead of drawn again.

    Kept once the same shapes come in two frames running.  Dragging the camera or playing an
    animation with no readout in view leaves the panels unchanged;
    on a software renderer drawing them costs a few milliseconds a frame, copying their column a
    fraction of one.  The same pixels: the kept picture is the one drawn.  The shapes are compared by
    imgui's vertex and index buffers, its draw commands (clip rectangles, textures) and the typeset
    formulas' uploads (a texture name may come back with a new picture); a texture imgui is still
    updating, or a shape outside the column (a tooltip, a window over the scene), draws again.
    """

    def __init__(self, ctx):
        self.ctx = ctx
        self._target = None
        self._key = None  # the last frame's shapes
        self._kept = None  # the shapes whose picture the target holds
        #: how the last frame's panels were drawn: "drawn" or "kept"; tests and benchmarks read it
        self.last_path = None

    def draw(self, draw_data, imgui_renderer, framebuffer, framebuffer_size, column):
        """Draw ``draw_data`` over ``framebuffer`` whose column (x, y, w, h) holds no scene, or copy it."""
        key = self._shapes(draw_data, framebuffer_size, column)
        target = self._target
        if key is not None and key == self._kept and target is not None:
            target.copy_to(framebuffer, column)
            self.last_path = "kept"
            return
        # Kept once the same shapes come twice running (panels that change every frame, a readout
        # while the animation plays, are not copied out every frame for nothing), and all in the
        # column (looked at before drawing: the renderer scales the clip rectangles in place).
        keep = key is not None and key == self._key and self._inside(draw_data, column)
        framebuffer.use()
        self.ctx.viewport = (0, 0, *framebuffer_size)
        framebuffer.clear(*column_color(), viewport=column)
        imgui_renderer.render(draw_data)
        self.last_path = "drawn"
        self._kept = None
        if keep:
            if target is None or target.size != tuple(framebuffer_size):
                if target is not None:
                    target.release()
                target = self._target = OffscreenTarget(self.ctx, framebuffer_size, samples=0)
            target.copy_from(framebuffer, column)
            self._kept = key
        self._key = key

    @staticmethod
    def _shapes(draw_data, framebuffer_size, column):
        """What imgui draws this frame, to compare with the last; None while imgui updates a texture."""
        if draw_data is None or any(t.status != imgui.ImTextureStatus.ok for t in imgui.get_platform_io().textures):
            return None
        io = imgui.get_io()
        parts: list = [tuple(framebuffer_size), tuple(column), tuple(io.display_framebuffer_scale), column_color()]
        parts.append(formulas.uploads)
        for commands in draw_data.cmd_lists:
            parts += [
                (*command.clip_rect, command.tex_ref.get_tex_id(), command.elem_count, command.idx_offset)
                for command in commands.cmd_buffer
            ]
            parts.append(_vertices(commands))
            parts.append(_indices(commands))
        return tuple(parts)

    @staticmethod
    def _inside(draw_data, column):
        """Whether every shape imgui draws (cut to its clip rectangle) lies in the column (x, y, w, h),
        the framebuffer's whole height from its left edge."""
        x, _, w, h = column
        sx, sy = imgui.get_io().display_framebuffer_scale
        right, bottom = (x + w) / sx + 0.5, h / sy + 0.5  # imgui's anti-aliased edges reach half a pixel out
        index_type = np.uint16 if imgui.INDEX_SIZE == 2 else np.uint32
        for commands in draw_data.cmd_lists:
            corners = np.frombuffer(_vertices(commands), dtype=np.float32).reshape(-1, imgui.VERTEX_SIZE // 4)
            numbers = np.frombuffer(_indices(commands), dtype=index_type)
            for command in commands.cmd_buffer:
                first = command.idx_offset
                used = corners[numbers[first : first + command.elem_count] + command.vtx_offset, :2]  # x, y
                if not len(used):
                    continue
                clip, low, high = command.clip_rect, used.min(axis=0), used.max(axis=0)
                if max(low[0], clip[0]) < -0.5 or max(low[1], clip[1]) < -0.5:
                    return False
                if min(high[0], clip[2]) > right or min(high[1], clip[3]) > bottom:
                    return False  # (partly) outside the column: a tooltip, a window over the scene
        return True

    def release(self):
        if self._target is not None:
            self._target.release()
            self._target = None
        self._key = self._kept = None
