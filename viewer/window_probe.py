"""What tests and benchmarks read from a running window: the window's options ``--status-file``,
``--exit-after-frames`` and ``--frame-times``.

The window command makes a :class:`WindowProbe` from those options and hands
it to the window (viewer.app); the frame loop calls :meth:`WindowProbe.after_frame`
once a frame, after the buffer swap, and :meth:`WindowProbe.close` at the end.
Without those options the window gets no probe and does none of this.
"""

import json
import time
from dataclasses import dataclass, field

from . import keys
from .files import write_atomically
from .state_file import state_to_dict

#: The --frame-times file: a line a frame, from the end of event polling to the end of the buffer swap.
FRAME_TIMES_HEADER = (
    "# frame_ms python_ms gl_ms scene panels: python = the mode's advance, the panels (imgui) and the "
    "scene description; gl = drawing the scene and the panels and the swap; scene: 0 drawn "
    "without MSAA (moving), 1 drawn into the target (MSAA when still or every frame), "
    "2 the target copied again (nothing changed); panels: 0 drawn, 1 copied from their last "
    "picture (unchanged)\n"
)
_SCENE_PATHS: dict[str | None, int] = {"direct": 0, "msaa": 1, "plain": 1, "kept": 2}


@dataclass
class WindowProbe:
    """The window's instrumentation: a status file, an exit after N frames, the frame times."""

    status_file: str | None = None  # a JSON status after every frame (tests, benchmarks)
    exit_after_frames: int | None = None  # close the window after this many frames
    frame_times_file: str | None = None  # per-frame times (ms), one line a frame, written at close
    start_time: float = field(default_factory=time.perf_counter)
    frame_times: list = field(default_factory=list)  # (total, python, gl, scene path, panels kept) a frame

    def after_frame(self, window, started, python_done):
        """After frame ``window.frame`` (counted from 1) was swapped: ``started`` the clock when it
        began (after event polling), ``python_done`` when its Python part ended (None: the frame failed)."""
        if self.frame_times_file:  # incl. the swap: llvmpipe rasterises there
            end = time.perf_counter()
            python = (python_done or end) - started
            self.frame_times.append(
                (
                    end - started,
                    python,
                    end - started - python,
                    _SCENE_PATHS.get(window.window_frame.last_path, -1),
                    int(window.window_frame.panels.last_path == "kept"),
                )
            )
        if self.status_file:
            write_atomically(self.status_file, json.dumps(self.status(window)).encode())
        if self.exit_after_frames and window.frame >= self.exit_after_frames:
            window.quit()

    def status(self, window):
        """The --status-file's JSON: what the window shows and holds after its last frame."""
        glfw, ui, session, state = window.glfw, window.ui, window.session, window.state
        status = {
            "frame": window.frame,
            "time": session.time,
            "seconds_since_start": time.perf_counter() - self.start_time,
            "window_size": list(glfw.get_window_size(window.window)),
            "framebuffer_size": list(glfw.get_framebuffer_size(window.window)),
            "scene_viewport": list(getattr(window, "viewport", (0, 0, 0, 0))),
            "panel_width": ui.panel_width(),
            "panels_shown": ui.layout.panels_shown,
            "panels_collapsed": ui.layout.panels_collapsed,
            "quit_pending": keys.quit_pending(ui),
            "drafts": sorted(name for name, _ in ui.drafts),
            "fullscreen": bool(glfw.get_window_monitor(window.window)),
            "antialiasing": window.window_frame.policy(state.display),  # what "auto" came to here
            "scene_drawn": window.window_frame.last_path,  # direct / msaa / plain / kept: see WindowFrame
            "panels_drawn": window.window_frame.panels.last_path,  # drawn / kept: see PanelLayer
            "gl_renderer": window.ctx.info.get("GL_RENDERER", ""),
            "state": state_to_dict(state),
            "euler_deg": [float(a) for a in ui.sync.euler_deg],
            "errors": {k: v for k, v in ui.sync.errors.items() if v},
            "message": ui.message,
            "frame_error": ui.frame_error,
            "want_capture_mouse": bool(window.imgui.get_io().want_capture_mouse),
            "mode_status": session.mode.status(state, session.settings) if session.mode.status else {},
        }
        player = session.lesson
        if player is not None:
            status["lesson"] = {
                "title": player.title,
                "step": player.index,
                "steps": len(player.steps),
                "step_time": player.step_time,
                "paused": player.paused,
                "error": str(player.error) if player.error else "",
                "message": player.message,
                "reloads": player.reloads,
            }
        return status

    def close(self):
        """At the window's end: the --frame-times file."""
        if self.frame_times_file:
            lines = [FRAME_TIMES_HEADER] + [
                f"{total * 1e3:.3f} {python * 1e3:.3f} {gl * 1e3:.3f} {path} {kept}\n"
                for total, python, gl, path, kept in self.frame_times
            ]
            write_atomically(self.frame_times_file, "".join(lines).encode())
