"""The state file: a ViewerState as versioned JSON, and back.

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

This module sits above both viewer.state (the data) and the modes' registry
(viewer.modes), which names each mode's section: the state itself knows no
mode.
"""

import json
import os
import re
from pathlib import Path

import numpy as np

from . import modes
from . import rotations as rot
from .files import read_bounded, write_atomically
from .messages import shown
from .settings import Choice, SettingsError, Vector, section_from_dict, section_to_dict
from .state import CORE_SECTIONS, StateError, ViewerState, lecture_orientation

STATE_FORMAT = "rotation-viewer-state"
STATE_VERSION = 1
STATE_FILE_LIMIT = 1 << 20  # bytes; a state is a few hundred
STATE_NESTING_LIMIT = 8  # a state nests 3 deep (orientation.matrix rows)
NUMBER_DIGITS_LIMIT = 40  # characters of one number literal; json.dumps writes at most 24


def mode_sections():
    """(name in the file, settings dataclass) of every registered mode that has settings."""
    return tuple((mode.name, mode.settings) for mode in modes.REGISTRY.values() if mode.settings)


def state_to_dict(state):
    """A JSON-ready dict of ``state`` (matrix rows as lists of floats)."""
    q = state.given_quaternion()
    orientation = (
        {"quaternion_wxyz": q.tolist()}
        if q is not None
        else {"matrix": np.asarray(state.orientation, dtype=float).tolist()}
    )
    data = {"format": STATE_FORMAT, "version": STATE_VERSION, "orientation": orientation}
    for name, _ in CORE_SECTIONS:
        data[name] = section_to_dict(getattr(state, name))
    data["mode"] = modes.of(state).name
    for name, cls in mode_sections():
        data[name] = section_to_dict(state.settings(cls))
    return data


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
        raise StateError(f"field 'version' is {shown(version)}, but this viewer reads version {STATE_VERSION} only")
    sections = CORE_SECTIONS + mode_sections()
    known = (
        "format",
        "version",
        "orientation",
        *(name for name, _ in CORE_SECTIONS),
        "mode",
        *(name for name, _ in mode_sections()),
    )
    unknown = sorted(set(data) - set(known))
    if unknown:
        raise StateError(f"unknown field '{shown(unknown[0])[1:-1]}' (known: {', '.join(known)})")
    try:
        loaded = {name: section_from_dict(cls, data.get(name, {}), name) for name, cls in sections}
        mode = Choice(*modes.names())(data.get("mode", modes.DEFAULT), "mode")
    except SettingsError as exc:
        raise StateError(str(exc)) from None
    orientation, quaternion = _orientation(data)
    return ViewerState(
        orientation=orientation,
        quaternion_wxyz=quaternion,
        mode=mode,
        **{name: loaded[name] for name, _ in CORE_SECTIONS},
        mode_settings={cls: loaded[name] for name, cls in mode_sections()},
    )


# --------------------------------------------------------------------------
# Files
# --------------------------------------------------------------------------


def _number(text, kind):
    if len(text) > NUMBER_DIGITS_LIMIT:
        raise StateError(
            f"the number {shown(text)[1:-1]} has {len(text):,} characters; a state's numbers "
            f"have at most {NUMBER_DIGITS_LIMIT}"
        )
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
        return json.loads(
            text,
            parse_int=lambda t: _number(t, int),
            parse_float=lambda t: _number(t, float),
            object_pairs_hook=_unique_keys,
        )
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
        raise StateError(
            f"state file {path} is not valid JSON: it is not UTF-8 text ({exc.reason} at byte {exc.start})"
        ) from None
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
    raise StateError(
        f"no state file and no example named {shown(text)}; the examples are "
        f"{', '.join(example_names())} (or give a path to a .json file)"
    )


def save_state(state, path):
    """Write ``state`` as pretty JSON, atomically (see viewer.files)."""
    text = json.dumps(state_to_dict(state), indent=2) + "\n"
    write_atomically(path, text.encode("utf-8"))
