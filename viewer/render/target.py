"""An offscreen render target and the one read-back helper.

Three known pitfalls live here, in one place: offscreen contexts have no
default framebuffer (so we make one); a multisampled buffer must be resolved
before it is read (reading it directly returns garbage with only a silent GL
error); and ``fbo.read`` returns rows bottom-up (so we flip them).
"""

import numpy as np


class OffscreenTarget:
    """A colour + depth framebuffer of ``size = (width, height)``, MSAA if asked.

    Render into :attr:`framebuffer`; :meth:`read_rgb` returns the picture.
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
        self._resolved = ctx.framebuffer(
            color_attachments=[ctx.renderbuffer(self.size, components=4)],
            depth_attachment=ctx.depth_renderbuffer(self.size))
        if self.samples:
            self.framebuffer = ctx.framebuffer(
                color_attachments=[ctx.renderbuffer(self.size, components=4, samples=self.samples)],
                depth_attachment=ctx.depth_renderbuffer(self.size, samples=self.samples))
        else:
            self.framebuffer = self._resolved

    def read_rgb(self):
        """The rendered picture as an (H, W, 3) uint8 array, top row first."""
        if self.framebuffer is not self._resolved:
            self.ctx.copy_framebuffer(self._resolved, self.framebuffer)
        raw = self._resolved.read(components=3, alignment=1)
        width, height = self.size
        return np.frombuffer(raw, dtype=np.uint8).reshape(height, width, 3)[::-1].copy()

    def release(self):
        for fbo in {self.framebuffer, self._resolved}:
            for attachment in (*fbo.color_attachments, fbo.depth_attachment):
                attachment.release()
            fbo.release()
