"""Golden-image comparison with a written tolerance policy.

Policy (both must hold):
* RMS over all pixels and channels <= 1.0 (on the 0..255 scale), and
* at most 0.1 % of the pixels differ by more than 24 in any channel.

Why: llvmpipe renders bit-exactly on the same Mesa build, so a correct run
differs by 0.  Another Mesa version may move anti-aliased edge pixels by a few
levels (small RMS, few strong pixels); a real regression -- a cube moved, a
wrong colour, a missing axis -- changes hundreds of pixels by far more than
24.  An RMS threshold alone would miss small defects (one fully wrong pixel
moves a 256x192 image's RMS by only ~0.5), hence the cap on strong pixels.
"""

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

SNAPSHOTS = Path(__file__).parent / "snapshots"
OUTPUT = Path(__file__).parent.parent / "test-output" / "snapshots"
BASELINE_INFO = SNAPSHOTS / "baseline.json"

RMS_LIMIT = 1.0
STRONG_DIFFERENCE = 24
STRONG_FRACTION_LIMIT = 0.001


def compare(actual, expected):
    """(ok, report, diff_image) for two (H, W, 3) uint8 images."""
    if actual.shape != expected.shape:
        return False, f"size {actual.shape} != expected {expected.shape}", None
    diff = np.abs(actual.astype(np.int16) - expected.astype(np.int16))
    rms = float(np.sqrt(np.mean(diff.astype(np.float64) ** 2)))
    strong = int(np.count_nonzero(diff.max(axis=-1) > STRONG_DIFFERENCE))
    limit = int(STRONG_FRACTION_LIMIT * diff.shape[0] * diff.shape[1])
    ok = rms <= RMS_LIMIT and strong <= limit
    report = f"RMS {rms:.3f} (limit {RMS_LIMIT}), {strong} strongly differing pixels (limit {limit})"
    # Diff image: black where equal, bright red where different (amplified x4).
    magnitude = np.clip(diff.max(axis=-1) * 4, 0, 255).astype(np.uint8)
    diff_image = np.stack([magnitude, magnitude // 4, magnitude // 4], axis=-1)
    return ok, report, diff_image


def _driver(ctx):
    return {"GL_RENDERER": ctx.info["GL_RENDERER"], "GL_VERSION": ctx.info["GL_VERSION"]}


def check_against_baseline(name, actual, ctx, update):
    """Compare ``actual`` with tests/snapshots/<name>.png, or rewrite it when ``update``.

    On failure, writes actual/expected/diff PNGs to test-output/snapshots/ and
    says whether the GL driver differs from the one the baselines were made with.
    """
    path = SNAPSHOTS / f"{name}.png"
    if update:
        SNAPSHOTS.mkdir(exist_ok=True)
        Image.fromarray(actual).save(path)
        BASELINE_INFO.write_text(json.dumps(_driver(ctx), indent=2) + "\n")
        return
    assert path.exists(), f"no baseline {path}; run the tests once with --update-snapshots"
    expected = np.asarray(Image.open(path).convert("RGB"))
    ok, report, diff = compare(actual, expected)
    if ok:
        return
    OUTPUT.mkdir(parents=True, exist_ok=True)
    for label, image in (("actual", actual), ("expected", expected), ("diff", diff)):
        if image is not None:
            Image.fromarray(image).save(OUTPUT / f"{name}-{label}.png")
    baseline_driver = json.loads(BASELINE_INFO.read_text()) if BASELINE_INFO.exists() else {}
    driver = _driver(ctx)
    note = (
        ""
        if driver == baseline_driver
        else (
            f"\nNOTE: the baselines were made with {baseline_driver}, this run uses {driver}: "
            f"a different driver, not necessarily a regression."
        )
    )
    pytest.fail(f"{name}: {report}; images in {OUTPUT}{note}")
