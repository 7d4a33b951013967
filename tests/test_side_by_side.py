"""Bodies that a lesson step compares: side by side, each seen the same way.

The test of the point: two equal orientations give equal pictures.  A body's pixel
mask is the picture with the step's drawings minus the picture without them (labels
left out, since they name the bodies differently); the left view's mask, shifted by
the view's width, must be the right view's.
"""

import numpy as np

from key_vectors import pixels, visible_mask, without
from test_exercises import SOLUTIONS, student_copy
from viewer import rotations as rot
from viewer import scene as sd
from viewer.lesson import Stage
from viewer.lesson_player import LessonPlayer, side_by_side
from viewer.modes import explore
from viewer.session import Session
from viewer.state import ViewerState

SIZE = (1280, 720)
R = rot.euler_to_matrix(np.radians([30.0, 30.0, 40.0]), "ZYX")


def lesson_scene(state, stage):
    """The explore mode's picture of ``state`` with the stage's drawings, as the lesson player adds them."""
    scene = explore.build_scene(state, state.settings(explore.ExploreSettings), 0.0)
    view = scene.views[0]
    view.items = [*view.items, *stage.drawings]
    if stage.panes:
        scene.views[:1] = side_by_side(view, stage.panes)
    return scene


def halves(mask):
    width = mask.shape[1] // 2
    return mask[:, :width], mask[:, width:]


def body_masks(headless, scene, drawings):
    """The left and right halves of the mask of ``drawings`` (ids), labels left out."""
    plain = without(scene, lambda item: isinstance(item, sd.Label))
    mask = visible_mask(headless, plain, lambda item: id(item) in drawings, SIZE)
    return halves(mask)


def plain_state():
    state = ViewerState()
    state.display.show_cubes = state.display.show_local_axes = False
    return state


def test_two_equal_bodies_side_by_side_give_the_same_picture(headless):
    state = plain_state()
    stage = Stage(state)
    stage.side_by_side(2)
    for view in (0, 1):
        with stage.view(view):
            stage.body(R, size=0.8)
    drawings = {id(item) for pane in stage.panes for item in pane}
    left, right = body_masks(headless, lesson_scene(state, stage), drawings)
    assert left.sum() > 5000  # a body the back row can see
    assert np.array_equal(left, right), f"{np.sum(left != right)} pixels differ"


def test_equal_bodies_along_world_x_in_one_view_look_different(headless):
    """What the views replace: at x = -1.1 and +1.1 (world x points at the viewer) one body stands
    nearer the camera, so the same orientation gives two pictures (exercise 11's tilted arrows)."""
    state = plain_state()
    stage = Stage(state)
    for x in (-1.1, 1.1):  # the old layout of attempt.show
        stage.body(R, at=(x, 0.0, 0.0), size=0.7)
    scene = lesson_scene(state, stage)
    drawings = {id(item) for item in stage.drawings}
    plain = without(scene, lambda item: isinstance(item, sd.Label))
    mask = visible_mask(headless, plain, lambda item: id(item) in drawings, SIZE)
    a, b = pixels([(-1.1, 0.0, 0.0), (1.1, 0.0, 0.0)], scene.views[0].camera, SIZE)
    ys, xs = np.nonzero(mask)
    near_a = np.hypot(xs - a[0], ys - a[1]) < np.hypot(xs - b[0], ys - b[1])
    sizes = np.array([near_a.sum(), (~near_a).sum()])
    assert sizes.max() / sizes.min() > 1.2, "one body stands nearer the camera: it looks bigger"


def test_a_right_answer_to_exercise_11_gives_the_references_picture(tmp_path, headless):
    path = student_copy(tmp_path, "rodrigues", SOLUTIONS["rodrigues"])
    player = LessonPlayer(path)
    session = Session()
    session.lesson = player
    player.begin(session, 0, camera="step")
    assert player.error is None and player.notes[-1] == "yours: right"
    scene = session.scene()
    assert len(scene.views) == 2
    mode_items = {
        id(item)
        for item in explore.build_scene(session.state, session.state.settings(explore.ExploreSettings), 0.0)
        .views[0]
        .items
    }
    drawings = {id(item) for view in scene.views for item in view.items if id(item) not in mode_items}
    # The masks, not the colours: yours is orange, the reference gray (so a few anti-aliased edge
    # pixels, blended with the background, may pass the threshold in one and not the other).
    left, right = body_masks(headless, scene, drawings)
    assert left.sum() > 5000
    assert np.sum(left != right) <= 0.001 * left.sum(), f"{np.sum(left != right)} of {left.sum()} pixels differ"
