"""Ray tracing in a window (scenes/raytrace_scene.py with `in_window`): a band of rows per frame,
ending in exactly the picture traced at once; the shipped scene file is found from any folder."""

from __future__ import annotations

import numpy as np

import app
from app.scene.headless import render_scene
from scenes import scene_class


def test_tracing_by_bands_ends_in_the_picture_traced_at_once(monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)  # a student's folder: the default file is still found
    monkeypatch.setattr("scenes.raytrace_scene.RAYS_PER_BAND", 64 * 8)  # 8 rows a frame
    scene = scene_class("raytrace")()
    scene.in_window = True
    frames = []
    with app.headless((64, 48)) as gl:
        scene.init(gl)
        scene.reshape(gl, 64, 48)
        for _ in range(7):
            scene.display(gl)
            frames.append(gl.read_image())
    whole = render_scene(scene_class("raytrace")(), (64, 48))
    assert not np.array_equal(frames[0], whole)  # the first frame has only the top band
    assert not frames[0][-8:, :, :3].any()  # ... and the rows below it still black
    assert not frames[0][24:, :, :3].any()  # below the progress label, nothing traced yet
    assert np.array_equal(frames[5], whole) and np.array_equal(frames[6], whole)  # 48 rows in 6 frames


def test_on_a_hardware_gpu_the_window_traces_at_once_with_the_gpu_tracer(monkeypatch):
    from scenes import raytrace_scene

    scene = scene_class("raytrace")()
    scene.in_window = True
    with app.headless((64, 48)) as gl:
        assert not raytrace_scene.hardware_gpu(gl)  # llvmpipe here: the CPU by bands
        monkeypatch.setattr(raytrace_scene, "hardware_gpu", lambda gl: True)  # as on a real GPU
        scene.init(gl)
        scene.reshape(gl, 64, 48)
        scene.display(gl)
        first = gl.read_image()
    cpu = render_scene(scene_class("raytrace")(), (64, 48))
    close = (np.abs(first.astype(int) - cpu).max(axis=2) <= 2).mean()
    assert close >= 0.99  # the whole picture in the first frame, as the CPU traces it
    assert scene.gpu is not None
