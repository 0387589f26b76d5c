"""A window split into equal viewports: several pictures of one scene side by side, GL-style.

Each cell is a `glViewport(x, y, w, h)` rectangle in window pixels with GL's origin at the bottom
left; cells are numbered row by row from the top left, as one reads a page.
"""

from __future__ import annotations

import math


def columns_for(count: int, width: int, height: int) -> int:
    """The column count that makes the cells closest to square (one column where nothing fits)."""
    best, best_badness = 1, math.inf
    for columns in range(1, count + 1):
        rows = math.ceil(count / columns)
        if width < columns or height < rows:  # a cell of no pixels has no aspect to compare
            continue
        aspect = (width / columns) / (height / rows)
        badness = abs(math.log(aspect))
        if badness < best_badness:
            best, best_badness = columns, badness
    return best


def grid(count: int, width: int, height: int, columns: int | None = None, top: int = 0):
    """`count` viewports (x, y, w, h) filling `width` x (`height` − `top`) below a `top` band.

    In a window too small for them some cells are empty (w or h 0); `drawable` keeps the others."""
    if count < 1:
        raise ValueError("a grid needs at least one cell")
    usable = max(0, height - top)
    columns = columns or columns_for(count, width, usable)
    rows = math.ceil(count / columns)
    cells = []
    for index in range(count):
        row, column = divmod(index, columns)
        x0, x1 = column * width // columns, (column + 1) * width // columns
        y1 = usable - row * usable // rows  # GL's y grows upwards: row 0 is the highest
        y0 = usable - (row + 1) * usable // rows
        cells.append((x0, y0, x1 - x0, y1 - y0))
    return cells


def drawable(viewport) -> bool:
    """Whether a viewport (x, y, w, h) holds a pixel: a projection needs w / h, an empty cell has none."""
    return viewport[2] >= 1 and viewport[3] >= 1
