"""Pictures for people: labelled side-by-side strips and the contact sheet of every scene."""

from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw, ImageFont

LABEL_HEIGHT = 18
BACKGROUND = (32, 32, 36)


def _font(size: int = 12):
    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1 has one fixed size
        return ImageFont.load_default()


def labelled_strip(images: list[np.ndarray], labels: list[str], gap: int = 4) -> np.ndarray:
    """Images side by side on a dark band, each with its label above it."""
    height = max(im.shape[0] for im in images)
    width = sum(im.shape[1] for im in images) + gap * (len(images) + 1)
    canvas = Image.new("RGB", (width, height + LABEL_HEIGHT + gap), BACKGROUND)
    draw = ImageDraw.Draw(canvas)
    x = gap
    for image, label in zip(images, labels, strict=True):
        canvas.paste(Image.fromarray(np.ascontiguousarray(image[:, :, :3])), (x, LABEL_HEIGHT))
        draw.text((x + 2, 2), label, fill=(230, 230, 230), font=_font())
        x += image.shape[1] + gap
    return np.asarray(canvas)


def contact_sheet(entries: list[tuple[str, np.ndarray]], columns: int = 3, cell: int = 320) -> np.ndarray:
    """Every scene's picture, scaled into equal cells with its name, in a grid."""
    rows = -(-len(entries) // columns)
    sheet = Image.new("RGB", (columns * (cell + 8) + 8, rows * (cell + LABEL_HEIGHT + 8) + 8), BACKGROUND)
    draw = ImageDraw.Draw(sheet)
    for i, (name, image) in enumerate(entries):
        picture = Image.fromarray(np.ascontiguousarray(image[:, :, :3]))
        picture.thumbnail((cell, cell), Image.Resampling.LANCZOS)
        x = 8 + (i % columns) * (cell + 8)
        y = 8 + (i // columns) * (cell + LABEL_HEIGHT + 8)
        draw.text((x + 2, y + 2), name, fill=(230, 230, 230), font=_font(13))
        sheet.paste(picture, (x + (cell - picture.width) // 2, y + LABEL_HEIGHT))
    return np.asarray(sheet)
