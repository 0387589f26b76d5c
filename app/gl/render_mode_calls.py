"""glRenderMode, selection's name stack and buffer, feedback's buffer and glPassThrough (GL 1.x §5.2,
§5.3): thin entry points over the render-mode stage (app/gl/render_mode.py). glRenderMode,
glSelectBuffer and glFeedbackBuffer run at once even while a list compiles (GL 1.x §5.4); the name
calls and glPassThrough are recorded."""

from __future__ import annotations

import ctypes

import numpy as np

from app.enums import GL
from app.gl.commands import IMMEDIATE, command
from app.gl.render_mode import GL_FEEDBACK, MAX_NAME_STACK_DEPTH, PASS_THROUGH_TOKEN
from app.gl.state_calls import QUERIES

QUERIES.update(
    {
        GL["GL_RENDER_MODE"]: lambda s: s.render_mode.mode,
        GL["GL_NAME_STACK_DEPTH"]: lambda s: len(s.render_mode.names),
        GL["GL_MAX_NAME_STACK_DEPTH"]: lambda s: MAX_NAME_STACK_DEPTH,
        GL["GL_SELECTION_BUFFER_SIZE"]: lambda s: s.render_mode.select_size,
        GL["GL_FEEDBACK_BUFFER_SIZE"]: lambda s: s.render_mode.feedback_size,
        GL["GL_FEEDBACK_BUFFER_TYPE"]: lambda s: s.render_mode.feedback_type,
    }
)


def _caller_buffer(function: str, buffer, dtype):
    """The caller's own array, written in place as C writes it; None for a new one."""
    if buffer is None:
        return None
    if isinstance(buffer, ctypes.Array):
        buffer = np.ctypeslib.as_array(buffer)
    if not isinstance(buffer, np.ndarray) or buffer.dtype != dtype:
        raise TypeError(f"{function}: buffer must be a numpy {np.dtype(dtype).name} array or a ctypes array")
    return buffer.reshape(-1)


class RenderModeCalls:
    @command(compiled=IMMEDIATE)
    def glRenderMode(self, mode):
        return self.render_mode.switch(int(mode), self.render_mode_pipeline)

    @command(compiled=IMMEDIATE)
    def glSelectBuffer(self, size, buffer=None):
        return self.render_mode.select_buffer_call(
            int(size), _caller_buffer("glSelectBuffer", buffer, np.uint32)
        )

    @command(compiled=IMMEDIATE)
    def glFeedbackBuffer(self, size, kind, buffer=None):
        buffer = _caller_buffer("glFeedbackBuffer", buffer, np.float32)
        return self.render_mode.feedback_buffer_call(int(size), int(kind), buffer)

    @command()
    def glInitNames(self) -> None:
        self.render_mode.name_call("glInitNames")

    @command()
    def glLoadName(self, name) -> None:
        self.render_mode.name_call("glLoadName", name)

    @command()
    def glPushName(self, name) -> None:
        self.render_mode.name_call("glPushName", name)

    @command()
    def glPopName(self) -> None:
        self.render_mode.name_call("glPopName")

    @command()
    def glPassThrough(self, token) -> None:
        if self.render_mode.mode == GL_FEEDBACK:
            self.render_mode.tokens([PASS_THROUGH_TOKEN, float(token)])
