"""ViewerState: everything a frame shows, and nothing else; saved as versioned JSON.

The renderer draws a ViewerState; the window, the panels, the command line
and lesson scripts change one.  The file format:

    {"format": "rotation-viewer-state", "version": 1,
     "orientation": {"matrix": [[...], [...], [...]]},   # or {"quaternion_wxyz": [w, x, y, z]}
     "camera":  {"azimuth_deg": 35, "elevation_deg": 20, "distance": 4.6, ...},
     "display": {"show_global_axes": true, ...},
     "euler":   {"order": "ZYX", "intrinsic": true, "angles_deg": [30, 30, 0]},
     "mode": "explore"}

"version" is required; every other section and field is optional on load
(defaults fill in).  An unknown field, a wrong type or an out-of-range value
is an error that names the field.
"""

import dataclasses
import json
import math
import os
import tempfile
from dataclasses import dataclass, field

import numpy as np

from . import rotations as rot

STATE_FORMAT = "rotation-viewer-state"
STATE_VERSION = 1
MODES = ("explore",)
BACKGROUNDS = ("light", "dark")
MSAA_CHOICES = (0, 2, 4, 8, 16)  # more than the GPU offers is clamped to what it offers
UI_SCALE_RANGE = (0.5, 4.0)      # the text-size slider, the +/- keys and --ui-scale share it


class StateError(ValueError):
    """A state file or dict that cannot be used; the message names the field."""


@dataclass
class Camera:
    """Orbit camera around ``target`` (see viewer.camera.orbit_eye)."""
    azimuth_deg: float = 35.0      # about world y, from +z towards +x
    elevation_deg: float = 20.0    # above the x-z plane
    distance: float = 4.6          # from the target, world units
    target: tuple = (0.0, 0.0, 0.0)
    fovy_deg: float = 45.0         # gluPerspective(45, ...) as in the lecture
    near: float = 0.1
    far: float = 100.0


@dataclass
class Display:
    """What is drawn, and how."""
    show_global_axes: bool = True  # world x/y/z in red/green/blue
    show_local_axes: bool = True   # the object's own frame, thinner
    show_grid: bool = True         # the x-z ground grid
    show_cubes: bool = True        # the lecture's four cubes
    background: str = "light"      # "light" projects best in a lit room
    msaa_samples: int = 4          # anti-aliasing; clamped to what the GPU offers
    ui_scale: float = 1.0          # panel text size: 2.0 for the back of a lecture hall


@dataclass
class EulerSettings:
    """How the panels write the orientation as Euler angles.

    ``angles_deg`` are the angles the Euler panel shows.  They matter where
    the matrix alone cannot tell them apart: at gimbal lock (40, 90, 25) and
    (15, 90, 0) are one matrix.  On load they are used only if they give the
    orientation's matrix; otherwise the matrix wins.
    """
    order: str = "ZYX"
    intrinsic: bool = True
    angles_deg: tuple = None


def lecture_orientation():
    """The lecture's practice angles: ZYX Euler, z = 30 deg, y = 30 deg, x = 0."""
    return rot.euler_to_matrix(np.radians([30.0, 30.0, 0.0]), "ZYX")


@dataclass
class ViewerState:
    """The one input of a frame."""
    orientation: np.ndarray = field(default_factory=lecture_orientation)  # (3, 3) rotation
    camera: Camera = field(default_factory=Camera)
    display: Display = field(default_factory=Display)
    euler: EulerSettings = field(default_factory=EulerSettings)
    mode: str = "explore"

    def copy(self):
        return state_from_dict(state_to_dict(self))


# --------------------------------------------------------------------------
# dict <-> state, with field-naming validation
# --------------------------------------------------------------------------

def state_to_dict(state):
    """A JSON-ready dict of ``state`` (matrix rows as lists of floats)."""
    return {
        "format": STATE_FORMAT,
        "version": STATE_VERSION,
        "orientation": {"matrix": np.asarray(state.orientation, dtype=float).tolist()},
        "camera": {**dataclasses.asdict(state.camera), "target": list(state.camera.target)},
        "display": dataclasses.asdict(state.display),
        "euler": {"order": state.euler.order, "intrinsic": state.euler.intrinsic,
                  **({"angles_deg": [float(a) for a in state.euler.angles_deg]}
                     if state.euler.angles_deg is not None else {})},
        "mode": state.mode,
    }


def _number(value, name, *, low=-math.inf, high=math.inf, low_open=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise StateError(f"field '{name}' must be a finite number, got {value!r}")
    if value < low or value > high or (low_open and value == low):
        bound = f"> {low}" if low_open else f">= {low}"
        raise StateError(f"field '{name}' must be {bound} and <= {high}, got {value!r}")
    return float(value)


def _boolean(value, name):
    if not isinstance(value, bool):
        raise StateError(f"field '{name}' must be true or false, got {value!r}")
    return value


def _choice(value, name, choices):
    if value not in choices:
        raise StateError(f"field '{name}' must be one of {', '.join(map(repr, choices))}, got {value!r}")
    return value


def _section(data, name, known):
    section = data.get(name, {})
    if not isinstance(section, dict):
        raise StateError(f"field '{name}' must be an object, got {type(section).__name__}")
    unknown = sorted(set(section) - set(known))
    if unknown:
        raise StateError(f"unknown field '{name}.{unknown[0]}' (known: {', '.join(known)})")
    return section


def _orientation(data):
    section = _section(data, "orientation", ("matrix", "quaternion_wxyz"))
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


def _camera(data):
    section = _section(data, "camera", [f.name for f in dataclasses.fields(Camera)])
    c = Camera()
    get = section.get
    c.azimuth_deg = _number(get("azimuth_deg", c.azimuth_deg), "camera.azimuth_deg")
    c.elevation_deg = _number(get("elevation_deg", c.elevation_deg), "camera.elevation_deg",
                              low=-89.9, high=89.9)
    c.distance = _number(get("distance", c.distance), "camera.distance", low=0.0, high=1e4, low_open=True)
    target = get("target", list(c.target))
    if not isinstance(target, (list, tuple)) or len(target) != 3:
        raise StateError(f"field 'camera.target' must be a list of 3 numbers, got {target!r}")
    c.target = tuple(_number(v, f"camera.target[{i}]") for i, v in enumerate(target))
    c.fovy_deg = _number(get("fovy_deg", c.fovy_deg), "camera.fovy_deg", low=1.0, high=170.0)
    c.near = _number(get("near", c.near), "camera.near", low=0.0, high=1e4, low_open=True)
    c.far = _number(get("far", c.far), "camera.far", low=c.near, high=1e6, low_open=True)
    return c


def _display(data):
    section = _section(data, "display", [f.name for f in dataclasses.fields(Display)])
    d = Display()
    for flag in ("show_global_axes", "show_local_axes", "show_grid", "show_cubes"):
        setattr(d, flag, _boolean(section.get(flag, getattr(d, flag)), f"display.{flag}"))
    d.background = _choice(section.get("background", d.background), "display.background", BACKGROUNDS)
    samples = section.get("msaa_samples", d.msaa_samples)
    if type(samples) is not int or samples not in MSAA_CHOICES:
        raise StateError(f"field 'display.msaa_samples' must be one of "
                         f"{', '.join(map(str, MSAA_CHOICES))}, got {samples!r}")
    d.msaa_samples = samples
    d.ui_scale = _number(section.get("ui_scale", d.ui_scale), "display.ui_scale", low=UI_SCALE_RANGE[0],
                         high=UI_SCALE_RANGE[1])
    return d


def _euler(data):
    section = _section(data, "euler", ("order", "intrinsic", "angles_deg"))
    e = EulerSettings()
    e.order = _choice(section.get("order", e.order), "euler.order", rot.EULER_ORDERS)
    e.intrinsic = _boolean(section.get("intrinsic", e.intrinsic), "euler.intrinsic")
    angles = section.get("angles_deg")
    if angles is not None:
        if not isinstance(angles, (list, tuple)) or len(angles) != 3:
            raise StateError(f"field 'euler.angles_deg' must be a list of 3 numbers, got {angles!r}")
        e.angles_deg = tuple(_number(v, f"euler.angles_deg[{i}]") for i, v in enumerate(angles))
    return e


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
    known = ("format", "version", "orientation", "camera", "display", "euler", "mode")
    unknown = sorted(set(data) - set(known))
    if unknown:
        raise StateError(f"unknown field '{unknown[0]}' (known: {', '.join(known)})")
    return ViewerState(orientation=_orientation(data), camera=_camera(data), display=_display(data),
                       euler=_euler(data), mode=_choice(data.get("mode", "explore"), "mode", MODES))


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
