"""glTexGen (GL 1.1 §2.10.4) for s and t: GL_OBJECT_LINEAR, GL_EYE_LINEAR and GL_SPHERE_MAP, on
the state of app/gl/texgen_state.py; the vertex stage generates them (shaders/fixed_function.glsl,
`TEXGEN_*`). r and q are not generated: glEnable refuses their capabilities."""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl.commands import command, unsupported
from app.gl.texgen_state import COORDS, MODES


class TexGenCalls:
    def _texgen_coord(self, function: str, coord) -> int | None:
        if coord in COORDS:
            return COORDS[coord]
        if coord in (GL["GL_R"], GL["GL_Q"]):
            raise unsupported(function, "coordinate GL_R or GL_Q (GL_S and GL_T are)")
        self.errors.record("GL_INVALID_ENUM", f"{function} coord {coord}")
        return None

    @command()
    def glTexGeni(self, coord, pname, param) -> None:
        index = self._texgen_coord("glTexGen", coord)
        if index is None:
            return
        if pname != GL["GL_TEXTURE_GEN_MODE"] or int(param) not in MODES:
            if int(param) in (GL.get("GL_NORMAL_MAP", -1), GL.get("GL_REFLECTION_MAP", -1)):
                raise unsupported("glTexGen", f"mode {param} (object linear, eye linear, sphere map are)")
            return self.errors.record("GL_INVALID_ENUM", f"glTexGen({coord}, {pname}, {param})")
        self.state.textures.texgen.modes[index] = int(param)

    def glTexGenf(self, coord, pname, param) -> None:
        self.glTexGeni(coord, pname, int(param))

    glTexGend = glTexGenf

    @command()
    def glTexGenfv(self, coord, pname, params) -> None:
        index = self._texgen_coord("glTexGen", coord)
        if index is None:
            return
        values = tuple(float(v) for v in np.ravel(params))
        if pname == GL["GL_TEXTURE_GEN_MODE"]:
            return self.glTexGeni(coord, pname, int(values[0]))
        if len(values) != 4:
            raise ValueError(f"glTexGenfv: a plane takes 4 values, not {len(values)}")
        texgen = self.state.textures.texgen
        if pname == GL["GL_OBJECT_PLANE"]:
            texgen.object_planes[index] = values
        elif pname == GL["GL_EYE_PLANE"]:
            # GL stores p · M⁻¹ with the modelview at the call (§2.10.4).
            inverse = np.linalg.inv(self.state.modelview.top)
            texgen.eye_planes[index] = tuple(float(v) for v in np.asarray(values) @ inverse)
        else:
            self.errors.record("GL_INVALID_ENUM", f"glTexGenfv pname {pname}")

    glTexGendv = glTexGenfv
    glTexGeniv = glTexGenfv
