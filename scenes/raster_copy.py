"""Raster copying (rasterkopiering): a blue triangle, copied, read back and drawn zoomed.

Lecture pages 89 (C) and 91 (JOGL); both versions give this picture. What you see, bottom left
origin: the blue triangle (0,0) (50,0) (50,70) drawn with GL_POLYGON; at (100,100) an exact copy
made with glCopyPixels; at (200,100) the same 50x70 pixels read back with glReadPixels into the
30000-byte array `Minne` and drawn with glDrawPixels zoomed 2x3 (100x210 pixels); at (200,10)
the 4x4 array M — a row of red, of green, of blue, of yellow pixels, GL_BYTE 127 meaning full
intensity — zoomed 4x4 into a 16x16 block.

Why the zoomed copy is not skewed: glReadPixels packs each 50-pixel RGB row (150 bytes) padded
to 152 bytes under the default GL_PACK_ALIGNMENT of 4, and glDrawPixels unpacks with the same
default GL_UNPACK_ALIGNMENT, so writer and reader agree. The 4x4 M is 12 bytes per row, already a
multiple of 4.

Why parts vanish in small windows: a raster position outside the window's clip volume is
*invalid*, and GL then draws nothing at all for the following glDrawPixels / glCopyPixels — at
150x100, (200,100) and (200,10) are outside, so only the triangle and nothing else (not even a
clipped piece of the zoomed image) appears; at 260x180 the zoomed copy starts at x=200 and is
clipped at the window edge.
"""

from __future__ import annotations

import numpy as np

from app.scene.base import Scene

M = [127, 0, 0, 127, 0, 0, 127, 0, 0, 127, 0, 0,
     0, 127, 0, 0, 127, 0, 0, 127, 0, 0, 127, 0,
     0, 0, 127, 0, 0, 127, 0, 0, 127, 0, 0, 127,
     127, 127, 0, 127, 127, 0, 127, 127, 0, 127, 127, 0]  # fmt: skip


class RasterCopy(Scene):
    """Raster copying: glCopyPixels, glReadPixels and zoomed glDrawPixels of a blue triangle."""

    name = "raster-copy"
    page = "89, 91"
    size = (400, 300)
    pixel_exact = True  # the window shows it at a whole zoom, centred, rather than stretched

    def my_figure(self, gl, x: int, y: int) -> None:
        gl.glBegin(gl.GL_POLYGON)
        gl.glVertex2i(x, y)
        gl.glVertex2i(x + 50, y)
        gl.glVertex2i(x + 50, y + 70)
        gl.glEnd()

    def display(self, gl) -> None:
        minne = np.zeros(30000, dtype=np.int8)  # GLbyte Minne[30000];
        m = np.array(M, dtype=np.int8)  # GLbyte M[48] = {...};
        gl.glClearColor(1.0, 1.0, 1.0, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glColor3f(0.0, 0.0, 1.0)
        self.my_figure(gl, 0, 0)
        gl.glRasterPos2d(100, 100)
        gl.glCopyPixels(0, 0, 50, 70, gl.GL_COLOR)
        gl.glReadPixels(0, 0, 50, 70, gl.GL_RGB, gl.GL_BYTE, minne)
        gl.glRasterPos2d(200, 100)
        gl.glPixelZoom(2.0, 3.0)
        gl.glDrawPixels(50, 70, gl.GL_RGB, gl.GL_BYTE, minne)
        gl.glRasterPos2d(200, 10)
        gl.glPixelZoom(4.0, 4.0)
        gl.glDrawPixels(4, 4, gl.GL_RGB, gl.GL_BYTE, m)
        gl.glPixelZoom(1.0, 1.0)

    def reshape(self, gl, width: int, height: int) -> None:  # myReshape
        gl.glViewport(0, 0, width, height)
        self.global_height = height
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0.0, width, 0.0, height, -1.0, 1.0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
