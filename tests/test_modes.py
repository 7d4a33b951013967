"""The mode registry, the session and its clock, the key table, and the state's mode sections.

A mode plugs in through one registry entry: these tests add a mode of their
own (``spin``, below) to the registry and check that the state file, the
session, the key table, the panels and headless rendering all pick it up
with no other change.
"""

import dataclasses
import json

import numpy as np
import pytest

from viewer import keys, modes
from viewer import rotations as rot
from viewer import scene as sd
from viewer.modes import explore, parts
from viewer.modes.explore import ExploreSettings
from viewer.session import Session, session_at
from viewer.settings import Boolean, Number, setting
from viewer.state import Camera, StateError, ViewerState, lecture_orientation
from viewer.state_file import load_state, save_state, state_from_dict, state_to_dict

# --------------------------------------------------------------------------
# A mode made here: a gray cube that spins about y at a set speed
# --------------------------------------------------------------------------


@dataclasses.dataclass
class SpinSettings:
    spinning: bool = setting(True, Boolean())
    turns_per_s: float = setting(0.25, Number(-10.0, 10.0))


def spin_scene(state, settings, t):
    angle = 2 * np.pi * settings.turns_per_s * t if settings.spinning else 0.0
    cube = sd.MeshItem("cube", parts.model_matrix(rot.rot_y(angle), scale=0.4), (0.5, 0.5, 0.5))
    return sd.Scene([sd.View(sd.ViewCamera.orbit(state.camera), [cube])])


def _faster(ui, key, shift):
    ui.state.settings(SpinSettings).turns_per_s *= 2


def _start_spinning(settings):
    settings.spinning = True


def _explore_panel():
    from viewer.ui.explore_panel import SECTIONS

    return SECTIONS


SPIN = modes.Mode(
    "spin",
    "Spin",
    "a test mode",
    spin_scene,
    panel=_explore_panel,
    settings=SpinSettings,
    uses_time=True,
    is_animating=lambda settings: settings.spinning,
    play=_start_spinning,
    keys=(keys.KeyBinding(("T",), "T", "spin faster", _faster),),
)


@pytest.fixture
def with_spin(monkeypatch):
    monkeypatch.setitem(modes.REGISTRY, "spin", SPIN)
    yield SPIN


# --------------------------------------------------------------------------
# The registry
# --------------------------------------------------------------------------


def test_every_registered_mode_is_complete():
    for name, mode in modes.REGISTRY.items():
        assert mode.name == name and mode.title and mode.summary
        sections = mode.panel()
        assert sections and all(callable(fn) for _, fn in sections)
        state = ViewerState()
        scene = mode.build_scene(state, mode.settings_of(state), 0.0)
        assert isinstance(scene, sd.Scene) and scene.views
        if mode.settings:
            for f in dataclasses.fields(mode.settings):
                assert "check" in f.metadata, f"{name}.{f.name} has no check"


def test_unknown_modes_are_refused_with_the_list_of_modes():
    with pytest.raises(ValueError, match="unknown mode 'gimbal-lock'.*explore"):
        modes.get("gimbal-lock")
    with pytest.raises(StateError, match="'mode'"):
        state_from_dict({"version": 1, "mode": "gimbal-lock"})
    session = Session()
    with pytest.raises(ValueError):
        session.set_mode("nope")
    assert session.state.mode == "explore"


def test_a_registered_mode_gets_its_section_in_the_state_file(with_spin, tmp_path):
    state = ViewerState()
    assert isinstance(state.settings(SpinSettings), SpinSettings)
    state.mode = "spin"
    state.settings(SpinSettings).turns_per_s = 1.5
    save_state(state, tmp_path / "s.json")
    data = json.loads((tmp_path / "s.json").read_text())
    assert data["mode"] == "spin" and data["spin"] == {"spinning": True, "turns_per_s": 1.5}
    again = load_state(tmp_path / "s.json")
    assert again.mode == "spin" and again.settings(SpinSettings) == state.settings(SpinSettings)
    with pytest.raises(StateError, match="'spin.turns_per_s'"):
        state_from_dict({"version": 1, "spin": {"turns_per_s": 99}})
    with pytest.raises(StateError, match="'spin.colour'"):
        state_from_dict({"version": 1, "spin": {"colour": "red"}})


def test_the_explore_section_is_saved_and_checked(tmp_path):
    state = ViewerState()
    state.mode_settings[ExploreSettings] = explore.ExploreSettings(playing=True, speed_deg_per_s=-30.0, angle_index=0)
    save_state(state, tmp_path / "e.json")
    loaded = load_state(tmp_path / "e.json")
    assert loaded.settings(ExploreSettings) == state.settings(ExploreSettings)
    for bad, field in (
        ({"playing": 1}, "playing"),
        ({"speed_deg_per_s": float("nan")}, "speed_deg_per_s"),
        ({"angle_index": 3}, "angle_index"),
        ({"angle_index": 1.0}, "angle_index"),
        ({"loop": True}, "loop"),
    ):
        with pytest.raises(StateError, match=f"'explore.{field}'"):
            state_from_dict({"version": 1, "explore": bad})
    assert state_from_dict({"version": 1}).settings(ExploreSettings) == explore.ExploreSettings()


# --------------------------------------------------------------------------
# The session and its clock
# --------------------------------------------------------------------------


def _playing_state(speed=40.0, index=2):
    state = ViewerState()
    state.mode_settings[ExploreSettings] = explore.ExploreSettings(
        playing=True, speed_deg_per_s=speed, angle_index=index
    )
    return state


def test_explore_advance_moves_the_chosen_angle_by_speed_times_dt():
    session = Session(_playing_state(speed=40.0, index=0))
    before = np.array(session.sync.euler_deg)
    session.advance(0.5)
    np.testing.assert_allclose(session.sync.euler_deg, before + [20.0, 0.0, 0.0], atol=1e-9)
    np.testing.assert_allclose(
        session.state.orientation, rot.euler_to_matrix(np.radians(before + [20.0, 0.0, 0.0]), "ZYX"), atol=1e-12
    )
    assert session.time == 0.5 and session.animating
    session.state.settings(ExploreSettings).playing = False
    session.advance(1.0)
    assert not session.animating and session.time == 1.5
    np.testing.assert_allclose(session.sync.euler_deg, before + [20.0, 0.0, 0.0], atol=1e-9)
    with pytest.raises(ValueError, match="forwards"):
        session.advance(-0.1)


def test_many_small_steps_reach_the_same_orientation_as_one_step():
    """The window advances frame by frame, headless in one step: the same frame at time t."""
    window = Session(_playing_state(speed=57.3))
    for _ in range(120):
        window.advance(1 / 60)
    headless = session_at(_playing_state(speed=57.3), 2.0)
    np.testing.assert_allclose(window.state.orientation, headless.state.orientation, atol=1e-12)


def test_session_at_leaves_the_given_state_alone():
    state = _playing_state()
    before = state.orientation.copy()
    moved = session_at(state, 3.0)
    np.testing.assert_array_equal(state.orientation, before)
    assert not np.allclose(moved.state.orientation, before)


def test_loading_a_state_keeps_the_session_and_its_objects():
    session = Session()
    state_object = session.state
    other = ViewerState()
    other.orientation = rot.rot_x(0.3)
    other.euler.order = "ZXZ"
    session.load(other)
    assert session.state is state_object and session.sync.state is state_object
    np.testing.assert_allclose(session.state.orientation, rot.rot_x(0.3))
    np.testing.assert_allclose(
        rot.euler_to_matrix(np.radians(session.sync.euler_deg), "ZXZ"), rot.rot_x(0.3), atol=1e-12
    )


def test_headless_draws_a_mode_at_two_times_as_two_pictures_deterministically(headless):
    state = _playing_state(speed=90.0)
    at_0 = headless.render(state, (160, 120), time=0.0)
    at_1 = headless.render(state, (160, 120), time=1.0)
    assert np.abs(at_0.astype(int) - at_1.astype(int)).max() > 100, "the animation did not move"
    assert headless.render(state, (160, 120), time=1.0).tobytes() == at_1.tobytes()
    # ... and the frame at t = 1 is the state with the roll moved on by 90 degrees.
    moved = ViewerState()
    moved.orientation = rot.euler_to_matrix(np.radians([30.0, 30.0, 90.0]), "ZYX")
    np.testing.assert_array_equal(headless.render(moved, (160, 120)), at_1)


def test_a_registered_mode_is_drawn_headless_with_its_own_clock(with_spin, headless):
    state = ViewerState()
    state.mode = "spin"
    pictures = [headless.render(state, (96, 72), time=t) for t in (0.0, 0.5, 1.0, 4.0)]
    assert pictures[0].tobytes() != pictures[1].tobytes() != pictures[2].tobytes()
    assert pictures[0].tobytes() == pictures[3].tobytes()  # four seconds: one whole turn
    session = Session(state)
    assert session.mode is SPIN and session.animating
    session.state.settings(SpinSettings).spinning = False
    session.play()
    assert session.animating


def test_one_session_never_serves_a_timed_mode_stale(with_spin):
    """The window's path: one session, advanced frame by frame, asked for its scene each frame."""
    session = Session(ViewerState())
    session.set_mode("spin")
    first = session.scene()
    assert session.scene() is first  # no time passed: the same picture
    session.advance(0.25)
    moved = session.scene()
    assert moved is not first  # a quarter second later: a new one ...
    turned = [item.model for item in moved.views[0].items]
    assert not np.allclose(turned, [item.model for item in first.views[0].items])  # ... turned by 22.5 deg
    session.state.settings(SpinSettings).spinning = False
    assert not session.animating  # its switch still stops the frames


def test_a_mode_that_does_not_use_time_keeps_its_picture_while_the_clock_runs(with_spin, monkeypatch):
    """The control: the same mode, declared timeless, is cached across advances (so the key does the work)."""
    monkeypatch.setitem(modes.REGISTRY, "spin", dataclasses.replace(SPIN, uses_time=False))
    session = Session(ViewerState())
    session.set_mode("spin")
    first = session.scene()
    session.advance(0.25)
    assert session.scene() is first


def test_a_mode_is_handed_its_own_settings_object_and_the_clock(with_spin):
    seen = []

    def scene(state, settings, t):
        seen.append((settings, t))
        return spin_scene(state, settings, t)

    session = Session(ViewerState())
    with pytest.MonkeyPatch.context() as patch:
        patch.setitem(modes.REGISTRY, "spin", dataclasses.replace(SPIN, build_scene=scene))
        session.set_mode("spin")
        session.advance(0.5)
        session.scene()
    assert seen == [(session.state.settings(SpinSettings), 0.5)]
    assert seen[0][0] is session.state.mode_settings[SpinSettings]


def test_the_history_is_what_the_mode_declares():
    """The gimbal mode keeps its Euler angles while a motion plays; a mode that declares none keeps nothing."""
    session = Session(ViewerState())
    session.state.settings(explore.ExploreSettings).playing = True
    session.advance(0.1)
    assert not session.history  # explore declares no history
    session.set_mode("gimbal")
    session.play()
    session.advance(0.1)
    assert len(session.history) == 1 and session.history[0][1] == tuple(session.sync.euler_deg)


# --------------------------------------------------------------------------
# The key table
# --------------------------------------------------------------------------


class FakeActions:
    def __init__(self):
        self.calls = []

    def __getattr__(self, name):
        return lambda *args: self.calls.append((name, *args))


def _ui(session=None):
    from viewer.ui.panels import UIContext

    ui = UIContext(session=session or Session())
    ui.actions = FakeActions()
    return ui


def test_every_key_is_one_the_window_reports_and_none_is_bound_twice(with_spin):
    import glfw  # the key codes only: no window, no display needed

    from viewer.app import key_name

    names = {key_name(glfw, code) for code in range(512)} - {None}
    for mode in modes.REGISTRY.values():
        seen = set()
        for binding in keys.bindings(mode):
            for key in binding.keys:
                assert key in names, f"{mode.name}: the window never reports a key called {key!r}"
                ctrl = (True, False) if binding.ctrl is None else (binding.ctrl,)
                assert not seen & {(key, c) for c in ctrl}, f"{key} is bound twice in {mode.name}"
                seen |= {(key, c) for c in ctrl}
    assert ("T", "spin faster") in keys.help_rows(SPIN)
    assert ("T", "spin faster") not in keys.help_rows(modes.get("explore"))
    assert keys.help_rows(SPIN)[: len(keys.MOUSE_HELP)] == keys.MOUSE_HELP


def test_keys_do_what_the_help_says():
    ui = _ui()
    state = ui.state
    keys.press(ui, "space")
    assert state.settings(ExploreSettings).playing
    R = state.orientation.copy()
    keys.press(ui, "1")  # +15 about global x: R <- Rx R
    np.testing.assert_allclose(state.orientation, rot.rot_x(np.radians(15)) @ R, atol=1e-12)
    keys.press(ui, "4", shift=True)  # -15 about local x: R <- R Rx(-15)
    np.testing.assert_allclose(
        state.orientation, rot.rot_x(np.radians(15)) @ R @ rot.rot_x(np.radians(-15)), atol=1e-12
    )
    state.camera.azimuth_deg = 175.0
    keys.press(ui, "right")
    assert state.camera.azimuth_deg == pytest.approx(-175.0)
    keys.press(ui, "R")
    assert state.camera.azimuth_deg == Camera().azimuth_deg
    keys.press(ui, "+")
    assert state.display.ui_scale == pytest.approx(1.15)
    keys.press(ui, "S")  # S alone does nothing ...
    assert ui.actions.calls == []
    keys.press(ui, "S", ctrl=True)  # ... ctrl+S saves to the state path
    keys.press(ui, "F12")
    assert ui.actions.calls == [("save_state", ui.state_path), ("screenshot",)]
    keys.press(ui, "H")
    assert ui.show_help
    keys.press(ui, "escape")  # Esc closes the help first ...
    assert not ui.show_help and ui.actions.calls[-1] == ("screenshot",)
    keys.press(ui, "escape")  # ... then asks (the panels say "press Esc again") ...
    assert keys.quit_pending(ui) and ui.actions.calls[-1] != ("quit",)
    keys.press(ui, "1")  # ... any other key and the class stays ...
    assert not keys.quit_pending(ui)
    keys.press(ui, "escape")
    keys.press(ui, "escape")  # ... and only a second Esc quits
    assert ui.actions.calls[-1] == ("quit",)
    R = state.orientation.copy()
    keys.press(ui, "0")  # 0: back to the lecture's orientation
    np.testing.assert_allclose(state.orientation, lecture_orientation(), atol=1e-15)
    assert not np.allclose(R, state.orientation)
    assert ui.layout.panels_shown
    keys.press(ui, "tab")  # Tab hides the panels, and shows them again
    assert not ui.layout.panels_shown and ui.panel_width() == 0
    keys.press(ui, "tab")
    assert ui.layout.panels_shown
    assert keys.press(ui, "Q") is False and keys.press(ui, "1", ctrl=True) is False
    keys.press(ui, "R", ctrl=True)  # keys that do not need ctrl ignore it
    assert state.camera == type(state.camera)()


def test_esc_in_fullscreen_leaves_fullscreen_and_never_quits():
    ui = _ui()
    fullscreen = [True]
    ui.actions.is_fullscreen = lambda: fullscreen[0]
    ui.actions.toggle_fullscreen = lambda: fullscreen.__setitem__(0, not fullscreen[0])
    keys.press(ui, "escape")
    assert fullscreen == [False] and not keys.quit_pending(ui) and ("quit",) not in ui.actions.calls
    keys.press(ui, "escape")
    assert keys.quit_pending(ui) and ("quit",) not in ui.actions.calls


def test_keys_for_actions_a_host_lacks_do_nothing():
    from viewer.ui.panels import UIContext

    ui = UIContext(session=Session())  # a headless host: no fullscreen, screenshot, files or quit
    before = state_to_dict(ui.state)
    for key, ctrl in (("F11", False), ("F12", False), ("S", True), ("O", True), ("escape", False)):
        assert keys.press(ui, key, ctrl=ctrl)
    assert state_to_dict(ui.state) == before


def test_a_mode_key_works_only_in_its_mode(with_spin):
    ui = _ui()
    assert keys.press(ui, "T") is False
    ui.session.set_mode("spin")
    assert keys.press(ui, "T") is True
    assert ui.state.settings(SpinSettings).turns_per_s == 0.5


def test_state_dict_round_trip_keeps_every_section():
    state = _playing_state(speed=12.5, index=1)
    state.camera.azimuth_deg = -120.0
    state.display.background = "dark"
    state.euler.order = "ZXZ"
    again = state_from_dict(json.loads(json.dumps(state_to_dict(state))))
    assert state_to_dict(again) == state_to_dict(state)
