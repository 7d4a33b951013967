"""A frame described as plain data: what to draw, never how (numpy only).

A teaching mode (``viewer/modes/``) turns the state at a time t into a
:class:`Scene`; the renderer (``viewer.render``) turns a Scene into pixels.
Neither side knows the other's insides, so a mode is tested without OpenGL
and the renderer without any mode.

    Scene(background, views=[View(camera, items, viewport, label), ...], caption=Caption(...))

Coordinates: every item is in world space (right-handed, y up); a mesh
item's ``model`` matrix maps its mesh's model space to world space.  A
view's ``viewport`` is a fraction of the frame, ``(x, y, w, h)`` measured from
the frame's top-left corner, so one description fits any frame size.
Colours are RGB or RGBA floats in [0, 1].
"""

from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from . import camera as cam

#: The mesh kinds the renderer knows (``viewer.render.meshes``), all in model space:
#: cube      side 2, centred at the origin (the lecture's glutSolidCube(2))
#: cylinder  radius 1, from z = 0 to z = 1 (side only)
#: cone      base radius 1 at z = 0, tip at z = 1
#: sphere    radius 1, centred at the origin
#: torus     ring radius 1 about the z axis, tube radius ``mesh_args[0]`` (default 0.05)
#: dot       a sphere of radius 1 with few facets: a marker a few pixels wide
MESH_KINDS = ("cube", "cylinder", "cone", "sphere", "torus", "dot")

#: How strongly an ``xray`` item shows where something hides it (its alpha there).
XRAY_ALPHA = 0.5


def rgba(color):
    """A colour as an RGBA tuple of floats (alpha 1 when only RGB is given)."""
    values = tuple(float(c) for c in color)
    if len(values) == 3:
        values += (1.0,)
    if len(values) != 4:
        raise ValueError(f"a colour has 3 or 4 components (RGB or RGBA), got {color!r}")
    return values


@dataclass
class MeshItem:
    """A mesh drawn with ``model`` (4, 4): any matrix, sheared, scaled or singular.

    ``unlit`` = 0 is Phong-lit, 1 is the flat colour (mixed in between).
    An item whose alpha is below 1 is drawn after the opaque ones, back to
    front, and does not hide what lies behind it.  An ``xray`` item (a key
    vector) is also seen where other items hide it: drawn there again,
    see-through, after everything else: at alpha :data:`XRAY_ALPHA` for
    ``xray=True``, at the alpha it gives for a number in (0, 1].
    """

    mesh: str
    model: np.ndarray
    color: tuple = (0.5, 0.5, 0.5, 1.0)
    unlit: float = 0.0
    mesh_args: tuple = ()
    xray: bool = False

    def __post_init__(self):
        if self.mesh not in MESH_KINDS:
            raise ValueError(f"unknown mesh {self.mesh!r}; the renderer draws {', '.join(MESH_KINDS)}")
        self.mesh_args = tuple(float(a) for a in self.mesh_args)
        if self.mesh != "torus" and self.mesh_args:
            raise ValueError(f"a {self.mesh} takes no mesh_args, got {self.mesh_args}")
        if self.mesh == "torus" and (len(self.mesh_args) > 1 or not all(0 < a < 1 for a in self.mesh_args)):
            raise ValueError(f"a torus takes mesh_args (tube radius,) with 0 < radius < 1, got {self.mesh_args}")
        self.model = np.asarray(self.model, dtype=np.float64)
        if self.model.shape != (4, 4):
            raise ValueError(f"a model matrix is (4, 4), got shape {self.model.shape}")
        self.color = rgba(self.color)
        self.xray = _xray(self.xray)


def _xray(value):
    """An item's ``xray``: False, True or an alpha in (0, 1]."""
    if isinstance(value, bool):
        return value
    alpha = float(value)
    if not 0.0 < alpha <= 1.0:
        raise ValueError(f"xray is True, False or an alpha in (0, 1], got {value!r}")
    return alpha


def xray_alpha(item):
    """The alpha an ``xray`` item is drawn with where something hides it."""
    return (XRAY_ALPHA if item.xray is True else float(item.xray)) * item.color[3]


@dataclass
class Polyline:
    """Connected line segments through ``points`` (n, 3), ``width`` pixels wide, never lit;
    ``xray`` as for a MeshItem: also seen, see-through, where other items hide it."""

    points: npt.ArrayLike  # kept as a float64 array
    color: tuple = (0.0, 0.0, 0.0, 1.0)
    width: float = 2.0
    xray: bool = False

    def __post_init__(self):
        self.points = np.asarray(self.points, dtype=np.float64)
        if self.points.ndim != 2 or self.points.shape[1] != 3:
            raise ValueError(f"polyline points are (n, 3), got shape {self.points.shape}")
        self.color = rgba(self.color)
        self.xray = _xray(self.xray)


@dataclass
class Label:
    """Text whose anchor sits at the world point ``position``, drawn on top of the scene.

    ``size`` is the text height in pixels; ``offset`` moves the text by
    (right, down) pixels from the anchor; ``align`` is "left", "center" or
    "right" (which part of the text sits at the anchor); ``background``
    (RGBA) draws a box behind the text so it reads on any colour.
    ``away_from`` (a world point) puts the text just beyond the anchor, on
    the screen ray from that point through the anchor: a label at an arrow's
    tip, away from the arrow's start, never covers the arrow head.
    """

    text: str
    position: npt.ArrayLike  # kept as a float64 array, as away_from
    color: tuple = (0.0, 0.0, 0.0, 1.0)
    size: float = 16.0
    offset: tuple = (0.0, 0.0)
    align: str = "left"
    background: tuple | None = None
    away_from: npt.ArrayLike | None = None

    def __post_init__(self):
        self.position = np.asarray(self.position, dtype=np.float64).reshape(3)
        if self.away_from is not None:
            self.away_from = np.asarray(self.away_from, dtype=np.float64).reshape(3)
        self.color = rgba(self.color)
        if self.background is not None:
            self.background = rgba(self.background)
        if self.align not in ("left", "center", "right"):
            raise ValueError(f"align must be left, center or right, got {self.align!r}")


@dataclass
class Grid:
    """A square grid of lines in the x-z plane (y = 0) that fades out towards its edge."""

    half_size: float = 2.0
    step: float = 0.25
    color: tuple = (0.35, 0.38, 0.45, 0.6)

    def __post_init__(self):
        self.color = rgba(self.color)


@dataclass
class ViewCamera:
    """Where a view looks from: a look-at view matrix and a perspective lens.

    ``view`` maps world space to eye space; the projection is made for the
    viewport's aspect ratio when the view is drawn.
    """

    view: np.ndarray
    fovy_deg: float = 45.0
    near: float = 0.1
    far: float = 100.0

    @classmethod
    def orbit(cls, camera):
        """The orbit camera of a ``viewer.state.Camera`` (azimuth, elevation, distance, target)."""
        return cls(cam.orbit_view_matrix(camera), camera.fovy_deg, camera.near, camera.far)

    def projection(self, aspect):
        """P: eye space -> clip space for a viewport of aspect ratio w / h (see camera.fitted_fovy)."""
        return cam.perspective(cam.fitted_fovy(self.fovy_deg, aspect), aspect, self.near, self.far)

    @property
    def eye(self):
        """The camera position in world space."""
        return np.linalg.inv(self.view)[:3, 3]


@dataclass
class View:
    """One camera's picture of some items, in a rectangle of the frame.

    ``items`` are MeshItem, Polyline, Label and Grid objects; opaque meshes
    are drawn in list order.  ``label`` is a caption in the view's top-left
    corner; ``background`` (RGB) fills the viewport first (None: the scene's).
    """

    camera: ViewCamera
    items: list = field(default_factory=list)
    viewport: tuple = (0.0, 0.0, 1.0, 1.0)
    label: str = ""
    background: tuple | None = None
    label_size: float = 16.0
    label_color: tuple = (0.1, 0.1, 0.12, 1.0)

    def pixel_rect(self, width, height):
        """The viewport in pixels of a ``width`` x ``height`` frame: (x, y, w, h) from the top-left."""
        fx, fy, fw, fh = self.viewport
        x0, y0 = int(round(fx * width)), int(round(fy * height))
        x1, y1 = int(round((fx + fw) * width)), int(round((fy + fh) * height))
        return x0, y0, max(x1 - x0, 1), max(y1 - y0, 1)


@dataclass
class Caption:
    r"""Words on a band across the bottom of the frame, below every view: a lesson step's text.

    ``title`` is one line, a quarter bigger than the text; ``text`` is wrapped
    to the frame's width (a blank line starts a new paragraph, a newline a
    new line).  The views share the frame above the band.  ``size`` is the text's height as a fraction of the frame's
    height, so the caption reads the same from the back of a room at any
    window size (1/30: 27 pixels in an 800-pixel frame); the renderer
    shrinks it, down to ``min_size`` pixels, when the band would cover more
    than 40 % of the frame, and cuts what still does not fit.  Mathematics is written in LaTeX between
    dollars and typeset (``viewer.typeset``): ``$R^\mathsf{T} R = I$`` inline, a paragraph that
    is only ``$$...$$`` as display math, centred (a matrix); ``\$`` is a dollar sign.  The words' font
    draws Latin-1 text.
    """

    text: str = ""
    title: str = ""
    size: float = 1.0 / 30.0
    min_size: float = 12.0
    color: tuple = (0.08, 0.08, 0.1, 1.0)
    title_color: tuple = (0.05, 0.22, 0.55, 1.0)
    background: tuple = (1.0, 1.0, 1.0, 0.86)

    def __post_init__(self):
        if not 0.0 < self.size <= 0.25:
            raise ValueError(f"a caption's size is a fraction of the frame height in (0, 0.25], got {self.size!r}")
        self.color, self.title_color, self.background = (
            rgba(c) for c in (self.color, self.title_color, self.background)
        )


@dataclass
class Scene:
    """Everything one frame shows: a background colour, one or more views and an optional caption."""

    views: list
    background: tuple = (0.93, 0.94, 0.955)
    caption: Caption | None = None
