"""A glfw window with a 3.3 core-profile context: the desktop path, visible or hidden."""

from __future__ import annotations

import glfw
import moderngl

from app.context import BackendUnavailable, CoreContext


def create_window(width: int, height: int, title: str, visible: bool = True):
    # glfw's own errors would print as Python warnings; a failure here says what it needs instead.
    glfw.ERROR_REPORTING = "ignore"
    if not glfw.init():
        _code, description = glfw.get_error()
        why = f": {description.decode(errors='replace')}" if description else " (no display?)"
        raise BackendUnavailable(f"glfw could not initialise{why}")
    glfw.window_hint(glfw.CONTEXT_VERSION_MAJOR, 3)
    glfw.window_hint(glfw.CONTEXT_VERSION_MINOR, 3)
    glfw.window_hint(glfw.OPENGL_PROFILE, glfw.OPENGL_CORE_PROFILE)
    glfw.window_hint(glfw.OPENGL_FORWARD_COMPAT, True)  # macOS insists
    glfw.window_hint(glfw.VISIBLE, visible)
    glfw.window_hint(glfw.RESIZABLE, True)
    window = glfw.create_window(width, height, title, None, None)
    if not window:
        glfw.terminate()
        raise BackendUnavailable("glfw could not open a 3.3 core-profile window")
    glfw.make_context_current(window)
    return window


def core_context_for(window, backend: str) -> CoreContext:
    ctx = moderngl.create_context(require=330)

    def release() -> None:
        ctx.release()
        glfw.destroy_window(window)

    return CoreContext(
        ctx=ctx,
        get_proc_address=lambda name: glfw.get_proc_address(name) or 0,
        backend=backend,
        make_current=lambda: glfw.make_context_current(window),
        _release=release,
    )


def open_hidden_window() -> CoreContext:
    try:
        window = create_window(16, 16, "datorgrafik", visible=False)
    except Exception as exc:
        raise BackendUnavailable(str(exc)) from exc
    return core_context_for(window, "glfw")
