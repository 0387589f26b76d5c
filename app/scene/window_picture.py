"""A picture of the window without a window: the scene's frame with the parameter panel and the
status line over it, composed headless by the window's own pieces (compositor, panel, status
line), for the README (`python -m app docs` writes docs/window-panel.png)."""

from __future__ import annotations

import time

import numpy as np

from app.scene.base import Scene
from app.scene.compositor import Compositor
from app.scene.panel import ParameterPanel
from app.scene.panel_picture import draw_panel
from app.scene.status_line import driver_name, status_picture, status_text
from app.scene.text_size import pixels_for


def window_picture(scene: Scene, size=(1280, 720), selected: int = 0, backend: str = "auto") -> np.ndarray:
    """(h, w, 4) uint8, row 0 at the top: what the window shows with F2 and F3 on."""
    from app.context import open_core
    from app.gl.emulator import EmulatedGL

    width, height = size
    core = open_core(backend)
    gl = EmulatedGL(core, size)
    compositor = Compositor(core.ctx)
    target_texture = core.ctx.texture(size, 4)
    target = core.ctx.framebuffer([target_texture])
    try:
        scene.in_window = True
        scene.init(gl)
        scene.reshape(gl, width, height)
        started = time.perf_counter()
        scene.display(gl)
        gl.finish()
        frame_ms = (time.perf_counter() - started) * 1000.0
        compositor.frame(target, gl.fbo, gl.color_texture, 1, size)
        text_px = pixels_for(height)
        panel = ParameterPanel()
        panel.selected = selected
        image = draw_panel(panel, scene, width, height, text_px).image
        margin = max(text_px // 2, 2)
        compositor.image(target, "panel", image, width - image.shape[1] - margin, margin)
        line = status_picture(status_text(scene, frame_ms, "emulated", driver_name(core.ctx)), width, text_px)
        compositor.image(target, "status", line, 0, height - line.shape[0])
        data = target.read(components=4, alignment=1)
        return np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1].copy()
    finally:
        target.release()
        target_texture.release()
        compositor.release()
        gl.release()
        core.release()
