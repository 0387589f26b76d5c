"""A GLU NURBS surface or curve as the primitives libGLU draws for it, evaluated: each map
(gluNurbsSurface/gluNurbsCurve call) cut into Bezier pieces at its breakpoints
(app/models/bezier.py), each piece sampled as libnurbs does (app/models/nurbs_sampling.py) and
tessellated as its slicer does (app/models/nurbs_tessellation.py), then every map evaluated at the
primitives' parameters as Mesa's glEvalCoord does: the parameter mapped into the piece's domain,
the Bernstein sum. The patch order is libnurbs' (subdivider.cc: s outer, t inner, ascending)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from app.models import bezier
from app.models.nurbs_sampling import (
    DOMAIN_DISTANCE,
    Sampling,
    curve_step,
    patch_steps,
    project,
    sampling_points,
    sampling_transform,
)
from app.models.nurbs_tessellation import (
    mesh_rows,
    outline_patch,
    patch_primitives,
    split_side,
    tessellate_sides,
)

F = np.float32
VERTEX_TARGETS = ("vertex4", "vertex3")  # Mesa evaluates GL_MAP2_VERTEX_4 when both are on


@dataclass
class Map:
    """One gluNurbsSurface (two knot vectors) or gluNurbsCurve (one) call."""

    target: str  # vertex3, vertex4, normal, color4, texcoord1..4
    knots: tuple[np.ndarray, ...]
    control: np.ndarray  # (s count[, t count], dim)

    @property
    def orders(self) -> tuple[int, ...]:
        return tuple(len(k) - n for k, n in zip(self.knots, self.control.shape, strict=False))


def knot_error(knots, order: int) -> int:
    """Knotvector::validate: 0 for a valid knot vector, else libnurbs' error number (1: an order it
    does not handle, 2: fewer than 2 x order knots, 3: an empty valid range, 4: a decreasing knot,
    5: a multiplicity above the order, within its 1e-5); GLU reports GLU_NURBS_ERROR1 + n - 1."""
    k = np.asarray(knots, np.float32)
    n = len(k)
    if not 1 <= order <= 24:
        return 1
    if n < 2 * order:
        return 2
    if k[n - 1 - (order - 1)] - k[order - 1] < 1e-5:
        return 3
    if np.any(k[1:] < k[:-1]):
        return 4
    multi = 1
    for i in range(n - 1, 0, -1):
        if k[i] - k[i - 1] < 1e-5:
            multi += 1
            continue
        if multi > order:
            return 5
        multi = 1
    return 5 if multi > order else 0


class Unsupported(ValueError):
    """A surface the emulation does not tessellate as libGLU would (the caller names it)."""


def _pieces_1d(knots, order, control):
    bps = bezier.breakpoints(np.asarray(knots, np.float64), order)
    return bps, bezier.bezier_segments(knots, order, control)


def _surface_pieces(m: Map):
    """The map's Bezier patches: s breakpoints, t breakpoints, patches[i][j] (so, to, dim) float32."""
    so, to = m.orders
    s_bps, rows = _pieces_1d(m.knots[0], so, m.control.astype(np.float64))
    t_bps = bezier.breakpoints(np.asarray(m.knots[1], np.float64), to)
    patches = []
    for row in rows:  # row: (so, t count, dim); cut each along t
        cut = bezier.bezier_segments(m.knots[1], to, np.swapaxes(row, 0, 1))
        patches.append([np.swapaxes(c, 0, 1).astype(F) for c in cut])
    return s_bps, t_bps, patches


def _culling_points(points: np.ndarray, cmat: np.ndarray) -> np.ndarray:
    """Control points (..., 3 or 4) in clip coordinates, homogeneous (Mapdesc::xformCulling)."""
    return sampling_transform(points, cmat)


def _rejected(c: np.ndarray) -> bool:
    """Mapdesc::cullCheck's trivial reject of clip-space points: one of the six clip planes has
    none of them inside (a point with w = 0 counts as inside all)."""
    c = c.reshape(-1, 4)
    w = c[:, 3:4]
    inside = np.where(w > 0, np.concatenate([c[:, :3] >= -w, c[:, :3] <= w], 1), False)
    inside |= (w < 0) & np.concatenate([c[:, :3] >= w, c[:, :3] <= -w], 1)
    inside |= w == 0
    return not inside.any(axis=0).all()


def _clipbits_reject(points: np.ndarray, cmat: np.ndarray) -> bool:
    return _rejected(_culling_points(points, cmat))


def surface(
    maps: list[Map],
    sampling: Sampling,
    smat,
    cmat,
    culling: bool,
    display: str = "fill",
    auto_normal: bool = False,
    tessellator: bool = False,
):
    """[(GL mode, {target: values (n, dim)})] for the maps of one gluBeginSurface/gluEndSurface;
    `display` fill, polygon (GLU_OUTLINE_POLYGON) or patch (GLU_OUTLINE_PATCH); `auto_normal`:
    derivative normals, replacing a normal map's (GL_AUTO_NORMAL: Mesa computes them last);
    `tessellator`: GLU_NURBS_TESSELLATOR's primitives (libGLU's own interior strips, the patches
    last to first)."""
    vertex = next((m for t in VERTEX_TARGETS for m in maps if m.target == t), None)
    if vertex is None:
        return []
    pieces = {m.target: _surface_pieces(m) for m in maps}
    s_bps, t_bps, vpatches = pieces[vertex.target]
    for target, (sb, tb, _) in pieces.items():
        if sb != s_bps or tb != t_bps:
            raise Unsupported(f"maps with different breakpoints ({target})")
    if culling and all(
        _clipbits_reject(np.stack([p for row in ps for p in row]), cmat)
        for _, _, ps in [pieces[vertex.target]]
    ):
        return []
    # the slicer's linear directions are read from the first map given (the head of libnurbs'
    # patch list: its quilts are prepended, then its patches again)
    so, to = maps[0].orders
    out = []
    for i in range(len(s_bps) - 1):
        for j in range(len(t_bps) - 1):
            u0, u1, v0, v1 = (F(x) for x in (s_bps[i], s_bps[i + 1], t_bps[j], t_bps[j + 1]))
            patch = vpatches[i][j]
            if culling and _clipbits_reject(patch, cmat):
                continue
            if sampling.method == DOMAIN_DISTANCE and display != "patch":
                nu = max(1, int(F(F(sampling.u_step) * F(u1 - u0))))
                nv = max(1, int(F(F(sampling.v_step) * F(v1 - v0))))
                prims = mesh_rows(u0, u1, nu, v1, v0, nv, _mesh(display, tessellator))
            else:
                prims = []
                h = sampling_transform(patch, smat)
                c = _culling_points(patch, cmat) if culling else None
                mesh = _mesh(display, tessellator)
                rect = (u0, u1, v0, v1)
                _sampling_split(rect, (h, c), [None] * 4, sampling, 6, 0, (so, to), prims, display, mesh)
            if not prims:
                continue
            # every primitive's parameters evaluated at once, then cut back into primitives
            lengths = [len(uv) for _, uv in prims]
            uv = np.array([p for _, ps in prims for p in ps], np.float64).reshape(-1, 2)
            uu = (uv[:, 0] - float(u0)) / (float(u1) - float(u0))
            vv = (uv[:, 1] - float(v0)) / (float(v1) - float(v0))
            evaluated = {t: bezier.evaluate_patch(ps[i][j], uu, vv) for t, (_, _, ps) in pieces.items()}
            if auto_normal:
                evaluated["normal"] = bezier.patch_normals(patch, uu, vv, avoid_zero=tessellator)
            ends = np.cumsum(lengths)
            out.append(
                [
                    (mode, {t: v[end - n : end] for t, v in evaluated.items()})
                    for (mode, _), end, n in zip(prims, ends, lengths, strict=True)
                ]
            )
    if tessellator:  # its patch meshes are prepended to a list, then called back from its head
        out.reverse()
    return [primitive for patch in out for primitive in patch]


def curve(maps: list[Map], sampling: Sampling, smat, cmat, culling: bool, tessellator: bool = False):
    """[(GL_LINE_STRIP, {target: values})] for one gluBeginCurve/gluEndCurve: per Bezier segment a
    glMapGrid1f + glEvalMesh1(GL_LINE) over the range libnurbs' samplingSplit (curvesub.cc) leaves
    (with `tessellator` libGLU's own line: u0 + i du, the last exactly u1, not sums)."""
    vertex = next((m for t in VERTEX_TARGETS for m in maps if m.target == t), None)
    if vertex is None:
        return []
    pieces = {m.target: _pieces_1d(m.knots[0], m.orders[0], m.control.astype(np.float64)) for m in maps}
    bps, vsegs = pieces[vertex.target]
    for target, (b, _) in pieces.items():
        if b != bps:
            raise Unsupported(f"maps with different breakpoints ({target})")
    out = []
    for i in range(len(bps) - 1):
        a, b = F(bps[i]), F(bps[i + 1])
        seg = vsegs[i].astype(F)
        if culling and _clipbits_reject(seg, cmat):
            continue
        for lo, hi in _curve_ranges(seg, float(a), float(b), sampling, smat, 6):
            step = _curve_step_of(seg, float(a), float(b), lo, hi, sampling, smat)
            nu = 1 + int(F(F(hi - lo) / F(step)))
            du = F(F(F(hi) - F(lo)) / F(nu))
            us, u = [], F(lo)
            for k in range(nu + 1):
                if tessellator:
                    u = F(hi) if k == nu else F(F(lo) + F(F(k) * du))
                us.append(u)
                u = F(u + du)
            t = (np.array(us, np.float64) - float(a)) / (float(b) - float(a))
            values = {k: bezier.evaluate_curve(segs[i], t) for k, (_, segs) in pieces.items()}
            out.append(("GL_LINE_STRIP", values))
    return out


def _sub_segment(seg, a, b, lo, hi):
    """The control points of the segment's piece over [lo, hi] (in its domain [a, b])."""
    pts = seg.astype(np.float64)
    if hi < b:
        pts, _ = bezier.split_curve(pts, (hi - a) / (b - a))
        b = hi
    if lo > a:
        _, pts = bezier.split_curve(pts, (lo - a) / (b - a))
    return pts.astype(F)


def _curve_step_of(seg, a, b, lo, hi, sampling, smat):
    pts = _sub_segment(seg, a, b, lo, hi)
    # Curvelist::getstepsize starts from the range: never a step longer than the piece
    return min(curve_step(sampling_points(pts, smat), float(F(hi - lo)), sampling)[0], float(F(hi - lo)))


def _curve_ranges(seg, a, b, sampling, smat, subdivisions, lo=None, hi=None):
    """samplingSplit's ranges: halved while the step is below the minimum, at most 6 times."""
    lo = a if lo is None else lo
    hi = b if hi is None else hi
    pts = _sub_segment(seg, a, b, lo, hi)
    _, split = curve_step(sampling_points(pts, smat), float(F(hi - lo)), sampling)
    if split and subdivisions > 0:
        mid = float(F(F(F(lo) + F(hi)) * F(0.5)))
        return _curve_ranges(seg, a, b, sampling, smat, subdivisions - 1, lo, mid) + _curve_ranges(
            seg, a, b, sampling, smat, subdivisions - 1, mid, hi
        )
    return [(lo, hi)]


def _mesh(display: str, tessellator: bool) -> str:
    return "glu" if tessellator else "line" if display == "polygon" else "fill"


def _sampling_split(
    rect, points, sides, sampling, subdivisions, param, orders, out, display="fill", mesh="fill"
):
    """Subdivider::samplingSplit for one untrimmed patch: the patch's steps; its unsampled sides
    sampled at them; while libGLU's test asks for it (the s step below the U_STEP minimum, which
    libnurbs' Patchlist reads for both directions), the rectangle and its sampling-space control
    points `h` halved, t first and then alternating, the lower half first; at the end the slicer.
    With culling, `c` the clip-space control points: a half outside the view is dropped."""
    u0, u1, v0, v1 = rect
    h, c = points
    if c is not None and _rejected(c):
        return
    s, t = patch_steps(project(h), (float(F(u1 - u0)), float(F(v1 - v0))), sampling)
    cut = [k for k, side in enumerate(sides) if side is None]  # the last split's new side
    sides = tessellate_sides(u0, u1, v0, v1, sides, s, t)
    if display == "patch":  # outlined before any subdivision
        out += outline_patch(sides)
        return
    if not (s.subdivide and subdivisions > 0):
        out += patch_primitives(u0, u1, v0, v1, s, t, orders[0] == 2, orders[1] == 2, sides, mesh)
        return
    param = 1 - param
    bottom, right, top, left = sides
    pieces = {}
    if param == 1:
        mid = F(F(v0 + v1) * F(0.5))
        d = F(F(mid - v0) / F(v1 - v0))
        lower_h, upper_h = _halves(h, 1, d)
        lower_c, upper_c = _halves(c, 1, d) if c is not None else (None, None)
        crossing = (3, 1)  # the sides split: left and right
        pieces[1] = split_side(right, 1, mid)  # lower piece first
        hi, lo, tri = split_side(left, 1, mid)
        pieces[3] = (lo, hi, tri)
        (right_lo, right_hi, _), (left_lo, left_hi, _) = pieces[1], pieces[3]
        halves = [
            ((u0, u1, v0, mid), (lower_h, lower_c), [bottom, right_lo, None, left_lo]),
            ((u0, u1, mid, v1), (upper_h, upper_c), [None, right_hi, top, left_hi]),
        ]
    else:
        mid = F(F(u0 + u1) * F(0.5))
        d = F(F(mid - u0) / F(u1 - u0))
        lower_h, upper_h = _halves(h, 0, d)
        lower_c, upper_c = _halves(c, 0, d) if c is not None else (None, None)
        crossing = (2, 0)  # top and bottom
        pieces[0] = split_side(bottom, 0, mid)
        hi, lo, tri = split_side(top, 0, mid)
        pieces[2] = (lo, hi, tri)
        (bottom_lo, bottom_hi, _), (top_lo, top_hi, _) = pieces[0], pieces[2]
        halves = [
            ((u0, mid, v0, v1), (lower_h, lower_c), [bottom_lo, None, top_lo, left]),
            ((mid, u1, v0, v1), (upper_h, upper_c), [bottom_hi, right, top_hi, None]),
        ]
    # the degenerate triangles of the split, in libnurbs' partition order: its bin is a stack, so
    # the side the last split made comes first; at the start the border's left before its right
    for k in sorted(crossing, key=lambda k: k not in cut):
        if pieces[k][2] is not None:
            out.append(pieces[k][2])
    for r, hh, ss in halves:
        _sampling_split(r, hh, ss, sampling, subdivisions - 1, param, orders, out, display, mesh)


def _halves(h, axis, d):
    """Mapdesc::subdivide: the patch's control points split at fraction d along `axis`."""
    moved = np.moveaxis(h, axis, 0)
    lower, upper = bezier.split_curve(moved, float(d))
    return (
        np.moveaxis(lower, 0, axis).astype(F),
        np.moveaxis(upper, 0, axis).astype(F),
    )
