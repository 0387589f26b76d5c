"""Where the vertex stream (app/gl/vertex_stream.py) puts a draw's indices: writeable ones and
read-only ones seen once go to the shared index buffer; read-only ones drawn again (a still
camera's hidden-face indices, one array a sphere) keep a buffer of their own and are not written
again; a moving camera's, new every frame, never fill the kept buffers."""

from __future__ import annotations

import numpy as np

import app
from app.gl.batch import FLOATS, LIT
from app.gl.vertex_stream import VertexStream


def read_only(array: np.ndarray) -> np.ndarray:
    array.flags.writeable = False
    return array


def test_indices_drawn_again_are_not_written_again_and_new_ones_do_not_fill_the_kept(monkeypatch):
    with app.headless((8, 8)) as gl:  # a context of its own, current while the stream works
        check_the_stream(VertexStream(gl.ctx), monkeypatch)


def check_the_stream(stream: VertexStream, monkeypatch) -> None:
    writes = []
    write = stream._write
    monkeypatch.setattr(stream, "_write", lambda buffer, raw: (writes.append(buffer), write(buffer, raw)))
    try:
        vertices = read_only(np.zeros((8, FLOATS[LIT]), np.float32))
        spheres = [read_only(np.arange(6, dtype=np.uint32) + k) for k in range(3)]

        def frame(indices_list):
            writes.clear()
            buffers = []
            for indices in indices_list:
                stream.upload(vertices, indices, LIT)
                buffers.append(stream._draw_indices)
            return buffers, [w for w in writes if w is stream._index_buffer]

        buffers, written = frame(spheres)
        assert len(written) == 3 and all(b is stream._index_buffer for b in buffers)  # seen once
        second, written = frame(spheres)
        assert len(written) == 0 and len({id(b) for b in second}) == 3  # one buffer each now
        assert frame(spheres) == (second, [])  # the same buffers again, nothing written
        moving = [read_only(np.arange(6, dtype=np.uint32)) for _ in range(3 * VertexStream.KEPT_INDICES)]
        buffers, written = frame(moving)  # each new: the shared buffer, written each time
        assert len(written) == len(moving) and all(b is stream._index_buffer for b in buffers)
        assert len(stream._kept_indices) <= 2
        writeable = np.arange(6, dtype=np.uint32)
        assert frame([writeable, writeable])[1] == [stream._index_buffer] * 2
    finally:
        stream.release()
