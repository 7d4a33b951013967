"""ViewerState: everything a frame shows, and nothing else; saved as versioned JSON.

The current mode (viewer.modes) turns a ViewerState into a scene description
for the renderer; the window, the panels, the command line and lesson
scripts change one.  The file format:

    {"format": "rotation-viewer-state", "version": 1,
     "orientation": {"matrix": [[...], [...], [...]]},   # or {"quaternion_wxyz": [w, x, y, z]}
     "camera":  {"azimuth_deg": 65, "elevation_deg": 20, "distance": 4.6, ...},
     "display": {"show_global_axes": true, ...},
     "euler":   {"order": "ZYX", "intrinsic": true, "angles_deg": [30, 30, 0]},
     "mode": "explore",
     "explore": {"playing": false, ...}}                  # one section per mode with settings

"version" is required; every other section and field is optional on load
(defaults fill in).  An unknown field, a wrong type or an out-of-range value
is an error that names the field.  Reading is bounded: a state file is a
regular file of at most ``STATE_FILE_LIMIT`` bytes, nested at most
``STATE_NESTING_LIMIT`` deep, its numbers JSON numbers of at most
``NUMBER_DIGITS_LIMIT`` characters, each key once per object.
"""

import dataclasses
import json
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import modes
from . import rotations as rot
from .files import read_bounded, write_atomically
from .messages import shown
from .antialiasing import ANTIALIASING_CHOICES
from .settings import (Boolean, Choice, Number, Optional, SettingsError, Vector, section_from_dict,
                       section_to_dict, setting)

STATE_FORMAT = "rotation-viewer-state"
STATE_VERSION = 1
STATE_FILE_LIMIT = 1 << 20     # bytes; a state is a few hundred
STATE_NESTING_LIMIT = 8        # a state nests 3 deep (orientation.matrix rows)
NUMBER_DIGITS_LIMIT = 40       # characters of one number literal; json.dumps writes at most 24
BACKGROUNDS = ("light", "dark")
MSAA_CHOICES = (0, 2, 4, 8, 16)  # more than the GPU offers is clamped to what it offers
UI_SCALE_RANGE = (0.5, 4.0)      # the text-size slider, the +/- keys and --ui-scale share it


class StateError(SettingsError):
    """A state file or dict that cannot be used; the message names the field."""


@dataclass
class Camera:
    """Orbit camera around ``target`` (see viewer.camera.orbit_eye)."""
    azimuth_deg: float = setting(65.0, Number(-1e6, 1e6))               # about world y, from +z towards +x;
    # 65 / 20: all four cubes show at the lecture's orientation, at ZYX pitch 90 and at the identity
    elevation_deg: float = setting(20.0, Number(-89.9, 89.9))           # above the x-z plane
    distance: float = setting(4.6, Number(0.0, 1e4, low_open=True))     # from the target, world units
    target: tuple = setting((0.0, 0.0, 0.0), Vector(3, Number(-1e4, 1e4)))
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
    antialiasing: str = setting("auto", Choice(*ANTIALIASING_CHOICES))  # "when still" on software GL (viewer/antialiasing.py)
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
    #: False: the panels read the angles in their canonical ranges (middle angle in [-90, 90], or [0, 180]
    #: for proper orders; the others in (-180, 180]), as a textbook prints them.  True: unwrapped,
    #: continuous with the angles shown before (an animation past 180 reads 181).
    unwrapped: bool = setting(False, Boolean())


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
    #: The unit quaternion (w, x, y, z) a state file gave for the orientation, or None.  q and -q are
    #: one matrix: this keeps the file's sign, which the panels show (and a save writes) while it gives
    #: the orientation.
    quaternion_wxyz: tuple = None

    def given_quaternion(self):
        """:attr:`quaternion_wxyz` as an array when it still gives the orientation, else None."""
        if self.quaternion_wxyz is None:
            return None
        q = np.asarray(self.quaternion_wxyz, dtype=np.float64)
        return q if np.abs(rot.quat_to_matrix(q) - self.orientation).max() < 1e-12 else None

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
    q = state.given_quaternion()
    orientation = ({"quaternion_wxyz": q.tolist()} if q is not None else
                   {"matrix": np.asarray(state.orientation, dtype=float).tolist()})
    data = {"format": STATE_FORMAT, "version": STATE_VERSION, "orientation": orientation}
    for name, _ in CORE_SECTIONS:
        data[name] = section_to_dict(getattr(state, name))
    data["mode"] = state.mode
    for name, _ in mode_settings_sections():
        data[name] = section_to_dict(state.mode_settings[name])
    return data


def fingerprint(state):
    """A hashable value that is equal for two states exactly when every field of them is.

    The session keys its scene description on it (a frame whose state did
    not change reuses the last one), so it is made every frame: it reads
    the fields and copies nothing but the matrix's 72 bytes.  0.0 and -0.0
    count as equal, as they do in the state file's numbers.
    """
    parts = [np.asarray(state.orientation, dtype=np.float64).tobytes(), state.mode]
    for name, _ in CORE_SECTIONS:
        parts.append(_section_values(getattr(state, name)))
    for name in sorted(state.mode_settings):
        parts.append((name, _section_values(state.mode_settings[name])))
    return tuple(parts)


def _section_values(section):
    return tuple(_frozen(getattr(section, name)) for name in _field_names(type(section)))


_FIELD_NAMES = {}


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


_QUATERNION = Vector(4)
_MATRIX = Vector(3, Vector(3))


def _orientation(data):
    """(R, q) of the section 'orientation': exactly one quaternion or one 3x3 matrix; q is the unit
    quaternion given (w, x, y, z, its sign kept), or None for a matrix."""
    section = data.get("orientation", {})
    if not isinstance(section, dict):
        raise StateError(f"field 'orientation' must be an object, got {type(section).__name__}")
    unknown = sorted(set(section) - {"matrix", "quaternion_wxyz"})
    if unknown:
        raise StateError(f"unknown field 'orientation.{shown(unknown[0])[1:-1]}' (known: matrix, quaternion_wxyz)")
    if len(section) > 1:
        raise StateError("field 'orientation' must give either 'matrix' or 'quaternion_wxyz', not both")
    if not section:
        return lecture_orientation(), None
    key = next(iter(section))
    check = _QUATERNION if key == "quaternion_wxyz" else _MATRIX
    try:
        values = np.array(check(section[key], f"orientation.{key}"), dtype=np.float64)
        if key == "quaternion_wxyz":
            q = rot.quat_normalize(values)
            return rot.quat_to_matrix(q), tuple(float(v) for v in q)
        return rot.check_rotation_matrix(values, "the matrix"), None
    except SettingsError as exc:
        raise StateError(str(exc)) from None
    except ValueError as exc:
        raise StateError(f"field 'orientation.{key}': {exc}") from None


def state_from_dict(data):
    """A ViewerState from a dict as written by :func:`state_to_dict`."""
    if not isinstance(data, dict):
        raise StateError(f"a state must be a JSON object, got {type(data).__name__}")
    if data.get("format", STATE_FORMAT) != STATE_FORMAT:
        raise StateError(f"field 'format' must be {STATE_FORMAT!r}, got {shown(data.get('format'))}")
    if "version" not in data:
        raise StateError(f"field 'version' is missing (this viewer reads version {STATE_VERSION})")
    version = data["version"]
    if type(version) is not int or version != STATE_VERSION:
        raise StateError(f"field 'version' is {shown(version)}, but this viewer reads version "
                         f"{STATE_VERSION} only")
    sections = CORE_SECTIONS + mode_settings_sections()
    known = ("format", "version", "orientation", *(name for name, _ in CORE_SECTIONS), "mode",
             *(name for name, _ in mode_settings_sections()))
    unknown = sorted(set(data) - set(known))
    if unknown:
        raise StateError(f"unknown field '{shown(unknown[0])[1:-1]}' (known: {', '.join(known)})")
    try:
        loaded = {name: section_from_dict(cls, data.get(name, {}), name) for name, cls in sections}
        mode = Choice(*modes.names())(data.get("mode", modes.DEFAULT), "mode")
    except SettingsError as exc:
        raise StateError(str(exc)) from None
    orientation, quaternion = _orientation(data)
    return ViewerState(orientation=orientation, quaternion_wxyz=quaternion, mode=mode,
                       **{name: loaded[name] for name, _ in CORE_SECTIONS},
                       mode_settings={name: loaded[name] for name, _ in mode_settings_sections()})


# --------------------------------------------------------------------------
# Files
# --------------------------------------------------------------------------

def _number(text, kind):
    if len(text) > NUMBER_DIGITS_LIMIT:
        raise StateError(f"the number {shown(text)[1:-1]} has {len(text):,} characters; a state's numbers "
                         f"have at most {NUMBER_DIGITS_LIMIT}")
    return kind(text)


def _unique_keys(pairs):
    data = {}
    for key, value in pairs:
        if key in data:
            raise StateError(f"the key {shown(key)} appears twice in one object")
        data[key] = value
    return data


# A string, or an unterminated one up to the end (so a lone quote never makes the match backtrack: linear).
_JSON_STRING = re.compile(r'"(?:[^"\\]|\\.)*(?:"|\\?\Z)', re.DOTALL)


def _nesting_depth(text):
    """How deep the arrays and objects of the JSON ``text`` nest (brackets inside strings do not count)."""
    skeleton = np.frombuffer(_JSON_STRING.sub("", text).encode("utf-8"), dtype=np.uint8)
    steps = np.isin(skeleton, (ord("["), ord("{"))).astype(np.int64) - np.isin(skeleton, (ord("]"), ord("}")))
    return int(np.cumsum(steps).max(initial=0))


def parse_state_json(text):
    """The JSON value of ``text``, within the bounds of a state file; StateError otherwise."""
    depth = _nesting_depth(text)
    if depth > STATE_NESTING_LIMIT:
        raise StateError(f"it nests {depth:,} levels deep; a state nests at most {STATE_NESTING_LIMIT}")
    try:
        return json.loads(text, parse_int=lambda t: _number(t, int), parse_float=lambda t: _number(t, float),
                          object_pairs_hook=_unique_keys)
    except json.JSONDecodeError as exc:
        raise StateError(f"it is not valid JSON: {exc}") from None


def load_state(path):
    """Read a ViewerState from a JSON file; StateError names the file and the field."""
    try:
        raw = read_bounded(path, STATE_FILE_LIMIT, "state file")
    except OSError as exc:
        raise StateError(f"cannot read state file {path}: {exc.strerror or exc}") from None
    try:
        text = raw.decode("utf-8-sig")  # Windows editors may put a byte-order mark first
    except UnicodeDecodeError as exc:
        raise StateError(f"state file {path} is not valid JSON: it is not UTF-8 text ({exc.reason} "
                         f"at byte {exc.start})") from None
    try:
        return state_from_dict(parse_state_json(text))
    except StateError as exc:
        raise StateError(f"state file {path}: {exc}") from None


#: The example states of the lecture's situations, shipped with the viewer: ``--state NAME`` opens one.
EXAMPLES_DIR = Path(__file__).resolve().parent / "states"


def example_names():
    """The names of the shipped example states (``gimbal-lock``, ...), sorted."""
    return tuple(sorted(p.stem for p in EXAMPLES_DIR.glob("*.json")))


def resolve_state_path(name_or_path):
    """The file ``--state`` means: an existing path as it is, else the shipped example of that name.

    A name that is neither is returned as it is when it looks like a path (the
    window saves a new state file there); otherwise StateError lists the examples.
    """
    text = os.fspath(name_or_path)
    if os.path.exists(text):
        return text
    if text in example_names():
        return str(EXAMPLES_DIR / f"{text}.json")
    if text.endswith(".json") or os.sep in text or (os.altsep and os.altsep in text):
        return text
    raise StateError(f"no state file and no example named {shown(text)}; the examples are "
                     f"{', '.join(example_names())} (or give a path to a .json file)")


def save_state(state, path):
    """Write ``state`` as pretty JSON, atomically (see viewer.files)."""
    text = json.dumps(state_to_dict(state), indent=2) + "\n"
    write_atomically(path, text.encode("utf-8"))
