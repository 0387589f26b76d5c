"""Every scene, at each example parameter set native can draw: the emulation against Mesa's own
fixed-function pipeline, at least 99.5 % of pixels within 2/255."""

from __future__ import annotations

import pytest

from app.oracle.compare import compare_images
from app.scene.headless import render_scene
from scenes import all_scenes

CASES = [
    (name, values)
    for name, cls in all_scenes().items()
    for values in cls.examples
    if cls.native_can_draw({**{k: p.default for k, p in cls.params.items()}, **values})
]


@pytest.mark.parametrize(("scene", "values"), CASES, ids=[f"{n}{sorted(v.items())}" for n, v in CASES])
def test_emulated_matches_native(scene, values, xvfb):
    cls = all_scenes()[scene]
    emulated = render_scene(cls(**values))
    native = render_scene(cls(**values), fixed_function="native")
    metrics = compare_images(emulated, native)
    assert metrics["match"] >= 0.995, f"{scene} {values}: match {metrics['match']:.4%}, max {metrics['max']}"
