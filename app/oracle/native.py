"""Mesa's own fixed-function pipeline: PyOpenGL in a compatibility-profile OSMesa context.

This is the accuracy oracle. `NativeGL` has the shape of the emulated namespace: PyOpenGL's
`OpenGL.GL`, `OpenGL.GLU` and `OpenGL.GLUT` names, plus `read_image()`. What only the emulation
has (per-fragment Phong, the R·V specular) raises NotImplementedError here.
"""

from __future__ import annotations

import numpy as np

from app.context import BackendUnavailable
from app.enums import extensions
from app.oracle.pyopengl_platform import choose_osmesa

_MISSING = object()


class NativeGL:
    """Attribute lookup falls through to PyOpenGL; a few names are the project's own."""

    def __init__(self, size: tuple[int, int], checked: bool = False):
        choose_osmesa()
        self._checked = checked
        try:
            from OpenGL import GL, GLU, osmesa
        except Exception as exc:  # PyOpenGL raises assorted errors when libOSMesa is missing
            raise BackendUnavailable(f"PyOpenGL's OSMesa platform is unavailable: {exc}") from exc
        self._modules = [GL, GLU]
        self._osmesa = osmesa
        self.width, self.height = size
        attrs = [osmesa.OSMESA_FORMAT, osmesa.OSMESA_RGBA, osmesa.OSMESA_DEPTH_BITS, 24]
        attrs += [osmesa.OSMESA_STENCIL_BITS, 8]  # as the emulation's framebuffer has
        attrs += [osmesa.OSMESA_PROFILE, osmesa.OSMESA_COMPAT_PROFILE, 0]
        self._handle = osmesa.OSMesaCreateContextAttribs(attrs, None)
        if not self._handle:
            raise BackendUnavailable("OSMesa refused a compatibility-profile context")
        self._buffer = np.zeros((self.height, self.width, 4), np.uint8)
        self.make_current()
        # PyOpenGL's error checking lets the first checked call after a context is made current
        # pass unchecked (measured: a first glEnable(0x1234) raised nothing and its error was
        # gone): a harmless first call here, so the user's first wrong call is the one that raises.
        GL.glFlush()
        for name in extensions.NAMES:
            setattr(self, name, getattr(extensions, name))

    def make_current(self) -> None:
        from OpenGL import GL

        if not self._osmesa.OSMesaMakeCurrent(
            self._handle, self._buffer, GL.GL_UNSIGNED_BYTE, self.width, self.height
        ):
            raise BackendUnavailable("OSMesaMakeCurrent failed")

    def __getattr__(self, name: str):
        # Only reached when ordinary lookup fails. A GL or GLU name found once is stored on the
        # instance, so every later `gl.glVertex3f` is a plain attribute read — what a program doing
        # `from OpenGL.GL import *` gets — and the oracle's timings carry no cost of this wrapper.
        # GLUT names are not stored: each call checks that freeglut is initialised (glutInit).
        if name.startswith("glut"):
            from app.oracle import native_glut

            return native_glut.function(name)
        for module in self._modules:
            value = getattr(module, name, _MISSING)
            if value is not _MISSING:
                if self._checked and callable(value) and name.startswith("gl"):
                    value = _reworded(value, name)
                setattr(self, name, value)
                return value
        raise AttributeError(f"the native pipeline has no {name!r}")

    # The project's extensions, refused clearly where Mesa has no equivalent ------------
    def glShadeModel(self, mode) -> None:
        from OpenGL import GL

        if mode == extensions.PHONG:
            raise NotImplementedError("glShadeModel(PHONG): per-fragment Phong shading exists only emulated")
        GL.glShadeModel(mode)

    def glLightModeli(self, pname, param) -> None:
        from OpenGL import GL

        if pname == extensions.LIGHT_MODEL_SPECULAR:
            if param == extensions.SPECULAR_HALF_VECTOR:
                return
            raise NotImplementedError(
                "glLightModeli(LIGHT_MODEL_SPECULAR, SPECULAR_REFLECT) exists only emulated"
            )
        GL.glLightModeli(pname, param)

    # PyOpenGL's glDrawPixels sets GL_PACK_ALIGNMENT to 1 (and PACK_ROW_LENGTH, PACK_SKIP_ROWS to
    # 0) while converting its input, and glReadPixels without an array does the same for the array
    # it returns. A C program keeps the pixel-store state it set, so the oracle must too.
    def glDrawPixels(self, *args):
        return self._keeping_pack_state("glDrawPixels", args)

    def glReadPixels(self, *args, **kwargs):
        return self._keeping_pack_state("glReadPixels", args, kwargs)

    # Its glTexImage and glTexSubImage convert their pixels the same way (OpenGL/GL/images.py).
    def glTexImage1D(self, *args):
        return self._keeping_pack_state("glTexImage1D", args)

    def glTexImage2D(self, *args):
        return self._keeping_pack_state("glTexImage2D", args)

    def glTexSubImage1D(self, *args):
        return self._keeping_pack_state("glTexSubImage1D", args)

    def glTexSubImage2D(self, *args):
        return self._keeping_pack_state("glTexSubImage2D", args)

    def _keeping_pack_state(self, name: str, args, kwargs=None):
        from OpenGL import GL

        pnames = (GL.GL_PACK_ALIGNMENT, GL.GL_PACK_ROW_LENGTH, GL.GL_PACK_SKIP_ROWS, GL.GL_PACK_SKIP_PIXELS)
        saved = [(pname, int(GL.glGetIntegerv(pname))) for pname in pnames]
        try:
            return getattr(GL, name)(*args, **(kwargs or {}))
        finally:
            for pname, value in saved:
                GL.glPixelStorei(pname, value)

    def read_image(self) -> np.ndarray:
        """The framebuffer as an (h, w, 4) uint8 array, row 0 at the top."""
        from OpenGL import GL

        GL.glFinish()
        return self._buffer[::-1].copy()

    def finish(self) -> None:
        from OpenGL import GL

        GL.glFinish()

    def release(self) -> None:
        # A glBegin left open (a test or program raising inside it) leaves PyOpenGL's process-wide
        # error checker suspended, so every later native context would check nothing: PyOpenGL
        # closes such a block, in the context that opened it, when asked before a context goes.
        from OpenGL import GL, error

        if hasattr(error, "end_abandoned_block"):
            error.end_abandoned_block()
        # Mesa crashes destroying a context whose vertex buffer still holds an unfinished
        # primitive (a glBegin with too few vertices); finishing first drains it.
        GL.glFinish()
        self._osmesa.OSMesaDestroyContext(self._handle)
        self._handle = None


def _reworded(function, name: str):
    """PyOpenGL's GLError (its ERROR_CHECKING, process-wide) reworded as the emulation's checked
    mode words it: the call, the error's name, the user's file and line (app/enums/gl_error.py)."""
    from OpenGL import GL
    from OpenGL.error import GLError as PyOpenGLError

    from app.enums.gl_error import GLError, user_call

    glu = name.startswith("glu")  # libGLU's own GL calls are C's, unchecked: read the flag after

    def call(*args, **kwargs):
        try:
            result = function(*args, **kwargs)
        except PyOpenGLError as exc:
            raise GLError(int(exc.err), name, "", user_call(2)[1]) from None
        if glu:
            code = int(GL.glGetError())
            if code:
                raise GLError(code, name, "", user_call(2)[1])
        return result

    call.__name__ = call.__qualname__ = name
    return call
