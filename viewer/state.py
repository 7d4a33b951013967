"""ViewerState: everything a frame shows, and nothing else.

The current mode (viewer.modes) turns a ViewerState, its own settings section
and the clock into a scene description for the renderer; the window, the
panels, the command line and lesson scripts change one.  The state file (JSON)
is read and written by :mod:`viewer.state_file`, which sits above both this
module and the modes' registry: the registry hands it the modes' sections.

A mode's settings live in ``ViewerState.mode_settings``, keyed by the mode's
settings dataclass; ``state.settings(GimbalSettings)`` gives the one object
(made with its defaults the first time it is asked for).  This module knows no
mode by name.
"""

import copy
import dataclasses
from dataclasses import dataclass, field

import numpy as np

from . import rotations as rot
from .antialiasing import ANTIALIASING_CHOICES
from .settings import Boolean, Choice, Number, Optional, SettingsError, Vector, setting

BACKGROUNDS = ("light", "dark")
MSAA_CHOICES = (0, 2, 4, 8, 16)  # more than the GPU offers is clamped to what it offers
UI_SCALE_RANGE = (0.5, 4.0)  # the text-size slider, the +/- keys and --ui-scale share it


class StateError(SettingsError):
    """A state file or dict that cannot be used; the message names the field."""


@dataclass
class Camera:
    """Orbit camera around ``target`` (see viewer.camera.orbit_eye)."""

    azimuth_deg: float = setting(65.0, Number(-1e6, 1e6))  # about world y, from +z towards +x;
    # 65 / 20: all four cubes show at the lecture's orientation, at ZYX pitch 90 and at the identity
    elevation_deg: float = setting(20.0, Number(-89.9, 89.9))  # above the x-z plane
    distance: float = setting(4.6, Number(0.0, 1e4, low_open=True))  # from the target, world units
    target: tuple = setting((0.0, 0.0, 0.0), Vector(3, Number(-1e4, 1e4)))
    fovy_deg: float = setting(45.0, Number(1.0, 170.0))  # gluPerspective(45, ...) as in the lecture
    near: float = setting(0.1, Number(0.0, 1e4, low_open=True))
    far: float = setting(100.0, Number(0.0, 1e6, low_open=True))

    def check_together(self, name):
        if self.far <= self.near:
            raise StateError(f"field '{name}.far' must be > near ({self.near}), got {self.far!r}")


@dataclass
class Display:
    """What is drawn, and how."""

    show_global_axes: bool = setting(True, Boolean())  # world x/y/z in red/green/blue
    show_local_axes: bool = setting(True, Boolean())  # the object's own frame, thinner
    show_grid: bool = setting(True, Boolean())  # the x-z ground grid
    show_cubes: bool = setting(True, Boolean())  # the lecture's four cubes
    background: str = setting("light", Choice(*BACKGROUNDS))  # "light" projects best in a lit room
    msaa_samples: int = setting(4, Choice(*MSAA_CHOICES))  # anti-aliasing; clamped to what the GPU offers
    antialiasing: str = setting(
        "auto", Choice(*ANTIALIASING_CHOICES)
    )  # "when still" on software GL (viewer/antialiasing.py)
    ui_scale: float = setting(1.0, Number(*UI_SCALE_RANGE))  # panel text size: 2.0 for a lecture hall


@dataclass
class EulerSettings:
    """How the panels write the orientation as Euler angles.

    ``angles_deg`` are the angles the Euler panel shows.  They matter where
    the matrix alone cannot tell them apart: at gimbal lock (40, 90, 25) and
    (15, 90, 0) are one matrix.  On load they are used only if they give the
    orientation's matrix; otherwise the matrix wins.
    """

    order: str = setting("ZYX", Choice(*rot.EULER_ORDERS))
    intrinsic: bool = setting(True, Boolean())
    angles_deg: tuple = setting(None, Optional(Vector(3)))
    #: False: the panels read the angles in their canonical ranges (middle angle in [-90, 90], or [0, 180]
    #: for proper orders; the others in (-180, 180]), as a textbook prints them.  True: unwrapped,
    #: continuous with the angles shown before (an animation past 180 reads 181).
    unwrapped: bool = setting(False, Boolean())


#: The sections of the file that are settings dataclasses: (name in the file, dataclass).
#: ViewerState has one attribute per core section; the modes' sections are in
#: ``ViewerState.mode_settings`` (see :meth:`ViewerState.settings`).
CORE_SECTIONS = (("camera", Camera), ("display", Display), ("euler", EulerSettings))


def lecture_orientation():
    """The lecture's practice angles: ZYX Euler, z = 30 deg, y = 30 deg, x = 0."""
    return rot.euler_to_matrix(np.radians([30.0, 30.0, 0.0]), "ZYX")


@dataclass(eq=False)
class ViewerState:
    """Everything the viewer shows: the input of a mode's scene, saved as one file."""

    orientation: np.ndarray = field(default_factory=lecture_orientation)  # (3, 3) rotation
    camera: Camera = field(default_factory=Camera)
    display: Display = field(default_factory=Display)
    euler: EulerSettings = field(default_factory=EulerSettings)
    #: The name of the current mode (the registry's, viewer.modes); None until a session or the state
    #: file names one, which stands for the registry's default mode.
    mode: str | None = None
    #: {a mode's settings dataclass: its one object}; read it through :meth:`settings`.
    mode_settings: dict = field(default_factory=dict)
    #: The unit quaternion (w, x, y, z) a state file gave for the orientation, or None.  q and -q are
    #: one matrix: this keeps the file's sign, which the panels show (and a save writes) while it gives
    #: the orientation.
    quaternion_wxyz: tuple | None = None

    def settings(self, cls):
        """The state's object of the settings dataclass ``cls`` (a mode's section), made with its
        defaults the first time: the panels, the keys and the lesson steps change it in place."""
        section = self.mode_settings.get(cls)
        if section is None:
            section = self.mode_settings[cls] = cls()
        return section

    def given_quaternion(self):
        """:attr:`quaternion_wxyz` as an array when it still gives the orientation, else None."""
        if self.quaternion_wxyz is None:
            return None
        q = np.asarray(self.quaternion_wxyz, dtype=np.float64)
        return q if np.abs(rot.quat_to_matrix(q) - self.orientation).max() < 1e-12 else None

    def copy(self):
        """An independent copy: changing one never changes the other."""
        return copy.deepcopy(self)

    def replace_with(self, other):
        """Take every field of ``other`` (after loading a file: the same object, new contents)."""
        for f in dataclasses.fields(self):
            setattr(self, f.name, getattr(other, f.name))


def fingerprint(state):
    """A hashable value that is equal for two states exactly when every field of them is.

    The session keys its scene description on it (a frame whose state did
    not change reuses the last one), so it is made every frame: it reads
    the fields and copies nothing but the matrix's 72 bytes.  0.0 and -0.0
    count as equal, as they do in the state file's numbers.  A mode's section
    that still has its defaults counts the same as one not made yet.
    """
    parts = [np.asarray(state.orientation, dtype=np.float64).tobytes(), state.mode, state.quaternion_wxyz]
    for name, _ in CORE_SECTIONS:
        parts.append(_section_values(getattr(state, name)))
    for cls in sorted(state.mode_settings, key=lambda c: (c.__module__, c.__qualname__)):
        values = _section_values(state.mode_settings[cls])
        if values != _defaults(cls):
            parts.append((cls.__module__, cls.__qualname__, values))
    return tuple(parts)


_DEFAULTS: dict[type, tuple] = {}


def _defaults(cls):
    if cls not in _DEFAULTS:
        _DEFAULTS[cls] = _section_values(cls())
    return _DEFAULTS[cls]


def _section_values(section):
    return tuple(_frozen(getattr(section, name)) for name in _field_names(type(section)))


_FIELD_NAMES: dict[type, tuple[str, ...]] = {}


def _field_names(cls):
    if cls not in _FIELD_NAMES:
        _FIELD_NAMES[cls] = tuple(f.name for f in dataclasses.fields(cls))
    return _FIELD_NAMES[cls]


def _frozen(value):
    if isinstance(value, np.ndarray):
        return value.shape, str(value.dtype), value.tobytes()
    if isinstance(value, (list, tuple)):
        return tuple(_frozen(v) for v in value)
    if isinstance(value, dict):
        return tuple(sorted((k, _frozen(v)) for k, v in value.items()))
    return value
