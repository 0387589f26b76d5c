"""Which edges of a polygon's triangles are the polygon's own: GL 1.x's edge flags (GL 2.1 §2.6.2).

In line mode GL draws a quad, a quad strip's quads and a polygon as their outlines; the diagonals
their triangulation adds are flagged as non-boundary edges and left out (the flags matter for
independent triangles too, but without glEdgeFlag every edge of those is a boundary; strips and
fans have no flags). A triangle's flag k is for its edge from corner k to corner k + 1 (mod 3), as
Mesa's draw module numbers them (DRAW_PIPE_EDGE_FLAG_k).

From app/gl/primitives.py's triangulations the diagonals are recognisable by their corners alone:
within a quad two corners are neighbours (index difference 1 or 3) or opposite (2); a quad strip's
diagonal joins 2k and 2k + 3; a polygon's edges join neighbours or the last corner to the first.
"""

from __future__ import annotations

import numpy as np

from app.enums import GL

POLYGON_PRIMITIVES = (GL["GL_QUADS"], GL["GL_QUAD_STRIP"], GL["GL_POLYGON"])


def boundary_flags(mode: int, vertex_count: int, triangles: np.ndarray) -> np.ndarray | None:
    """(m, 3) bool for the (m, 3) corner indices of one primitive's triangles; None where every
    edge is a boundary edge (every other primitive)."""
    if mode not in POLYGON_PRIMITIVES:
        return None
    corners = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    apart = np.abs(corners - np.roll(corners, -1, axis=1))
    if mode == GL["GL_QUADS"]:
        return apart != 2
    if mode == GL["GL_QUAD_STRIP"]:
        return apart != 3
    return (apart == 1) | (apart == vertex_count - 1)


def corner_flags(flags: np.ndarray) -> np.ndarray:
    """The flags as one float per triangle corner (the edge that starts there), for a vertex attribute."""
    return np.ascontiguousarray(flags, dtype=np.float32).reshape(-1)
