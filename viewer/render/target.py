"""An offscreen render target, the one read-back helper, and presenting it on screen.

Three known pitfalls live here, in one place: offscreen contexts have no
default framebuffer (so we make one); a multisampled buffer must be resolved
before it is read (reading it directly returns garbage with only a silent GL
error); and ``fbo.read`` returns rows bottom-up (so we flip them).

The window draws its scene through one of these too (see :meth:`present`),
so the window and a headless snapshot resolve their anti-aliasing the same
way and show the same pixels.
"""

import moderngl
import numpy as np

from .shaders import load_program


def read_rgb(framebuffer):
    """The pixels of a single-sampled ``framebuffer`` as (H, W, 3) uint8, top row first."""
    width, height = framebuffer.size
    try:  # our own buffer: moderngl's read() does not check its allocation, and crashes when it fails
        pixels = np.empty((height, width, 3), dtype=np.uint8)
        framebuffer.read_into(pixels, components=3, alignment=1)
        return np.ascontiguousarray(pixels[::-1])
    except MemoryError:
        raise FrameTooLarge(f"not enough memory to read back a {width}x{height} frame") from None


def read_screen_rgb(ctx, size):
    """The window's pixels (``ctx.screen``, ``size`` = its framebuffer size) as (H, W, 3) uint8.

    Read through a plain framebuffer: should a driver make the window's own
    one multisampled anyway, a direct read gives unblended pixels and a GL error.
    """
    plain = ctx.simple_framebuffer(tuple(size), components=4)
    try:
        ctx.copy_framebuffer(plain, ctx.screen)
        return read_rgb(plain)
    finally:
        plain.release()


class FrameTooLarge(RuntimeError):
    """The GL driver (or the memory) cannot hold a frame of this size and sampling."""


class OffscreenTarget:
    """A colour + depth framebuffer of ``size = (width, height)``, MSAA if asked.

    Render into :attr:`framebuffer`; :meth:`read_rgb` returns the picture and
    :meth:`present` copies it into a region of another framebuffer.
    ``samples`` is clamped to what the driver offers (``ctx.max_samples``).
    """

    def __init__(self, ctx, size, samples=4):
        width, height = size
        if width < 1 or height < 1:
            raise ValueError(f"size must be at least 1x1, got {width}x{height}")
        self.ctx = ctx
        self.size = (int(width), int(height))
        self.samples = max(0, min(int(samples), ctx.max_samples))
        if self.samples == 1:
            self.samples = 0
        self._present = None
        made = []

        def make(obj):
            made.append(obj)
            return obj
        try:
            self.texture = make(ctx.texture(self.size, 4))  # the resolved picture
            self._resolved = make(ctx.framebuffer(color_attachments=[self.texture],
                                                  depth_attachment=make(ctx.depth_renderbuffer(self.size))))
            if self.samples:
                self.framebuffer = make(ctx.framebuffer(
                    color_attachments=[make(ctx.renderbuffer(self.size, components=4, samples=self.samples))],
                    depth_attachment=make(ctx.depth_renderbuffer(self.size, samples=self.samples))))
            else:
                self.framebuffer = self._resolved
        except (moderngl.Error, MemoryError) as exc:
            for obj in made[::-1]:
                obj.release()
            megabytes = self.size[0] * self.size[1] * 8 * (1 + self.samples) / 2 ** 20
            sampled = f" with {self.samples}x multisampling" if self.samples else ""
            raise FrameTooLarge(f"the GL driver cannot allocate a {self.size[0]}x{self.size[1]} frame{sampled} "
                                f"(about {megabytes:,.0f} MB): {exc or type(exc).__name__}") from None

    def resolve(self):
        """Average the samples into :attr:`texture` (nothing to do without MSAA)."""
        if self.framebuffer is not self._resolved:
            self.ctx.copy_framebuffer(self._resolved, self.framebuffer)

    def read_rgb(self):
        """The rendered picture as an (H, W, 3) uint8 array, top row first."""
        self.resolve()
        return read_rgb(self._resolved)

    def present(self, framebuffer, origin=(0, 0)):
        """Copy the picture, pixel for pixel, into ``framebuffer`` with its corner at ``origin``."""
        self.resolve()
        if self._present is None:
            program = load_program(self.ctx, "present_texture")
            self._present = (program, self.ctx.vertex_array(program, []))
        program, vao = self._present
        framebuffer.use()
        self.ctx.viewport = (*origin, *self.size)
        program["u_origin"].value = tuple(int(v) for v in origin)
        self.texture.use(0)
        self.ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND)
        vao.render(moderngl.TRIANGLES, vertices=3)

    def release(self):
        # moderngl re-binds the framebuffer it believes is current; if that were
        # one of ours, the next bind would name a deleted object (GL_INVALID_OPERATION).
        if self.ctx.fbo in (self.framebuffer, self._resolved):
            (self.ctx.screen or self.ctx.detect_framebuffer(0)).use()
        if self._present:
            for obj in self._present[::-1]:
                obj.release()
        for fbo in {self.framebuffer, self._resolved}:
            for attachment in (*fbo.color_attachments, fbo.depth_attachment):
                attachment.release()
            fbo.release()
