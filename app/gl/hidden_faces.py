"""Back faces no pixel can show: the triangles of a closed convex GLUT solid that lie behind its own
front so far that the depth test must discard every one of their fragments. Leaving them out of the
draw changes no pixel and saves their vertex, set-up and raster work, about 40% of a lit sphere's
frame on llvmpipe (`python -m app bench lighting` has a row that draws every face for comparison).

Why a left-out triangle B is never seen, for a convex solid P drawn with the depth test on:
- With every vertex in front of the eye and of the near plane (clip w > 0 and z ≥ −w), P lies in
  front of the eye, the near plane does not cut it, and its image in window space (x, y, depth) is
  again convex: the projection maps planes to planes. Along the line of sight through a sample,
  P's front surface comes first and its back surface last.
- The side planes and the far plane may still trim P, but only where neither face can show: inside
  the viewport a trimmed triangle's samples are its untrimmed ones (the new corners lie on the
  viewport's edges, their depths interpolated, far inside the margin below), and beyond the far
  plane a back face is clipped with or without the front before it.
- Every sample of B that is inside P's outline is covered by exactly one front triangle (shared
  edges are rasterised once), so what B could show there is decided by the depth test alone.
- Over B the gap between P's back surface (B's own plane) and its front surface is a concave
  function (a plane minus a convex function), so it is smallest at one of B's corners.
- At a corner v, the front surface is no deeper than where the line of sight through v enters a
  ball inside P (`InnerBall`), so the gap there is at least depth(v) − depth(entry).
If that bound is at least `DEPTH_MARGIN` at all three corners, B is behind the front by a thousand
steps of a 24-bit depth buffer at each of its samples — far beyond the float rounding of either
pipeline — so GL_LESS and GL_LEQUAL both discard it whatever the drawing order. Triangles near the
outline, where the gap closes, fail the bound and are drawn as before. A flattened solid (a huge
non-uniform glScale), a camera inside or touching the solid, a near plane cutting it, polygon
modes other than fill, face culling, or other depth functions turn the saving off.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.enums import GL

# Window-space depth by which a left-out triangle must lie behind the front: 2^-14, a thousand
# steps of a 24-bit depth buffer, against float32 rounding of a few steps in either pipeline.
DEPTH_MARGIN = 2.0**-14
# Below this many triangles the test (about 50 µs of numpy) costs more than drawing the back faces
# saves: measured, the materials scene's 29 spheres of 702 triangles drew 3–7% slower with it, and
# gl-ljus's of 1332 and 2162 9% faster. So a smaller solid is tested only when a view comes back
# (`front_triangles`): a still camera's frames after the first then pay a lookup (about 1 µs)
# instead — nine lit gluSpheres of 720 triangles in fog, 1.22 -> 0.9 × Mesa's time — while a
# moving one pays nothing but the lookup. Below MIN_REMEMBERED_TRIANGLES the back faces cost too
# little to look for.
MIN_TRIANGLES = 1024
MIN_REMEMBERED_TRIANGLES = 256
# The index arrays one solid keeps for the views it has seen, in bytes, before it starts over: a
# 720-triangle sphere's views are 4.3 kB each at most, so a scene's dozens of still copies fit.
VIEW_BYTES = 1 << 20
VIEWS_KEPT = 256  # views of one solid remembered, tested or seen once
_DEPTH_FUNCS = (GL["GL_LESS"], GL["GL_LEQUAL"])
_GL_DEPTH_TEST, _GL_CULL_FACE, _FILLED = (
    GL["GL_DEPTH_TEST"],
    GL["GL_CULL_FACE"],
    (GL["GL_FILL"], GL["GL_FILL"]),
)
# Per-fragment work under which a back face leaves a trace although its fragments are hidden, or
# shows where the front's do not: blending and logic ops (a back face drawn before the front is mixed
# into the colour), the stencil test (its depth-fail and depth-pass ops count the back faces), and
# what discards front fragments or cuts the front away: the alpha test, the polygon stipple and the
# user's clip planes; and the polygon offset, which moves each face's depth by its own slope, so a
# steep back face can come forward past the front (glPolygonOffset(-50, 0): 2% of a sphere's pixels
# changed with its back faces left out, tests/gl/test_array_hidden_faces.py). Measured: a stencil-counted glutSolidSphere matched Mesa on 69% of pixels with
# the back faces left out, on all of them drawn (tests/gl/test_hidden_faces_state.py).
_REVEALING_CAPS = frozenset(
    GL[name]
    for name in (
        "GL_BLEND",
        "GL_COLOR_LOGIC_OP",
        "GL_STENCIL_TEST",
        "GL_ALPHA_TEST",
        "GL_POLYGON_STIPPLE",
        "GL_POLYGON_OFFSET_FILL",
        *(f"GL_CLIP_PLANE{i}" for i in range(6)),
    )
)


@dataclass(frozen=True)
class ConvexSolid:
    """What the per-draw test needs of one convex mesh, laid out for it: a ball inside the solid
    (centre at the vertices' mean, radius its distance to the nearest face plane, shrunk by a
    millionth for the float32 rounding of the drawn vertices), the vertices as homogeneous columns
    and as offsets from the centre, and the triangles with each corner's vertex indices apart."""

    centre: np.ndarray  # (3,)
    radius: float
    points: np.ndarray  # (4, n): x, y, z, 1 per vertex
    offsets: np.ndarray  # (3, n): position - centre
    constant: np.ndarray  # (n,): |offset|^2 - radius^2
    triangles: np.ndarray  # (m, 3), the draw's index type
    corners: tuple[np.ndarray, np.ndarray, np.ndarray]  # triangles[:, k] as index arrays
    views: ViewMemo = field(default_factory=lambda: ViewMemo(), init=False, compare=False, repr=False)


class ViewMemo:
    """The triangles a solid keeps under each view it was drawn in (the view: clip_from_object's
    bytes and the depth range), and the views seen once where the solid is too small to test at
    first sight."""

    SEEN_ONCE = object()

    def __init__(self) -> None:
        self.kept: dict[tuple, object] = {}
        self.bytes = 0

    def remember(self, view: tuple, front) -> None:
        size = 0 if front is None or front is self.SEEN_ONCE else front.nbytes
        if self.bytes + size > VIEW_BYTES or len(self.kept) >= VIEWS_KEPT:
            self.kept.clear()
            self.bytes = 0
        self.kept[view] = front
        self.bytes += size


def front_triangles(solid: ConvexSolid, clip_from_object: np.ndarray, depth_range) -> np.ndarray | None:
    """`visible_triangles` as flat, read-only indices, remembered per view: the same view gives the
    same object again (which the vertex stream need not upload again); None to draw every face. A
    solid of fewer than MIN_TRIANGLES triangles is tested only at a view's second draw."""
    view = (clip_from_object.tobytes(), tuple(depth_range))
    memo = solid.views
    front = memo.kept.get(view, memo)  # the memo itself: never seen
    if front is not memo and front is not ViewMemo.SEEN_ONCE:
        return front
    if front is memo and len(solid.triangles) < MIN_TRIANGLES:
        memo.remember(view, ViewMemo.SEEN_ONCE)
        return None
    front = visible_triangles(solid, clip_from_object, depth_range)
    if front is not None:
        front = front.reshape(-1)
        front.flags.writeable = False
    memo.remember(view, front)
    return front


def convex_solid(positions: np.ndarray, triangles: np.ndarray) -> ConvexSolid | None:
    """The test's data for a convex mesh's vertices and (m, 3) triangles; None if it has no inside."""
    positions = np.asarray(positions, np.float64)
    if len(triangles) == 0:
        return None
    centre = positions.mean(axis=0)
    corners = positions[triangles]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    lengths = np.linalg.norm(normals, axis=1)
    proper = lengths > 1e-12 * float(lengths.max())  # degenerate slivers have no plane
    if not proper.any():
        return None
    distances = np.abs(np.einsum("ij,ij->i", normals[proper], corners[proper, 0] - centre)) / lengths[proper]
    radius = float(distances.min()) * (1.0 - 1e-6)
    if not radius > 0.0:
        return None
    offsets = np.ascontiguousarray((positions - centre).T)
    points = np.vstack([positions.T, np.ones(len(positions))])
    return ConvexSolid(
        centre,
        radius,
        points,
        offsets,
        np.einsum("ij,ij->j", offsets, offsets) - radius**2,
        triangles,
        tuple(np.ascontiguousarray(triangles[:, k], dtype=np.intp) for k in range(3)),
    )


def state_allows(state) -> bool:
    """Whether the fragment state makes a back face's hidden fragments invisible: depth test with
    GL_LESS or GL_LEQUAL writing depth, both faces filled, no face culling (which decides on its
    own), a depth range that keeps near in front, and none of `_REVEALING_CAPS`."""
    enabled = state.enabled
    near, far = state.depth_range
    return (
        _GL_DEPTH_TEST in enabled
        and state.depth_func in _DEPTH_FUNCS
        and state.fragment.depth_mask
        and _GL_CULL_FACE not in enabled
        and state.polygon_mode == _FILLED
        and far > near
        and enabled.isdisjoint(_REVEALING_CAPS)
    )


def visible_triangles(solid: ConvexSolid, clip_from_object: np.ndarray, depth_range) -> np.ndarray | None:
    """The triangles, in their order, less those whose three corners are hidden (`hidden_vertices`);
    None where the draw must keep them all."""
    hidden = hidden_vertices(solid, clip_from_object, depth_range)
    if hidden is None:
        return None
    first, second, third = solid.corners
    all_hidden = np.take(hidden, first)
    all_hidden &= np.take(hidden, second)
    all_hidden &= np.take(hidden, third)
    return np.compress(~all_hidden, solid.triangles, axis=0)


def hidden_vertices(solid: ConvexSolid, clip_from_object: np.ndarray, depth_range) -> np.ndarray | None:
    """For each vertex, whether the solid's front lies at least DEPTH_MARGIN in front of it along its
    line of sight; None where every face must be drawn (a vertex behind the eye or the near plane,
    a degenerate projection, the eye inside the ball)."""
    m = np.asarray(clip_from_object, np.float64)
    clip = m @ solid.points
    w = clip[3]
    if not (w > 0.0).all() or (clip[2] < -w).any():
        return None
    eye = _centre_of_projection(m)
    if eye is None:
        return None
    # Along the line of sight V + sX through a vertex V, clip x, y and w stay those of V, so the
    # window depth changes linearly in s: by `rate` per unit of s, over w.
    near, far = depth_range
    rate = float(m[2] @ eye) * 0.5 * (far - near)
    if rate == 0.0:
        return None
    sign = 1.0 if rate > 0.0 else -1.0
    # The line meets the ball where |offset + s A|^2 = r^2 (1 + s X_w)^2: qa s^2 + qb s + qc = 0.
    r2 = solid.radius**2
    along = eye[:3] - solid.centre * eye[3]
    qa = float(along @ along) - r2 * eye[3] ** 2
    if not qa > 0.0:  # the eye is inside or on the ball
        return None
    # The crossing with the smaller depth is s = (-qb - sign·√disc) / 2qa, and V is hidden when its
    # depth exceeds that crossing's by the margin: -s·rate/w ≥ margin, which is
    # √disc ≥ 2qa·margin·w/|rate| − sign·qb (both sides scaled by sign, so no square root is taken).
    signed_qb = (2.0 * sign) * (along @ solid.offsets) - (2.0 * sign * r2 * eye[3])
    discriminant = signed_qb * signed_qb - (4.0 * qa) * solid.constant
    needed = w * (2.0 * qa * DEPTH_MARGIN / abs(rate)) - signed_qb
    return (discriminant > 0.0) & ((needed <= 0.0) | (discriminant >= needed * needed))


_MINORS = np.array([[1, 2, 3], [0, 2, 3], [0, 1, 3], [0, 1, 2]])
_MINOR_SIGNS = np.array([1.0, -1.0, 1.0, -1.0])


def _centre_of_projection(clip_from_object: np.ndarray) -> np.ndarray | None:
    """The homogeneous object-space point every line of sight passes through — where clip x, y and
    w all vanish (the eye for a perspective, a direction for an orthographic projection) — or None
    for a projection that flattens the view. Cofactors of the x, y, w rows: their null vector."""
    rows = clip_from_object[[0, 1, 3]]
    eye = _MINOR_SIGNS * np.linalg.det(rows[:, _MINORS].transpose(1, 0, 2))
    scale = float(np.abs(rows).max()) ** 3
    if not float(np.abs(eye).max()) > 1e-12 * scale:
        return None
    return eye
