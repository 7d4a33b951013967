"""The teaching modes and their registry: the one place that lists them.

A mode is a module pair plus one row in :data:`REGISTRY`:

* ``viewer/modes/NAME.py`` turns the state, its own settings and the clock
  into a scene description (``build_scene(state, settings, t) ->
  viewer.scene.Scene``), numpy only; it owns its settings dataclass (its
  section of the state file), an ``advance(session, settings, dt)`` for its
  animation and key bindings of its own;
* ``viewer/ui/NAME_panel.py`` holds its panel sections (imgui, ``SECTIONS``).

The row names both.  A mode is handed its settings object (the state's one
object of its dataclass, ``state.settings(cls)``) and the session's clock; it
is never asked for by a name string.  The panel is named by a function that
imports it: the registry (and the scene path, headless) loads no GUI module
until a host with panels asks for the panel.

The window, headless mode, the command line and the renderer never ask
which mode is on: they ask the registry for the current mode's functions.
"""

from collections.abc import Callable
from dataclasses import dataclass

from ..messages import shown
from . import explore, gimbal, interpolate, space


@dataclass(frozen=True)
class Mode:
    name: str  # the state's "mode" field and --mode NAME
    title: str  # the mode menu's entry
    summary: str  # one line for --help and under the mode menu
    build_scene: Callable  # (state, settings, t) -> viewer.scene.Scene
    panel: Callable  # () -> the (title, function) sections of its panel in viewer/ui/
    settings: type | None = None  # dataclass: the mode's section of the state file
    advance: Callable | None = None  # (session, settings, dt): move the mode's animation on
    is_animating: Callable | None = None  # (settings) -> bool: frames must keep coming
    play: Callable | None = None  # (settings): start the animation (--play)
    status: Callable | None = None  # (state, settings) -> dict for the window's status file
    history: Callable | None = None  # (session) -> tuple: a sample the session keeps while it plays
    uses_time: bool = False  # build_scene draws the clock t: a new picture each moment it plays
    add_arguments: Callable | None = None  # (argparse group): the mode's options of `snapshot`
    apply_arguments: Callable | None = None  # (state, args): take those options into the state
    keys: tuple = ()  # viewer.keys.KeyBinding rows the mode adds

    def settings_of(self, state):
        """The mode's settings object in ``state`` (None for a mode without settings)."""
        return state.settings(self.settings) if self.settings else None


def _explore_panel():
    from ..ui.explore_panel import SECTIONS

    return SECTIONS


def _gimbal_panel():
    from ..ui.gimbal_panel import SECTIONS

    return SECTIONS


def _interpolate_panel():
    from ..ui.interpolate_panel import SECTIONS

    return SECTIONS


def _space_panel():
    from ..ui.space_panel import SECTIONS

    return SECTIONS


REGISTRY = {
    mode.name: mode
    for mode in (
        Mode(
            "explore",
            "Explore",
            "the lecture's cube scene: one orientation, every representation",
            explore.build_scene,
            panel=_explore_panel,
            settings=explore.ExploreSettings,
            advance=explore.advance,
            is_animating=explore.is_animating,
            play=explore.play,
            keys=explore.KEYS,
        ),
        Mode(
            "gimbal",
            "Gimbal lock",
            "three nested rings that lock; the lost direction and the Euler rates",
            gimbal.build_scene,
            panel=_gimbal_panel,
            settings=gimbal.GimbalSettings,
            advance=gimbal.advance,
            is_animating=gimbal.is_animating,
            play=gimbal.play,
            status=gimbal.status,
            history=gimbal.history,
            keys=gimbal.KEYS,
        ),
        Mode(
            "interpolate",
            "Interpolation lab",
            "slerp against every naive lerp, side by side, with trails and charts",
            interpolate.build_scene,
            panel=_interpolate_panel,
            settings=interpolate.InterpolateSettings,
            advance=interpolate.advance,
            is_animating=interpolate.is_animating,
            play=interpolate.play,
            status=interpolate.status,
            keys=interpolate.KEYS,
            add_arguments=interpolate.add_arguments,
            apply_arguments=interpolate.apply_arguments,
        ),
        Mode(
            "space",
            "Rotation spaces",
            "where the orientation sits among all rotations: the rotation-vector ball, the quaternions, the Euler box",
            space.build_scene,
            panel=_space_panel,
            settings=space.SpaceSettings,
            advance=space.advance,
            is_animating=space.is_animating,
            play=space.play,
            status=space.status,
            keys=space.KEYS,
            add_arguments=space.add_arguments,
            apply_arguments=space.apply_arguments,
        ),
    )
}

#: The mode a new state starts in, and a state file without a "mode" field.
DEFAULT = "explore"


def names():
    return tuple(REGISTRY)


def get(name):
    """The mode called ``name``; ValueError naming the modes there are."""
    try:
        return REGISTRY[name]
    except KeyError:
        raise ValueError(f"unknown mode {shown(name)}; the modes are {', '.join(REGISTRY)}") from None


def of(state):
    """The mode ``state`` is in (the default mode while the state names none)."""
    return get(DEFAULT if state.mode is None else state.mode)
