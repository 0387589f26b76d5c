"""The window's help (F1) as a picture: the scene's keys and the window's, in two columns or one.

The layout that allows the largest font wins — two columns of short lines on a wide window, one
column on a narrow or tall one — at the largest size where it fits 90 % of the window (at most a
sixteenth of its height), so the help is readable from the back of a room at any window size.
"""

from __future__ import annotations

import textwrap

import numpy as np
from PIL import Image, ImageDraw

from app.scene.labels import font

BACKGROUND = (20, 22, 30, 235)
TEXT = (235, 235, 220, 255)
KEY = (255, 210, 90, 255)
FILL = 0.9
LINE_SPACING = 1.3
SMALLEST = 6

WINDOW_KEYS = (
    ("F1", "help"),
    ("F2", "parameter panel"),
    ("F3", "status line"),
    ("F4", "pixel zoom / fill"),
    ("F5", "reload the file"),
    ("F11", "fullscreen"),
    ("F12", "screenshot"),
    ("Ctrl+R", "record / stop"),
    ("Ctrl+ +/-", "text size"),
    ("Tab", "next scene (Shift: back)"),
    ("Ctrl+1-9", "scene by number"),
    ("Esc", "quit"),
)


class Layout:
    """Title lines and columns of (key, what) rows, measured at one font size."""

    def __init__(self, title: list[str], columns: list[list[tuple[str, str]]], size: int) -> None:
        self.title, self.columns, self.size = title, columns, size
        self.face = face = font(size)
        self.gap = size
        self.key_w = [max((face.getlength(k) for k, _ in c), default=0) + size // 2 for c in columns]
        self.what_w = [max((face.getlength(w) for _, w in c), default=0) for c in columns]
        body = sum(self.key_w) + sum(self.what_w) + 2 * self.gap * (len(columns) - 1)
        self.width = max([body] + [face.getlength(line) for line in title]) + 2 * self.gap
        rows = len(title) + max(len(c) for c in columns) + 1
        self.height = rows * size * LINE_SPACING + self.gap

    def fits(self, width: int, height: int) -> bool:
        return self.width <= width * FILL and self.height <= height * FILL


def largest(title, columns, width: int, height: int, scale: float = 1.0) -> Layout:
    """The largest layout that fits; `scale` (the text-size keys) moves the cap of 1/16 height."""
    rows = len(title) + max(len(c) for c in columns) + 1
    size = max(int(min(height * FILL / (rows * LINE_SPACING), height / 16 * scale)), SMALLEST)
    layout = Layout(title, columns, size)
    while size > SMALLEST and not layout.fits(width, height):
        size -= 1
        layout = Layout(title, columns, size)
    return layout


def help_picture(
    heading: str, scene_keys: dict, width: int, height: int, browsing: bool, scale=1.0
) -> np.ndarray:
    return draw(help_layout(heading, scene_keys, width, height, browsing, scale), width, height)


def help_layout(heading: str, scene_keys: dict, width: int, height: int, browsing: bool, scale=1.0) -> Layout:
    window = [(k, w) for k, w in WINDOW_KEYS if browsing or k not in ("Tab", "Ctrl+1-9")]
    scene = list(scene_keys.items()) or [("", "(no keys: see F2)")]
    candidates = [
        largest(textwrap.wrap(heading, 60) or [""], [scene, window], width, height, scale),
        largest(textwrap.wrap(heading, 36) or [""], [scene, window], width, height, scale),
        largest(textwrap.wrap(heading, 36) or [""], [scene + window], width, height, scale),
    ]
    return max(candidates, key=lambda c: c.size)  # the first of the largest: two columns on a tie


def draw(layout: Layout, width: int, height: int) -> np.ndarray:
    size = (max(min(int(layout.width), width), 1), max(min(int(layout.height), height), 1))
    image = Image.new("RGBA", size, BACKGROUND)
    paint = ImageDraw.Draw(image)
    face, gap = layout.face, layout.gap
    step = layout.size * LINE_SPACING
    y = gap / 2
    for line in layout.title:
        paint.text((gap, y), line, font=face, fill=KEY)
        y += step
    y += step / 2
    x = gap
    for index, column in enumerate(layout.columns):
        for row, (key, what) in enumerate(column):
            top = y + row * step
            paint.text(
                (x + layout.key_w[index] - face.getlength(key) - gap // 2, top), key, font=face, fill=KEY
            )
            paint.text((x + layout.key_w[index], top), what, font=face, fill=TEXT)
        x += layout.key_w[index] + layout.what_w[index] + 2 * gap
    return np.asarray(image)
