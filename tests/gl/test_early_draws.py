"""Batches drawn early (app/gl/draw_batch.py, EARLY_DRAW_VERTICES): a long run of glBegin/glEnd is
drawn in pieces so llvmpipe can rasterise while Python goes on — with the same pixels as one draw,
against Mesa too, and never for quads whose split Mesa decides per draw."""

from __future__ import annotations

import numpy as np
import pytest
from lighting_harness import assert_matches, camera, sphere

import app
from app.gl import draw_batch


def lit_spheres(gl, mode_quads: bool = False) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    camera(gl, distance=4.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    if mode_quads:
        for i in range(400):  # 400 glBegin/glEnd quads, the last row beyond the view's edge
            x, y = -1.9 + 0.19 * (i % 20), -1.9 + 0.2 * (i // 20)
            gl.glBegin(gl.GL_QUADS)
            for dx, dy in ((0, 0), (0.17, 0), (0.17, 0.17), (0, 0.17)):
                gl.glNormal3f(0.3 * dx, 0.2 * dy, 1.0)
                gl.glVertex3f(x + dx, y + dy, 0.1 * np.sin(3 * x))
            gl.glEnd()
        return
    for offset in (-0.6, 0.6):
        gl.glPushMatrix()
        gl.glTranslatef(offset, 0.0, 0.0)
        sphere(gl, 0.7, 32, 24)  # 24 strips of 66 vertices: early draws after every 16 strips
        gl.glPopMatrix()


def pictures(program, threshold: int) -> np.ndarray:
    original = draw_batch.EARLY_DRAW_VERTICES
    draw_batch.EARLY_DRAW_VERTICES = threshold
    try:
        with app.headless((96, 96)) as gl:
            program(gl)
            return gl.read_image()
    finally:
        draw_batch.EARLY_DRAW_VERTICES = original


@pytest.mark.parametrize("threshold", [64, 1024])
def test_pieces_draw_what_one_draw_does(threshold):
    whole = pictures(lit_spheres, 10**9)
    assert np.array_equal(pictures(lit_spheres, threshold), whole)
    assert (whole[..., :3] > 0).any()


def test_pieces_match_mesa():
    assert_matches(lit_spheres, size=(96, 96), at_least=1.0)


def test_smooth_quads_stay_one_draw(monkeypatch):
    """Mesa splits smooth quads by whether the whole draw is clipped: pieces could split apart."""
    draws = []
    original = draw_batch.DrawBatch.flush

    def counting(self):
        draws.append(self.batch.count)
        original(self)

    monkeypatch.setattr(draw_batch.DrawBatch, "flush", counting)
    monkeypatch.setattr(draw_batch, "EARLY_DRAW_VERTICES", 64)
    with app.headless((96, 96)) as gl:
        lit_spheres(gl, mode_quads=True)
        gl.finish()
    assert max(draws) == 1600  # all 400 quads in one draw despite the low threshold of 64
    assert_matches(lambda gl: lit_spheres(gl, mode_quads=True), size=(96, 96), at_least=1.0)


def nine_spheres(gl) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    camera(gl, distance=6.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    quadric = gl.gluNewQuadric()
    for i in range(9):
        gl.glPushMatrix()
        gl.glTranslatef(0.9 * (i % 3 - 1), 0.9 * (i // 3 - 1), -0.3 * i)
        gl.gluSphere(quadric, 0.4, 24, 16)  # 720 triangles, 2,160 indices a draw
        gl.glPopMatrix()
    gl.gluDeleteQuadric(quadric)


def test_queued_work_goes_to_the_rasteriser_before_the_next_draw(monkeypatch):
    """Once FLUSH_AFTER_VERTICES are queued the next draw flushes first; the frame's last draw is
    followed by no flush of its own (nothing would overlap it), and the picture is Mesa's."""
    from app.gl import drawing

    events = []
    with app.headless((96, 96)) as gl:
        gl.hide_back_faces = False  # every draw 2,160 indices, whatever the view
        driver_flush, draw = gl.driver.glFlush, drawing.Draw._draw
        monkeypatch.setattr(gl.driver, "glFlush", lambda: (events.append("flush"), driver_flush()))
        monkeypatch.setattr(drawing.Draw, "_draw", lambda self, *a: (events.append("draw"), draw(self, *a)))
        nine_spheres(gl)
        assert events == ["draw"] + ["flush", "draw"] * 8, events  # each draw passes 2,048 alone
        events.clear()
        gl.glFinish()  # the frame's end: the count starts again
        nine_spheres(gl)
        assert events[:3] == ["draw", "flush", "draw"]
    monkeypatch.undo()
    assert_matches(nine_spheres, size=(96, 96), at_least=1.0)


def test_small_draws_are_flushed_only_once_enough_is_queued(monkeypatch):
    from app.gl import drawing

    events = []
    monkeypatch.setattr(drawing, "FLUSH_AFTER_VERTICES", 3 * 2160)
    with app.headless((96, 96)) as gl:
        gl.hide_back_faces = False
        driver_flush, draw = gl.driver.glFlush, drawing.Draw._draw
        monkeypatch.setattr(gl.driver, "glFlush", lambda: (events.append("flush"), driver_flush()))
        monkeypatch.setattr(drawing.Draw, "_draw", lambda self, *a: (events.append("draw"), draw(self, *a)))
        nine_spheres(gl)
    assert events == ["draw"] * 3 + ["flush"] + ["draw"] * 3 + ["flush"] + ["draw"] * 3, events
