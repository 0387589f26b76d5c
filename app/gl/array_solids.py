"""Whether an array draw's triangles are a closed convex solid, so that the back faces the depth test
must hide can be left out of its draws as GLUT's and GLU's spheres leave theirs out
(app/gl/hidden_faces.py, whose argument needs exactly that: a convex surface with no hole, so that
its front covers every sample its back could reach).

GLUT and GLU know their shapes are closed and convex; a program's arrays are only data, so the data
is checked: every vertex on the inner side of every face's plane (convex), and every edge shared by
exactly two faces (closed). Positions closer than `WELD` of the solid's extent count as one corner:
a sphere's seam repeats its first meridian as sin(2π) ≈ -2.4e-16 rather than 0, and its poles'
corners differ by as little, which float32 transformation and the rasteriser's 1/256-pixel snapping
put on the same window position; pairs that straddle a rounding step of the weld are not joined and
make the mesh count as open, which only keeps its faces. Faces that collapse in the weld (the poles'
slivers) are no part of the surface. The check costs a few milliseconds for a 2048-triangle sphere,
so it is made once per unchanged content, on the second draw that finds it unchanged
(app/gl/array_draw_cache.py); arrays that change every frame never pay for it."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from app.gl import hidden_faces

WELD = 2.0**-20  # of the extent: corners this close are one; and how far off a plane is still on it
# The convexity check compares every corner with every face: beyond this many pairs (a 2048-triangle
# sphere has about 2 million) it would take more memory and time than the saving is worth.
MAX_PAIRS = 1 << 23


def closed_convex_solid(positions: np.ndarray, triangles: np.ndarray) -> hidden_faces.ConvexSolid | None:
    """The hidden-face test's solid for (n, 3) `positions` and (m, 3) `triangles` (rows of them),
    or None where they are too few to pay, too many to check, open, or not convex. The solid's
    vertices are the welded corners (a glDrawArrays sphere's 6144 rows are 1057 corners, so each
    draw's test looks at those), its triangles the given rows."""
    if len(triangles) < hidden_faces.MIN_REMEMBERED_TRIANGLES:
        return None
    points = np.asarray(positions, np.float64)
    low = points.min(axis=0)
    extent = float((points.max(axis=0) - low).max())
    if not extent > 0.0 or not np.isfinite(extent):
        return None
    step = extent * WELD
    quantised = np.round((points - low) / step).astype(np.int64)  # 0 ... 2^20 each: 21 bits
    keys = (quantised[:, 0] << 42) | (quantised[:, 1] << 21) | quantised[:, 2]
    _, first_row, welded = np.unique(keys, return_index=True, return_inverse=True)
    welded = welded.reshape(-1)
    corners = points[first_row]
    count = len(corners)
    all_faces = welded[triangles]
    a, b, c = all_faces[:, 0], all_faces[:, 1], all_faces[:, 2]
    faces = all_faces[(a != b) & (b != c) & (c != a)]
    if len(faces) < 4 or count * len(faces) > MAX_PAIRS:
        return None
    # Closed: each undirected edge in exactly two faces.
    first = faces.reshape(-1)
    second = faces[:, [1, 2, 0]].reshape(-1)
    edges = np.minimum(first, second) * count + np.maximum(first, second)
    _, uses = np.unique(edges, return_counts=True)
    if not (uses == 2).all():
        return None
    # Convex: no corner beyond any face's plane (the side away from the centre) by more than WELD.
    centre = corners.mean(axis=0)
    p0, p1, p2 = (corners[faces[:, k]] for k in range(3))
    normals = np.cross(p1 - p0, p2 - p0)
    lengths = np.linalg.norm(normals, axis=1)
    proper = lengths > 1e-12 * float(lengths.max())
    normals, p0, lengths = normals[proper], p0[proper], lengths[proper]
    offsets = np.einsum("ij,ij->i", normals, p0 - centre)
    outward = normals * np.where(offsets < 0.0, -1.0, 1.0)[:, None]  # turned away from the centre
    if (np.dot(corners - centre, outward.T) > np.abs(offsets) + step * lengths).any():
        return None
    solid = hidden_faces.convex_solid(corners, all_faces)
    if solid is None:
        return None
    return replace(solid, triangles=triangles)
