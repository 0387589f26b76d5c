"""Text over a scene, the lecture's way: a picture made with pillow, put up with glDrawPixels.

The help overlay (`h`) must be readable from the back of a classroom, so the font size follows the
window: the panel is sized to fill most of the window's height (or width, whichever binds first)
rather than using a fixed point size that shrinks to nothing on a projector. The text is drawn on
an opaque panel so it stays legible over any scene (and gives the same bytes on the emulation and
on Mesa), through `glWindowPos` so that no matrix of the scene's has to be touched. The pixel
rectangle itself is `app.scene.labels`' (the lit scenes' text labels); this module only sizes the panel.
"""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw

from app.scene.labels import draw_pixels_at, font

# Fractions of the window the panel may take; the rest keeps the scene visible around it.
MAX_HEIGHT = 0.9
MAX_WIDTH = 0.9
LINE_SPACING = 1.25
SMALLEST = 8  # below this no font is readable anyway; the panel is clipped instead
LARGEST_FRACTION = 1 / 16  # a short help text should not turn into a poster
PANEL = (20, 22, 30, 255)
TEXT = (235, 235, 220, 255)
HEADING = (255, 210, 90, 255)


def font_size_for(lines: list[str], width: int, height: int) -> int:
    """The largest font size at which `lines` fit in the panel's share of a `width`×`height` window."""
    rows = len(lines) + 1  # one row of margin in all
    size = min(height * MAX_HEIGHT / (rows * LINE_SPACING), height * LARGEST_FRACTION)
    longest = max(lines, key=len, default="")
    if longest:
        probe = font(100)
        per_unit = probe.getlength(longest) / 100.0  # text width scales linearly with the size
        size = min(size, width * MAX_WIDTH / (per_unit + 1.0))
    return max(int(size), SMALLEST)


def text_panel(lines: list[str], width: int, height: int) -> np.ndarray:
    """(h, w, 4) uint8 RGBA picture of `lines` (row 0 at the top), the first line as a heading."""
    size = font_size_for(lines, width, height)
    face = font(size)
    step = int(round(size * LINE_SPACING))
    margin = size // 2
    text_width = max((face.getlength(line) for line in lines), default=0.0)
    panel_w = min(int(np.ceil(text_width)) + 2 * margin, width)
    panel_h = min(step * len(lines) + 2 * margin, height)
    image = Image.new("RGBA", (max(panel_w, 1), max(panel_h, 1)), PANEL)
    draw = ImageDraw.Draw(image)
    for i, line in enumerate(lines):
        draw.text((margin, margin + i * step), line, font=face, fill=HEADING if i == 0 else TEXT)
    return np.asarray(image)


def draw_rgba(gl, image: np.ndarray, x: int, y: int) -> None:
    """Draw an RGBA picture (row 0 at the top) with its bottom-left corner at window pixel (x, y).

    The depth test is switched off around it (an overlay lies in front of everything) and restored.
    The raster position and the pixel zoom (1, 1) are left as the overlay set them: GL has no cheap way
    to save them, and a lecture program sets both before each glDrawPixels of its own."""
    depth_test = gl.glIsEnabled(gl.GL_DEPTH_TEST)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glPixelZoom(1.0, 1.0)
    draw_pixels_at(gl, np.ascontiguousarray(image[::-1]), x, y)  # glDrawPixels reads bottom-up
    if depth_test:
        gl.glEnable(gl.GL_DEPTH_TEST)


def draw_help(gl, lines: list[str], width: int, height: int, image: np.ndarray | None = None) -> np.ndarray:
    """The help panel, top-left of the window; returns the picture so a caller can reuse it."""
    if image is None:
        image = text_panel(lines, width, height)
    margin = max(height // 40, 2)
    x = min(margin, max(width - image.shape[1], 0))
    y = max(height - margin - image.shape[0], 0)
    draw_rgba(gl, image, x, y)
    return image
