"""glLineStipple as llvmpipe applies it: lines cut into their "on" pieces before they are drawn.

Mesa's gallium draw module stipples in its primitive pipeline (draw_pipe_stipple.c, after the
clip stage and before llvmpipe's line setup): each clipped line is measured in window
coordinates (length = max(|dx|, |dy|), intlength = ceil(length)), the stipple counter walks
0..intlength-1 from the line's first vertex, and every run of set pattern bits is drawn as a
line of its own from t0 = start / length to t1 = end / length (1 for a run that reaches the
end), every output interpolated linearly in t in window space. The counter is reset at a line
the draw flags as a primitive's first (every GL_LINES segment, the first segment of a strip or
loop) and otherwise grows by intlength per line.

The emulation does the same on the CPU, with numpy, at a batch's flush: it clips the segments as
draw_pipe_clip.c does (t0, t1 per plane, in clip space), measures them in float32 window
coordinates, and hands the draw the pieces, as vertices of the same layout: the attributes at
the window-space t (as Mesa interpolates them), the position at the object-space parameter that
lands on the same window point (equal to t under an orthographic projection). The pieces are then
drawn as plain lines by the same llvmpipe line setup as Mesa's own pieces, wide ones included, so
no shader code is needed for the stipple.

A batch does not keep which glBegin its lines came from; a segment whose first vertex is the
previous segment's last (the same index) continues a strip or loop, any other starts a new one.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.enums import GL
from app.gl.batch import LIT_LAYOUTS
from app.gl.clip_planes import CLIP_PLANE_CAPS
from app.gl.commands import unsupported
from app.gl.primitives import LINES, assemble

GL_LINE_STIPPLE, GL_FLAT, GL_LIGHTING = GL["GL_LINE_STIPPLE"], GL["GL_FLAT"], GL["GL_LIGHTING"]
GL_LINE = GL["GL_LINE"]
LINE_STIPPLE_CAPS = (GL_LINE_STIPPLE,)
LINE_STIPPLE_QUERIES = {
    GL["GL_LINE_STIPPLE_PATTERN"]: lambda s: s.line_stipple.pattern,
    GL["GL_LINE_STIPPLE_REPEAT"]: lambda s: s.line_stipple.factor,
}
COLOR = slice(4, 8)  # the colour columns of the layouts that carry one (app/gl/batch.py)


@dataclass
class LineStipple:
    """glLineStipple's factor (1..256) and 16-bit pattern, bit 0 first along the line."""

    factor: int = 1
    pattern: int = 0xFFFF


def stipple_on(state) -> bool:
    return GL_LINE_STIPPLE in state.enabled and state.line_stipple.pattern != 0xFFFF


def check_stippled_lines(state, layout: str) -> None:
    """Refuse what the CPU split cannot reproduce: Mesa lights the line's own vertices and
    interpolates the colours, and clips against the user's planes before it stipples."""
    if GL_LIGHTING in state.enabled:
        raise unsupported("glEnable", "GL_LINE_STIPPLE on lines drawn with GL_LIGHTING")
    if any(cap in state.enabled for cap in CLIP_PLANE_CAPS):
        raise unsupported("glEnable", "GL_LINE_STIPPLE with a clip plane enabled")


def stipple_lines(vertices: np.ndarray, indices: np.ndarray, state, layout: str, reset=None) -> np.ndarray:
    """The stippled pieces of the lines `indices` (pairs, provoking vertex last) draws from
    `vertices`: (2 * pieces, floats of the layout) float32, to be drawn as consecutive pairs.
    `reset`: where the counter restarts, one flag a line (by default from the indices, above)."""
    check_stippled_lines(state, layout)
    pairs = np.asarray(indices, dtype=np.int64).reshape(-1, 2)
    if len(pairs) == 0:
        return vertices[:0]
    if reset is None:
        reset = np.ones(len(pairs), dtype=bool)
        reset[1:] = pairs[1:, 0] != pairs[:-1, 1]
    a = vertices[pairs[:, 0]].astype(np.float64)
    b = vertices[pairs[:, 1]].astype(np.float64)
    if state.shade_model == GL_FLAT and layout not in LIT_LAYOUTS:
        a[:, COLOR] = b[:, COLOR]  # Mesa's flatshade stage runs first: every piece has the last colour
    return _pieces(a, b, reset, state, vertices.shape[1])


def mesh_lines(mesh, color) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(vertices in the BASIC layout with `color`, line indices, resets) of a mesh's line draws
    (GLUT's wire solids: app/models/mesh.py keeps freeglut's own draw calls): the counter restarts
    at every GL_LINES segment and at each strip's or loop's first, one glDrawElements each."""
    n = len(mesh.positions)
    rows = np.zeros((n, 11), dtype=np.float32)
    rows[:, :3], rows[:, 3], rows[:, 4:8], rows[:, 8:] = mesh.positions, 1.0, color, mesh.normals
    pairs, resets = [], []
    for mode, indices in mesh.draws:
        kind, local = assemble(mode, len(indices))
        if kind != LINES or not len(local):
            continue
        pairs.append(np.asarray(indices)[local.reshape(-1, 2)])
        reset = np.full(len(local), mode == GL["GL_LINES"])
        reset[0] = True
        resets.append(reset)
    if not pairs:
        return rows, np.zeros((0, 2), np.int64), np.zeros(0, bool)
    return rows, np.concatenate(pairs), np.concatenate(resets)


def stipple_outlines(vertices: np.ndarray, indices: np.ndarray, flags, state, layout: str) -> np.ndarray:
    """The stippled pieces of the outlines of the triangles `indices` (triples, provoking vertex
    last, Mesa's own triangulation: app/gl/primitives.py) with both faces in GL_LINE mode; `flags`:
    one per corner, whether the edge from it to the next corner is the polygon's (None: all are).

    As Mesa's pipeline does it: the cull stage drops zero-area and culled triangles, the flatshade
    stage gives all three corners the provoking colour, and the unfilled stage (draw_pipe_unfilled.c)
    emits the edges v2→v0, v0→v1, v1→v2 that are flagged, resetting the counter at a triangle
    flagged as its primitive's first — which, in the draw module's decomposition
    (draw_decompose_tmp.h), is exactly a triangle whose edge v2→v0 is a boundary edge: every
    independent, strip and fan triangle, the first of a quad's two, a polygon's first."""
    check_stippled_lines(state, layout)
    if state.polygon_mode != (GL_LINE, GL_LINE):
        raise unsupported("glPolygonMode", "front and back in different modes with GL_LINE_STIPPLE")
    if any(GL[cap] in state.enabled for cap in ("GL_POLYGON_OFFSET_LINE", "GL_POLYGON_OFFSET_POINT")):
        raise unsupported("glEnable", "GL_LINE_STIPPLE with polygon offset on polygons in GL_LINE mode")
    triangles = np.asarray(indices, dtype=np.int64).reshape(-1, 3)
    edge = np.ones(triangles.shape, bool) if flags is None else np.asarray(flags).reshape(-1, 3) > 0.5
    if len(triangles) == 0:
        return vertices[:0]
    corners = vertices[triangles].astype(np.float64)  # (m, 3, floats)
    if _outside_view(vertices[np.unique(triangles)], state):
        # Mesa clips the polygon before it turns it into lines: the clipped outline starts elsewhere.
        raise unsupported("glEnable", "GL_LINE_STIPPLE on polygons in GL_LINE mode crossing the view volume")
    if state.shade_model == GL_FLAT and layout not in LIT_LAYOUTS:
        corners[:, :2, COLOR] = corners[:, 2:3, COLOR]
    mvp = state.clip_from_object().astype(np.float32)
    window = _window(corners[:, :, :4].astype(np.float32).reshape(-1, 4) @ mvp.T, state).reshape(-1, 3, 2)
    e, f = window[:, 0] - window[:, 2], window[:, 1] - window[:, 2]
    det = e[:, 0] * f[:, 1] - e[:, 1] * f[:, 0]  # > 0: counter-clockwise in GL's window (y up)
    front = (det > 0) == (state.front_face == GL["GL_CCW"])
    kept = np.isfinite(det) & (det != 0)
    if GL["GL_CULL_FACE"] in state.enabled:
        culled = state.cull_face
        kept &= ~((culled == GL["GL_FRONT_AND_BACK"]) | ((culled == GL["GL_FRONT"]) == front))
    corners, edge = corners[kept], edge[kept]
    resets = edge[:, 2].copy()
    # Each triangle's edges in the unfilled stage's order; the reset goes with its first edge.
    order = ((2, 0, 2), (0, 1, 0), (1, 2, 1))  # (from corner, to corner, flag)
    starts = np.stack([corners[:, i] for i, _, _ in order], axis=1)  # (m, 3, floats)
    ends = np.stack([corners[:, j] for _, j, _ in order], axis=1)
    emitted = np.stack([edge[:, k] for _, _, k in order], axis=1)  # (m, 3)
    pending = np.cumsum(resets)  # a reset reaches the next edge emitted at or after its triangle
    seg_triangle = np.repeat(np.arange(len(corners)), 3).reshape(-1, 3)[emitted]
    a, b = starts[emitted], ends[emitted]
    reset = np.ones(len(a), dtype=bool)
    if len(a):
        seen = pending[seg_triangle]
        reset[1:] = seen[1:] != seen[:-1]
        reset[0] = seen[0] > 0
    return _pieces(a, b, reset, state, vertices.shape[1])


def _pieces(a: np.ndarray, b: np.ndarray, reset: np.ndarray, state, floats: int) -> np.ndarray:
    """The stipple stage on the lines from rows `a` to rows `b` (float64, a layout's columns),
    clipped first; `reset`: the counter restarts at that line."""
    if len(a) == 0:
        return np.zeros((0, floats), dtype=np.float32)
    mvp = state.clip_from_object().astype(np.float32)
    clip_a = a[:, :4].astype(np.float32) @ mvp.T
    clip_b = b[:, :4].astype(np.float32) @ mvp.T
    kept, t0, t1 = _clip(clip_a, clip_b)
    a, b, clip_a, clip_b, reset = a[kept], b[kept], clip_a[kept], clip_b[kept], reset[kept]
    t0, t1 = t0[kept, None], t1[kept, None]
    a, b = a + t0 * (b - a), b + t1 * (a - b)
    clip_a, clip_b = (
        (clip_a + t0.astype(np.float32) * (clip_b - clip_a)).astype(np.float32),
        (clip_b + t1.astype(np.float32) * (clip_a - clip_b)).astype(np.float32),
    )
    win_a, win_b = _window(clip_a, state), _window(clip_b, state)
    with np.errstate(invalid="ignore"):
        length = np.maximum(np.abs(win_b[:, 0] - win_a[:, 0]), np.abs(win_b[:, 1] - win_a[:, 1]))
    finite = np.isfinite(length)
    intlength = np.where(finite, np.ceil(np.where(finite, length, 0)), 0).astype(np.int64)

    # The counter at each line's start: the lengths before it since the last reset.
    before = np.concatenate([[0], np.cumsum(intlength)[:-1]])
    counter = before - np.maximum.accumulate(np.where(reset, before, 0))
    line = np.repeat(np.arange(len(intlength)), intlength)
    step = np.arange(len(line)) - np.repeat(before, intlength)
    stip = state.line_stipple
    on = ((stip.pattern >> (((counter[line] + step) // stip.factor) & 15)) & 1).astype(bool)
    prev_on = np.zeros_like(on)
    prev_on[1:] = on[:-1]
    prev_on[step == 0] = False
    next_on = np.zeros_like(on)
    next_on[:-1] = on[1:]
    next_on[np.append(step[1:] == 0, True)] = False
    starts = np.flatnonzero(on & ~prev_on)
    ends = np.flatnonzero(on & ~next_on)
    piece_line = line[starts]
    span = length[piece_line].astype(np.float32)
    p0 = (step[starts].astype(np.float32) / span).astype(np.float32)
    reaches_end = step[ends] == intlength[piece_line] - 1
    p1 = np.where(reaches_end, np.float32(1.0), (step[ends] + 1).astype(np.float32) / span).astype(np.float32)

    # Each piece's ends: attributes linear in the window-space t, as Mesa's screen_interp makes
    # them; the position at the object-space fraction whose projection is that window point.
    w_a, w_b = clip_a[piece_line, 3:4].astype(np.float64), clip_b[piece_line, 3:4].astype(np.float64)
    pa = a[piece_line]
    d = b[piece_line] - pa
    out = np.empty((2 * len(starts), floats), dtype=np.float32)
    for half, t in ((out[0::2], p0), (out[1::2], p1)):
        t = t.astype(np.float64)[:, None]
        half[:] = pa + t * d
        half[:, :4] = pa[:, :4] + (t * w_a / ((1.0 - t) * w_b + t * w_a)) * d[:, :4]
    return out


def _outside_view(vertices: np.ndarray, state) -> bool:
    clip = vertices[:, :4].astype(np.float64) @ state.clip_from_object().T
    w = clip[:, 3:4]
    return bool(np.any(np.abs(clip[:, :3]) > w) or np.any(w <= 0))


def _clip(clip_a: np.ndarray, clip_b: np.ndarray):
    """(kept, t0, t1) as draw_pipe_clip.c's do_clip_line computes them against the view volume:
    t0 from the first vertex, t1 from the second; a line with t0 + t1 >= 1 is dropped."""
    n = len(clip_a)
    t0, t1 = np.zeros(n, np.float32), np.zeros(n, np.float32)
    kept = np.ones(n, dtype=bool)
    with np.errstate(divide="ignore", invalid="ignore"):
        for axis in range(3):
            for sign in (1.0, -1.0):
                dp0 = (clip_a[:, 3] + sign * clip_a[:, axis]).astype(np.float32)
                dp1 = (clip_b[:, 3] + sign * clip_b[:, axis]).astype(np.float32)
                kept &= np.isfinite(dp0) & np.isfinite(dp1)
                t1 = np.where(dp1 < 0, np.maximum(t1, dp1 / (dp1 - dp0)), t1).astype(np.float32)
                t0 = np.where(dp0 < 0, np.maximum(t0, dp0 / (dp0 - dp1)), t0).astype(np.float32)
                kept &= t0 + t1 < 1.0
    return kept, t0, t1


def _window(clip: np.ndarray, state) -> np.ndarray:
    """Window x, y in float32, as the draw module's viewport transform makes them."""
    x, y, w, h = state.viewport
    with np.errstate(divide="ignore", invalid="ignore"):
        ndc = clip[:, :2] / clip[:, 3:4]
    scale = np.array([w / 2, h / 2], dtype=np.float32)
    translate = np.array([x + w / 2, y + h / 2], dtype=np.float32)
    return (ndc * scale + translate).astype(np.float32)
