"""ViewerState: everything a frame shows, and nothing else; saved as versioned JSON.

The current mode (viewer.modes) turns a ViewerState into a scene description
for the renderer; the window, the panels, the command line and lesson
scripts change one.  The file format:

    {"format": "rotation-viewer-state", "version": 1,
     "orientation": {"matrix": [[...], [...], [...]]},   # or {"quaternion_wxyz": [w, x, y, z]}
     "camera":  {"azimuth_deg": 35, "elevation_deg": 20, "distance": 4.6, ...},
     "display": {"show_global_axes": true, ...},
     "euler":   {"order": "ZYX", "intrinsic": true, "angles_deg": [30, 30, 0]},
     "mode": "explore",
     "explore": {"playing": false, ...}}                  # one section per mode with settings

"version" is required; every other section and field is optional on load
(defaults fill in).  An unknown field, a wrong type or an out-of-range value
is an error that names the field.
"""

import dataclasses
import json
import os
import tempfile
from dataclasses import dataclass, field

import numpy as np

from . import modes
from . import rotations as rot
from .settings import (Boolean, Choice, Number, Optional, SettingsError, Vector, section_from_dict,
                       section_to_dict, setting)

STATE_FORMAT = "rotation-viewer-state"
STATE_VERSION = 1
BACKGROUNDS = ("light", "dark")
MSAA_CHOICES = (0, 2, 4, 8, 16)  # more than the GPU offers is clamped to what it offers
UI_SCALE_RANGE = (0.5, 4.0)      # the text-size slider, the +/- keys and --ui-scale share it


class StateError(SettingsError):
    """A state file or dict that cannot be used; the message names the field."""


@dataclass
class Camera:
    """Orbit camera around ``target`` (see viewer.camera.orbit_eye)."""
    azimuth_deg: float = setting(35.0, Number())                        # about world y, from +z towards +x
    elevation_deg: float = setting(20.0, Number(-89.9, 89.9))           # above the x-z plane
    distance: float = setting(4.6, Number(0.0, 1e4, low_open=True))     # from the target, world units
    target: tuple = setting((0.0, 0.0, 0.0), Vector(3))
    fovy_deg: float = setting(45.0, Number(1.0, 170.0))                 # gluPerspective(45, ...) as in the lecture
    near: float = setting(0.1, Number(0.0, 1e4, low_open=True))
    far: float = setting(100.0, Number(0.0, 1e6, low_open=True))

    def check_together(self, name):
        if self.far <= self.near:
            raise StateError(f"field '{name}.far' must be > near ({self.near}), got {self.far!r}")


@dataclass
class Display:
    """What is drawn, and how."""
    show_global_axes: bool = setting(True, Boolean())   # world x/y/z in red/green/blue
    show_local_axes: bool = setting(True, Boolean())    # the object's own frame, thinner
    show_grid: bool = setting(True, Boolean())          # the x-z ground grid
    show_cubes: bool = setting(True, Boolean())         # the lecture's four cubes
    background: str = setting("light", Choice(*BACKGROUNDS))  # "light" projects best in a lit room
    msaa_samples: int = setting(4, Choice(*MSAA_CHOICES))     # anti-aliasing; clamped to what the GPU offers
    ui_scale: float = setting(1.0, Number(*UI_SCALE_RANGE))   # panel text size: 2.0 for a lecture hall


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


#: The sections of the file that are settings dataclasses: (name in the file, dataclass).
#: ViewerState has one attribute per core section; each mode's section is in
#: ``ViewerState.mode_settings[mode name]``.
CORE_SECTIONS = (("camera", Camera), ("display", Display), ("euler", EulerSettings))


def mode_settings_sections():
    """(mode name, settings dataclass) of every registered mode that has settings."""
    return tuple((mode.name, mode.settings) for mode in modes.REGISTRY.values() if mode.settings)


def default_mode_settings():
    return {name: cls() for name, cls in mode_settings_sections()}


def lecture_orientation():
    """The lecture's practice angles: ZYX Euler, z = 30 deg, y = 30 deg, x = 0."""
    return rot.euler_to_matrix(np.radians([30.0, 30.0, 0.0]), "ZYX")


@dataclass
class ViewerState:
    """Everything the viewer shows: the input of a mode's scene, saved as one file."""
    orientation: np.ndarray = field(default_factory=lecture_orientation)  # (3, 3) rotation
    camera: Camera = field(default_factory=Camera)
    display: Display = field(default_factory=Display)
    euler: EulerSettings = field(default_factory=EulerSettings)
    mode: str = modes.DEFAULT
    mode_settings: dict = field(default_factory=default_mode_settings)  # {mode name: its settings}

    def copy(self):
        return state_from_dict(state_to_dict(self))

    def replace_with(self, other):
        """Take every field of ``other`` (after loading a file: the same object, new contents)."""
        for f in dataclasses.fields(self):
            setattr(self, f.name, getattr(other, f.name))


# --------------------------------------------------------------------------
# dict <-> state, with field-naming validation
# --------------------------------------------------------------------------

def state_to_dict(state):
    """A JSON-ready dict of ``state`` (matrix rows as lists of floats)."""
    data = {"format": STATE_FORMAT, "version": STATE_VERSION,
            "orientation": {"matrix": np.asarray(state.orientation, dtype=float).tolist()}}
    for name, _ in CORE_SECTIONS:
        data[name] = section_to_dict(getattr(state, name))
    data["mode"] = state.mode
    for name, _ in mode_settings_sections():
        data[name] = section_to_dict(state.mode_settings[name])
    return data


def _orientation(data):
    section = data.get("orientation", {})
    if not isinstance(section, dict):
        raise StateError(f"field 'orientation' must be an object, got {type(section).__name__}")
    unknown = sorted(set(section) - {"matrix", "quaternion_wxyz"})
    if unknown:
        raise StateError(f"unknown field 'orientation.{unknown[0]}' (known: matrix, quaternion_wxyz)")
    if len(section) > 1:
        raise StateError("field 'orientation' must give either 'matrix' or 'quaternion_wxyz', not both")
    try:
        if "quaternion_wxyz" in section:
            return rot.quat_to_matrix(section["quaternion_wxyz"])
        if "matrix" in section:
            R = rot.check_rotation_matrix(section["matrix"], "the matrix")
            return np.array(R, dtype=np.float64)
    except ValueError as exc:
        key = next(iter(section))
        raise StateError(f"field 'orientation.{key}': {exc}") from None
    return lecture_orientation()


def state_from_dict(data):
    """A ViewerState from a dict as written by :func:`state_to_dict`."""
    if not isinstance(data, dict):
        raise StateError(f"a state must be a JSON object, got {type(data).__name__}")
    if data.get("format", STATE_FORMAT) != STATE_FORMAT:
        raise StateError(f"field 'format' must be {STATE_FORMAT!r}, got {data.get('format')!r}")
    if "version" not in data:
        raise StateError(f"field 'version' is missing (this viewer reads version {STATE_VERSION})")
    version = data["version"]
    if type(version) is not int or version != STATE_VERSION:
        raise StateError(f"field 'version' is {version!r}, but this viewer reads version "
                         f"{STATE_VERSION} only")
    sections = CORE_SECTIONS + mode_settings_sections()
    known = ("format", "version", "orientation", *(name for name, _ in CORE_SECTIONS), "mode",
             *(name for name, _ in mode_settings_sections()))
    unknown = sorted(set(data) - set(known))
    if unknown:
        raise StateError(f"unknown field '{unknown[0]}' (known: {', '.join(known)})")
    try:
        loaded = {name: section_from_dict(cls, data.get(name, {}), name) for name, cls in sections}
        mode = Choice(*modes.names())(data.get("mode", modes.DEFAULT), "mode")
    except SettingsError as exc:
        raise StateError(str(exc)) from None
    return ViewerState(orientation=_orientation(data), mode=mode,
                       **{name: loaded[name] for name, _ in CORE_SECTIONS},
                       mode_settings={name: loaded[name] for name, _ in mode_settings_sections()})


# --------------------------------------------------------------------------
# Files
# --------------------------------------------------------------------------

def load_state(path):
    """Read a ViewerState from a JSON file; StateError names the file and the field."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except OSError as exc:
        raise StateError(f"cannot read state file {path}: {exc.strerror or exc}") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise StateError(f"state file {path} is not valid JSON: {exc}") from None
    try:
        return state_from_dict(data)
    except StateError as exc:
        raise StateError(f"state file {path}: {exc}") from None


def write_atomically(path, data: bytes):
    """Write ``data`` to ``path`` via a temporary file and a rename.

    A failed write never leaves a half-written file and never replaces a good
    one.  Raises OSError with the reason.
    """
    path = os.fspath(path)
    directory = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=".tmp-", suffix=os.path.splitext(path)[1])
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; give the usual permissions
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def save_state(state, path):
    """Write ``state`` as pretty JSON, atomically."""
    text = json.dumps(state_to_dict(state), indent=2) + "\n"
    write_atomically(path, text.encode("utf-8"))
