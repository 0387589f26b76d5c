"""The window on Mesa's own pipeline (`run PROGRAM.py --fixed-function native`): the program draws
with PyOpenGL into an OSMesa compatibility context, and each finished frame is uploaded into a
texture of the window's context, which the window blits as it blits the emulation's framebuffer —
so the window shows the pixels `render --fixed-function native` produces.

Mesa's OSMesa and the window's GLX context share one GL dispatch in the process: whichever was made
current last receives every GL call. So the program's code runs with OSMesa current (`activate`,
called by app/glut/program_scene.py before each callback) and the window's own drawing with its
context current (`finish`, `resize` and `release` switch back). A resize keeps the OSMesa context —
its GL state is the program's — and gives it a buffer of the new size."""

from __future__ import annotations

import numpy as np

from app.oracle.native import NativeGL


class NativeInWindow(NativeGL):
    def __init__(self, core, size, checked: bool = False):
        super().__init__(size, checked=checked)
        self._core = core
        self.fbo = None
        self._texture = None
        self._upload_target(size)

    @property
    def size(self) -> tuple[int, int]:
        return self.width, self.height

    @property
    def color_texture(self):
        """The finished frame in the window's context, where the window composes its layers."""
        return self._texture

    def _window_current(self) -> None:
        """The window's context current again. GLX skips a make-current of the context it believes
        current, which would leave OSMesa's dispatch in place: so it is released first."""
        import glfw

        glfw.make_context_current(None)
        self._core.make_current()

    def activate(self) -> None:
        """OSMesa current: the program's GL calls are about to run."""
        self.make_current()

    def _upload_target(self, size) -> None:
        self._window_current()
        if self.fbo is not None:
            self.fbo.release()
            self._texture.release()
        self._texture = self._core.ctx.texture(size, 4)
        self.fbo = self._core.ctx.framebuffer([self._texture])

    def resize(self, size) -> None:
        self.make_current()
        super().finish()
        self.width, self.height = size
        self._buffer = np.zeros((self.height, self.width, 4), np.uint8)
        self.make_current()  # the same context on a buffer of the new size: its state stays
        self._upload_target(size)
        self.make_current()

    def finish(self) -> None:
        """The frame so far into the window's texture (rows bottom-up in both); the window's own
        context is current afterwards, for its blit and swap."""
        self.make_current()
        super().finish()
        self._window_current()
        self._texture.write(np.ascontiguousarray(self._buffer).tobytes())

    def release(self) -> None:
        if self.fbo is None:
            return
        self._window_current()
        self.fbo.release()
        self._texture.release()
        self.fbo = None
        self.make_current()
        super().release()
        self._window_current()


def native_window_app(entries, options):
    """The window app with each program on Mesa's pipeline instead of the emulation."""
    from app.scene.window import WindowApp

    class NativeWindowApp(WindowApp):
        def start_scene(self) -> None:
            self.new_gl = NativeInWindow
            super().start_scene()

    return NativeWindowApp(entries, options)
