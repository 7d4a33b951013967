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
        self.sync = OrientationSync(self.state)
        self.time = 0.0  # seconds of animation since the session began
        #: (time, Euler angles in degrees) after each advance while a motion plays, for plots
        self.history = deque(maxlen=HISTORY_LENGTH)
        #: objects a mode's panel keeps between frames and never saves (e.g. edit models); loading clears it
        self.mode_data = {}
        #: the lesson being shown (a viewer.lesson_player.LessonPlayer), or None
        self.lesson = None
        self._scene = None  # (key, the scene description built for it): see scene()

    @property
    def mode(self):
        """The current mode (a viewer.modes.Mode)."""
        return modes.get(self.state.mode)

    def set_mode(self, name):
        modes.get(name)  # ValueError for an unknown name, before anything changes
        self.state.mode = name

    def next_mode(self):
        """Switch to the mode after the current one in the registry (the last wraps to the first)."""
        names = modes.names()
        self.set_mode(names[(names.index(self.state.mode) + 1) % len(names)])

    @property
    def animating(self):
        """True while the current mode's animation plays (frames must keep coming)."""
        mode = self.mode
        if self.lesson is not None and self.lesson.animating:
            return True
        return bool(mode.is_animating and mode.is_animating(self.state))

    def advance(self, dt):
        """Let ``dt`` seconds pass: the clock and the current mode's animation move on."""
        if dt < 0:
            raise ValueError(f"time runs forwards only: dt = {dt}")
        self.time += dt
        if self.mode.advance:
            self.mode.advance(self, dt)
        if self.lesson is not None:
            self.lesson.advance(self, dt)
        if self.animating:
            self.history.append((self.time, tuple(float(a) for a in self.sync.euler_deg)))

    def scene(self):
        """The scene description of this moment (a viewer.scene.Scene), with the lesson's drawings if any.

        A mode's picture is a function of the state alone (``build_scene``'s t
        is the session's clock, for modes that would want it; none of ours
        does), so it is built again only when the state (or the lesson's
        stage) changed since the last call.  Otherwise the very same object
        comes back: the window takes that to mean the picture is still.
        """
        lesson = self.lesson.decoration_key() if self.lesson is not None else None
        key = (state_fingerprint(self.state), lesson)
        if self._scene is None or self._scene[0] != key:
            scene = self.mode.build_scene(self.state, self.time)
            if self.lesson is not None:
                scene = self.lesson.decorate(scene, self.state)
            self._scene = (key, scene)
        return self._scene[1]

    def load(self, state):
        """Show ``state`` instead (a loaded file): the same session, the clock keeps running."""
        self.state.replace_with(state)
        self.sync.reload()
        self.mode_data.clear()

    def play(self):
        """Start the current mode's animation (the window's --play); a mode without one stays still."""
        if self.mode.play:
            self.mode.play(self.state)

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
