"""The teaching modes and their registry: the one place that lists them.

A mode is a module pair plus one entry in :data:`REGISTRY`:

* ``viewer/modes/NAME.py`` turns the state at time t into a scene
  description (``build_scene(state, t) -> viewer.scene.Scene``), numpy only;
  it may own a settings dataclass (its section of the state file), an
  ``advance(session, dt)`` for its animation and key bindings of its own;
* ``viewer/ui/NAME_panel.py`` holds its panel sections (imgui).

The window, headless mode, the command line and the renderer never ask
which mode is on: they ask the registry for the current mode's functions.
"""

from dataclasses import dataclass
from typing import Callable, Optional

from ..messages import shown
from . import explore, gimbal, interpolate


@dataclass(frozen=True)
class Mode:
    name: str                    # the state's "mode" field and --mode NAME
    title: str                   # the mode menu's entry
    summary: str                 # one line for --help and the README
    build_scene: Callable        # (state, t) -> viewer.scene.Scene
    panel: str                   # the module in viewer/ui/ with the panel's SECTIONS
    settings: Optional[type] = None        # dataclass: the mode's section of the state file
    advance: Optional[Callable] = None     # (session, dt): move the mode's animation on
    is_animating: Optional[Callable] = None  # (state) -> bool: frames must keep coming
    play: Optional[Callable] = None        # (state): start the animation (--play)
    status: Optional[Callable] = None      # (state) -> dict for the window's status file
    add_arguments: Optional[Callable] = None    # (argparse group): the mode's options of `snapshot`
    apply_arguments: Optional[Callable] = None  # (state, args): take those options into the state
    keys: tuple = ()             # viewer.keys.KeyBinding rows the mode adds


REGISTRY = {mode.name: mode for mode in (
    Mode("explore", "Explore", "the lecture's cube scene: one orientation, every representation",
         explore.build_scene, panel="explore_panel", settings=explore.ExploreSettings,
         advance=explore.advance, is_animating=explore.is_animating, play=explore.play, keys=explore.KEYS),
    Mode("gimbal", "Gimbal lock", "three nested rings that lock; the lost direction and the Euler rates",
         gimbal.build_scene, panel="gimbal_panel", settings=gimbal.GimbalSettings, advance=gimbal.advance,
         is_animating=gimbal.is_animating, play=gimbal.play, status=gimbal.status, keys=gimbal.KEYS),
    Mode("interpolate", "Interpolation lab", "slerp against every naive lerp, side by side, with trails and charts",
         interpolate.build_scene, panel="interpolate_panel", settings=interpolate.InterpolateSettings,
         advance=interpolate.advance, is_animating=interpolate.is_animating, play=interpolate.play,
         status=interpolate.status, keys=interpolate.KEYS, add_arguments=interpolate.add_arguments,
         apply_arguments=interpolate.apply_arguments),
)}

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
