"""viewer.state: ViewerState, its versioned JSON form, and the field-naming validation.

Expected matrices are written out here in numpy (not computed with
viewer.rotations), so a convention mistake there cannot hide in the oracle.
"""

import copy
import json
import math
import re

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from rotation_helpers import elementary
from viewer import modes
from viewer.modes.explore import ExploreSettings
from viewer.state import Camera, Display, EulerSettings, StateError, ViewerState
from viewer.state_file import STATE_FORMAT, STATE_VERSION, load_state, save_state, state_from_dict, state_to_dict


def rz(deg):
    return elementary("Z", math.radians(deg))


def ry(deg):
    return elementary("Y", math.radians(deg))


def quat_matrix(w, x, y, z):
    """The textbook matrix of the unit quaternion (w, x, y, z)."""
    n = math.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def assert_states_equal(a, b):
    assert a.orientation.dtype == b.orientation.dtype == np.float64
    assert a.orientation.shape == (3, 3)
    assert a.orientation.tobytes() == b.orientation.tobytes(), "orientation not equal to the bit"
    assert a.camera == b.camera
    assert a.display == b.display
    assert a.euler == b.euler
    assert modes.of(a) is modes.of(b)  # a state that names no mode is in the default one


def odd_state():
    """A state with no default left and numbers that do not round nicely."""
    s = ViewerState()
    s.orientation = quat_matrix(0.3, -0.5, 0.7, 0.1)
    s.camera = Camera(
        azimuth_deg=-123.456789012345678,
        elevation_deg=math.pi * 10,
        distance=1 / 3,
        target=(0.1, -0.2, 1e-300),
        fovy_deg=33.3,
        near=0.01,
        far=55.5,
    )
    s.display = Display(
        show_global_axes=False,
        show_local_axes=True,
        show_grid=False,
        show_cubes=False,
        background="dark",
        msaa_samples=8,
    )
    s.euler = EulerSettings(order="ZXZ", intrinsic=False)
    return s


# --------------------------------------------------------------------------
# Defaults
# --------------------------------------------------------------------------


def test_default_orientation_is_the_lectures_zyx_30_30_0():
    R = ViewerState().orientation
    assert R.shape == (3, 3)
    np.testing.assert_allclose(R, rz(30) @ ry(30), rtol=0, atol=1e-15)


def test_default_camera_display_and_euler():
    s = ViewerState()
    assert s.camera.fovy_deg == 45.0  # gluPerspective(45, ...) as in the lecture
    assert s.camera.target == (0.0, 0.0, 0.0)
    assert s.camera.distance > 0 and -89.9 <= s.camera.elevation_deg <= 89.9
    assert 0 < s.camera.near < s.camera.far
    assert (s.display.show_global_axes, s.display.show_local_axes, s.display.show_grid, s.display.show_cubes) == (
        True,
        True,
        True,
        True,
    )
    assert s.display.background == "light"
    assert s.euler == EulerSettings(order="ZYX", intrinsic=True)
    assert s.mode is None and modes.of(s).name == "explore"  # no mode named: the registry's default


def test_every_section_is_optional_on_load():
    assert_states_equal(state_from_dict({"version": STATE_VERSION}), ViewerState())
    assert_states_equal(
        state_from_dict(
            {"format": STATE_FORMAT, "version": 1, "camera": {}, "display": {}, "euler": {}, "orientation": {}}
        ),
        ViewerState(),
    )


def test_a_partial_section_keeps_the_other_defaults():
    s = state_from_dict({"version": 1, "camera": {"distance": 7}, "display": {"show_grid": False}})
    assert s.camera == Camera(distance=7.0)
    assert s.display == Display(show_grid=False)


def test_default_states_do_not_share_mutable_parts():
    a, b = ViewerState(), ViewerState()
    a.orientation[0, 0] = 5.0
    a.camera.distance = 99.0
    assert b.orientation[0, 0] != 5.0 and b.camera.distance != 99.0


def test_copy_is_equal_and_independent():
    original = odd_state()
    duplicate = original.copy()
    assert_states_equal(duplicate, original)
    duplicate.orientation[:] = np.eye(3)
    duplicate.camera.distance = 2.0
    assert original.camera.distance == 1 / 3
    assert not np.array_equal(original.orientation, np.eye(3))


# --------------------------------------------------------------------------
# Round trips
# --------------------------------------------------------------------------


def test_save_then_load_is_exact(tmp_path):
    state = odd_state()
    save_state(state, tmp_path / "state.json")
    assert_states_equal(load_state(tmp_path / "state.json"), state)


def test_save_then_load_accepts_str_paths(tmp_path):
    path = str(tmp_path / "state.json")
    save_state(ViewerState(), path)
    assert_states_equal(load_state(path), ViewerState())


def test_saving_twice_gives_the_same_file(tmp_path):
    save_state(odd_state(), tmp_path / "a.json")
    save_state(load_state(tmp_path / "a.json"), tmp_path / "b.json")
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()


unit = st.floats(-1, 1, allow_nan=False, allow_infinity=False)


@given(
    st.tuples(unit, unit, unit, unit).filter(lambda q: sum(c * c for c in q) > 1e-6),
    st.floats(-1e3, 1e3, allow_nan=False),
    st.floats(-89.9, 89.9),
    st.floats(1e-3, 1e4),
)
def test_dict_json_round_trip_is_exact(q, azimuth, elevation, distance):
    state = ViewerState(orientation=quat_matrix(*q))
    state.camera.azimuth_deg, state.camera.elevation_deg, state.camera.distance = azimuth, elevation, distance
    text = json.dumps(state_to_dict(state), indent=2)
    assert_states_equal(state_from_dict(json.loads(text)), state)


def test_state_to_dict_does_not_change_the_state():
    state = odd_state()
    before = copy.deepcopy(state)
    data = state_to_dict(state)
    data["camera"]["distance"] = 1000.0
    data["orientation"]["matrix"][0][0] = 7.0
    assert_states_equal(state, before)


# --------------------------------------------------------------------------
# The file format
# --------------------------------------------------------------------------


def test_file_is_pretty_json_with_format_and_version(tmp_path):
    save_state(ViewerState(), tmp_path / "state.json")
    text = (tmp_path / "state.json").read_text(encoding="utf-8")
    data = json.loads(text)
    assert isinstance(data, dict)
    assert list(data)[:2] == ["format", "version"], "format and version should head the file"
    assert data["format"] == STATE_FORMAT == "rotation-viewer-state"
    assert data["version"] == STATE_VERSION == 1 and type(data["version"]) is int
    assert set(data) == {
        "format",
        "version",
        "orientation",
        "camera",
        "display",
        "euler",
        "mode",
        "explore",
        "gimbal",
        "interpolate",
        "space",
    }
    assert text.endswith("\n")
    lines = text.splitlines()
    assert len(lines) > 20, "not pretty-printed"
    assert lines[0] == "{" and lines[1].startswith('  "format"'), lines[:2]
    assert np.array(data["orientation"]["matrix"]).shape == (3, 3)


def test_quaternion_form_of_orientation_loads():
    c, s = math.cos(math.radians(45)), math.sin(math.radians(45))
    state = state_from_dict({"version": 1, "orientation": {"quaternion_wxyz": [c, 0, 0, s]}})
    np.testing.assert_allclose(state.orientation, rz(90), rtol=0, atol=1e-15)
    assert state.orientation.dtype == np.float64


@pytest.mark.parametrize("q", [[0.3, -0.5, 0.7, 0.1], [-0.3, 0.5, -0.7, -0.1], [2.0, 0, 0, 0], [0, 0, 0, 5]])
def test_quaternions_are_normalised_and_sign_free(q):
    state = state_from_dict({"version": 1, "orientation": {"quaternion_wxyz": q}})
    np.testing.assert_allclose(state.orientation, quat_matrix(*q), rtol=0, atol=1e-14)


def test_a_quaternion_state_file_keeps_its_sign_and_saves_as_a_matrix_once_the_orientation_moves(tmp_path):
    path = tmp_path / "q.json"
    path.write_text(
        json.dumps({"format": STATE_FORMAT, "version": 1, "orientation": {"quaternion_wxyz": [-2, 0, 0, 0]}}),
        encoding="utf-8",
    )
    state = load_state(path)
    np.testing.assert_array_equal(state.orientation, np.eye(3))
    assert state.quaternion_wxyz == (-1.0, 0.0, 0.0, 0.0)  # unit, and its sign (the other of q and -q) kept
    save_state(state, tmp_path / "q2.json")
    saved = json.loads((tmp_path / "q2.json").read_text(encoding="utf-8"))
    assert saved["orientation"] == {"quaternion_wxyz": [-1.0, 0.0, 0.0, 0.0]}
    state.orientation = rz(30)  # the file's quaternion no longer gives it: the matrix is saved
    save_state(state, tmp_path / "m.json")
    saved = json.loads((tmp_path / "m.json").read_text(encoding="utf-8"))
    assert saved["orientation"] == {"matrix": rz(30).tolist()}


def test_a_slightly_noisy_rotation_matrix_is_accepted():
    noisy = (rz(30) + 1e-9).tolist()
    loaded = state_from_dict({"version": 1, "orientation": {"matrix": noisy}}).orientation
    np.testing.assert_array_equal(loaded, noisy)


# --------------------------------------------------------------------------
# Validation: every error names its field
# --------------------------------------------------------------------------

NAN = float("nan")
ROT = rz(30).tolist()

# (changes to a valid version-1 dict, the field the message must name in quotes)
BAD = [
    ({"format": "something-else"}, "format"),
    ({"version": 2}, "version"),
    ({"version": 0}, "version"),
    ({"version": "1"}, "version"),
    ({"version": True}, "version"),
    ({"version": None}, "version"),
    ({"colour": "red"}, "colour"),
    ({"mode": "edit"}, "mode"),
    ({"orientation": [1, 0, 0, 0]}, "orientation"),
    ({"orientation": {"matrix": ROT, "quaternion_wxyz": [1, 0, 0, 0]}}, "orientation"),
    ({"orientation": {"euler": [1, 2, 3]}}, "orientation.euler"),
    ({"orientation": {"matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 2]]}}, "orientation.matrix"),
    ({"orientation": {"matrix": [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}}, "orientation.matrix"),
    ({"orientation": {"matrix": [[1, 0], [0, 1]]}}, "orientation.matrix"),
    ({"orientation": {"matrix": [[1, 0, 0], [0, 1, 0], [0, 0, NAN]]}}, "orientation.matrix"),
    ({"orientation": {"matrix": "identity"}}, "orientation.matrix"),
    ({"orientation": {"quaternion_wxyz": [0, 0, 0, 0]}}, "orientation.quaternion_wxyz"),
    ({"orientation": {"quaternion_wxyz": [1, 0, 0]}}, "orientation.quaternion_wxyz"),
    ({"orientation": {"quaternion_wxyz": [1, 0, 0, NAN]}}, "orientation.quaternion_wxyz"),
    ({"orientation": {"quaternion_wxyz": ["a", 0, 0, 0]}}, "orientation.quaternion_wxyz"),
    ({"camera": "far away"}, "camera"),
    ({"camera": {"zoom": 2}}, "camera.zoom"),
    ({"camera": {"azimuth_deg": "north"}}, "camera.azimuth_deg"),
    ({"camera": {"azimuth_deg": True}}, "camera.azimuth_deg"),
    ({"camera": {"azimuth_deg": NAN}}, "camera.azimuth_deg"),
    ({"camera": {"azimuth_deg": float("inf")}}, "camera.azimuth_deg"),
    ({"camera": {"elevation_deg": 90}}, "camera.elevation_deg"),
    ({"camera": {"elevation_deg": -90}}, "camera.elevation_deg"),
    ({"camera": {"distance": -1}}, "camera.distance"),
    ({"camera": {"distance": 0}}, "camera.distance"),
    ({"camera": {"distance": None}}, "camera.distance"),
    ({"camera": {"target": [0, 0]}}, "camera.target"),
    ({"camera": {"target": "origin"}}, "camera.target"),
    ({"camera": {"target": [0, 0, "z"]}}, "camera.target[2]"),
    ({"camera": {"fovy_deg": 0}}, "camera.fovy_deg"),
    ({"camera": {"fovy_deg": 180}}, "camera.fovy_deg"),
    ({"camera": {"near": 0}}, "camera.near"),
    ({"camera": {"near": 10, "far": 5}}, "camera.far"),
    ({"camera": {"far": 0.1}}, "camera.far"),
    ({"display": []}, "display"),
    ({"display": {"wireframe": True}}, "display.wireframe"),
    ({"display": {"show_grid": 1}}, "display.show_grid"),
    ({"display": {"show_cubes": "yes"}}, "display.show_cubes"),
    ({"display": {"show_global_axes": None}}, "display.show_global_axes"),
    ({"display": {"show_local_axes": 0}}, "display.show_local_axes"),
    ({"display": {"background": "blue"}}, "display.background"),
    ({"display": {"msaa_samples": 32}}, "display.msaa_samples"),
    ({"display": {"msaa_samples": -1}}, "display.msaa_samples"),
    ({"display": {"msaa_samples": 4.0}}, "display.msaa_samples"),
    ({"display": {"msaa_samples": True}}, "display.msaa_samples"),
    ({"euler": "ZYX"}, "euler"),
    ({"euler": {"order": "zyx"}}, "euler.order"),
    ({"euler": {"order": "XXY"}}, "euler.order"),
    ({"euler": {"intrinsic": "yes"}}, "euler.intrinsic"),
    ({"euler": {"degrees": True}}, "euler.degrees"),
]


@pytest.mark.parametrize("changes, field", BAD, ids=[f"{field}-{i}" for i, (_, field) in enumerate(BAD)])
def test_validation_error_names_the_field(changes, field):
    data = {"format": STATE_FORMAT, "version": STATE_VERSION, **changes}
    with pytest.raises(StateError) as caught:
        state_from_dict(data)
    assert re.search(rf"'{re.escape(field)}(\[\d+\])*'", str(caught.value)), (
        f"{str(caught.value)!r} does not name '{field}'"
    )
    assert "\n" not in str(caught.value)


def test_every_good_field_passes_the_same_validation():
    """The table above is not passing by accident: each field takes a good value."""
    good = {
        "format": STATE_FORMAT,
        "version": 1,
        "mode": "explore",
        "orientation": {"matrix": ROT},
        "camera": {
            "azimuth_deg": -400,
            "elevation_deg": 89.9,
            "distance": 1e-3,
            "target": [1, 2, 3],
            "fovy_deg": 170,
            "near": 1,
            "far": 2,
        },
        "display": {
            "show_global_axes": False,
            "show_local_axes": False,
            "show_grid": False,
            "show_cubes": False,
            "background": "dark",
            "msaa_samples": 16,
        },
        "euler": {"order": "YZY", "intrinsic": False},
    }
    state = state_from_dict(good)
    assert state.camera.target == (1.0, 2.0, 3.0) and state.camera.far == 2.0
    assert state.display.msaa_samples == 16 and state.euler.order == "YZY"


def test_missing_version_says_so():
    with pytest.raises(StateError, match=r"'version' is missing"):
        state_from_dict({"format": STATE_FORMAT, "camera": {}})


def test_unknown_version_names_the_version_it_reads():
    with pytest.raises(StateError) as caught:
        state_from_dict({"format": STATE_FORMAT, "version": 7})
    message = str(caught.value)
    assert "'version'" in message and "7" in message and str(STATE_VERSION) in message


def test_matrix_error_says_it_is_not_a_rotation_matrix():
    with pytest.raises(StateError, match="not a rotation matrix"):
        state_from_dict({"version": 1, "orientation": {"matrix": [[2, 0, 0], [0, 1, 0], [0, 0, 1]]}})


def test_both_matrix_and_quaternion_are_refused():
    with pytest.raises(StateError) as caught:
        state_from_dict({"version": 1, "orientation": {"matrix": ROT, "quaternion_wxyz": [1, 0, 0, 0]}})
    message = str(caught.value)
    assert "'orientation'" in message and "matrix" in message and "quaternion_wxyz" in message


@pytest.mark.parametrize("value", [[], [1, 2], "state", 3, 1.5, None, True])
def test_not_an_object_is_refused(value):
    with pytest.raises(StateError, match="JSON object"):
        state_from_dict(value)


@pytest.mark.parametrize("text", ["[]", '"state"', "3", "null"])
def test_not_an_object_file_is_refused(tmp_path, text):
    path = tmp_path / "state.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(StateError) as caught:
        load_state(path)
    assert "JSON object" in str(caught.value) and str(path) in str(caught.value)


# --------------------------------------------------------------------------
# Files that cannot be read
# --------------------------------------------------------------------------


@pytest.mark.parametrize("content", [b"", b'{"version": 1,', b"{'version': 1}", b"\xff\xfe\x00garbage"])
def test_malformed_file_names_the_file_and_the_problem(tmp_path, content):
    path = tmp_path / "broken.json"
    path.write_bytes(content)
    with pytest.raises(StateError) as caught:
        load_state(path)
    message = str(caught.value)
    assert str(path) in message and "not valid JSON" in message


def test_field_errors_from_a_file_name_the_file_and_the_field(tmp_path):
    path = tmp_path / "state.json"
    path.write_text('{"version": 1, "camera": {"distance": -1}}', encoding="utf-8")
    with pytest.raises(StateError) as caught:
        load_state(path)
    assert str(path) in str(caught.value) and "'camera.distance'" in str(caught.value)


def test_missing_file(tmp_path):
    with pytest.raises(StateError) as caught:
        load_state(tmp_path / "nope.json")
    assert "cannot read" in str(caught.value) and "nope.json" in str(caught.value)


def test_a_folder_is_not_a_state_file(tmp_path):
    with pytest.raises(StateError, match="cannot read"):
        load_state(tmp_path)


def test_state_error_is_a_value_error():
    assert issubclass(StateError, ValueError)


def test_failed_save_keeps_the_old_file(tmp_path):
    path = tmp_path / "state.json"
    save_state(odd_state(), path)
    before = path.read_bytes()

    broken = ViewerState()
    broken.camera.azimuth_deg = object()  # json.dumps fails before anything is written
    with pytest.raises(TypeError):
        save_state(broken, path)
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["state.json"]


# --------------------------------------------------------------------------
# The shipped example states
# --------------------------------------------------------------------------


def test_every_shipped_example_loads_and_shows_its_lecture_situation():
    from viewer import rotations as rot
    from viewer.state_file import EXAMPLES_DIR, example_names, resolve_state_path

    names = example_names()
    assert {
        "practice",
        "gimbal-lock",
        "zxz-lock",
        "arbitrary-axis",
        "half-turn",
        "double-cover",
        "slerp-vs-lerp",
        "near-half-turn-lerp",
    } <= set(names)
    states = {name: load_state(resolve_state_path(name)) for name in names}
    lock = states["gimbal-lock"]
    assert lock.mode == "gimbal" and lock.euler.angles_deg == (40.0, 90.0, 25.0)
    assert rot.is_gimbal_locked(np.radians(lock.euler.angles_deg), "ZYX")
    zxz = states["zxz-lock"]
    assert zxz.euler.order == "ZXZ" and rot.is_gimbal_locked(np.radians(zxz.euler.angles_deg), "ZXZ")
    np.testing.assert_allclose(
        zxz.orientation, rot.euler_to_matrix(np.radians(zxz.euler.angles_deg), "ZXZ"), atol=1e-12
    )
    _, angle = rot.matrix_to_axis_angle(states["half-turn"].orientation)
    assert angle == pytest.approx(np.pi, abs=1e-12)
    assert states["practice"].settings(ExploreSettings).playing
    assert states["slerp-vs-lerp"].mode == "interpolate"
    assert resolve_state_path(str(EXAMPLES_DIR / "practice.json")) == str(EXAMPLES_DIR / "practice.json")
    assert resolve_state_path("mine.json") == "mine.json"  # a new file the window will save to
    with pytest.raises(StateError, match="no state file and no example named 'gimbal'; the examples are"):
        resolve_state_path("gimbal")
