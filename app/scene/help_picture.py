"""The window's help (F1) as a picture: the scene's keys beside the window's, in two columns.

Two columns of short lines let the font be about twice as large as one column of long ones; the
size is the largest at which both columns fit 90 % of the window (at most a sixteenth of its
height), so the help is readable from the back of a room at any window size.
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
    ("Tab", "next scene"),
    ("Esc", "quit"),
)


def help_picture(heading: str, scene_keys: dict, width: int, height: int, browsing: bool) -> np.ndarray:
    window = [(k, w) for k, w in WINDOW_KEYS if browsing or k != "Tab"]
    scene = list(scene_keys.items()) or [("", "(no keys: see F2)")]
    title = textwrap.wrap(heading, 60) or [""]
    rows = len(title) + max(len(scene), len(window)) + 1

    def layout(size: int):
        face = font(size)
        gap = size
        key_w = [
            max((face.getlength(k) for k, _ in column), default=0) + gap // 2 for column in (scene, window)
        ]
        what_w = [max((face.getlength(w) for _, w in column), default=0) for column in (scene, window)]
        columns = key_w[0] + what_w[0] + 2 * gap + key_w[1] + what_w[1]
        text_w = max([columns] + [face.getlength(line) for line in title])
        return face, key_w, what_w, gap, text_w + 2 * gap, rows * size * LINE_SPACING + gap

    size = max(int(min(height * FILL / (rows * LINE_SPACING), height / 16)), SMALLEST)
    while size > SMALLEST and layout(size)[4] > width * FILL:
        size -= 1
    face, key_w, what_w, gap, panel_w, panel_h = layout(size)
    image = Image.new(
        "RGBA", (max(min(int(panel_w), width), 1), max(min(int(panel_h), height), 1)), BACKGROUND
    )
    draw = ImageDraw.Draw(image)
    step = size * LINE_SPACING
    y = gap / 2
    for line in title:
        draw.text((gap, y), line, font=face, fill=KEY)
        y += step
    y += step / 2
    x = gap
    for index, column in enumerate((scene, window)):
        for row, (key, what) in enumerate(column):
            top = y + row * step
            draw.text((x + key_w[index] - face.getlength(key) - gap // 2, top), key, font=face, fill=KEY)
            draw.text((x + key_w[index], top), what, font=face, fill=TEXT)
        x += key_w[index] + what_w[index] + 2 * gap
    return np.asarray(image)
