"""Golden images of named states, compared with the policy in image_compare.py.

Regenerate after an intended visual change with

    python3 dev.py test tests/test_render_snapshots.py --update-snapshots

and look at every changed PNG before committing it.  On failure the actual,
expected and diff images are written to test-output/snapshots/.
"""

import numpy as np
import pytest

from image_compare import SNAPSHOTS, check_against_baseline, compare
from scene_states import LESSON_GOLDENS, NAMED_STATES, PANEL_STATES

SIZE = (256, 192)


@pytest.mark.parametrize("name", sorted(NAMED_STATES))
def test_snapshot_matches_baseline(name, render, headless, request):
    actual = render(NAMED_STATES[name](), SIZE)
    check_against_baseline(name, actual, headless.ctx, request.config.getoption("--update-snapshots"))


def test_every_baseline_has_a_named_state():
    stale = {p.stem for p in SNAPSHOTS.glob("*.png")} - set(NAMED_STATES) - set(PANEL_STATES) - set(LESSON_GOLDENS)
    assert not stale, f"baselines without a named state: {sorted(stale)}"


def test_comparison_catches_a_small_defect():
    """The policy must see a 8x8 block of wrong pixels, which RMS alone would not."""
    image = np.full((192, 256, 3), 200, dtype=np.uint8)
    broken = image.copy()
    broken[10:18, 10:18] = 0
    ok, report, _ = compare(broken, image)
    assert not ok, report
    assert compare(image, image)[0]
