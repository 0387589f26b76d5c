"""`GLError`: what the checked mode raises on both pipelines when a GL call records an error — the
call, the error's name and the user's file and line, in one line (docs/errors.md).

The emulation raises it where the error is recorded (app/gl/errors.py); the native pipeline rewords
PyOpenGL's own GLError into it (app/oracle/native.py)."""

from __future__ import annotations

import os
import sys

ERROR_NAMES = {
    0x0500: "GL_INVALID_ENUM",
    0x0501: "GL_INVALID_VALUE",
    0x0502: "GL_INVALID_OPERATION",
    0x0503: "GL_STACK_OVERFLOW",
    0x0504: "GL_STACK_UNDERFLOW",
    0x0505: "GL_OUT_OF_MEMORY",
}
# Frames in these folders are the GL implementations', not the user's (PyOpenGL's included).
_APP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_INSIDE = tuple(
    os.path.join(_APP, name) + os.sep for name in ("gl", "glut", "oracle", "enums", "models", "scene")
)


class GLError(RuntimeError):
    """`err` is the GL error code, `call` the GL or GLU function the user called, `where` their
    file:line (empty when no frame of theirs is on the stack)."""

    def __init__(self, err: int, call: str, detail: str = "", where: str = "") -> None:
        self.err, self.call, self.detail, self.where = err, call, detail, where
        name = ERROR_NAMES.get(err, f"GL error {err:#06x}")
        text = f"{call}: {name}" + (f" ({detail})" if detail else "")
        super().__init__(f"{where}: {text}" if where else text)


def user_call(depth: int = 1) -> tuple[str, str]:
    """(the outermost gl*/glu* function on the stack, the user's file:line calling it)."""
    frame = sys._getframe(depth)
    call = ""
    while frame is not None:
        path = os.path.abspath(frame.f_code.co_filename)
        inside = path.startswith(_INSIDE) or f"{os.sep}OpenGL{os.sep}" in path
        if not inside:
            return call, f"{frame.f_code.co_filename}:{frame.f_lineno}"
        if frame.f_code.co_name.startswith("gl"):
            call = frame.f_code.co_name
        frame = frame.f_back
    return call, ""
