"""Golden images of named states, compared with the policy in image_compare.py.

Regenerate after an intended visual change with

    python3 dev.py test tests/test_render_snapshots.py --update-snapshots

and look at every changed PNG before committing it.  On failure the actual,
expected and diff images are written to test-output/snapshots/.
"""

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from image_compare import compare
from scene_states import NAMED_STATES

SNAPSHOTS = Path(__file__).parent / "snapshots"
OUTPUT = Path(__file__).parent.parent / "test-output" / "snapshots"
SIZE = (256, 192)
BASELINE_INFO = SNAPSHOTS / "baseline.json"


def _driver(ctx):
    return {"GL_RENDERER": ctx.info["GL_RENDERER"], "GL_VERSION": ctx.info["GL_VERSION"]}


@pytest.mark.parametrize("name", sorted(NAMED_STATES))
def test_snapshot_matches_baseline(name, render, headless, request):
    actual = render(NAMED_STATES[name](), SIZE)
    path = SNAPSHOTS / f"{name}.png"
    if request.config.getoption("--update-snapshots"):
        SNAPSHOTS.mkdir(exist_ok=True)
        Image.fromarray(actual).save(path)
        BASELINE_INFO.write_text(json.dumps(_driver(headless.ctx), indent=2) + "\n")
        return
    assert path.exists(), f"no baseline {path}; run the tests once with --update-snapshots"
    expected = np.asarray(Image.open(path).convert("RGB"))
    ok, report, diff = compare(actual, expected)
    if not ok:
        OUTPUT.mkdir(parents=True, exist_ok=True)
        Image.fromarray(actual).save(OUTPUT / f"{name}-actual.png")
        Image.fromarray(expected).save(OUTPUT / f"{name}-expected.png")
        if diff is not None:
            Image.fromarray(diff).save(OUTPUT / f"{name}-diff.png")
        baseline_driver = json.loads(BASELINE_INFO.read_text()) if BASELINE_INFO.exists() else {}
        driver = _driver(headless.ctx)
        note = "" if driver == baseline_driver else (
            f"\nNOTE: the baselines were made with {baseline_driver}, this run uses {driver}: "
            f"a different driver, not necessarily a regression.")
        pytest.fail(f"{name}: {report}; images in {OUTPUT}{note}")


def test_every_baseline_has_a_named_state():
    stale = {p.stem for p in SNAPSHOTS.glob("*.png")} - set(NAMED_STATES)
    assert not stale, f"baselines without a named state: {sorted(stale)}"


def test_comparison_catches_a_small_defect():
    """The policy must see a 8x8 block of wrong pixels, which RMS alone would not."""
    image = np.full((192, 256, 3), 200, dtype=np.uint8)
    broken = image.copy()
    broken[10:18, 10:18] = 0
    ok, report, _ = compare(broken, image)
    assert not ok, report
    assert compare(image, image)[0]
