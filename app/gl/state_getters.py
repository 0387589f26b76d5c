"""The getters of single state tables: glGetTexGen and glGetPolygonStipple (glGetLight,
glGetMaterial, glGetClipPlane and glGetTexEnv, app/gl/texture_env_queries.py, are their stages'
own). Answers have PyOpenGL's shapes — one
value as a numpy scalar, several as an array — and integers convert as glGetIntegerv's do
(app/gl/state_queries.py): glGetTexGeniv truncates."""

from __future__ import annotations

import struct

import numpy as np

from app.enums import GL
from app.gl.commands import IMMEDIATE, command, unsupported
from app.gl.texgen_state import COORDS

GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE = GL["GL_TEXTURE_ENV"], GL["GL_TEXTURE_ENV_MODE"]
GL_TEXTURE_ENV_COLOR, GL_TEXTURE_GEN_MODE = GL["GL_TEXTURE_ENV_COLOR"], GL["GL_TEXTURE_GEN_MODE"]
GL_OBJECT_PLANE, GL_EYE_PLANE = GL["GL_OBJECT_PLANE"], GL["GL_EYE_PLANE"]


class StateGetterCalls:
    def _tex_gen(self, function: str, coord, pname):
        if coord in (GL["GL_R"], GL["GL_Q"]):
            raise unsupported(function, "coordinate GL_R or GL_Q (GL_S and GL_T are)")
        if coord not in COORDS or pname not in (GL_TEXTURE_GEN_MODE, GL_OBJECT_PLANE, GL_EYE_PLANE):
            self.errors.record("GL_INVALID_ENUM", f"{function}({coord}, {pname})")
            return None
        index, texgen = COORDS[coord], self.state.textures.texgen
        if pname == GL_TEXTURE_GEN_MODE:
            return np.float64(texgen.modes[index])
        planes = texgen.object_planes if pname == GL_OBJECT_PLANE else texgen.eye_planes
        return np.array(planes[index], dtype=np.float64)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetTexGendv(self, coord, pname):
        return self._tex_gen("glGetTexGendv", coord, pname)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetTexGenfv(self, coord, pname):
        value = self._tex_gen("glGetTexGenfv", coord, pname)
        return None if value is None else np.asarray(value, dtype=np.float32)[()]

    @command(flush=False, compiled=IMMEDIATE)
    def glGetTexGeniv(self, coord, pname):
        value = self._tex_gen("glGetTexGeniv", coord, pname)
        # Truncated, not rounded as glGetIntegerv rounds (measured: Mesa's eye plane 1.5 reads 1).
        return None if value is None else np.trunc(np.asarray(value)).astype(np.int32)[()]

    @command(flush=False, compiled=IMMEDIATE)
    def glGetPolygonStipple(self):
        """The 32×32 pattern as 128 bytes, bottom row first, each row's leftmost pixel in its
        first byte's most significant bit (GL_PACK_LSB_FIRST false), as PyOpenGL returns it."""
        pack = self.state.pack
        if pack.row_length or pack.skip_rows or pack.skip_pixels:
            raise unsupported("glGetPolygonStipple", "GL_PACK_ROW_LENGTH or skips other than 0")
        words = struct.unpack("32I", self.state.fragment.polygon_stipple)
        return np.frombuffer(b"".join(w.to_bytes(4, "big") for w in words), dtype=np.uint8).copy()
