"""The primitives' way through GL_SELECT and GL_FEEDBACK (app/gl/render_mode.py): transformed,
clipped, culled and turned into outlines or points by the polygon mode on the CPU, in float32 as
Mesa's draw module does it (llvmpipe's selection and feedback run through that module, with its
own last stage in place of the rasteriser: state_tracker/st_cb_feedback.c), then reported as hits
or as feedback tokens.

While the mode is not GL_RENDER the stages that draw send their primitives here instead (their
`divert`): the draw batch (immediate mode, vertex arrays, glRect, GLU quadrics), display-list
playback and the GLUT meshes.

The draw module's order, which the feedback buffer shows:
- a triangle is clipped first, plane by plane (the six of the view volume, then the user's, taken
  to clip space as Mesa hands them to the module), as a Sutherland–Hodgman polygon starting at its
  first corner, and the clipped polygon is sent on as the fan (p[i-1], p[i], p[0]); a triangle
  inside every plane goes on as it is, one outside a single plane is dropped;
- then culling, by the sign of its window-space area (a zero area is culled too);
- then polygon offset: the factor times the larger depth slope, on every triangle of a draw or on
  none, as the draw's first triangle's face's mode says;
- then the polygon mode: a line-mode triangle sends its edges c→a, a→b, b→c where their edge flags
  say they are the polygon's own (edges the view volume cuts are not, a user plane's are); a
  point-mode one its corners a, b, c likewise; a triangle that starts a unit of its glBegin mode
  (every triangle of GL_TRIANGLES, strips and fans, each quad, a polygon's first) and the first
  piece of a clipped triangle reset the line stipple, which the feedback shows as the next line's
  GL_LINE_RESET_TOKEN (all measured against Mesa);
- a line is clipped by moving its ends along it; a point outside any plane is dropped.
A feedback vertex is the window x, y, z (the viewport transform of x/w, y/w, z/w, in float32), the
clip w, the colour (per vertex under GL_FLAT too) and the vertex's texture coordinate (through
glTexGen and the texture matrix only where a complete texture is enabled, as measured on Mesa).
"""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl import feedback_lighting
from app.gl.batch import (
    LIT_LAYOUTS,
    MATERIAL_LAYOUTS,
    TEXTURED,
    texcoord_columns,
    to_array,
)
from app.gl.clip_planes import enabled_planes
from app.gl.commands import unsupported
from app.gl.primitives import LINES, POINTS, TRIANGLES, assemble
from app.gl.render_mode import (
    GL_FEEDBACK,
    GL_SELECT,
    LINE_RESET_TOKEN,
    LINE_TOKEN,
    POINT_TOKEN,
    POLYGON_TOKEN,
)

f4 = np.float32
# The view volume's planes as the draw module numbers them: x <= w, -w <= x, y <= w, -w <= y,
# -w <= z, z <= w.
VOLUME = np.array(
    [(-1, 0, 0, 1), (1, 0, 0, 1), (0, -1, 0, 1), (0, 1, 0, 1), (0, 0, 1, 1), (0, 0, -1, 1)], dtype=f4
)
GL_LINE, GL_POINT = GL["GL_LINE"], GL["GL_POINT"]
FILLED = (GL["GL_FILL"], GL["GL_FILL"])
GL_POLYGON, GL_QUADS, GL_QUAD_STRIP = GL["GL_POLYGON"], GL["GL_QUADS"], GL["GL_QUAD_STRIP"]
# The polygon offset each polygon mode takes (draw_pipe_offset.c picks it by the face's mode).
OFFSET_CAPS = {
    GL["GL_FILL"]: GL["GL_POLYGON_OFFSET_FILL"],
    GL["GL_LINE"]: GL["GL_POLYGON_OFFSET_LINE"],
    GL["GL_POINT"]: GL["GL_POLYGON_OFFSET_POINT"],
}


def product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a @ b for float32 4×4 matrices, each element summed left to right as Mesa's C does it."""
    a, b = a.astype(f4), b.astype(f4)
    out = a[:, 0:1] * b[0:1, :]
    for k in range(1, 4):
        out = out + a[:, k : k + 1] * b[k : k + 1, :]
    return out


def transformed(m: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(n, 4) points by the float32 matrix `m`, as the vertex program's MUL and three MADs."""
    p = points.astype(f4)
    out = p[:, 0:1] * m[:, 0]
    for k in range(1, 4):
        out = p[:, k : k + 1] * m[:, k] + out
    return out


def unit_starts(mode, triangles: int) -> np.ndarray:
    """Which of a primitive's triangles start a unit of its glBegin mode (the stipple reset);
    `mode` may also be a display list run's (mode, index count) per primitive."""
    if isinstance(mode, tuple):
        parts = [unit_starts(m, count // 3) for m, count in mode]
        return np.concatenate(parts) if parts else np.zeros(triangles, dtype=bool)
    first = np.zeros(triangles, dtype=bool)
    if mode in (GL_QUADS, GL_QUAD_STRIP):
        first[::2] = True
    elif mode == GL_POLYGON or mode is None:
        first[:1] = True
    else:
        first[:] = True
    return first


def saturated(z: np.ndarray) -> np.ndarray:
    """Mesa's SATURATE, x > 0 ? min(x, 1) : 0, which takes NaN to 0."""
    with np.errstate(invalid="ignore"):
        return np.where(z > 0, np.where(z < 1, z, f4(1.0)), f4(0.0)).astype(f4)


def rejected(outside: np.ndarray, primitives: np.ndarray) -> np.ndarray:
    """Which primitives lie wholly outside one plane: (m,) bool from each vertex's (n, planes) bool
    of the planes it is outside and the (m, k) vertex indices."""
    return np.any(np.all(outside[primitives], axis=1), axis=1)


class RenderModePipeline:
    def __init__(self, state, render_mode, assembly) -> None:
        self.state = state
        self.assembly = assembly  # the glBegin mode of the primitive handed over
        self.render_mode = render_mode
        self.reset_pending = False  # a stipple reset waiting for the next line (st_cb_feedback.c)
        self.pending: list = []  # the draw batch's primitives not reported yet (`add`, `flush`)
        self._transforms_key = None
        self._texcoord = None  # the current texture coordinate of the run being reported, if kept
        self._z_offset = None  # the polygon offset of the triangle being reported (`_after_clip`)
        self._offset_on = None  # whether this draw's triangles are offset (`_z_offsets`)
        self._transforms_value = None

    # --- what the diverted stages hand over -----------------------------------------------------
    def add(self, kind, layout, vertices, indices, clipped=None, edges=None) -> None:
        """The draw batch's `add` (app/gl/draw_batch.py): one primitive as assembly made it, kept
        until the batch flushes (before the next command, so before any state or name changes),
        then reported with the primitives before it in one pass (`flush`)."""
        # Mesa's draw module splits smooth quads as the clipped draw does (app/gl/primitives.py).
        chosen = indices if clipped is None else clipped
        flags = None if edges is None else edges[0 if clipped is None else 1]
        # the current texture coordinate as of the primitive (what feedback reports without texturing)
        texcoord = tuple(self.state.current.texcoord)
        self.pending.append((kind, layout, vertices, chosen, flags, self.assembly.last_mode, texcoord))

    def flush(self) -> None:
        """Report the kept primitives, runs of one kind and layout together, in their order."""
        pending, self.pending = self.pending, []
        self._offset_on = None  # the kept primitives are one draw, as Mesa's buffered ones are
        start = 0
        while start < len(pending):
            kind, layout, _, _, flags, _, texcoord = pending[start]
            end = start + 1
            while (
                end < len(pending)
                and pending[end][:2] == (kind, layout)
                and (pending[end][4] is None) == (flags is None)
                and pending[end][6] == texcoord
            ):
                end += 1
            self._report_run(pending[start:end], new_draw=False)
            start = end

    def _report_run(self, run: list, new_draw: bool) -> None:
        kind, layout = run[0][0], run[0][1]
        lists = [item[2] for item in run if not isinstance(item[2], np.ndarray)]
        if len(lists) == len(run):
            rows = to_array(lists, layout)
            sizes = [len(v) // (rows.shape[1]) for v in lists]
        else:
            parts = [v if isinstance(v, np.ndarray) else to_array([v], layout) for _, _, v, *_ in run]
            rows, sizes = np.concatenate(parts), [len(p) for p in parts]
        offsets = np.cumsum([0, *sizes[:-1]])
        indices = np.concatenate(
            [
                np.asarray(item[3], dtype=np.int64).reshape(-1) + o
                for item, o in zip(run, offsets, strict=True)
            ]
        )
        flags = (
            None
            if run[0][4] is None
            else np.concatenate([np.asarray(item[4]).reshape(-1, 3) for item in run])
        )
        modes = tuple((item[5], np.asarray(item[3]).size) for item in run)
        self._texcoord = run[0][6]
        try:
            self.primitives(kind, layout, rows, indices, flags, modes, new_draw)
        finally:
            self._texcoord = None

    def mesh(self, mesh) -> None:
        """A GLUT solid (app/gl/meshes.py): its draws in the order freeglut makes them."""
        rows = np.zeros((len(mesh.positions), 11), dtype=f4)
        rows[:, :3], rows[:, 3] = mesh.positions, 1.0
        rows[:, 4:8] = self.state.current.color
        rows[:, 8:] = mesh.normals
        runs: list = []  # consecutive draws of one kind: (kind, [indices], [(mode, count)])
        # with polygon offset each of freeglut's draws is its own, as Mesa's offset decides per draw
        offset = any(cap in self.state.enabled for cap in OFFSET_CAPS.values())
        for mode, indices in mesh.draws:
            kind, local = assemble(mode, len(indices))
            chosen = np.asarray(indices)[local].reshape(-1)
            if not runs or runs[-1][0] != kind or offset:
                runs.append((kind, [], []))
            runs[-1][1].append(chosen)
            runs[-1][2].append((mode, len(chosen)))
        for kind, parts, modes in runs:  # the mesh's vertices transformed once a run, not a draw
            self.primitives(kind, "basic", rows, np.concatenate(parts), None, tuple(modes))

    def primitives(self, kind, layout, rows, indices, flags, mode, new_draw: bool = True) -> None:
        """One draw's primitives (`new_draw`), or a part of the kept ones (`flush`)."""
        s, rm = self.state, self.render_mode
        if new_draw:
            self._offset_on = None
        indices = np.asarray(indices, dtype=np.int64)
        if kind == TRIANGLES:
            indices = indices.reshape(-1, 3)
        elif kind == LINES:
            indices = indices.reshape(-1, 2)
        else:
            indices = indices.reshape(-1, 1)
        if not len(indices):
            return
        attributes = self._attributes(layout, rows)
        # All at once where the depths are the clipped polygons' corners: filled (outlined, a corner
        # between two edges that clipping makes is in no line; as points, no such corner is one).
        offset = any(cap in s.enabled for cap in OFFSET_CAPS.values())
        if rm.mode == GL_SELECT and kind == TRIANGLES and s.polygon_mode == FILLED and not offset:
            return self._select_triangles(attributes, indices)
        self._one_by_one(kind, attributes, indices, flags, mode)

    # --- vertices ---------------------------------------------------------------------------------
    def _attributes(self, layout: str, rows: np.ndarray) -> np.ndarray:
        """(n, 12) float32: clip position, colour, texture coordinate; and the planes that clip
        them (`_planes`: the view volume's, then the user's taken to clip space)."""
        s, rm = self.state, self.render_mode
        positions = rows[:, :4].astype(f4)
        mvp, self._planes = self._transforms()
        clip = transformed(mvp, positions)
        n = len(rows)
        out = np.empty((n, 12), dtype=f4)
        out[:, :4] = clip
        colored = layout not in LIT_LAYOUTS  # the layouts that carry a colour (app/gl/batch.py)
        out[:, 4:8] = np.clip(rows[:, 4:8], 0.0, 1.0) if colored else s.current.color
        if rm.wants_color and GL["GL_LIGHTING"] in s.enabled:
            feedback_lighting.refuse_unlit_cases(s)
            normals = rows[:, 8:11] if colored else rows[:, 4:7]
            per_vertex = rows[:, 11:45] if layout in MATERIAL_LAYOUTS else None
            vertex_colors = out[:, 4:8].copy()
            out[:, 4:8] = feedback_lighting.lit_colors(s, positions, normals, vertex_colors, per_vertex)
            if s.lighting.two_side:  # the back face's colour, for the faces that turn out back-facing
                back = feedback_lighting.lit_colors(
                    s, positions, normals, vertex_colors, per_vertex, back=True
                )
                out = np.concatenate([out, back.astype(f4)], axis=1)
        if not rm.wants_texture:
            return out
        if layout in TEXTURED:  # each vertex's own (the batch carries them while feedback wants them)
            out[:, 8:12] = rows[:, texcoord_columns(layout)]
        else:  # a GLUT solid's: none of its own
            out[:, 8:12] = s.current.texcoord if self._texcoord is None else self._texcoord
        if GL["GL_TEXTURE_2D"] in s.enabled and s.textures.current.complete():
            out[:, 8:12] = self._texture_unit(positions, out[:, 8:12])
        return out

    def _texture_unit(self, positions: np.ndarray, texcoords: np.ndarray) -> np.ndarray:
        """What an enabled, complete texture unit makes of the coordinates (measured: Mesa's
        feedback reports them as given where the texture is incomplete or off): glTexGen's object
        or eye planes for s and t, then the texture matrix, in float32."""
        s = self.state
        texgen = s.textures.texgen
        out = texcoords.copy()
        for i, mode in enumerate(texgen.inputs(s.enabled)):
            if mode == "object":
                out[:, i] = transformed(np.array([texgen.object_planes[i]], dtype=f4), positions)[:, 0]
            elif mode == "eye":
                eye = transformed(s.modelview.top.astype(f4), positions)
                out[:, i] = transformed(np.array([texgen.eye_planes[i]], dtype=f4), eye)[:, 0]
            elif mode == "sphere":
                raise unsupported("glRenderMode", "GL_FEEDBACK texture coordinates from GL_SPHERE_MAP")
        return transformed(s.texture.top.astype(f4), out)

    def _transforms(self) -> tuple[np.ndarray, np.ndarray]:
        """The float32 modelview-projection and the clipping planes, kept while the matrices and
        the planes stay (a pick names each primitive: one pass per name)."""
        s = self.state
        planes = enabled_planes(s.enabled)
        key = (
            s.projection.top.tobytes(),
            s.modelview.top.tobytes(),
            tuple(s.clip_planes.eye[i] for i in planes),
        )
        if key != self._transforms_key:
            mvp = product(s.projection.top.astype(f4), s.modelview.top.astype(f4))
            # The user's planes clip in clip space, as Mesa hands them to the draw module: the
            # eye-space plane times the inverse projection (main/clip.c's _ClipUserPlane), float32.
            user = []
            if planes:
                inverse = np.linalg.inv(s.projection.top.astype(f4).astype(np.float64)).astype(f4)
                user = [transformed(inverse.T, np.array([s.clip_planes.eye[i]], dtype=f4))[0] for i in planes]
            self._transforms_key = key
            self._transforms_value = (mvp, np.concatenate([VOLUME, np.array(user, dtype=f4).reshape(-1, 4)]))
        return self._transforms_value

    def _distances(self, attributes: np.ndarray) -> np.ndarray:
        """(n, 6 + user planes): each vertex's distance to each plane (a float32 dot product with its
        clip position, as draw_pipe_clip.c's), negative outside."""
        return transformed(self._planes, attributes[:, :4])

    def _window(self, attributes: np.ndarray) -> np.ndarray:
        """(n, 4) window x, y, z and clip w, as the draw module computes them in float32."""
        vx, vy, vw, vh = self.state.viewport
        near, far = self.state.depth_range
        scale = np.array([f4(vw) * f4(0.5), f4(vh) * f4(0.5), (f4(far) - f4(near)) * f4(0.5)], dtype=f4)
        trans = np.array([scale[0] + f4(vx), scale[1] + f4(vy), f4(near) + scale[2]], dtype=f4)
        clip = attributes[:, :4]
        oow = f4(1.0) / clip[:, 3:4]
        out = np.empty((len(clip), 4), dtype=f4)
        out[:, :3] = clip[:, :3] * oow * scale + trans
        out[:, 3] = f4(1.0) / oow[:, 0]
        return out

    # --- selection of unclipped, filled triangles, all at once --------------------------------------
    def _select_triangles(self, attributes: np.ndarray, triangles: np.ndarray) -> None:
        outside = self._distances(attributes) < 0
        triangles = triangles[~rejected(outside, triangles)]
        inside = ~np.any(outside, axis=1)
        whole = np.all(inside[triangles], axis=1)
        window = self._window(attributes)
        kept = triangles[whole]
        if len(kept):
            kept = kept[~self._culled(window[kept[:, 0]], window[kept[:, 1]], window[kept[:, 2]])]
        if len(kept):
            z = window[kept.reshape(-1), 2]
            self.render_mode.hit(z.min(), z.max())
        rest = triangles[~whole]
        if len(rest):
            self._select_clipped(attributes[rest])

    def _select_clipped(self, corners: np.ndarray) -> None:
        """The triangles that cross a plane, (m, 3, attributes): clipped all at once, plane by plane,
        with the same float32 steps as `_triangle` (a plane no corner is outside changes nothing,
        so every triangle goes through every plane), then culled as fans, their depths a hit."""
        polygons, counts = corners, np.full(len(corners), 3)
        with np.errstate(all="ignore"):  # the slots past a polygon's count hold no vertex
            for k in range(self._distances(corners[0]).shape[1]):
                polygons, counts = self._clip_all(polygons, counts, k)
                keep = counts >= 3
                polygons, counts = polygons[keep], counts[keep]
                if not len(polygons):
                    return
                polygons = polygons[:, : counts.max()]
            window = self._window(polygons.reshape(-1, polygons.shape[2])).reshape(len(polygons), -1, 4)
        width = polygons.shape[1]
        i = np.arange(2, width)
        a, b, c = window[:, i - 1], window[:, i], window[:, :1].repeat(len(i), axis=1)
        fans = (i[None, :] < counts[:, None]) & ~self._culled(a, b, c)  # (m, fans)
        used = np.zeros(window.shape[:2], dtype=bool)
        rows = np.nonzero(fans)
        for offset in (-1, 0):
            used[rows[0], i[rows[1]] + offset] = True
        used[np.any(fans, axis=1), 0] = True
        if used.any():
            z = window[..., 2][used]
            self.render_mode.hit(z.min(), z.max())

    def _clip_all(self, polygons: np.ndarray, counts: np.ndarray, k: int):
        """Every polygon against plane k: Sutherland–Hodgman as draw_pipe_clip.c walks it."""
        m, width, size = polygons.shape
        d = self._distances(polygons.reshape(-1, size))[:, k].reshape(m, width)
        j = np.arange(width)
        following = np.where(j[None, :] + 1 < counts[:, None], j[None, :] + 1, 0)
        prev, vert = polygons, np.take_along_axis(polygons, following[:, :, None], axis=1)
        d_prev, d_vert = d, np.take_along_axis(d, following, axis=1)
        valid = j[None, :] < counts[:, None]
        going_out = d_vert < 0
        t_out = d_vert / (d_vert - d_prev)
        t_in = d_prev / (d_prev - d_vert)
        from_out = vert + t_out[..., None] * (prev - vert)
        from_in = prev + t_in[..., None] * (vert - prev)
        new = np.where(going_out[..., None], from_out, from_in)
        candidates = np.stack([prev, new], axis=2).reshape(m, 2 * width, size)
        keep = np.stack([valid & (d_prev >= 0), valid & ((d_vert < 0) != (d_prev < 0))], axis=2).reshape(
            m, -1
        )
        order = np.argsort(~keep, axis=1, kind="stable")
        out = np.take_along_axis(candidates, order[:, :, None], axis=1)
        return out, keep.sum(axis=1)

    def _culled(self, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
        """Which triangles culling removes (all False with GL_CULL_FACE off)."""
        if GL["GL_CULL_FACE"] not in self.state.enabled:
            return np.zeros(a.shape[:-1], dtype=bool)
        front = self._front(a, b, c)
        det = self._det(a, b, c)
        cull = self.state.cull_face
        removed = (
            np.ones(a.shape[:-1], dtype=bool)
            if cull == GL["GL_FRONT_AND_BACK"]
            else (front if cull == GL["GL_FRONT"] else ~front)
        )
        return removed | (det == 0)

    @staticmethod
    def _det(a, b, c):
        ex, ey = a[..., 0] - c[..., 0], a[..., 1] - c[..., 1]
        fx, fy = b[..., 0] - c[..., 0], b[..., 1] - c[..., 1]
        return ex * fy - ey * fx

    def _front(self, a, b, c):
        counter_clockwise = self._det(a, b, c) >= 0
        return counter_clockwise if self.state.front_face == GL["GL_CCW"] else ~counter_clockwise

    # --- everything else, primitive by primitive --------------------------------------------------
    def _one_by_one(self, kind, attributes, indices, flags, mode) -> None:
        distances = self._distances(attributes)
        self._rows = list(attributes)
        self._dists = list(distances)
        user_start = 6
        if kind == POINTS:
            for (i,) in indices:
                if not np.any(distances[i] < 0):
                    self._emit(POINT_TOKEN, [i])
        elif kind == LINES:
            for i, j in indices:
                self._line(i, j)
        else:
            starts = unit_starts(mode, len(indices))
            # the draw module drops a triangle outside one plane without clipping it (draw_pipe_clip.c)
            gone = rejected(distances < 0, indices)
            # Filled triangles inside every plane go to the feedback buffer in runs, all at once.
            simple = ~np.any(np.any(distances < 0, axis=1)[indices], axis=1)
            if self.render_mode.mode != GL_FEEDBACK or self.state.polygon_mode != FILLED:
                simple[:] = False
            t = 0
            while t < len(indices):
                if simple[t]:
                    end = t + int(np.argmin(simple[t:])) if not simple[t:].all() else len(indices)
                    self._filled_at_once(attributes, indices[t:end])
                    t = end
                    continue
                corners = indices[t]
                t += 1
                if gone[t - 1]:
                    continue
                edge = (True, True, True) if flags is None else tuple(bool(f) for f in flags[t - 1])
                self._triangle(list(corners), list(edge), bool(starts[t - 1]), user_start)
        self._rows = self._dists = None

    def _filled_at_once(self, attributes: np.ndarray, triangles: np.ndarray) -> None:
        """Unclipped, filled triangles in feedback: culled, then one GL_POLYGON_TOKEN record each."""
        window = self._window(attributes)
        kept = triangles[
            ~self._culled(window[triangles[:, 0]], window[triangles[:, 1]], window[triangles[:, 2]])
        ]
        if not len(kept):
            return
        corners = kept.reshape(-1)
        colors = attributes[corners, 4:8]
        if attributes.shape[1] > 12:  # two-sided lighting: back faces take the back colour
            a, b, c = (window[kept[:, k]] for k in range(3))
            back = np.repeat(~self._front(a, b, c), 3)
            colors = np.where(back[:, None], attributes[corners, 12:16], colors)
        window = window[corners]
        a, b, c = (window[k::3] for k in range(3))
        offsets = self._z_offsets(a, b, c)
        if offsets is not None:
            window[:, 2] = saturated(window[:, 2] + np.repeat(offsets, 3))
        floats = self.render_mode.vertex_floats(window, colors, attributes[corners, 8:12])
        head = np.tile(np.array([POLYGON_TOKEN, 3], dtype=f4), (len(kept), 1))
        self.render_mode.tokens(np.concatenate([head, floats.reshape(len(kept), -1)], axis=1))

    def _new_vertex(self, t, out: int, inside: int) -> int:
        """The point a fraction `t` of the way from `out` to `inside` (draw_pipe_clip.c's interp)."""
        a, b = self._rows[out], self._rows[inside]
        row = a + f4(t) * (b - a)
        self._rows.append(row)
        self._dists.append(self._distances(row[None, :])[0])
        return len(self._rows) - 1

    def _line(self, i: int, j: int) -> None:
        d0, d1 = self._dists[i], self._dists[j]
        t0 = t1 = f4(0.0)
        for k in range(len(d0)):
            if d0[k] < 0 and d1[k] < 0:  # both ends outside one plane: nothing of it is left
                return
            if d1[k] < 0:
                t1 = max(t1, f4(d1[k] / (d1[k] - d0[k])))
            if d0[k] < 0:
                t0 = max(t0, f4(d0[k] / (d0[k] - d1[k])))
            if t0 + t1 >= 1.0:
                return
        a = self._new_vertex(t0, i, j) if np.any(d0 < 0) else i
        b = self._new_vertex(t1, j, i) if np.any(d1 < 0) else j
        self._emit_line(a, b)

    def _z_offsets(self, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
        """The polygon offset of each of these triangles (culled ones left out, in their order):
        the factor times the larger depth slope, in float32 as draw_pipe_offset.c has it (the units
        add nothing there: measured, the feedback draw context's minimum resolvable depth is 0).
        Whether a draw's triangles are offset at all, Mesa's offset stage decides once, at the
        draw's first triangle, by that triangle's face's mode (measured: a back face after a front
        one takes the front's decision), so `_offset_on` holds the decision until the next draw.
        None where no offset is enabled; C's arithmetic otherwise, so a zero-area triangle's NaN
        (0 × ∞) comes out as depth 0 in `saturated`, offset on or off, as Mesa's does."""
        s = self.state
        if not any(cap in s.enabled for cap in OFFSET_CAPS.values()):
            return None
        ex, ey, ez = (a[:, k] - c[:, k] for k in range(3))
        fx, fy, fz = (b[:, k] - c[:, k] for k in range(3))
        det = ex * fy - ey * fx
        if self._offset_on is None and len(a):
            first_front = bool(self._front(a[:1], b[:1], c[:1])[0]) and det[0] != 0  # zero area: back
            self._offset_on = OFFSET_CAPS[s.polygon_mode[0 if first_front else 1]] in s.enabled
        scale = f4(s.fragment.polygon_offset[0]) if self._offset_on else f4(0.0)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            inv_det = f4(1.0) / det
            dzdx, dzdy = np.abs((ey * fz - ez * fy) * inv_det), np.abs((ez * fx - ex * fz) * inv_det)
            return (np.where(dzdx > dzdy, dzdx, dzdy) * scale).astype(f4)

    def _emit_line(self, a: int, b: int, back: bool = False) -> None:
        token = LINE_RESET_TOKEN if self.reset_pending else LINE_TOKEN
        self.reset_pending = False
        self._emit(token, [a, b], back)

    def _triangle(self, corners: list, edges: list, starts_unit: bool, user_start: int) -> None:
        outside = [np.flatnonzero(self._dists[c] < 0) for c in corners]
        planes = sorted(set(np.concatenate(outside).tolist()))
        if not planes:
            return self._after_clip(corners, edges, starts_unit)
        polygon, polygon_edges = corners, edges
        for k in planes:
            if len(polygon) < 3:
                return
            out, out_edges = [], []
            n = len(polygon)
            prev, d_prev = polygon[0], self._dists[polygon[0]][k]
            for i in range(1, n + 1):
                vert = polygon[i % n]
                d = self._dists[vert][k]
                if d_prev >= 0:
                    out.append(prev)
                    out_edges.append(polygon_edges[i - 1])
                if (d < 0) != (d_prev < 0):
                    if d < 0:  # going out: the new edge runs along the plane
                        new = self._new_vertex(d / (d - d_prev), vert, prev)
                        out_edges.append(k >= user_start)
                    else:  # coming back in: the rest of the edge that went out
                        new = self._new_vertex(d_prev / (d_prev - d), prev, vert)
                        out_edges.append(polygon_edges[i - 1])
                    out.append(new)
                prev, d_prev = vert, d
            polygon, polygon_edges = out, out_edges
        n = len(polygon)
        for i in range(2, n):
            fan = [polygon[i - 1], polygon[i], polygon[0]]
            fan_edges = [
                polygon_edges[i - 1],
                i == n - 1 and polygon_edges[n - 1],
                i == 2 and polygon_edges[0],
            ]
            self._after_clip(fan, fan_edges, i == 2)

    def _after_clip(self, corners: list, edges: list, starts_unit: bool) -> None:
        """Culling, then the polygon mode, then the report."""
        window = self._window(np.array([self._rows[c] for c in corners], dtype=f4))
        a, b, c = window[0:1], window[1:2], window[2:3]
        if self._culled(a, b, c)[0]:
            return
        front = bool(self._front(a, b, c)[0])
        # a zero area takes the back face's mode (measured: the pole of a GLUT sphere)
        flat = self._det(a, b, c)[0] == 0
        polygon_mode = self.state.polygon_mode[1 if flat or not front else 0]
        back = not front  # the back colour where two-sided lighting computed one (`_emit`)
        offsets = self._z_offsets(a, b, c)  # for this triangle's points, lines or itself
        self._z_offset = None if offsets is None else offsets[0]
        if polygon_mode == GL_LINE:
            if starts_unit:
                self.reset_pending = True
            for start, end, flag in ((2, 0, edges[2]), (0, 1, edges[0]), (1, 2, edges[1])):
                if flag:
                    self._emit_line(corners[start], corners[end], back)
        elif polygon_mode == GL_POINT:
            for corner, flag in zip(corners, edges, strict=True):
                if flag:
                    self._emit(POINT_TOKEN, [corner], back)
        else:
            self._emit(POLYGON_TOKEN, corners, back)
        self._z_offset = None

    def _emit(self, token: int, corners: list, back: bool = False) -> None:
        rm = self.render_mode
        rows = np.array([self._rows[c] for c in corners], dtype=f4)
        window = self._window(rows)
        if self._z_offset is not None:
            window[:, 2] = saturated(window[:, 2] + self._z_offset)
        if rm.mode == GL_SELECT:
            return rm.hit(window[:, 2].min(), window[:, 2].max())
        if rm.mode != GL_FEEDBACK:
            return
        head = [token, len(corners)] if token == POLYGON_TOKEN else [token]
        rm.tokens(head)
        colors = rows[:, 12:16] if back and rows.shape[1] > 12 else rows[:, 4:8]
        rm.tokens(rm.vertex_floats(window, colors, rows[:, 8:12]))

    # --- the raster position's tokens -------------------------------------------------------------
    def raster_token(self, token: int) -> None:
        """GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN: the raster position as a
        feedback vertex, where it is valid (main/drawpix.c, main/bitmap.c)."""
        raster = self.state.raster
        if self.render_mode.mode != GL_FEEDBACK or not raster.valid:
            return
        if raster.lit and self.render_mode.wants_color:
            raise unsupported("glRenderMode", "GL_FEEDBACK of a raster position set with GL_LIGHTING on")
        if raster.texcoord is None and self.render_mode.wants_texture:
            raise unsupported("glRenderMode", "GL_FEEDBACK of a raster position set with glTexGen on")
        window = np.array([[*raster.window, raster.clip_w]], dtype=f4)
        color = np.array([raster.color], dtype=f4)
        texcoord = np.array([raster.texcoord or (0.0, 0.0, 0.0, 1.0)], dtype=f4)
        self.render_mode.tokens([token])
        self.render_mode.tokens(self.render_mode.vertex_floats(window, color, texcoord))
