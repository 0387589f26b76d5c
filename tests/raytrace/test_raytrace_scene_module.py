"""The `raytrace` scene puts the traced pixels on screen unchanged (emulated and native GL)."""

from __future__ import annotations

import numpy as np
import pytest

import app
from app.raytrace.cpu import render_cpu, to_uint8
from app.raytrace.scene_file import load_scene
from scenes.raytrace_scene import RaytraceScene


@pytest.mark.parametrize("fixed_function", ["emulated", "native"])
def test_scene_draws_the_traced_image(fixed_function):
    scene = RaytraceScene(file="scenes/raytrace/lecture.toml", depth=1)
    with app.headless(size=(90, 70), fixed_function=fixed_function) as gl:
        scene.init(gl)
        scene.reshape(gl, 90, 70)
        scene.display(gl)
        shown = gl.read_image()[:, :, :3]
    traced = load_scene("scenes/raytrace/lecture.toml").with_overrides(size=(90, 70), max_depth=1)
    assert np.array_equal(shown, to_uint8(render_cpu(traced, progress=False)[0]))
