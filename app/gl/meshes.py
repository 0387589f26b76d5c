"""The mesh stage: GLUT's solids (app/models/glut_solids.py's freeglut meshes) uploaded once per mesh
and drawn from cached buffers through the same draw stage as everything else (app/gl/drawing.py).

A mesh's vertices are stored once (position, normal; the current colour is a uniform, since
freeglut's arrays carry no colour) with one index buffer per primitive kind, built by the same
Mesa triangulation as glBegin/glEnd so flat shading takes the same provoking vertex.

A convex solid's triangles that the depth test must hide are left out of each draw where that is
provably invisible (app/gl/hidden_faces.py); their indices go to a second, per-draw index buffer."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.gl import hidden_faces
from app.gl.batch import BASIC, index_dtype, vertex_array
from app.gl.line_stipple import mesh_lines, stipple_on
from app.gl.primitives import LINES, POINTS, TRIANGLES, assemble
from app.gl.shader_key import DrawShape

# A mesh's draws: its colour is a uniform (freeglut's arrays carry none).
MESH_SHAPES = {kind: DrawShape(kind, color_uniform=True) for kind in (TRIANGLES, LINES, POINTS)}


@dataclass
class MeshBuffers:
    vertices: object
    indices: dict  # kind -> (index buffer, count), kinds in draw order
    index_size: int = 4  # bytes per index (app/gl/batch.py, `index_dtype`)
    arrays: dict = field(default_factory=dict)  # (kind, program glo) -> vertex array
    # A convex solid's triangles as the hidden-face test needs them; None where none are left out.
    solid: hidden_faces.ConvexSolid | None = None
    visible: object = None  # the index buffer of the triangles one draw keeps
    visible_arrays: dict = field(default_factory=dict)  # program glo -> vertex array over `visible`

    def release(self) -> None:
        for vao in (*self.arrays.values(), *self.visible_arrays.values()):
            vao.release()
        for index_buffer, _ in self.indices.values():
            index_buffer.release()
        if self.visible is not None:
            self.visible.release()
        self.vertices.release()


def upload_mesh(ctx, mesh) -> MeshBuffers:
    n = len(mesh.positions)
    data = np.zeros((n, 11), dtype=np.float32)
    data[:, :3], data[:, 3], data[:, 8:] = mesh.positions, 1.0, mesh.normals
    per_kind: dict[str, list[np.ndarray]] = {}
    for mode, indices in mesh.draws:
        kind, local = assemble(mode, len(indices))
        per_kind.setdefault(kind, []).append(indices[local.reshape(-1)])
    dtype = index_dtype(n)
    joined = {kind: np.concatenate(parts).astype(dtype) for kind, parts in per_kind.items()}
    buffers = {kind: (ctx.buffer(indices.tobytes()), len(indices)) for kind, indices in joined.items()}
    result = MeshBuffers(ctx.buffer(data.tobytes()), buffers, np.dtype(dtype).itemsize)
    triangles = joined.get(TRIANGLES)
    if mesh.convex and triangles is not None and len(triangles) // 3 >= hidden_faces.MIN_REMEMBERED_TRIANGLES:
        result.solid = hidden_faces.convex_solid(mesh.positions, triangles.reshape(-1, 3))
    return result


def _visible_indices(buffers: MeshBuffers, state) -> np.ndarray | None:
    """The triangles this draw must keep, or None to draw them all."""
    if buffers.solid is None or not hidden_faces.state_allows(state):
        return None
    return hidden_faces.front_triangles(buffers.solid, state.clip_from_object(), state.depth_range)


class MeshCache:
    def __init__(self, ctx, state, draw, stippled=None) -> None:
        self.ctx = ctx
        self.state = state
        self.draw = draw
        self.stippled = stippled  # draws stippled lines' pieces (DrawBatch.draw_stippled)
        self.meshes: dict = {}  # Mesh -> MeshBuffers
        # Whether convex solids leave out the back faces the depth test must hide; tests and the
        # benchmark switch it off to show that nothing else changes.
        self.hide_back_faces = True
        self.divert = None  # the render-mode pipeline outside GL_RENDER (app/gl/render_mode_pipeline.py)

    def buffers(self, mesh) -> MeshBuffers:
        found = self.meshes.get(mesh)
        if found is None:
            found = self.meshes[mesh] = upload_mesh(self.ctx, mesh)
        return found

    def left_out_share(self, mesh) -> float:
        """The share of `mesh`'s triangles that a draw in the current state leaves out (0 where it
        draws them all)."""
        buffers = self.buffers(mesh)
        visible = _visible_indices(buffers, self.state) if self.hide_back_faces else None
        if visible is None:
            return 0.0
        return 1.0 - visible.size / buffers.solid.triangles.size

    def draw_mesh(self, mesh) -> None:
        if self.divert is not None:
            return self.divert.mesh(mesh)
        buffers = self.buffers(mesh)
        for kind, (index_buffer, count) in buffers.indices.items():
            if kind == LINES and stipple_on(self.state) and self.stippled is not None:
                rows, pairs, resets = mesh_lines(mesh, self.state.current.color)
                self.stippled(BASIC, rows, pairs.reshape(-1), reset=resets)
                continue
            program = self.draw.program(MESH_SHAPES[kind])
            # A GLSL program may place the vertices elsewhere: the hidden faces are not known.
            if kind == TRIANGLES and self.hide_back_faces and self.state.glsl_program is None:
                visible = _visible_indices(buffers, self.state)
                if visible is not None:
                    self.draw.draw(kind, self._visible_array(buffers, program, visible), visible.size)
                    continue
            vao = buffers.arrays.get((kind, program.glo))
            if vao is None:
                vao = vertex_array(
                    self.ctx, program, buffers.vertices, BASIC, index_buffer, buffers.index_size
                )
                buffers.arrays[(kind, program.glo)] = vao
            self.draw.draw(kind, vao, count)

    def _visible_array(self, buffers: MeshBuffers, program, visible: np.ndarray):
        """A vertex array over the mesh's vertices and `visible` as indices, written for this draw
        into storage of its own (orphaned: the previous draw may still be reading it)."""
        size = buffers.solid.triangles.nbytes
        if buffers.visible is None:
            buffers.visible = self.ctx.buffer(reserve=size, dynamic=True)
        buffers.visible.orphan(size)
        buffers.visible.write(visible)
        vao = buffers.visible_arrays.get(program.glo)
        if vao is None:
            vao = vertex_array(
                self.ctx, program, buffers.vertices, BASIC, buffers.visible, buffers.index_size
            )
            buffers.visible_arrays[program.glo] = vao
        return vao

    def release(self) -> None:
        for mesh in self.meshes.values():
            mesh.release()
        self.meshes.clear()
