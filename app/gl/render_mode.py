"""Selection and feedback (GL 1.x §5.2, §5.3): the render modes in which primitives are reported
instead of drawn. This stage holds their state — the name stack, the select buffer and its hit
record, the feedback buffer — and writes both buffers as Mesa's main/feedback.c writes them; the
primitives come from app/gl/render_mode_pipeline.py, which takes the draws' place while the mode is
GL_SELECT or GL_FEEDBACK (the draw batch, display-list playback and the GLUT meshes divert to it).

What Mesa does that the specification leaves open, measured against it:
- a hit record's depths are float32 products with (float)(2^32 - 1), which rounds up to 2^32, and
  converted to an unsigned int the x86-64 way, so a depth of exactly 1.0 is written as 0;
- glLoadName with an empty stack is GL_INVALID_OPERATION; glPushName past 64 names is
  GL_STACK_OVERFLOW, glPopName of an empty stack GL_STACK_UNDERFLOW; all of them, and glInitNames,
  do nothing outside GL_SELECT; a hit is written before the stack changes;
- a full buffer keeps counting, and leaving the mode returns -1, which PyOpenGL turns into a
  GLError(GL_STACK_OVERFLOW): the emulation raises the same.

glRenderMode returns what PyOpenGL returns: the number 0 from GL_RENDER, the hit records
(`SelectRecord`: near, far, names) from GL_SELECT, the parsed feedback (tuples of a token and
`FeedbackVertex`es, or of GL_PASS_THROUGH_TOKEN and its value) from GL_FEEDBACK."""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.enums.gl_error import GLError

GL_RENDER, GL_SELECT, GL_FEEDBACK = GL["GL_RENDER"], GL["GL_SELECT"], GL["GL_FEEDBACK"]
MAX_NAME_STACK_DEPTH = 64
# Floats per vertex after the window x, y: (z, w, colour, texture coordinate) by feedback type.
FEEDBACK_TYPES = {
    GL["GL_2D"]: (False, False, False, False),
    GL["GL_3D"]: (True, False, False, False),
    GL["GL_3D_COLOR"]: (True, False, True, False),
    GL["GL_3D_COLOR_TEXTURE"]: (True, False, True, True),
    GL["GL_4D_COLOR_TEXTURE"]: (True, True, True, True),
}
POINT_TOKEN, LINE_TOKEN, LINE_RESET_TOKEN = (
    GL["GL_POINT_TOKEN"],
    GL["GL_LINE_TOKEN"],
    GL["GL_LINE_RESET_TOKEN"],
)
POLYGON_TOKEN, PASS_THROUGH_TOKEN = GL["GL_POLYGON_TOKEN"], GL["GL_PASS_THROUGH_TOKEN"]
BITMAP_TOKEN, DRAW_PIXEL_TOKEN, COPY_PIXEL_TOKEN = (
    GL["GL_BITMAP_TOKEN"],
    GL["GL_DRAW_PIXEL_TOKEN"],
    GL["GL_COPY_PIXEL_TOKEN"],
)
ONE_VERTEX = (POINT_TOKEN, BITMAP_TOKEN, DRAW_PIXEL_TOKEN, COPY_PIXEL_TOKEN)
TWO_VERTICES = (LINE_TOKEN, LINE_RESET_TOKEN)
DEPTH_SCALE = np.float32(4294967295.0)  # (GLfloat)(2^32 - 1): 2^32 as a float32
DISTANCE_DIVISOR = float(2**32 - 1)  # PyOpenGL's, turning the written depths back into 0..1


class SelectRecord:
    """One hit as PyOpenGL gives it: depths in 0..1 (the written integers over 2^32 - 1) and the names."""

    __slots__ = ("near", "far", "names")

    def __init__(self, near, far, names: list) -> None:
        self.near, self.far, self.names = near / DISTANCE_DIVISOR, far / DISTANCE_DIVISOR, names

    def __getitem__(self, key):
        return (self.near, self.far, self.names)[key] if isinstance(key, int) else getattr(self, key)

    def __repr__(self) -> str:
        return f"SelectRecord(near={self.near!r}, far={self.far!r}, names={self.names!r})"


class FeedbackVertex:
    """One vertex of a feedback record as PyOpenGL gives it (None where the type has no such part)."""

    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None) -> None:
        self.vertex, self.color, self.texture = vertex, color, texture


def depth_as_written(z: np.float32) -> int:
    """Mesa's `(GLuint)((GLfloat)zscale * z)`: a float32 product, truncated, kept to 32 bits."""
    return int(np.float32(DEPTH_SCALE * np.float32(z))) & 0xFFFFFFFF


class RenderMode:
    def __init__(self, errors) -> None:
        self.errors = errors
        self.mode = GL_RENDER
        self.diverted: list = []  # the stages that send their primitives here outside GL_RENDER
        # selection
        self.select_buffer: np.ndarray | None = None
        self.select_size = 0
        self.select_count = 0
        self.hits = 0
        self.names: list[int] = []
        self.hit_flag = False
        self.hit_min = np.float32(1.0)
        self.hit_max = np.float32(0.0)
        # feedback
        self.feedback_buffer: np.ndarray | None = None
        self.feedback_size = 0
        self.feedback_type = GL["GL_2D"]
        self.feedback_count = 0

    # --- glRenderMode ------------------------------------------------------------------------
    def switch(self, mode: int, pipeline):
        """glRenderMode: finish the old mode (its result), then enter `mode`, as Mesa orders it."""
        old, result = self.mode, 0
        if old == GL_SELECT:
            if self.hit_flag:
                self._write_hit_record()
            result = -1 if self.select_count > self.select_size else self.hits
            written = self.select_buffer
            self.select_count, self.hits, self.names = 0, 0, []
        elif old == GL_FEEDBACK:
            result = -1 if self.feedback_count > self.feedback_size else self.feedback_count
            written = self.feedback_buffer
            self.feedback_count = 0
        if mode not in (GL_RENDER, GL_SELECT, GL_FEEDBACK):
            self.errors.record("GL_INVALID_ENUM", f"glRenderMode({mode})")
            return 0 if old == GL_RENDER else self._returned(old, 0, written)
        if mode == GL_SELECT and self.select_size == 0:
            self.errors.record("GL_INVALID_OPERATION", "glRenderMode(GL_SELECT) before glSelectBuffer")
        if mode == GL_FEEDBACK and self.feedback_size == 0:
            self.errors.record("GL_INVALID_OPERATION", "glRenderMode(GL_FEEDBACK) before glFeedbackBuffer")
        self.mode = mode
        for stage in self.diverted:
            stage.divert = None if mode == GL_RENDER else pipeline
        if old == GL_RENDER:
            return result
        return self._returned(old, result, written)

    def _returned(self, old: int, result: int, written):
        """What PyOpenGL's glRenderMode returns on leaving `old` with GL's `result`."""
        if result < 0:
            which = "glSelectBuffer" if old == GL_SELECT else "glFeedbackBuffer"
            raise GLError(GL["GL_STACK_OVERFLOW"], "glRenderMode", f"{which} too small to hold the results")
        if written is None:  # the mode was entered without a buffer (GL_INVALID_OPERATION then)
            return []
        if old == GL_SELECT:
            return select_records(written, result)
        return parse_feedback(written, result, self.feedback_type)

    # --- selection ---------------------------------------------------------------------------
    def select_buffer_call(self, size: int, buffer) -> np.ndarray | None:
        if size < 0:
            return self.errors.record("GL_INVALID_VALUE", f"glSelectBuffer size {size}: a size >= 0")
        if self.mode == GL_SELECT:
            return self.errors.record("GL_INVALID_OPERATION", "glSelectBuffer in GL_SELECT mode")
        if buffer is None:
            buffer = np.zeros(int(size), dtype=np.uint32)
        self.select_buffer, self.select_size, self.select_count = buffer, int(size), 0
        self.hit_flag, self.hit_min, self.hit_max = False, np.float32(1.0), np.float32(0.0)
        return buffer

    def hit(self, z_min, z_max) -> None:
        """A primitive (or a raster position) reached the window between these depths."""
        self.hit_flag = True
        z_min, z_max = np.float32(z_min), np.float32(z_max)
        if z_min < self.hit_min:
            self.hit_min = z_min
        if z_max > self.hit_max:
            self.hit_max = z_max

    def _write(self, value: int) -> None:
        if self.select_count < self.select_size:
            self.select_buffer[self.select_count] = value
        self.select_count += 1

    def _write_hit_record(self) -> None:
        self._write(len(self.names))
        self._write(depth_as_written(self.hit_min))
        self._write(depth_as_written(self.hit_max))
        for name in self.names:
            self._write(name)
        self.hits += 1
        self.hit_flag, self.hit_min, self.hit_max = False, np.float32(1.0), np.float32(-1.0)

    def name_call(self, function: str, name: int | None = None) -> None:
        """glInitNames, glLoadName, glPushName, glPopName (`function`), ignored outside GL_SELECT."""
        if self.mode != GL_SELECT:
            return
        names = self.names
        if function == "glLoadName" and not names:
            return self.errors.record("GL_INVALID_OPERATION", "glLoadName with an empty name stack")
        if self.hit_flag:
            self._write_hit_record()
        if function == "glInitNames":
            self.names = []
            self.hit_flag, self.hit_min, self.hit_max = False, np.float32(1.0), np.float32(0.0)
        elif function == "glLoadName":
            names[-1] = int(name) & 0xFFFFFFFF
        elif function == "glPushName":
            if len(names) >= MAX_NAME_STACK_DEPTH:
                return self.errors.record("GL_STACK_OVERFLOW", "glPushName: 64 names already")
            names.append(int(name) & 0xFFFFFFFF)
        elif not names:
            return self.errors.record("GL_STACK_UNDERFLOW", "glPopName with an empty name stack")
        else:
            names.pop()

    # --- feedback ------------------------------------------------------------------------------
    def feedback_buffer_call(self, size: int, kind: int, buffer) -> np.ndarray | None:
        if self.mode == GL_FEEDBACK:
            return self.errors.record("GL_INVALID_OPERATION", "glFeedbackBuffer in GL_FEEDBACK mode")
        if size < 0:
            return self.errors.record("GL_INVALID_VALUE", f"glFeedbackBuffer size {size}: a size >= 0")
        if kind not in FEEDBACK_TYPES:
            accepted = "GL_2D, GL_3D, GL_3D_COLOR, GL_3D_COLOR_TEXTURE or GL_4D_COLOR_TEXTURE"
            return self.errors.record("GL_INVALID_ENUM", f"glFeedbackBuffer type {kind}: {accepted}")
        if buffer is None:
            buffer = np.zeros(int(size), dtype=np.float32)
        self.feedback_buffer, self.feedback_size, self.feedback_type = buffer, int(size), int(kind)
        self.feedback_count = 0
        return buffer

    def tokens(self, values) -> None:
        """Floats into the feedback buffer, counted past its end as Mesa counts them."""
        values = np.asarray(values, dtype=np.float32).reshape(-1)
        start = self.feedback_count
        room = max(0, min(len(values), self.feedback_size - start))
        if room:
            self.feedback_buffer[start : start + room] = values[:room]
        self.feedback_count = start + len(values)

    def vertex_floats(self, window, color, texcoord) -> np.ndarray:
        """(n, floats) of the feedback type for n vertices: window x, y (z, w), colour, texture."""
        has_z, has_w, has_color, has_texture = FEEDBACK_TYPES[self.feedback_type]
        parts = [window[:, :2]]
        if has_z:
            parts.append(window[:, 2:3])
        if has_w:
            parts.append(window[:, 3:4])
        if has_color:
            parts.append(color)
        if has_texture:
            parts.append(texcoord)
        return np.concatenate(parts, axis=1).astype(np.float32)

    @property
    def wants_color(self) -> bool:
        return self.mode == GL_FEEDBACK and FEEDBACK_TYPES[self.feedback_type][2]

    @property
    def wants_texture(self) -> bool:
        return self.mode == GL_FEEDBACK and FEEDBACK_TYPES[self.feedback_type][3]


def select_records(buffer, hits: int) -> list[SelectRecord]:
    """PyOpenGL's GLSelectRecord.fromArray: the first `hits` records of the buffer."""
    out, index, length = [], 0, len(buffer)
    for _ in range(hits):
        if index + 2 >= length:
            break
        count = int(buffer[index])
        # numpy scalars, as PyOpenGL hands them out (a program printing them prints the same)
        names = [np.uint32(v) for v in buffer[index + 3 : index + 3 + count]]
        out.append(SelectRecord(np.uint32(buffer[index + 1]), np.uint32(buffer[index + 2]), names))
        index += 3 + count
    return out


def parse_feedback(buffer, count: int, kind: int) -> list[tuple]:
    """PyOpenGL's parseFeedback: the first `count` floats as records."""
    has_z, has_w, has_color, has_texture = FEEDBACK_TYPES[kind]
    size = 2 + has_z + has_w

    def vertex(i: int):
        end = i + size
        color = buffer[end : end + 4] if has_color else None
        end += 4 if has_color else 0
        texture = buffer[end : end + 4] if has_texture else None
        end += 4 if has_texture else 0
        return FeedbackVertex(buffer[i : i + size], color, texture), end

    out, i = [], 0
    while i < count:
        token = int(buffer[i])
        i += 1
        if token in ONE_VERTEX:
            v, i = vertex(i)
            out.append((token, v))
        elif token in TWO_VERTICES:
            v0, i = vertex(i)
            v1, i = vertex(i)
            out.append((token, v0, v1))
        elif token == PASS_THROUGH_TOKEN:
            out.append((token, buffer[i]))
            i += 1
        elif token == POLYGON_TOKEN:
            n, i = int(buffer[i]), i + 1
            record = [token]
            for _ in range(n):
                v, i = vertex(i)
                record.append(v)
            out.append(tuple(record))
        else:
            raise ValueError(f"glRenderMode: unrecognised token {token} in the feedback buffer")
    return out
