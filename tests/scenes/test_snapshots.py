"""Snapshot tests: every scene at each of its example parameter sets against a committed PNG.

References are regenerated only by `make snapshots` (pytest --update-snapshots) and reviewed
as pictures. On a mismatch the rendered image and an amplified difference are written to
out/snapshot-failures/ so the failure can be looked at, not only read."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from app.oracle.compare import side_by_side
from app.oracle.metrics import compare
from app.scene.headless import render_scene
from scenes import all_scenes

SNAPSHOTS = Path(__file__).parent / "snapshots"
FAILURES = Path("out") / "snapshot-failures"
MIN_MATCH = 0.999  # llvmpipe is deterministic; the margin absorbs a rare rounding change


def snapshot_name(scene: str, values: dict) -> str:
    suffix = "".join(f"_{k}-{v}" for k, v in sorted(values.items())).replace(",", "-").replace(" ", "")
    return f"{scene}{suffix}.png"


CASES = [(name, values) for name, cls in all_scenes().items() for values in cls.examples]


@pytest.mark.parametrize(("scene", "values"), CASES, ids=[snapshot_name(n, v)[:-4] for n, v in CASES])
def test_scene_matches_snapshot(scene, values, request):
    cls = all_scenes()[scene]
    image = render_scene(cls(**values))
    path = SNAPSHOTS / snapshot_name(scene, values)
    if request.config.getoption("--update-snapshots"):
        SNAPSHOTS.mkdir(exist_ok=True)
        Image.fromarray(image).save(path)
        return
    assert path.exists(), f"no snapshot {path.name}: run `make snapshots` and review the picture"
    reference = np.asarray(Image.open(path).convert("RGBA"))
    assert reference.shape == image.shape, f"{path.name}: size {reference.shape} vs rendered {image.shape}"
    metrics = compare(reference, image, flip=False)
    if metrics["match"] < MIN_MATCH:
        os.makedirs(FAILURES, exist_ok=True)
        Image.fromarray(image).save(FAILURES / path.name)
        Image.fromarray(side_by_side(reference, image, labels=("snapshot", "rendered"))).save(
            FAILURES / f"diff-{path.name}"
        )
    assert metrics["match"] >= MIN_MATCH, f"{path.name}: match {metrics['match']:.4%}, see {FAILURES}"
