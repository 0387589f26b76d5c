"""glBegin/glEnd primitives turned into independent triangles, lines and points.

Each triangle and line lists its provoking vertex last (the core profile's convention), which
keeps GL 1.x's flat-shading rule: the polygon's first vertex, every other primitive's last.
The triangulation is Mesa's own (draw module, last-vertex convention), so smooth-shaded quads
and polygons interpolate across the same diagonals as the native pipeline — including Mesa's one
shade-model-dependent rule, the GL_QUADS diagonal (`assemble`'s `shade_model`).

Immediate mode draws the collected vertices once each with these indices (an index buffer), so
the provoking vertex is the last index of each triangle or line, where a `flat` varying reads it.
"""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl.polygon_edges import boundary_flags

TRIANGLES, LINES, POINTS = "triangles", "lines", "points"


def _triangles(n: int) -> np.ndarray:
    return np.arange(n - n % 3).reshape(-1, 3)


def _triangle_strip(n: int) -> np.ndarray:
    i = np.arange(max(n - 2, 0))
    odd = i & 1
    return np.stack([i + odd, i + 1 - odd, i + 2], axis=1)


def _triangle_fan(n: int) -> np.ndarray:
    i = np.arange(max(n - 2, 0))
    return np.stack([np.zeros_like(i), i + 1, i + 2], axis=1)


def _polygon(n: int) -> np.ndarray:
    i = np.arange(max(n - 2, 0))
    return np.stack([i + 1, i + 2, np.zeros_like(i)], axis=1)  # vertex 0 provokes


def _quads(n: int) -> np.ndarray:
    q = np.arange(n // 4) * 4
    first = np.stack([q, q + 1, q + 3], axis=1)
    second = np.stack([q + 1, q + 2, q + 3], axis=1)
    return np.stack([first, second], axis=1).reshape(-1, 3)


def _smooth_quads(n: int) -> np.ndarray:
    q = np.arange(n // 4) * 4
    first = np.stack([q, q + 1, q + 2], axis=1)
    second = np.stack([q, q + 2, q + 3], axis=1)
    return np.stack([first, second], axis=1).reshape(-1, 3)


def _quad_strip(n: int) -> np.ndarray:
    q = np.arange(max((n - 2) // 2, 0)) * 2
    first = np.stack([q + 2, q, q + 3], axis=1)
    second = np.stack([q, q + 1, q + 3], axis=1)
    return np.stack([first, second], axis=1).reshape(-1, 3)


def _lines(n: int) -> np.ndarray:
    return np.arange(n - n % 2).reshape(-1, 2)


def _line_strip(n: int) -> np.ndarray:
    i = np.arange(max(n - 1, 0))
    return np.stack([i, i + 1], axis=1)


def _line_loop(n: int) -> np.ndarray:
    if n < 2:
        return np.zeros((0, 2), dtype=np.int64)
    i = np.arange(n)
    return np.stack([i, (i + 1) % n], axis=1)


def _points(n: int) -> np.ndarray:
    return np.arange(n).reshape(-1, 1)


ASSEMBLY = {
    GL["GL_POINTS"]: (POINTS, _points),
    GL["GL_LINES"]: (LINES, _lines),
    GL["GL_LINE_STRIP"]: (LINES, _line_strip),
    GL["GL_LINE_LOOP"]: (LINES, _line_loop),
    GL["GL_TRIANGLES"]: (TRIANGLES, _triangles),
    GL["GL_TRIANGLE_STRIP"]: (TRIANGLES, _triangle_strip),
    GL["GL_TRIANGLE_FAN"]: (TRIANGLES, _triangle_fan),
    GL["GL_QUADS"]: (TRIANGLES, _quads),
    GL["GL_QUAD_STRIP"]: (TRIANGLES, _quad_strip),
    GL["GL_POLYGON"]: (TRIANGLES, _polygon),
}


def assemble(mode: int, vertex_count: int, shade_model: int | None = None) -> tuple[str, np.ndarray]:
    """(kind, indices): indices has shape (primitives, 3 | 2 | 1), provoking vertex last.

    With `shade_model` GL_SMOOTH (or PHONG), GL_QUADS split as Mesa splits them when shading is
    smooth: along the 0–2 diagonal (the first-vertex decomposition; measured against the native
    pipeline, which differs from the flat case by up to 50/255 across a quad). Flat quads, and
    meshes whose shade model is unknown when they are built (None), keep the last-vertex split,
    whose triangles both end in the provoking vertex 3; for convex quads both cover the same pixels.
    A smooth quad whose draw Mesa has to clip (any vertex of the draw outside the view volume) goes
    through its clipping pipeline, which splits it like the flat case: the batch keeps both index
    sets and picks one per draw (app/gl/batch.py, `Batch.take`).
    """
    if mode == GL["GL_QUADS"] and shade_model is not None and shade_model != GL["GL_FLAT"]:
        return TRIANGLES, _smooth_quads(vertex_count)
    kind, build = ASSEMBLY[mode]
    return kind, build(vertex_count)


class IndexCache:
    """`assemble` as flat, read-only uint32 arrays, remembered per (mode, count, shade model):
    a program draws the same primitive sizes frame after frame (one per sphere stack), so glEnd
    builds each index list once instead of once per primitive."""

    def __init__(self, limit: int = 4096) -> None:
        self._limit = limit
        self._built: dict[tuple[int, int, bool], tuple[str, np.ndarray]] = {}
        self._edges: dict[tuple[int, int, bool], np.ndarray | None] = {}

    @staticmethod
    def _key(mode: int, count: int, shade_model: int) -> tuple[int, int, bool]:
        return mode, count, mode == GL["GL_QUADS"] and shade_model != GL["GL_FLAT"]

    def get(self, mode: int, count: int, shade_model: int) -> tuple[str, np.ndarray]:
        key = self._key(mode, count, shade_model)
        found = self._built.get(key)
        if found is None:
            if len(self._built) >= self._limit:  # a program with endlessly varying sizes
                self._built.clear()
                self._edges.clear()
            kind, indices = assemble(mode, count, shade_model)
            flat = np.ascontiguousarray(indices.reshape(-1), dtype=np.uint32)
            flat.flags.writeable = False
            found = self._built[key] = (kind, flat)
        return found

    def edges(self, mode: int, count: int, shade_model: int) -> np.ndarray | None:
        """The edge flags of `get`'s triangles (app/gl/polygon_edges.py), remembered alike: line mode
        asks for them at every glEnd."""
        key = self._key(mode, count, shade_model)
        if key not in self._edges:
            triangles = self.get(mode, count, shade_model)[1].reshape(-1, 3)
            self._edges[key] = boundary_flags(mode, count, triangles)
        return self._edges[key]
