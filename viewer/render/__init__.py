"""Drawing with moderngl: a ViewerState in, pixels in a given framebuffer out.

The renderer never creates a context and never knows about windows or
panels: the window (viewer.app) and headless mode (viewer.headless) each make
a context and hand the renderer a framebuffer to draw into.
"""

from .scene import SceneRenderer
from .target import OffscreenTarget

__all__ = ["SceneRenderer", "OffscreenTarget"]
