"""Interactive OpenGL teaching viewer for 3D orientation and rotation."""

__version__ = "0.1.0"
