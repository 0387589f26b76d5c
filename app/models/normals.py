"""Face and vertex normals: the step the lecture says "you must do yourself" (page 98).

Gouraud shading (page 97) needs a normal per vertex — the average of the normals of the polygons that
meet there — while OpenGL only takes whatever `glNormal` says. For a model built from polygons the
program has to compute these averages; this module does it, with the usual choices of weight:

- `"area"`: each face counts by its area (large faces dominate; a finely split face counts once in total),
- `"angle"`: each face counts by its corner angle at the vertex (independent of how faces are split
  into triangles — a cube's corner gets the exact diagonal however it is triangulated),
- `"uniform"`: each face counts once (the lecture's plain average).

A crease angle keeps hard edges hard: where two faces meet more sharply than the crease angle, the
vertex is split so each side keeps its own normal (a cube stays a cube, as `glutSolidCube` is flat).

Faces are index sequences into `vertices`, counter-clockwise seen from the front (outside), as GL's
default front face is; a (F, k) integer array or a list of polygons of any size.
"""

from __future__ import annotations

import math

import numpy as np

WEIGHTINGS = ("area", "angle", "uniform")


def _polygons(faces) -> list[np.ndarray]:
    return [np.asarray(face, dtype=np.int64).ravel() for face in faces]


def _newell(vertices: np.ndarray, face: np.ndarray) -> np.ndarray:
    """Newell's normal: robust for any simple polygon, even a slightly non-planar one; its length is
    twice the polygon's area, and it points out of the counter-clockwise side."""
    p = vertices[face]
    q = np.roll(p, -1, axis=0)
    return 0.5 * np.cross(p, q).sum(axis=0)


def _unit(v: np.ndarray) -> np.ndarray:
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, length, out=np.zeros_like(v), where=length > 0)


def face_normals(vertices, faces) -> np.ndarray:
    """Unit normal of each face, out of its counter-clockwise side; zero for a degenerate face.

    This is the "true normal" of a polygon (page 98) that flat shading uses for the whole polygon.
    """
    vertices = np.asarray(vertices, np.float64)
    return _unit(np.array([_newell(vertices, face) for face in _polygons(faces)]).reshape(-1, 3))


def _corner_weights(vertices: np.ndarray, face: np.ndarray, weighting: str) -> np.ndarray:
    if weighting == "uniform" or weighting == "area":
        return np.ones(len(face))  # area is carried by the unnormalised Newell vector itself
    p = vertices[face]
    to_next = _unit(np.roll(p, -1, axis=0) - p)
    to_previous = _unit(np.roll(p, 1, axis=0) - p)
    cosine = np.clip((to_next * to_previous).sum(axis=1), -1.0, 1.0)
    return np.arccos(cosine)


def vertex_normals(vertices, faces, weighting: str = "area", crease_angle_deg: float | None = None):
    """Per-vertex normals averaged from the adjacent faces' normals (lecture page 98).

    Without a crease angle: returns an (N, 3) array, one unit normal per vertex (zero for a vertex
    that no non-degenerate face uses).

    With `crease_angle_deg`: at every face corner only the faces around that vertex whose normals are
    within the crease angle of this face's normal are averaged; corners that end up with the same set
    of faces share a vertex, the others get their own copy. Returns `(vertices, normals, faces)` of the
    split mesh (faces as a list of index arrays, or an array when all faces have one size).
    """
    if weighting not in WEIGHTINGS:
        raise ValueError(f"unknown weighting {weighting!r}; accepted: {', '.join(WEIGHTINGS)}")
    vertices = np.asarray(vertices, np.float64)
    polygons = _polygons(faces)
    raw = [_newell(vertices, face) for face in polygons]
    unit = _unit(np.array(raw).reshape(-1, 3))
    # What each face contributes at each of its corners.
    base = unit if weighting != "area" else np.array(raw).reshape(-1, 3)
    contributions = [
        np.outer(_corner_weights(vertices, face, weighting), base[f]) for f, face in enumerate(polygons)
    ]

    if crease_angle_deg is None:
        sums = np.zeros_like(vertices)
        for face, contribution in zip(polygons, contributions, strict=True):
            np.add.at(sums, face, contribution)
        return _unit(sums)

    # Corners around each vertex: (face, position in face).
    corners: dict[int, list[tuple[int, int]]] = {}
    for f, face in enumerate(polygons):
        for k, v in enumerate(face):
            corners.setdefault(int(v), []).append((f, k))
    threshold = math.cos(math.radians(crease_angle_deg))
    new_positions: list[np.ndarray] = []
    new_normals: list[np.ndarray] = []
    new_faces = [np.empty(len(face), np.int64) for face in polygons]
    for v, around in corners.items():
        shared: dict[tuple[int, ...], int] = {}
        for f, k in around:
            # Faces on the same side of a crease as this one; always the face itself, degenerate or not.
            group = tuple(sorted({g for g, _ in around if g == f or float(unit[g] @ unit[f]) >= threshold}))
            if group not in shared:
                total = sum(contributions[g][kk] for g, kk in around if g in group)
                shared[group] = len(new_positions)
                new_positions.append(vertices[v])
                new_normals.append(_unit(np.asarray(total, np.float64)))
            new_faces[f][k] = shared[group]
    sizes = {len(face) for face in polygons}
    out_faces = np.array(new_faces) if len(sizes) == 1 else new_faces
    return np.array(new_positions).reshape(-1, 3), np.array(new_normals).reshape(-1, 3), out_faces
