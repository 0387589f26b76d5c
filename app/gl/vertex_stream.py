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
    a draw, measured, and no fresh storage for llvmpipe to allocate). Read-only indices drawn a second
    time without being the index buffer's last keep a buffer of their own (the last `KEPT_INDICES`
    of them): nine still spheres each leaving out their own back faces (app/gl/hidden_faces.py)
    draw nine index arrays a frame, each the same object every frame, and after the first frame none
    is written again; a moving camera's are new every frame and go to the shared buffer as before."""

    KEPT_INDICES = 16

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
        # id(read-only indices) -> (the indices, their index type, their buffer), oldest first; and
        # the read-only indices drawn once from the shared buffer (kept alive, so ids stay theirs)
        self._kept_indices: dict[int, tuple] = {}
        self._seen_indices: dict[int, np.ndarray] = {}
        self._draw_indices: moderngl.Buffer | None = None  # the index buffer of the next draw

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
        size = np.dtype(dtype).itemsize
        if not indices.flags.writeable:
            kept = self._kept_indices.get(id(indices))
            if kept is not None and kept[0] is indices and kept[1] is dtype:
                self._draw_indices = kept[2]
                return size
            resident = self._resident_indices
            if resident is not None and resident[0] is indices and resident[1] is dtype:
                self._draw_indices = self._index_buffer
                return size
            if self._seen_indices.get(id(indices)) is indices:
                self._draw_indices = self._keep(indices, dtype)
                return size
            if len(self._seen_indices) >= 4 * self.KEPT_INDICES:
                self._seen_indices.clear()
            self._seen_indices[id(indices)] = indices
        if self._index_buffer is None:
            self._index_buffer = self.ctx.buffer(reserve=max(indices.nbytes, 4 * 3 * 4096), dynamic=True)
        self._write(self._index_buffer, np.ascontiguousarray(indices, dtype=dtype))
        self._resident_indices = (indices, dtype) if not indices.flags.writeable else None
        self._draw_indices = self._index_buffer
        return size

    def _keep(self, indices: np.ndarray, dtype) -> moderngl.Buffer:
        """A buffer of their own for read-only `indices` as `dtype`, written once."""
        if id(indices) in self._kept_indices:  # the same id for other indices or another type
            self._forget_indices(id(indices))
        if len(self._kept_indices) >= self.KEPT_INDICES:
            self._forget_indices(next(iter(self._kept_indices)))
        buffer = self.ctx.buffer(np.ascontiguousarray(indices, dtype=dtype))
        self._kept_indices[id(indices)] = (indices, dtype, buffer)
        return buffer

    def _forget_indices(self, key: int) -> None:
        _, _, buffer = self._kept_indices.pop(key)
        for array_key in [k for k in self._arrays if k[3] == buffer.glo]:
            self._arrays.pop(array_key).release()
        buffer.release()

    def release(self) -> None:
        for vao in self._arrays.values():
            vao.release()
        for buffer in (*self._buffers.values(), self._index_buffer):
            if buffer is not None:
                buffer.release()
        for _, _, buffer in self._kept_indices.values():
            buffer.release()
        self._arrays.clear()
        self._buffers.clear()
        self._kept_indices.clear()
        self._seen_indices.clear()
        self._index_buffer = self._draw_indices = None
        self._resident_vertices.clear()
        self._resident_indices = None

    def array_for(self, program: moderngl.Program, layout: str, index_size: int = 4) -> moderngl.VertexArray:
        """The vertex array over `layout`'s buffer and the indices of the last upload."""
        indices = self._draw_indices
        key = (program.glo, layout, index_size, indices.glo)
        vao = self._arrays.get(key)
        if vao is None:
            vao = self._arrays[key] = vertex_array(
                self.ctx, program, self._buffers[layout], layout, indices, index_size
            )
        return vao
