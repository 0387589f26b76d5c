"""A display list's closed convex solid drawn without the back faces the depth test must hide, as
GLUT's and GLU's spheres and unchanged vertex arrays are (app/gl/hidden_faces.py): a sphere a
program compiles from quad strips once and calls every frame is such a solid.

A run of the list (one draw's vertices and indices) is looked at on its second playback, so a list
played once pays nothing: its corners welded and checked for a closed convex surface
(app/gl/array_solids.py, once per index set: the clipped and unclipped splits of smooth quads
differ). Each draw then asks `front_triangles` for the view, which remembers it, and writes the
kept triangles into an index buffer of the run's own only when they are not the ones it holds."""

from __future__ import annotations

import numpy as np

from app.gl import hidden_faces
from app.gl.array_solids import closed_convex_solid
from app.gl.batch import vertex_array
from app.gl.primitives import TRIANGLES


class ListFrontFaces:
    """What one run keeps for leaving out its hidden faces: its solids per index set, the index
    buffer of the triangles last kept and the vertex arrays over it."""

    def __init__(self) -> None:
        self.plays = 0
        self.solids: dict[int, tuple] = {}  # id(indices) -> (indices, solid or None)
        self.buffer = None
        self.written = None  # the kept triangles the buffer holds
        self.arrays: dict[int, object] = {}  # program glo -> vertex array over `buffer`

    def front(self, run, indices: np.ndarray, state) -> np.ndarray | None:
        """The triangles of `indices` this draw must keep, or None to draw them all."""
        if run.kind != TRIANGLES or state.glsl_program is not None or not hidden_faces.state_allows(state):
            return None
        self.plays += 1
        if self.plays < 2:
            return None
        kept = self.solids.get(id(indices))
        if kept is None or kept[0] is not indices:
            vertices = run.vertices
            homogeneous = bool((vertices[:, 3] == 1.0).all())  # positions with w = 1 only
            solid = closed_convex_solid(vertices[:, :3], indices.reshape(-1, 3)) if homogeneous else None
            kept = self.solids[id(indices)] = (indices, solid)
        if kept[1] is None:
            return None
        return hidden_faces.front_triangles(kept[1], state.clip_from_object(), state.depth_range)

    def vertex_array(self, ctx, program, run, front: np.ndarray):
        """A vertex array over the run's vertices and `front` as its indices."""
        if self.buffer is None:
            self.buffer = ctx.buffer(reserve=run.indices.nbytes, dynamic=True)
        if front is not self.written:
            self.buffer.orphan(run.indices.nbytes)  # the previous draw may still read the old
            self.buffer.write(np.ascontiguousarray(front, dtype=run.indices.dtype))
            self.written = front
        vao = self.arrays.get(program.glo)
        if vao is None:
            vao = self.arrays[program.glo] = vertex_array(
                ctx, program, run.buffer, run.layout, self.buffer, run.indices.itemsize
            )
        return vao

    def release(self) -> None:
        for vao in self.arrays.values():
            vao.release()
        self.arrays.clear()
        if self.buffer is not None:
            self.buffer.release()
            self.buffer = None
