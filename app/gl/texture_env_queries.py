"""glGetTexEnv (GL 1.3 §6.1.3): the active texture unit's environment mode, colour and GL_COMBINE
state (app/gl/texture_units.py, app/gl/texture_combine.py), answered as PyOpenGL answers: one value
as a scalar, the colour as an array."""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl.commands import IMMEDIATE, command, unsupported
from app.gl.texture_combine import PNAMES as COMBINE_PNAMES
from app.gl.texture_combine import SCALES

GL_TEXTURE_ENV = GL["GL_TEXTURE_ENV"]
GL_TEXTURE_ENV_MODE, GL_TEXTURE_ENV_COLOR = GL["GL_TEXTURE_ENV_MODE"], GL["GL_TEXTURE_ENV_COLOR"]


class TextureEnvQueries:
    def _tex_env(self, function: str, target, pname):
        """The value as floats: a float or a tuple of 4; None with the GL error recorded."""
        if target != GL_TEXTURE_ENV:
            if target in GL.values():
                raise unsupported(function, f"target {target} (GL_TEXTURE_ENV is)")
            self.errors.record("GL_INVALID_ENUM", f"{function} target {target}")
            return None
        unit = self.state.textures.units[self.state.textures.active]
        if pname == GL_TEXTURE_ENV_MODE:
            return float(unit.env_mode)
        if pname == GL_TEXTURE_ENV_COLOR:
            return tuple(unit.env_color)
        if pname in COMBINE_PNAMES:
            field, index, _ = COMBINE_PNAMES[pname]
            return float(getattr(unit.combine, field)[index])
        if pname in SCALES:
            return unit.combine.scales[SCALES[pname]]
        self.errors.record("GL_INVALID_ENUM", f"{function} pname {pname}")
        return None

    @command(flush=False, compiled=IMMEDIATE)
    def glGetTexEnvfv(self, target, pname):
        value = self._tex_env("glGetTexEnvfv", target, pname)
        if value is None:
            return None
        return np.array(value, np.float32) if isinstance(value, tuple) else np.float32(value)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetTexEnviv(self, target, pname):
        value = self._tex_env("glGetTexEnviv", target, pname)
        if value is None:
            return None
        if isinstance(value, tuple):  # a colour: [0, 1] onto [0, 2^31 - 1], truncated as Mesa does
            # from the float32 it stores
            return np.array([int(2147483647.0 * float(np.float32(c))) for c in value], np.int32)
        return np.int32(value)
