"""The primitives libGLU (SGI's libnurbs in Mesa's GLU, GLU_NURBS_RENDERER mode, GLU_FILL) draws
for one untrimmed Bezier patch, as (GL mode, (u, v) parameters) in the order it issues them: its
border trim sampled by the side steps (libnurbs/internals/arctess.cc, pwl_*), then the slicer's
rectangle (slicer.cc: slice_new, triangulateRect, triangulateRectGen) with its fans along the
border (glsurfeval.cc: evalUStrip, evalVStrip) and its interior through glMapGrid2d + glEvalMesh2,
which Mesa draws as one triangle strip per row. Parameters are float32 sums, as libnurbs' REAL
and Mesa's evaluator grid are."""

from __future__ import annotations

import numpy as np

from app.models.nurbs_sampling import Steps

F = np.float32
FAN, QSTRIP, TSTRIP = "GL_TRIANGLE_FAN", "GL_QUAD_STRIP", "GL_TRIANGLE_STRIP"
LSTRIP = "GL_LINE_STRIP"


def _nsteps(extent, rate) -> int:
    return max(1, 1 + int(F(F(extent) / F(rate))))


def _run(start, end, n) -> list:
    """n+1 values from start to end: start plus the step summed, the last exactly end (arctess.cc)."""
    step = F(F(F(end) - F(start)) / F(n))
    out, x = [], F(start)
    for _ in range(n):
        out.append(x)
        x = F(x + step)
    out.append(F(end))
    return out


def border(u0, u1, v0, v1, s: Steps, t: Steps):
    """The four sides of the patch's border trim, each as (u, v) points in the loop's direction
    (bottom, right, top, left: counter-clockwise), sampled as arctess.cc's pwl_* do."""
    bottom = [(u, F(v0)) for u in _run(u0, u1, _nsteps(u1 - u0, s.side[0]))]
    right = [(F(u1), v) for v in _run(v0, v1, _nsteps(v1 - v0, t.side[1]))]
    # pwl_top and pwl_left sum from the low end and store backwards, first point the high end
    top_n = _nsteps(u1 - u0, s.side[1])
    top = [(u, F(v1)) for u in [F(u1)] + _run(u0, u1, top_n)[:top_n][::-1]]
    left_n = _nsteps(v1 - v0, t.side[0])
    left = [(F(u0), v) for v in [F(v1)] + _run(v0, v1, left_n)[:left_n][::-1]]
    return bottom, right, top, left


def tessellate_sides(u0, u1, v0, v1, sides, s: Steps, t: Steps):
    """Subdivider::tessellate: the sides still unsampled (None) sampled at these side steps."""
    made = border(u0, u1, v0, v1, s, t)
    return [made[k] if side is None else side for k, side in enumerate(sides)]


def split_side(points, axis: int, value):
    """Subdivider::arc_split for a straight side: its two pieces at `value` of coordinate `axis`,
    sharing the vertex there (a new one when no vertex lies on it), in the side's direction; and
    the degenerate triangle libnurbs issues for a new vertex (showingDegenerate: the vertex after
    it, the new one, the one before), or None."""
    for k, p in enumerate(points):
        if p[axis] == value:
            return points[: k + 1], points[k:], None
    for k in range(len(points) - 1):
        a, b = points[k][axis], points[k + 1][axis]
        if (a - value) * (b - value) < 0:
            new = list(points[k])
            new[axis] = F(value)
            new = tuple(new)
            triangle = (FAN, [points[k + 1], new, points[k]])
            return points[: k + 1] + [new], [new] + points[k + 1 :], triangle
    raise ValueError("the side does not cross the split")


def patch_primitives(
    u0, u1, v0, v1, s: Steps, t: Steps, ulinear: bool, vlinear: bool, sides=None, mesh="fill"
):
    """What Slicer::slice_new draws for the rectangle [u0, u1] x [v0, v1] with these sides
    (bottom, right, top, left; the border trim when not given). `mesh`: how the interior grid is
    drawn (MESHES): Mesa's glEvalMesh2 GL_FILL, its GL_LINE (GLU_OUTLINE_POLYGON, whose fans GL
    outlines as libGLU sets GL_LINE), or libGLU's own quad strips (GLU_NURBS_TESSELLATOR)."""
    bottom, right, top, left = sides or border(u0, u1, v0, v1, s, t)
    du, dv = abs(s.step), abs(t.step)
    urange, vrange = F(F(u1) - F(u0)), F(F(v1) - F(v0))
    num_u = 2 if du > urange else 3 + int(F(urange / F(du)))
    num_v = 2 if dv >= vrange else 2 + int(F(vrange / F(dv)))
    out: list = []
    if num_u <= 2 or num_v <= 2:
        if vlinear:
            _rect_aux(top, bottom, left, right, out)
        elif ulinear:
            _rect_aux(left, right, bottom, top, out)
        elif len(top) + len(bottom) < len(left) + len(right):
            _rect_aux(left, right, bottom, top, out)
        else:
            _rect_aux(top, bottom, left, right, out)
    else:
        _rect_gen(u0, u1, v0, v1, bottom, right, top, left, num_u - 2, num_v - 2, out, mesh)
    return out


def _rect_aux(top, bot, left, right, out):
    """triangulateRectAux: fans at the corners and one quad strip between top and bottom."""
    nt, nb = len(top), len(bot)
    if nt == 2:
        out.append((FAN, [top[0], *left, *bot[1 : nb - 1]]))
        out.append((FAN, [bot[nb - 2], *right]))
        return
    if nb == 2:
        out.append((FAN, [bot[0], *right, *top[1 : nt - 1]]))
        out.append((FAN, [top[nt - 2], *left]))
        return
    d = len(left) // 2
    out.append((FAN, [top[nt - 2], *left[: d + 1]]))
    out.append((FAN, [bot[1], top[nt - 2], *left[d:]]))
    d = len(right) // 2
    if d < len(right) - 1:
        out.append((FAN, [top[1], *right[d:]]))
    out.append((FAN, [bot[nb - 2], *right[: d + 1], top[1]]))
    topd_left, topd_right, botd_left, botd_right = nt - 2, 1, 1, nb - 2
    if nt < nb:
        delta = nb - nt
        u = delta // 2
        botd_left, botd_right = 1 + u, nb - 2 - (delta - u)
        if botd_left > 1:
            out.append((FAN, [top[nt - 2], *bot[1 : botd_left + 1]]))
        if botd_right < nb - 2:
            out.append((FAN, [top[1], *bot[botd_right : nb - 1]]))
    elif nt > nb:
        delta = nt - nb
        u = delta // 2
        topd_left, topd_right = nt - 2 - u, 1 + delta - u
        if topd_left < nt - 2:
            out.append((FAN, [bot[1], *top[topd_left : nt - 1]]))
        if topd_right > 1:
            out.append((FAN, [bot[nb - 2], *top[1 : topd_right + 1]]))
    if topd_left <= topd_right:
        return
    strip = []
    for k, i in enumerate(range(topd_left, topd_right - 1, -1)):
        strip += [top[i], bot[botd_left + k]]
    out.append((QSTRIP, strip))


def _rect_gen(u0, u1, v0, v1, bottom, right, top, left, n_u, n_v, out, mesh="fill"):
    """triangulateRectGen: n_u x n_v interior grid lines, fans from each side to the nearest one,
    and the interior through the evaluator's mesh."""
    u_step = F(F(F(u1) - F(u0)) / F(n_u + 1))
    v_step = F(F(F(v1) - F(v0)) / F(n_v + 1))
    u_val, x = [], F(F(u0) + u_step)
    for _ in range(n_u):
        u_val.append(x)
        x = F(x + u_step)
    v_val, x = [], F(F(v0) + v_step)
    for _ in range(n_v):
        v_val.append(x)
        x = F(x + v_step)
    _u_strip([p[0] for p in top][::-1], F(v1), u_val, v_val[-1], out)
    _u_strip(u_val, v_val[0], [p[0] for p in bottom], F(v0), out)
    _v_strip([p[1] for p in left][::-1], F(u0), v_val, u_val[0], out)
    _v_strip(v_val, u_val[-1], [p[1] for p in right], F(u1), out)
    if n_u > 1 and n_v > 1:
        MESHES[mesh](u_val[0], u_val[-1], n_u - 1, v_val[-1], v_val[0], n_v - 1, out)


def _u_strip(upper, v_upper, lower, v_lower, out):
    """evalUStrip: fans between two rows of u values (at v_upper and v_lower), left to right."""
    _strip(upper, lower, lambda a: (a, v_upper), lambda b: (b, v_lower), out)


def _v_strip(left, u_left, right, u_right, out):
    """evalVStrip: the same between two columns of v values, bottom to top."""
    _strip(left, right, lambda a: (u_left, a), lambda b: (u_right, b), out)


def _strip(a, b, pa, pb, out):
    na, nb = len(a), len(b)
    if a[0] <= b[0]:
        i, j, most = 1, 0, pa(a[0])
    else:
        i, j, most = 0, 1, pb(b[0])
    while True:
        if i >= na:
            if j < nb - 1:
                out.append((FAN, [most, *[pb(x) for x in b[j:]]]))
            return
        if j >= nb:
            if i < na - 1:
                out.append((FAN, [most, *[pa(x) for x in a[i:][::-1]]]))
            return
        if a[i] <= b[j]:
            k = i
            while k < na and not a[k] > b[j]:
                k += 1
            k -= 1
            out.append((FAN, [pb(b[j]), *[pa(x) for x in a[i : k + 1][::-1]], most]))
            i, most = k + 1, pa(a[k])
        else:
            fan = [pa(a[i]), most]
            k = j
            while k < nb and not b[k] >= a[i]:
                fan.append(pb(b[k]))
                k += 1
            out.append((FAN, fan))
            j, most = k, pb(b[k - 1])


def _sums(start, step, n) -> np.ndarray:
    """start, start + step, ... (n values) summed one by one in float32, as a C loop's x += step."""
    terms = np.full(n, F(step), F)
    terms[0] = F(start)
    return np.cumsum(terms, dtype=F)


def _eval_mesh(u1, u2, nu, v1, v2, nv, out):
    """glMapGrid2d(nu, u1, u2, nv, v1, v2) and glEvalMesh2(GL_FILL, 0, nu, 0, nv) as Mesa runs
    them: per row a triangle strip of (u, v), (u, v + dv), u and v summed in float."""
    du = F(F(F(u2) - F(u1)) / F(nu))
    dv = F(F(F(v2) - F(v1)) / F(nv))
    us = _sums(u1, du, nu + 1)
    for v in _sums(v1, dv, nv):
        strip = np.empty((2 * (nu + 1), 2), F)
        strip[:, 0] = np.repeat(us, 2)
        strip[0::2, 1] = v
        strip[1::2, 1] = F(v + dv)
        out.append((TSTRIP, strip))


def _mesh_lines(u1, u2, nu, v1, v2, nv, out):
    """Backend::surfmesh with wireframe quads (libnurbs is built with NOWIREFRAME, so
    glEvalMesh2(GL_LINE)) as Mesa runs it: a line strip along each grid row, then along each
    column, u and v summed in float."""
    du = F(F(F(u2) - F(u1)) / F(nu))
    dv = F(F(F(v2) - F(v1)) / F(nv))
    us, u = [], F(u1)
    for _ in range(nu + 1):
        us.append(u)
        u = F(u + du)
    vs, v = [], F(v1)
    for _ in range(nv + 1):
        vs.append(v)
        v = F(v + dv)
    out += [(LSTRIP, [(u, v) for u in us]) for v in vs]
    out += [(LSTRIP, [(u, v) for v in vs]) for u in us]


def outline_patch(sides):
    """Subdivider::outline for GLU_OUTLINE_PATCH: each side of the border trim as a line strip, its
    points last to first, the sides walked backwards from the bin's first arc, the left one (its
    arcs are pushed bottom, right, top, left)."""
    bottom, right, top, left = sides
    return [(LSTRIP, side[::-1]) for side in (left, top, right, bottom)]


def _glu_mesh(u0, u1, nu, v0, v1, nv, out):
    """OpenGLSurfaceEvaluator::mapmesh2f in GLU_NURBS_TESSELLATOR mode: libGLU's own quad strips,
    one per column (more columns than rows) or per row, from the grid's far end back; a grid
    value is u0 + i du (the last exactly u1), in float."""
    du = F(F(F(u1) - F(u0)) / F(nu))
    dv = F(F(F(v1) - F(v0)) / F(nv))

    def at(i, n, a, b, d):
        return F(b) if i == n else F(F(a) + F(F(i) * d))

    if nu >= nv:
        for i in range(nu):
            ua, ub = at(i, nu, u0, u1, du), at(i + 1, nu, u0, u1, du)
            strip = []
            for j in range(nv, -1, -1):
                v = at(j, nv, v0, v1, dv)
                strip += [(ua, v), (ub, v)]
            out.append((QSTRIP, strip))
    else:
        for i in range(nv):
            va, vb = at(i, nv, v0, v1, dv), at(i + 1, nv, v0, v1, dv)
            strip = []
            for j in range(nu, -1, -1):
                u = at(j, nu, u0, u1, du)
                strip += [(u, vb), (u, va)]
            out.append((QSTRIP, strip))


MESHES = {"fill": _eval_mesh, "line": _mesh_lines, "glu": _glu_mesh}


def mesh_rows(u1, u2, nu, v1, v2, nv, mesh="fill"):
    """The domain-distance path's mesh (subdivider.cc's untrimmed optimisation): the same evaluator
    mesh over the whole patch, v from its upper end down (MESHES)."""
    out: list = []
    MESHES[mesh](u1, u2, nu, v1, v2, nv, out)
    return out
