"""`app.headless(...)`: an offscreen framebuffer and the `gl` namespace that draws into it."""

from __future__ import annotations

import os
from contextlib import contextmanager

FIXED_FUNCTIONS = ("emulated", "native")


def check_size(size) -> tuple[int, int]:
    width, height = (int(v) for v in size)
    if width < 1 or height < 1 or width > 8192 or height > 8192:
        raise ValueError(f"size {width}x{height} is out of range; accepted: 1..8192 on each side")
    return width, height


@contextmanager
def open_headless(size=(400, 300), backend="auto", fixed_function="emulated", checked=False):
    """`checked`: a GL error raises `GLError` naming the call and the user's line (docs/errors.md)
    instead of waiting for glGetError; the CLI and the window run scenes and programs checked."""
    size = check_size(size)
    if fixed_function not in FIXED_FUNCTIONS:
        raise ValueError(f"unknown fixed_function {fixed_function!r}; accepted: {', '.join(FIXED_FUNCTIONS)}")
    if fixed_function == "native":
        from app.oracle.native import NativeGL

        gl = NativeGL(size, checked=checked)
        try:
            yield gl
            check_no_error(gl)
        finally:
            gl.release()
        return
    from app.context import open_core
    from app.gl.emulator import EmulatedGL

    core = open_core(backend)
    gl = EmulatedGL(core, size, checked=checked)
    try:
        yield gl
        check_no_error(gl)
    finally:
        gl.release()
        core.release()


def check_no_error(gl) -> None:
    """Under tests (DATORGRAFIK_CHECK_GL_ERRORS=1) a context must end with no GL error pending."""
    if os.environ.get("DATORGRAFIK_CHECK_GL_ERRORS") == "1":
        code = int(gl.glGetError())
        if code != 0:
            raise AssertionError(f"GL error {code:#06x} was left pending when the context closed")
