"""The session: the state, the panels' sync model and the clock, in one object.

The window and headless mode both drive a Session, so a headless snapshot
at time t is the frame the window shows t seconds after it opened with the
same state (for an animation, a state whose mode is playing: the state
file says so, e.g. ``"explore": {"playing": true}``).  Time moves only through :meth:`Session.advance`; the current
mode (``state.mode``, looked up in the registry ``viewer.modes``) decides
what an advance does and what the frame shows.
"""

from collections import deque

from . import modes
from .state import UI_SCALE_RANGE, Camera, ViewerState, lecture_orientation
from .state import fingerprint as state_fingerprint
from .sync import OrientationSync

HISTORY_LENGTH = 1200  # samples: 20 s at 60 frames a second


class Session:
    def __init__(self, state=None):
        self.state = state if state is not None else ViewerState()
        self.state.mode = modes.of(self.state).name  # a state that names no mode is in the default one
        self.sync = OrientationSync(self.state)
        self.time = 0.0  # seconds of animation since the session began
        #: (time, the current mode's history sample) after each advance while it plays, for its plots:
        #: the mode's ``history`` function says what it keeps (the gimbal mode: the Euler angles)
        self.history: deque[tuple[float, tuple]] = deque(maxlen=HISTORY_LENGTH)
        #: objects a mode's panel keeps between frames and never saves (e.g. edit models); loading clears it
        self.mode_data = {}
        #: the lesson being shown (a viewer.lesson_player.LessonPlayer), or None
        self.lesson = None
        self._scene = None  # (key, the scene description built for it): see scene()

    @property
    def mode(self):
        """The current mode (a viewer.modes.Mode)."""
        return modes.of(self.state)

    @property
    def settings(self):
        """The current mode's settings object (None for a mode without settings)."""
        return self.mode.settings_of(self.state)

    def set_mode(self, name):
        modes.get(name)  # ValueError for an unknown name, before anything changes
        self.state.mode = name

    def next_mode(self):
        """Switch to the mode after the current one in the registry (the last wraps to the first)."""
        names = modes.names()
        self.set_mode(names[(names.index(self.mode.name) + 1) % len(names)])

    @property
    def animating(self):
        """True while the current mode's animation plays (frames must keep coming)."""
        mode = self.mode
        if self.lesson is not None and self.lesson.animating:
            return True
        if mode.is_animating:
            return bool(mode.is_animating(mode.settings_of(self.state)))
        return mode.uses_time  # a picture of the clock, with no switch to stop it: every moment is new

    def advance(self, dt):
        """Let ``dt`` seconds pass: the clock and the current mode's animation move on."""
        if dt < 0:
            raise ValueError(f"time runs forwards only: dt = {dt}")
        self.time += dt
        mode = self.mode
        if mode.advance:
            mode.advance(self, mode.settings_of(self.state), dt)
        if self.lesson is not None:
            self.lesson.advance(self, dt)
        mode = self.mode  # a lesson step may have changed it
        if mode.history and self.animating:
            self.history.append((self.time, mode.history(self)))

    def scene(self):
        """The scene description of this moment (a viewer.scene.Scene), with the lesson's drawings if any.

        A mode's picture is a function of the state (``build_scene``'s t is
        the session's clock), so it is built again only when the state (or the
        lesson's stage) changed since the last call, or, for a mode that draws
        the clock (``uses_time`` in its registry row), when the clock moved.
        Otherwise the very same object comes back: the window takes that to
        mean the picture is still.
        """
        mode = self.mode
        lesson = self.lesson.decoration_key() if self.lesson is not None else None
        key = (state_fingerprint(self.state), lesson, self.time if mode.uses_time else None)
        if self._scene is None or self._scene[0] != key:
            scene = mode.build_scene(self.state, mode.settings_of(self.state), self.time)
            if self.lesson is not None:
                scene = self.lesson.decorate(scene, self.state)
            self._scene = (key, scene)
        return self._scene[1]

    def load(self, state):
        """Show ``state`` instead (a loaded file): the same session, the clock keeps running."""
        self.state.replace_with(state)
        self.state.mode = modes.of(self.state).name
        self.sync.reload()
        self.mode_data.clear()

    def play(self):
        """Start the current mode's animation (the window's --play); a mode without one stays still."""
        mode = self.mode
        if mode.play:
            mode.play(mode.settings_of(self.state))

    def reset_camera(self):
        self.state.camera = Camera()

    def reset_orientation(self):
        """Back to the lecture's orientation (ZYX 30, 30, 0), shown in the panels' current Euler order."""
        self.state.orientation = lecture_orientation()
        self.state.euler.angles_deg = None
        self.sync.reload()

    def scale_text(self, factor):
        low, high = UI_SCALE_RANGE
        display = self.state.display
        display.ui_scale = float(min(max(display.ui_scale * factor, low), high))


def session_at(state, t):
    """A new session on a copy of ``state``, advanced to time ``t`` (seconds) in one step."""
    session = Session(state.copy())
    if t:
        session.advance(t)
    return session
