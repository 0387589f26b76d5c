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

    def __init__(self, size: tuple[int, int]):
        choose_osmesa()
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
        from OpenGL import GL

        # Mesa crashes destroying a context whose vertex buffer still holds an unfinished
        # primitive (a glBegin with too few vertices); finishing first drains it.
        GL.glFinish()
        self._osmesa.OSMesaDestroyContext(self._handle)
        self._handle = None
