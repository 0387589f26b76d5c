"""glDrawPixels' upload textures (app/gl/pixel_rectangles.py): kept between calls, least recently used first out."""

from __future__ import annotations

import numpy as np

import app
from app.gl import pixel_rectangles as raster


def draw_sizes(gl, sizes) -> None:
    """Zoomed, so that the images go through upload textures (unzoomed bytes go straight in)."""
    gl.glWindowPos2i(0, 0)
    gl.glPixelZoom(2.0, 2.0)
    for width, height in sizes:
        gl.glDrawPixels(
            width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.zeros((height, width, 4), np.uint8)
        )


def upload_textures(gl) -> dict:
    return {key: t for key, t in gl.pixels.textures.items() if key[0] in raster.TEXTURE_KINDS}


def test_thirty_label_sizes_are_made_once(monkeypatch):
    sizes = [(20 + i, 11 + i % 3) for i in range(30)]  # a scene's labels: every one its own size
    with app.headless((64, 64)) as gl:
        draw_sizes(gl, sizes)
        made = []
        original = gl.ctx.texture
        monkeypatch.setattr(gl.ctx, "texture", lambda *a, **k: made.append(a) or original(*a, **k))
        draw_sizes(gl, sizes)  # the next frame
        assert made == []
        assert len(upload_textures(gl)) == 30
        assert gl.glGetError() == 0


def test_the_budget_releases_the_least_recently_used_first(monkeypatch):
    monkeypatch.setattr(raster, "PIXEL_TEXTURE_BYTES", 3 * 16 * 16 * 4)  # room for three 16×16 RGBA
    with app.headless((64, 64)) as gl:
        draw_sizes(gl, [(16, 16), (16, 15), (16, 14)])
        draw_sizes(gl, [(16, 16)])  # used again: now the most recent
        draw_sizes(gl, [(16, 13)])  # a fourth must push the least recently used, 16×15, out
        kept = {(key[1], key[2]) for key in upload_textures(gl)}
        assert kept == {(16, 16), (16, 14), (16, 13)}
        total = sum(t.width * t.height * t.components for t in upload_textures(gl).values())
        assert total <= raster.PIXEL_TEXTURE_BYTES
        assert gl.glGetError() == 0
