"""Text labels as pixel rectangles: pillow draws the text, glDrawPixels puts it in the window.

The lecture's raster operations (pages 89–91) at work in the lit scenes: a label is an RGBA image
whose rows run bottom to top, as glDrawPixels reads them, drawn at a window position with
glWindowPos2i. The text is opaque on its own background (no blending), so the same bytes land in the
framebuffer on the emulation and on Mesa's own pipeline.

A label's size is what the scene asks for at the window heights the scenes were designed at (up to
`DESIGN_HEIGHT`); a taller window (a projector at 1080 lines) scales every label with its height,
and the window's text-size keys multiply that by `text_scale` — so labels stay as readable as the
window's own text instead of shrinking to 1 % of the screen.
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

# 11 px labels are 2 % of this height; below it labels keep the size the scene asks for.
DESIGN_HEIGHT = 550
text_scale = 1.0  # the window's Ctrl+plus / Ctrl+minus factor; headless renders keep 1

WHITE = (255, 255, 255)
BLACK = (0, 0, 0)


@lru_cache(maxsize=16)
def font(size: int = 11):
    """DejaVu Sans as matplotlib (a dependency) ships it — it has the lecture's å, ä, ö, which
    Pillow's built-in font lacks; the same file everywhere keeps the labels' pixels reproducible."""
    try:
        import matplotlib

        return ImageFont.truetype(str(Path(matplotlib.get_data_path()) / "fonts/ttf/DejaVuSans.ttf"), size)
    except (ImportError, OSError):
        return ImageFont.load_default(size=size)


def text_pixels(text: str, color=WHITE, background=BLACK, size: int = 11, pad: int = 2) -> np.ndarray:
    """`text` (lines split at "\\n") as an (h, w, 4) uint8 RGBA array, row 0 at the *bottom*.

    Made once per text and style (read-only, shared): scenes label every frame, and pillow's
    layout and rendering cost about 0.5 ms a label, the better part of a lit scene's frame."""
    rgb = tuple(int(c) for c in color)
    return _text_pixels(str(text), rgb, tuple(int(c) for c in background), int(size), int(pad))


@lru_cache(maxsize=512)
def _text_pixels(text: str, color: tuple, background: tuple, size: int, pad: int) -> np.ndarray:
    face = font(size)
    probe = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    left, top, right, bottom = probe.multiline_textbbox((0, 0), text, font=face, spacing=2)
    width, height = right - left + 2 * pad, bottom - top + 2 * pad
    image = Image.new("RGBA", (max(width, 1), max(height, 1)), (*background, 255))
    ImageDraw.Draw(image).multiline_text(
        (pad - left, pad - top), text, fill=(*color, 255), font=face, spacing=2
    )
    pixels = np.ascontiguousarray(np.asarray(image)[::-1])
    pixels.setflags(write=False)
    return pixels


def draw_pixels_at(gl, pixels: np.ndarray, x: int, y: int) -> None:
    """glWindowPos2i(x, y) + glDrawPixels of an RGBA array (bottom-up rows): its lower-left at (x, y)."""
    height, width = pixels.shape[:2]
    gl.glWindowPos2i(int(x), int(y))
    gl.glDrawPixels(width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pixels)


def scaled_size(size: int, window_height: int | None) -> int:
    """`size` as drawn in a window `window_height` pixels high (see the module's docstring)."""
    factor = max(1.0, (window_height or 0) / DESIGN_HEIGHT) * text_scale
    return max(int(round(size * factor)), 6)


def window_height(gl) -> int | None:
    """The framebuffer's height (the emulation's `size`, the oracle's `height`)."""
    size = getattr(gl, "size", None)
    return size[1] if size is not None else getattr(gl, "height", None)


def draw_label(gl, text: str, x: int, y: int, color=WHITE, background=BLACK, size: int = 11, anchor="ll"):
    """Draw `text` with its lower-left (anchor "ll"), lower-centre ("lc") or upper-left ("ul") at
    window pixel (x, y), origin bottom-left as GL counts. Returns the label's (width, height)."""
    pixels = text_pixels(text, color, background, scaled_size(size, window_height(gl)))
    height, width = pixels.shape[:2]
    if anchor == "lc":
        x -= width // 2
    elif anchor == "ul":
        y -= height
    elif anchor != "ll":
        raise ValueError(f"anchor must be ll, lc or ul, not {anchor!r}")
    draw_pixels_at(gl, pixels, x, y)
    return width, height
