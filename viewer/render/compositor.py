"""The scene into a part of a framebuffer, anti-aliased as the policy says (viewer.antialiasing).

:class:`SceneCompositor` draws a scene description into a viewport of a
framebuffer (the window's, or a headless picture's), in one of two ways:

* into an offscreen target of the framebuffer's size (with MSAA if it has
  samples), resolved there and copied into the framebuffer (a blit).  The
  target is kept: while the picture does not change, it is copied again and
  not drawn again ("kept");
* straight into the framebuffer without MSAA ("direct", the whole framebuffer
  cleared first: the caller draws what lies outside the viewport again;
  under "when still" lit per vertex, which a software renderer does for a
  fraction of per-pixel lighting's cost: the picture that settles is lit
  per pixel, as every headless picture is), when the picture
  moves under the "when still" policy, or has no samples at all.  Under
  "when still", once the picture has not changed for :data:`SETTLE_SECONDS`,
  it is drawn once into the target with MSAA and kept from then on.  (Waiting
  a moment, not one frame, keeps a slow drag, whose frames do not all move,
  from paying for MSAA between its steps; :meth:`SceneCompositor.settle_in`
  tells the caller when to draw that frame.)

The picture has not changed when the caller hands over the same scene
description object (viewer.session.Session.scene keeps it while the state is
the same) for the same viewport and samples.  ``interactive=False``
(headless pictures): the full MSAA on every frame.  ``clock``: seconds, for tests.
"""

import time

from ..antialiasing import effective_policy, is_software_renderer
from .target import OffscreenTarget

SETTLE_SECONDS = 0.15  # "when still": how long the picture must rest before its anti-aliased frame


class SceneCompositor:
    """Draws scenes into a framebuffer's viewport through a kept offscreen target (see the module)."""

    def __init__(self, ctx, renderer, interactive=True, clock=time.perf_counter):
        self.ctx = ctx
        self.renderer = renderer  # a viewer.render.SceneRenderer
        self.software = is_software_renderer(ctx.info.get("GL_RENDERER", ""))
        self.interactive = interactive
        self.clock = clock
        self._target = None
        self._shown = None  # (scene, viewport, samples) the target holds, resolved
        self._last = None  # (scene, viewport, samples) of the last frame, however it was drawn
        self._changed_at = None  # clock time of the last frame whose picture changed
        #: how the last frame's scene was drawn: "direct", "msaa" or "plain" (into the target, with or
        #: without samples) or "kept" (the target copied again); tests and benchmarks read it
        self.last_path = None

    def policy(self, antialiasing):
        """ "every frame" or "when still": what the setting ``antialiasing`` ("auto", ...) means here."""
        if not self.interactive:
            return "every frame"
        return effective_policy(antialiasing, self.software)

    def settle_in(self, samples, antialiasing):
        """Seconds until the still, anti-aliased frame is due (0: now), or None when none is waited for."""
        if self.last_path != "direct" or not samples or self.policy(antialiasing) != "when still":
            return None
        return max(0.0, SETTLE_SECONDS - (self.clock() - self._changed_at))

    def draw(self, scene, framebuffer, framebuffer_size, viewport, samples, antialiasing, picture_taken=False):
        """Draw ``scene`` into ``viewport`` (x, y, w, h) of ``framebuffer`` with up to ``samples`` MSAA
        samples, as the policy for ``antialiasing`` says.  ``picture_taken``: this frame is saved (a
        screenshot): anti-aliased whatever the policy."""
        picture = (scene, tuple(viewport), samples)
        now = self.clock()
        moved = self._last is None or not self._same(self._last, picture)
        if moved:
            self._changed_at = now
        self._last = picture
        if picture_taken:  # a screenshot: through the target, lit per pixel (anti-aliased if it has samples)
            still = True
        elif not samples:
            still = not moved  # drawn once more into the target, then kept
        elif self.policy(antialiasing) == "when still":
            still = now - self._changed_at >= SETTLE_SECONDS
        else:
            still = True
        if still:
            self._draw_through_target(picture, framebuffer, framebuffer_size)
        else:
            # The whole framebuffer cleared, not only the viewport: a software renderer clears a whole
            # buffer almost for free, a rectangle pixel by pixel.  The caller draws the rest again.
            framebuffer.clear(*scene.background[:3], 1.0, depth=1.0)
            lighting = "per vertex" if self.policy(antialiasing) == "when still" else "per pixel"
            self.renderer.render(scene, framebuffer, viewport, cleared=True, lighting=lighting)
            self.last_path = "direct"

    @staticmethod
    def _same(a, b):
        return a[0] is b[0] and a[1:] == b[1:]

    def _draw_through_target(self, picture, framebuffer, framebuffer_size):
        scene, viewport, samples = picture
        target = self._scene_target(framebuffer_size, samples)  # the framebuffer's size: no offsets to copy with
        if self._shown is None or not self._same(self._shown, picture):
            target.framebuffer.clear(*scene.background[:3], 1.0, depth=1.0)  # the whole target: see above
            self.renderer.render(scene, target.framebuffer, viewport, cleared=True)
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
