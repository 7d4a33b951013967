"""An offscreen render target, the one read-back helper, and copying it to the window.

Three known pitfalls live here, in one place: offscreen contexts have no
default framebuffer (so we make one); a multisampled buffer must be resolved
before it is read (reading it directly returns garbage with only a silent GL
error); and ``fbo.read`` returns rows bottom-up (so we flip them).

The window draws its anti-aliased scene through one of these too (see
:meth:`OffscreenTarget.copy_to`), so the window and a headless snapshot
resolve their anti-aliasing the same way and show the same pixels.
"""

import moderngl
import numpy as np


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
    :meth:`copy_to` copies it into another framebuffer.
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
        made = []

        def make(obj):
            made.append(obj)
            return obj

        try:
            self.texture = make(ctx.texture(self.size, 4))  # the resolved picture
            # Colour only: copying a depth buffer along (into the window's, of another format) doubles a blit.
            self._color = make(ctx.framebuffer(color_attachments=[self.texture]))
            if self.samples:
                self.framebuffer = make(
                    ctx.framebuffer(
                        color_attachments=[make(ctx.renderbuffer(self.size, components=4, samples=self.samples))],
                        depth_attachment=make(ctx.depth_renderbuffer(self.size, samples=self.samples)),
                    )
                )
            else:
                self.framebuffer = make(
                    ctx.framebuffer(
                        color_attachments=[self.texture], depth_attachment=make(ctx.depth_renderbuffer(self.size))
                    )
                )
        except (moderngl.Error, MemoryError) as exc:
            for obj in made[::-1]:
                obj.release()
            megabytes = self.size[0] * self.size[1] * 8 * (1 + self.samples) / 2**20
            sampled = f" with {self.samples}x multisampling" if self.samples else ""
            raise FrameTooLarge(
                f"the GL driver cannot allocate a {self.size[0]}x{self.size[1]} frame{sampled} "
                f"(about {megabytes:,.0f} MB): {exc or type(exc).__name__}"
            ) from None

    def resolve(self, region=None):
        """Average the samples into :attr:`texture` (nothing to do without MSAA).

        ``region = (x, y, w, h)``: only there (a scissored blit), e.g. the
        window's scene beside the panels: resolving is the expensive part.
        """
        if self.samples:
            self._blit(self._color, self.framebuffer, region)

    def read_rgb(self):
        """The rendered picture as an (H, W, 3) uint8 array, top row first."""
        self.resolve()
        return read_rgb(self._color)

    def copy_to(self, framebuffer, region=None):
        """Copy the picture as last resolved (:meth:`resolve`), pixel for pixel, into ``framebuffer``.

        A blit (glBlitFramebuffer) from the lower-left corners, only inside
        ``region`` if given: on a software renderer a memory copy, where a
        textured quad would sample every pixel.  It does not resolve again:
        a picture that did not change is copied many times.
        """
        self._blit(framebuffer, self._color, region)

    def copy_from(self, framebuffer, region=None):
        """Copy ``framebuffer``'s pixels (inside ``region`` if given) into the picture: the reverse of
        :meth:`copy_to`, for a picture drawn elsewhere and kept here (a target without samples)."""
        self._blit(self._color, framebuffer, region)

    def _blit(self, destination, source, region):
        # The scissor test is the one per-fragment test that applies to a blit: it limits it to the region.
        destination.use()
        self.ctx.scissor = region
        try:
            self.ctx.copy_framebuffer(destination, source)
        finally:
            self.ctx.scissor = None

    def release(self):
        # moderngl re-binds the framebuffer it believes is current; if that were
        # one of ours, the next bind would name a deleted object (GL_INVALID_OPERATION).
        if self.ctx.fbo in (self.framebuffer, self._color):
            (self.ctx.screen or self.ctx.detect_framebuffer(0)).use()
        attachments = {self.texture}
        for fbo in (self.framebuffer, self._color):
            attachments |= {a for a in (*fbo.color_attachments, fbo.depth_attachment) if a is not None}
            fbo.release()
        for attachment in attachments:
            attachment.release()
