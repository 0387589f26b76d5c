"""The vertex buffers immediate mode draws from: one growing buffer per layout, one index buffer, and
a vertex array per program (app/gl/batch.py fills them at each flush)."""

from __future__ import annotations

import moderngl
import numpy as np

from app.gl.batch import FLOATS, index_dtype, vertex_array


class VertexStream:
    """One growing vertex buffer per layout, one index buffer, and a vertex array per program.

        Each upload orphans the buffer's storage first: the previous draw may still be reading it
        (llvmpipe rasterises in threads), and fresh storage lets the write go ahead without waiting.
        The fresh storage is just the batch's size: a scene's small batches (a label's quad, a few
        lines) then cost an allocation of bytes, not of the buffer's largest size (0.5 against 3.8 µs
        for a quad, measured with nothing pending; more while the rasteriser holds the old storage).

    A read-only array (a GLU quadric's cached rows and indices, drawn again under another matrix) that
    is the very one the buffer last received is not written again: read-only, it cannot have changed,
    and the earlier draw read what is still there (nine gluSpheres a frame: 5 of their 7 µs of upload
    a draw, measured, and no fresh storage for llvmpipe to allocate)."""

    def __init__(self, ctx: moderngl.Context):
        self.ctx = ctx
        self._buffers: dict[str, moderngl.Buffer] = {}
        self._index_buffer: moderngl.Buffer | None = None
        self._arrays: dict[tuple[int, str, int], moderngl.VertexArray] = {}
        # The read-only arrays last written to each layout's buffer and to the index buffer (with the
        # index type): the same objects again (an unchanged vertex-array draw,
        # app/gl/array_draw_cache.py) are in the buffers already.
        self._resident_vertices: dict[str, np.ndarray | None] = {}
        self._resident_indices: tuple | None = None

    def _write(self, buffer: moderngl.Buffer, raw: np.ndarray) -> None:
        buffer.orphan(raw.nbytes)
        buffer.write(raw)

    def upload(self, vertices: np.ndarray, indices: np.ndarray, layout: str) -> int:
        """Write the batch; returns the index size in bytes that `array_for` needs with it."""
        raw = vertices
        if vertices.flags.writeable or self._resident_vertices.get(layout) is not vertices:
            raw = np.ascontiguousarray(vertices, dtype=np.float32)
            buffer = self._buffers.get(layout)
            if buffer is None:
                buffer = self._buffers[layout] = self.ctx.buffer(
                    reserve=max(raw.nbytes, FLOATS[layout] * 4 * 4096), dynamic=True
                )
            self._write(buffer, raw)
            self._resident_vertices[layout] = vertices if not vertices.flags.writeable else None
        dtype = index_dtype(len(raw))
        resident = self._resident_indices
        if (
            indices.flags.writeable
            or resident is None
            or resident[0] is not indices
            or resident[1] is not dtype
        ):
            if self._index_buffer is None:
                self._index_buffer = self.ctx.buffer(reserve=max(indices.nbytes, 4 * 3 * 4096), dynamic=True)
            packed = np.ascontiguousarray(indices, dtype=dtype)
            self._write(self._index_buffer, packed)
            self._resident_indices = (indices, dtype) if not indices.flags.writeable else None
        return np.dtype(dtype).itemsize

    def release(self) -> None:
        for vao in self._arrays.values():
            vao.release()
        for buffer in (*self._buffers.values(), self._index_buffer):
            if buffer is not None:
                buffer.release()
        self._arrays.clear()
        self._buffers.clear()
        self._index_buffer = None
        self._resident_vertices.clear()
        self._resident_indices = None

    def array_for(self, program: moderngl.Program, layout: str, index_size: int = 4) -> moderngl.VertexArray:
        key = (program.glo, layout, index_size)
        vao = self._arrays.get(key)
        if vao is None:
            vao = self._arrays[key] = vertex_array(
                self.ctx, program, self._buffers[layout], layout, self._index_buffer, index_size
            )
        return vao
