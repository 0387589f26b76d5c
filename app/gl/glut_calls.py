"""GLUT's solids on the emulated namespace: app/models/glut_solids.py's freeglut meshes, uploaded once per mesh and
drawn from cached buffers through the same shader-variant path as everything else.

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
from app.gl.commands import command
from app.gl.primitives import TRIANGLES, assemble
from app.models import glut_solids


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
    if mesh.convex and triangles is not None and len(triangles) // 3 >= hidden_faces.MIN_TRIANGLES:
        result.solid = hidden_faces.convex_solid(mesh.positions, triangles.reshape(-1, 3))
    return result


def _visible_indices(buffers: MeshBuffers, state) -> np.ndarray | None:
    """The triangles this draw must keep, or None to draw them all."""
    if buffers.solid is None or not hidden_faces.state_allows(state):
        return None
    return hidden_faces.visible_triangles(buffers.solid, state.clip_from_object(), state.depth_range)


def left_out_share(gl, mesh) -> float:
    """The share of `mesh`'s triangles that a draw in `gl`'s current state leaves out (0 where it
    draws them all): what the stability catalogue and the benchmark's notes report."""
    buffers = gl._meshes.get(mesh)
    if buffers is None:
        buffers = gl._meshes[mesh] = upload_mesh(gl.ctx, mesh)
    visible = _visible_indices(buffers, gl.state) if gl.hide_back_faces else None
    if visible is None:
        return 0.0
    return 1.0 - len(visible) / len(buffers.solid.triangles)


class GlutCalls:
    # Whether convex solids leave out the back faces the depth test must hide (app/gl/hidden_faces.py);
    # tests and the benchmark switch it off to show that nothing else changes.
    hide_back_faces: bool = True

    @command()
    def _draw_mesh(self, mesh) -> None:
        buffers = self._meshes.get(mesh)
        if buffers is None:
            buffers = self._meshes[mesh] = upload_mesh(self.ctx, mesh)
        for kind, (index_buffer, count) in buffers.indices.items():
            program = self._geometry_program(False, True, kind)
            if kind == TRIANGLES and self.hide_back_faces:
                visible = _visible_indices(buffers, self.state)
                if visible is not None:
                    self._draw(kind, program, self._visible_array(buffers, program, visible), visible.size)
                    continue
            vao = buffers.arrays.get((kind, program.glo))
            if vao is None:
                vao = vertex_array(
                    self.ctx, program, buffers.vertices, BASIC, index_buffer, buffers.index_size
                )
                buffers.arrays[(kind, program.glo)] = vao
            self._draw(kind, program, vao, count)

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

    def glutSolidSphere(self, radius, slices, stacks) -> None:
        self._draw_mesh(glut_solids.solid_sphere(float(radius), int(slices), int(stacks)))

    def glutWireSphere(self, radius, slices, stacks) -> None:
        self._draw_mesh(glut_solids.wire_sphere(float(radius), int(slices), int(stacks)))

    def glutSolidCube(self, size) -> None:
        self._draw_mesh(glut_solids.solid_cube(float(size)))

    def glutWireCube(self, size) -> None:
        self._draw_mesh(glut_solids.wire_cube(float(size)))

    def glutSolidTorus(self, inner, outer, sides, rings) -> None:
        self._draw_mesh(glut_solids.solid_torus(float(inner), float(outer), int(sides), int(rings)))

    def glutWireTorus(self, inner, outer, sides, rings) -> None:
        self._draw_mesh(glut_solids.wire_torus(float(inner), float(outer), int(sides), int(rings)))

    def glutSolidCone(self, base, height, slices, stacks) -> None:
        self._draw_mesh(glut_solids.solid_cone(float(base), float(height), int(slices), int(stacks)))

    def glutWireCone(self, base, height, slices, stacks) -> None:
        self._draw_mesh(glut_solids.wire_cone(float(base), float(height), int(slices), int(stacks)))

    def glutSolidTeapot(self, size) -> None:
        self._draw_mesh(glut_solids.solid_teapot(float(size)))

    def glutWireTeapot(self, size) -> None:
        self._draw_mesh(glut_solids.wire_teapot(float(size)))


def _platonic(function_name: str):
    def call(self) -> None:
        self._draw_mesh(getattr(glut_solids, function_name)())

    return call


for _solid in ("tetrahedron", "octahedron", "dodecahedron", "icosahedron"):
    setattr(GlutCalls, f"glutSolid{_solid.capitalize()}", _platonic(f"solid_{_solid}"))
    setattr(GlutCalls, f"glutWire{_solid.capitalize()}", _platonic(f"wire_{_solid}"))
