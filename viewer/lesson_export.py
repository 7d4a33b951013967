"""A lesson rendered headless: every step to PNGs, a Markdown handout, one step's animation to a GIF.

Each step is drawn as the window shows it: a new session on the step, its
clock advanced to the step's picture time (``Step.snapshot``) or, for a
GIF, frame by frame.  Everything is rendered before anything is written, and
the files are written all or nothing (viewer.files), so a lesson that fails
half-way, or a disk that fills, leaves no half-written output.
"""

import errno
import io
import os

import numpy as np

from .files import write_files
from .headless import png_bytes
from .lesson_player import LessonError, LessonPlayer
from .lesson_worker import STEP_TIME_LIMIT
from .session import Session

GIF_FPS_RANGE = (1.0, 50.0)  # a GIF counts frame delays in hundredths of a second, 2 at least


def _session_on(player, index, ui_scale=1.0):
    """A new session showing step ``index`` at the text size ``ui_scale`` (labels, caption: as the window)."""
    session = Session()
    session.state.display.ui_scale = float(ui_scale)  # the step keeps the room's text size
    session.lesson = player
    player.begin(session, index, camera="step")
    _raise_if_failed(player)
    return session


def _raise_if_failed(player):
    if player.error:
        raise player.error


def step_file_name(index, step):
    return f"{index + 1:02d}-{step.name.replace('_', '-')}.png"


def render_steps(renderer, path, size, captions=True, ui_scale=1.0, step_time_limit=STEP_TIME_LIMIT):
    """The lesson of the file ``path`` and [(step, its picture (H, W, 3) uint8, its notes)] for every step.

    ``captions=False`` leaves the step's words off the pictures (a handout prints them beside);
    ``ui_scale`` is the text size of the labels and captions (2 for a lecture hall), as in the window;
    ``step_time_limit`` the seconds a step's call may run (viewer.lesson_worker).
    """
    player = LessonPlayer(path, time_limit=step_time_limit)
    player.show_caption = captions
    _raise_if_failed(player)
    pictures = []
    for index, step in enumerate(player.steps):
        session = _session_on(player, index, ui_scale)
        if step.snapshot > 0:
            session.advance(step.snapshot)
            _raise_if_failed(player)
        image = renderer.render_session(session, size)
        _raise_if_failed(player)
        pictures.append((step, image, player.notes))
    return player.lesson, pictures


def snapshot_files(folder, pictures):
    """The (path, PNG bytes) of each picture: folder/01-name.png, ..."""
    return [
        (os.path.join(folder, step_file_name(index, step)), png_bytes(image))
        for index, (step, image, _) in enumerate(pictures)
    ]


def handout_markdown(lesson, pictures):
    """The handout page: the title, the intro, then each step's picture, title, text and notes."""
    lines = [f"# {lesson.title}", ""]
    if lesson.intro:
        lines += [lesson.intro, ""]
    for index, (step, _, notes) in enumerate(pictures):
        lines += [
            f"## {index + 1}. {step.title}",
            "",
            f"![Step {index + 1}: {step.title}]({step_file_name(index, step)})",
            "",
        ]
        if step.text:
            lines += [step.text, ""]
        if notes:
            lines += [f"    {note}" for note in notes] + [""]
    return "\n".join(lines)


def handout_files(folder, lesson, pictures):
    """The pictures' (path, PNG bytes) without captions, and folder/handout.md's."""
    page = os.path.join(folder, "handout.md")
    return snapshot_files(folder, pictures) + [(page, handout_markdown(lesson, pictures).encode("utf-8"))]


def write_into_folder(folder, files):
    """Write ``files`` (path, bytes) all or nothing (viewer.files), making ``folder`` if needed.

    A folder made here is removed again if the writing fails.
    """
    if os.path.exists(folder) and not os.path.isdir(folder):
        raise OSError(errno.ENOTDIR, "exists and is not a folder", folder)
    made = not os.path.exists(folder)
    os.makedirs(folder, exist_ok=True)
    try:
        return write_files(files)
    except BaseException:
        if made:
            try:
                os.rmdir(folder)
            except OSError:
                pass
        raise


def gif_delays_ms(frames, fps):
    """Per-frame delays (ms, whole hundredths) whose running sum stays on k / fps seconds."""
    ends = np.round(np.arange(1, frames + 1) * 100.0 / fps)
    return [int(d) * 10 for d in np.diff(np.concatenate([[0.0], ends]))]


def record_gif(
    renderer,
    path,
    step_number,
    seconds=None,
    fps=20.0,
    size=(640, 480),
    progress=None,
    ui_scale=1.0,
    step_time_limit=STEP_TIME_LIMIT,
):
    """Render step ``step_number`` (1-based) of the lesson file ``path`` for ``seconds`` at ``fps``, text ``ui_scale``.

    Returns (GIF bytes, frame count).  ``seconds`` defaults to the step's own
    length (3 s for a step that runs on).  ``progress(done, total)`` is
    called after each frame (a progress bar); ``step_time_limit`` as for :func:`render_steps`.
    """
    from PIL import Image

    player = LessonPlayer(path, time_limit=step_time_limit)
    _raise_if_failed(player)
    if not 1 <= step_number <= len(player.steps):
        raise LessonError(path, None, f"--step must be from 1 to {len(player.steps)}, got {step_number}")
    step = player.steps[step_number - 1]
    if seconds is None:
        seconds = step.seconds or 3.0
    frames = max(int(round(seconds * fps)), 1)
    session = _session_on(player, step_number - 1, ui_scale)
    images = []
    for k in range(frames):
        if k:
            session.advance(1.0 / fps)
        image = renderer.render_session(session, size)
        _raise_if_failed(player)
        # One adaptive palette per frame; no dithering keeps flat colours flat (and the file small).
        images.append(
            Image.fromarray(image, "RGB").quantize(255, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE)
        )
        if progress:
            progress(k + 1, frames)
    buffer = io.BytesIO()
    images[0].save(
        buffer,
        format="GIF",
        save_all=True,
        append_images=images[1:],
        loop=0,
        duration=gif_delays_ms(frames, fps),
        disposal=1,
    )
    return buffer.getvalue(), frames
