"""GLU's quadric objects on the emulated namespace, with PyOpenGL's names: gluNewQuadric and its
settings, and gluSphere, gluCylinder, gluDisk, gluPartialDisk drawn through glBegin/glNormal3f/
glVertex3f with exactly the calls libGLU makes (the tessellation is app/models/quadrics.py), so they
go where libGLU's go: into the batch, or into the display list being compiled.

In immediate mode without line-mode polygons (no edge flags to keep per strip) a shape goes to the
batch as one primitive instead: its strips and fans joined once per parameter set, each vertex
stored once, the triangles and their provoking vertices unchanged (`joined_arrays`), and a large
filled sphere leaves out the back faces no pixel can show, as GLUT's solids do
(app/gl/hidden_faces.py). Measured: a 32 × 32 gluSphere from 1.4 × Mesa's time to about 0.8 ×.

GLU_FILL and GLU_LINE are drawn, GLU_SILHOUETTE for disks and for spheres without GLU_FLAT normals;
the rest raises NotImplementedError when a shape is drawn (GLU_POINT with GLU_FLAT normals and the
flat-normal silhouette read a normal cache libGLU never fills). Invalid sizes draw nothing, as libGLU reports them only to a GLU_ERROR callback
(gluQuadricCallback is not emulated)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from app.gl import hidden_faces
from app.gl.batch import LIT_LAYOUTS, TEXCOORD_UNITS
from app.gl.commands import unsupported
from app.gl.primitives import TRIANGLES, assemble
from app.gl.texture_units import textured_units
from app.models import quadrics

GLU_CONSTANTS = {
    "GLU_SMOOTH": quadrics.SMOOTH,
    "GLU_FLAT": quadrics.FLAT,
    "GLU_NONE": quadrics.NONE,
    "GLU_OUTSIDE": quadrics.OUTSIDE,
    "GLU_INSIDE": quadrics.INSIDE,
    "GLU_POINT": 100010,
    "GLU_LINE": 100011,
    "GLU_FILL": 100012,
    "GLU_SILHOUETTE": 100013,
}
FILL, LINE, SILHOUETTE = (GLU_CONSTANTS[f"GLU_{name}"] for name in ("FILL", "LINE", "SILHOUETTE"))
STYLES = {FILL: "fill", LINE: "line", SILHOUETTE: "silhouette"}  # the model's names (app/models/quadrics.py)
DRAW_STYLES = {v: k for k, v in GLU_CONSTANTS.items() if v in (100010, 100011, 100012, 100013)}
NORMALS = (quadrics.SMOOTH, quadrics.FLAT, quadrics.NONE)
ORIENTATIONS = (quadrics.OUTSIDE, quadrics.INSIDE)


@dataclass
class Quadric:
    """libGLU's GLUquadric: its defaults are gluNewQuadric's."""

    normals: int = quadrics.SMOOTH
    texture: bool = False
    orientation: int = quadrics.OUTSIDE
    draw_style: int = FILL


SHAPES = {"sphere": quadrics.sphere, "cylinder": quadrics.cylinder, "partial_disk": quadrics.partial_disk}


@lru_cache(maxsize=64)
def primitive_arrays(shape: str, *args) -> tuple:
    """The shape's primitives (app/models/quadrics.py, called with `args`) each as (mode, positions
    (n, 3), normals (n, 3), rows with no normal of libGLU's yet (bool (n,) or None), the last normal
    set or None); made once for the same arguments."""
    return tuple(_primitive_arrays(mode, calls) for mode, calls in SHAPES[shape](*args))


def _primitive_arrays(mode, calls):
    positions, normals, missing = [], [], []
    normal = None
    for kind, x, y, z in calls:
        if kind == "n":
            normal = (x, y, z)
        else:
            positions.append((x, y, z))
            normals.append(normal or (0.0, 0.0, 0.0))
            missing.append(normal is None)
    holes = np.array(missing, bool)
    return (
        mode,
        np.array(positions, np.float32).reshape(-1, 3),
        np.array(normals, np.float32).reshape(-1, 3),
        holes if holes.any() else None,
        normal,
    )


@lru_cache(maxsize=64)
def joined_arrays(shade_model: int, shape: str, *args) -> tuple | None:
    """The shape's primitives as one: (kind, positions, normals, indices into them, the last normal
    set), each primitive's triangles (or lines) in libGLU's order with its provoking vertex, so the
    batch draws the shape in one add instead of one per strip (33 for a 32 × 32 sphere). None where
    that would change the picture: a vertex takes the current normal of its moment (GLU_NONE, a
    GLU_FLAT fan's first vertices) before libGLU has set any, or the primitives are of different kinds."""
    kinds, positions, normals, indices = set(), [], [], []
    count, last = 0, None
    for mode, p, n, missing, set_last in primitive_arrays(shape, *args):
        if mode is not None:
            if missing is not None:
                if last is None:  # the caller's normal, known only when drawn
                    return None
                n = n.copy()
                n[missing] = last  # libGLU's normal set before this primitive's glBegin
            kind, part = assemble(mode, len(p), shade_model)
            kinds.add(kind)
            positions.append(p)
            normals.append(n)
            indices.append(np.asarray(part, np.uint32).reshape(-1) + np.uint32(count))
            count += len(p)
        if set_last is not None:
            last = set_last
    if len(kinds) != 1:
        return None
    joined = _shared(np.concatenate(positions), np.concatenate(normals), np.concatenate(indices))
    for array in joined:
        array.flags.writeable = False
    return (kinds.pop(), *joined, last)


def _shared(positions: np.ndarray, normals: np.ndarray, indices: np.ndarray) -> tuple:
    """The vertices once each: a quad strip repeats the ring its neighbour ends with (a sphere's
    rings are in two strips), and a vertex with the same position and normal is lit and
    transformed to the same result, so the triangles index one copy and the rasteriser's vertex
    stage does half the work. The triangles, their order and provoking vertices are unchanged."""
    rows = np.ascontiguousarray(np.concatenate([positions, normals], axis=1), np.float32)
    keys = rows.view(np.dtype((np.void, rows.dtype.itemsize * rows.shape[1]))).reshape(-1)
    _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
    order = np.argsort(first)  # the kept vertices in their first use's order
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    kept = first[order]
    return positions[kept], normals[kept], rank[inverse.reshape(-1)][indices].astype(np.uint32)


def _quadric(function: str, quad) -> Quadric:
    if not isinstance(quad, Quadric):
        raise TypeError(f"{function}: {quad!r} is not a quadric; accepted: what gluNewQuadric returned")
    return quad


_SOLIDS: dict[int, tuple] = {}  # id(joined) -> (joined, its solid): made once per joined sphere


def _solid(joined: tuple) -> hidden_faces.ConvexSolid | None:
    """A joined gluSphere as the hidden-face test's convex solid (app/gl/hidden_faces.py), where it
    has enough triangles for the test to pay; None otherwise. A sphere in GLU_FILL is closed and
    convex whatever its normals and orientation: they change its colours, not its surface."""
    kept = _SOLIDS.get(id(joined))
    if kept is not None and kept[0] is joined:
        return kept[1]
    kind, positions, _, indices, _ = joined
    solid = None
    if kind == TRIANGLES and len(indices) // 3 >= hidden_faces.MIN_REMEMBERED_TRIANGLES:
        solid = hidden_faces.convex_solid(positions, indices.reshape(-1, 3))
    if len(_SOLIDS) >= 64:  # as many as joined_arrays keeps
        _SOLIDS.clear()
    _SOLIDS[id(joined)] = (joined, solid)
    return solid


def _normal_at(layout: str) -> int:
    """The normal's first column in the layout (app/gl/batch.py): after the position where the
    vertices carry no colour (LIT_LAYOUTS), after position and colour otherwise."""
    return 4 if layout in LIT_LAYOUTS else 8


def _rows(positions: np.ndarray, normals, values, layout: str) -> np.ndarray:
    """(n, floats of the layout) float32: the positions (w 1), then the current attributes, with
    `normals` in the normal's place where given."""
    values = np.array(values, dtype=np.float32)
    rows = np.empty((len(positions), 4 + values.size), np.float32)
    rows[:, 4:] = values
    rows[:, :3] = positions
    rows[:, 3] = 1.0
    if normals is not None:
        at = _normal_at(layout)
        rows[:, at : at + 3] = normals
    return rows


class GluQuadricCalls:
    def gluNewQuadric(self) -> Quadric:
        return Quadric()

    def gluDeleteQuadric(self, quad) -> None:
        _quadric("gluDeleteQuadric", quad)

    def gluQuadricNormals(self, quad, normals) -> None:
        if normals in NORMALS:  # libGLU ignores other values (a GLU_INVALID_ENUM to the callback)
            _quadric("gluQuadricNormals", quad).normals = int(normals)

    def gluQuadricOrientation(self, quad, orientation) -> None:
        if orientation in ORIENTATIONS:
            _quadric("gluQuadricOrientation", quad).orientation = int(orientation)

    def gluQuadricDrawStyle(self, quad, draw_style) -> None:
        if draw_style in DRAW_STYLES:
            _quadric("gluQuadricDrawStyle", quad).draw_style = int(draw_style)

    def gluQuadricTexture(self, quad, texture) -> None:
        # Kept: texture coordinates are not generated until texturing exists, but the sphere's
        # tessellation already follows it, as libGLU's does.
        _quadric("gluQuadricTexture", quad).texture = bool(texture)

    def _drawable(self, function: str, quad) -> Quadric:
        quad = _quadric(function, quad)
        if quad.draw_style not in STYLES:
            style = DRAW_STYLES[quad.draw_style]
            raise unsupported(function, f"draw style {style} (GLU_FILL, GLU_LINE and GLU_SILHOUETTE are)")
        if quad.texture and textured_units(self.state):
            # libGLU's texture coordinates are not generated yet: drawing with the current one
            # would be a wrong picture, not a missing feature
            raise unsupported(function, "gluQuadricTexture(GL_TRUE) with GL_TEXTURE_2D enabled")
        return quad

    def _issue(self, shape: str, *args) -> None:
        """libGLU's calls, with what they leave: each primitive goes to assembly as one array of its
        vertices (positions, libGLU's normals, the current normal where libGLU sets none yet), and
        the current normal is the last one libGLU set, as after its glNormal3f calls."""
        current, assembly = self.current, self.assembly
        if assembly.mode is not None:  # glBegin inside glBegin: GL's error, as libGLU's would get
            return self.errors.record("GL_INVALID_OPERATION", "a GLU quadric between glBegin and glEnd")
        sink, state = assembly.sink, self.state
        if not sink.wants_edge_flags(state):  # no edge flags to keep per strip: one add for the shape
            joined = joined_arrays(state.shade_model, shape, *args)
            if joined is not None:
                kind, positions, normals, indices, last = joined
                layout = sink.layout_for(state)
                # glBegin's choice of what each vertex carries (app/gl/current.py), then glEnd's
                current.start(layout not in LIT_LAYOUTS, TEXCOORD_UNITS.get(layout, 0))
                rows = self._joined_rows(joined, current.values, layout)
                current.take()
                if shape == "sphere" and args[-1] == "fill":
                    indices = self._front_of(joined, indices)
                sink.add(kind, layout, rows, indices)
                if last is not None:
                    current.set_normal(last)
                return
        for mode, positions, normals, missing, last in primitive_arrays(shape, *args):
            if mode is not None:
                assembly.begin(mode)
                rows = _rows(positions, None, current.values, assembly.layout)
                at = _normal_at(assembly.layout)
                if missing is None:
                    rows[:, at : at + 3] = normals
                else:
                    rows[~missing, at : at + 3] = normals[~missing]
                assembly.end(vertices=rows)
            if last is not None:
                current.set_normal(last)

    def _front_of(self, joined: tuple, indices: np.ndarray) -> np.ndarray:
        """The sphere's triangles less the back faces no pixel can show, as GLUT's solid sphere
        leaves them out (app/gl/meshes.py), under the same switch (`hide_back_faces`)."""
        if not self.meshes.hide_back_faces:
            return indices
        solid = _solid(joined)  # None for a small sphere: asked first, as it is cheaper
        if solid is None or not hidden_faces.state_allows(self.state):
            return indices
        visible = hidden_faces.front_triangles(solid, self.state.clip_from_object(), self.state.depth_range)
        return indices if visible is None else visible

    def _joined_rows(self, joined: tuple, values: tuple, layout: str) -> np.ndarray:
        """`_rows` for a joined shape, kept while the same shape is drawn with the same current
        attributes (a program's gluSphere every frame, or nine of them under other matrices):
        read-only, as the batch and the stream only read it."""
        key = (id(joined), values, layout)
        kept = getattr(self, "_quadric_rows", None)
        if kept is not None and kept[0] == key and kept[1] is joined:
            return kept[2]
        rows = _rows(joined[1], joined[2], values, layout)
        rows.flags.writeable = False
        self._quadric_rows = (key, joined, rows)
        return rows

    def gluSphere(self, quad, radius, slices, stacks) -> None:
        q = self._drawable("gluSphere", quad)
        if q.draw_style == SILHOUETTE and q.normals == quadrics.FLAT:
            # libGLU reads its vertex-normal cache there without having filled it
            raise unsupported("gluSphere", "GLU_SILHOUETTE with GLU_FLAT normals")
        if slices < 2 or stacks < 1 or radius < 0.0:
            return
        args = (
            float(radius),
            int(slices),
            int(stacks),
            q.normals,
            q.orientation,
            q.texture,
            STYLES[q.draw_style],
        )
        self._issue("sphere", *args)

    def gluCylinder(self, quad, base, top, height, slices, stacks) -> None:
        q = self._drawable("gluCylinder", quad)
        if q.draw_style == SILHOUETTE:
            raise unsupported("gluCylinder", "draw style GLU_SILHOUETTE")
        if slices < 2 or stacks < 1 or base < 0.0 or top < 0.0 or height < 0.0:
            return
        args = (
            float(base),
            float(top),
            float(height),
            int(slices),
            int(stacks),
            q.normals,
            q.orientation,
            STYLES[q.draw_style],
        )
        self._issue("cylinder", *args)

    def gluDisk(self, quad, inner, outer, slices, loops) -> None:
        self.gluPartialDisk(quad, inner, outer, slices, loops, 0.0, 360.0)

    def gluPartialDisk(self, quad, inner, outer, slices, loops, start, sweep) -> None:
        q = self._drawable("gluPartialDisk", quad)
        if slices < 2 or loops < 1 or outer <= 0.0 or inner < 0.0 or inner > outer:
            return
        args = (
            float(inner),
            float(outer),
            int(slices),
            int(loops),
            float(start),
            float(sweep),
            q.normals,
            q.orientation,
            STYLES[q.draw_style],
        )
        self._issue("partial_disk", *args)
