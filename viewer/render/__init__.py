"""Drawing with moderngl: a scene description (viewer.scene) in, pixels in a given framebuffer out.

The renderer never creates a context and never knows about states, modes,
windows or panels: the window (viewer.app) and headless mode
(viewer.headless) each make a context and hand the renderer a framebuffer
to draw into.
"""

from .renderer import SceneRenderer
from .target import FrameTooLarge, OffscreenTarget

__all__ = ["SceneRenderer", "OffscreenTarget", "FrameTooLarge"]
