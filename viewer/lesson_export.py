"""A lesson rendered headless: every step to PNGs, a Markdown handout, one step's animation to a GIF.

Each step is drawn as the window shows it: a new session on the step, its
clock advanced to the step's picture time (``Step.snapshot``) or, for a
GIF, frame by frame.  The files are written all or nothing (viewer.files):
the pictures of ``--snapshot`` and ``--handout`` one by one as they are made
(:func:`write_steps`, memory flat with the number of steps), the GIF once
its frames are made; a lesson that fails half-way, or a disk that fills,
leaves no half-written output, and no output is ever the lesson file itself.
A GIF's frames are held until it is written, so :func:`check_record_budget`
refuses, before the first frame, more than MAX_RECORD_FRAMES or MAX_RECORD_BYTES.
"""

import io
import os
import re

import numpy as np

from .files import FolderWriter, check_outputs
from .headless import png_bytes
from .lesson_player import LessonError, LessonPlayer
from .lesson_worker import STEP_TIME_LIMIT
from .session import Session

GIF_FPS_RANGE = (1.0, 50.0)  # a GIF counts frame delays in hundredths of a second, 2 at least
MAX_RECORD_FRAMES = 3000  # frames of one GIF: 2.5 minutes at 20 fps, and the GIF stays a size a page can show
MAX_RECORD_BYTES = 2 * 1024**3  # frames * W * H * 3: the RGB frames a GIF holds, at most 2 GiB of memory
STEP_NAME_CHARS = 60  # the step's part of a picture's file name


class BudgetError(ValueError):
    """An export that would ask more than its stated budget (frames, memory): one line, what to change."""


def check_record_budget(frames, size):
    """BudgetError unless ``frames`` RGB frames of ``size`` (W, H) fit MAX_RECORD_FRAMES and MAX_RECORD_BYTES."""
    width, height = size
    need = frames * width * height * 3
    if frames <= MAX_RECORD_FRAMES and need <= MAX_RECORD_BYTES:
        return
    raise BudgetError(
        f"--record would make {frames:,} frames of {width}x{height} ({need / 1024**3:.1f} GiB); the budget is "
        f"{MAX_RECORD_FRAMES:,} frames and {MAX_RECORD_BYTES / 1024**3:g} GiB (frames = seconds x fps, "
        "bytes = frames x W x H x 3): use fewer --seconds, a lower --fps or a smaller --size"
    )


def _session_on(player, index, ui_scale=1.0, samples=None):
    """A new session showing step ``index`` at the text size ``ui_scale`` (labels, caption: as the window)
    and ``samples`` MSAA samples (None: the state's)."""
    session = Session()
    session.state.display.ui_scale = float(ui_scale)  # the step keeps the room's text size
    session.lesson = player
    player.begin(session, index, camera="step")
    _raise_if_failed(player)
    if samples is not None:
        session.state.display.msaa_samples = int(samples)
    return session


def _raise_if_failed(player):
    if player.error:
        raise player.error


def step_file_name(index, step):
    """``01-name.png``: the step's number and its function's name as a safe file name (letters, digits and
    dashes only, at most STEP_NAME_CHARS of them: never a folder, never ``..``)."""
    name = re.sub(r"[^\w]+|_+", "-", str(step.name)).strip("-")[:STEP_NAME_CHARS].strip("-")
    return f"{index + 1:02d}-{name or 'step'}.png"


def each_picture(renderer, player, size, captions=True, ui_scale=1.0, samples=None):
    """(index, step, its picture (H, W, 3) uint8, its notes) for every step of ``player``, one at a time."""
    player.show_caption = captions
    _raise_if_failed(player)
    for index, step in enumerate(player.steps):
        session = _session_on(player, index, ui_scale, samples)
        if step.snapshot > 0:
            session.advance(step.snapshot)
            _raise_if_failed(player)
        image = renderer.render_session(session, size)
        _raise_if_failed(player)
        yield index, step, image, player.notes


def render_steps(renderer, path, size, captions=True, ui_scale=1.0, step_time_limit=STEP_TIME_LIMIT):
    """The lesson of the file ``path`` and [(step, its picture (H, W, 3) uint8, its notes)] for every step.

    ``captions=False`` leaves the step's words off the pictures (a handout prints them beside);
    ``ui_scale`` is the text size of the labels and captions (2 for a lecture hall), as in the window.
    Every picture is held: for a few steps (tests); the exports write them one by one (:func:`write_steps`).
    ``step_time_limit`` is the seconds a step's call may run (viewer.lesson_worker).
    """
    player = LessonPlayer(path, time_limit=step_time_limit)
    pictures = [
        (step, image, notes) for _, step, image, notes in each_picture(renderer, player, size, captions, ui_scale)
    ]
    return player.lesson, pictures


def handout_markdown(lesson, pictures):
    """The handout page: the title, the intro, then each step's picture, title, text and notes.

    ``pictures``: (step, anything, notes) for each step (the picture itself is not read)."""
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


def write_steps(
    renderer, path, folder, size, handout=False, ui_scale=1.0, samples=None, step_time_limit=STEP_TIME_LIMIT
):
    """Every step of the lesson file ``path`` to ``folder/01-name.png``, ... (and ``folder/handout.md``
    with ``handout``: the pictures without captions), each PNG written as it is made, all or nothing
    (viewer.files.FolderWriter); no output is ever the lesson file.  ``step_time_limit`` as for
    :func:`render_steps`.  The paths written.
    """
    player = LessonPlayer(path, time_limit=step_time_limit)
    _raise_if_failed(player)
    names = [step_file_name(index, step) for index, step in enumerate(player.steps)]
    names += ["handout.md"] if handout else []
    if os.path.isdir(folder):  # before the first picture: a name that is the lesson file is refused now
        check_outputs([os.path.join(folder, name) for name in names], inputs=[path])
    done = []  # (step, None, notes): what the handout page says of each step
    with FolderWriter(folder, inputs=[path]) as out:
        for index, step, image, notes in each_picture(renderer, player, size, not handout, ui_scale, samples):
            out.add(names[index], png_bytes(image))
            done.append((step, None, notes))
        if handout:
            page = handout_markdown(player.lesson, done)
            out.add("handout.md", page.encode("utf-8", errors="replace"))  # a lone surrogate: "?"
        return out.commit()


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
    samples=None,
    step_time_limit=STEP_TIME_LIMIT,
):
    """Render step ``step_number`` (1-based) of the lesson file ``path`` for ``seconds`` at ``fps``, text ``ui_scale``.

    Returns (GIF bytes, frame count).  ``seconds`` defaults to the step's own
    length (3 s for a step that runs on).  ``progress(done, total)`` is
    called after each frame (a progress bar).  BudgetError, before the step
    first runs, if the frames would not fit the budget (:func:`check_record_budget`); ``step_time_limit``
    as for :func:`render_steps`.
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
    check_record_budget(frames, size)
    session = _session_on(player, step_number - 1, ui_scale, samples)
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
