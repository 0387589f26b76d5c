"""gluScaleImage (GLU 1.3 §3.1) as libGLU scales: the caller's image unpacked under the GL_UNPACK_*
state, scaled by app/gl/glu_scaling.py and packed into the caller's buffer under GL_PACK_*."""

from __future__ import annotations

import ctypes

import numpy as np

from app.enums import GL
from app.gl.commands import IMMEDIATE, command, unsupported
from app.gl.glu_scaling import scale_ushort
from app.gl.mipmaps import unpacked
from app.gl.pixel_store import COMPONENTS, writable_pointer

GL_UNSIGNED_BYTE = GL["GL_UNSIGNED_BYTE"]
GLU_INVALID_VALUE, GLU_INVALID_ENUM = 100901, 100900
FORMATS = {f for f in COMPONENTS if f != GL["GL_DEPTH_COMPONENT"]}


class GluImageCalls:
    @command(flush=False, compiled=IMMEDIATE)
    def gluScaleImage(
        self, fmt, width_in, height_in, type_in, data_in, width_out, height_out, type_out, data_out
    ):  # noqa: N803
        """0, or a GLU error code as libGLU returns it."""
        sizes = [int(v) for v in (width_in, height_in, width_out, height_out)]
        if 0 in sizes:
            return 0
        if min(sizes) < 0:
            return GLU_INVALID_VALUE
        if fmt not in FORMATS:
            return GLU_INVALID_ENUM
        if type_in != GL_UNSIGNED_BYTE or type_out != GL_UNSIGNED_BYTE:
            raise unsupported("gluScaleImage", f"types {type_in}, {type_out} (GL_UNSIGNED_BYTE is)")
        width_in, height_in, width_out, height_out = sizes
        components = COMPONENTS[fmt]
        image = unpacked(data_in, width_in, height_in, components, self.state.unpack)
        widened = image.astype(np.uint16) * np.uint16(257)  # libGLU's fill_image
        scaled = (scale_ushort(widened, width_out, height_out) >> 8).astype(np.uint8)  # empty_image
        pack = self.state.pack
        needed = pack.bytes_needed(width_out, height_out, fmt, GL_UNSIGNED_BYTE)
        pointer = writable_pointer(data_out, needed, "gluScaleImage")
        row_bytes = (pack.row_length or width_out) * components
        stride = -(-row_bytes // pack.alignment) * pack.alignment
        start = pointer.value + pack.skip_rows * stride + pack.skip_pixels * components
        for row in range(height_out):
            line = np.ascontiguousarray(scaled[row]).tobytes()
            ctypes.memmove(start + row * stride, line, len(line))
        return 0
