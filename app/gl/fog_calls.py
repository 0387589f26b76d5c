"""glFog* and glHint: the fog state of app/gl/fog_state.py, which the shader key (the mode) and the
uniforms (the numbers) read; the fog itself is the FOG block of shaders/fixed_function.glsl."""

from __future__ import annotations

from app.enums import GL
from app.gl.commands import command, unsupported
from app.gl.fog_state import FOG_MODES

GL_FOG_MODE, GL_FOG_DENSITY, GL_FOG_START = GL["GL_FOG_MODE"], GL["GL_FOG_DENSITY"], GL["GL_FOG_START"]
GL_FOG_END, GL_FOG_COLOR, GL_FOG_INDEX = GL["GL_FOG_END"], GL["GL_FOG_COLOR"], GL["GL_FOG_INDEX"]
GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH = GL["GL_FOG_COORD_SRC"], GL["GL_FRAGMENT_DEPTH"]
HINT_TARGETS = {
    GL[name]
    for name in (
        "GL_PERSPECTIVE_CORRECTION_HINT",
        "GL_POINT_SMOOTH_HINT",
        "GL_LINE_SMOOTH_HINT",
        "GL_POLYGON_SMOOTH_HINT",
        "GL_FOG_HINT",
        "GL_GENERATE_MIPMAP_HINT",
        "GL_TEXTURE_COMPRESSION_HINT",
        "GL_FRAGMENT_SHADER_DERIVATIVE_HINT",
    )
}
HINT_MODES = (GL["GL_DONT_CARE"], GL["GL_FASTEST"], GL["GL_NICEST"])
INT_MAX = 2**31 - 1


class FogCalls:
    def _fog(self, function: str, pname, values: tuple[float, ...]) -> None:
        fog = self.state.fog
        if pname == GL_FOG_COLOR:
            if len(values) < 4:
                raise ValueError(f"{function}(GL_FOG_COLOR): needs 4 values (r, g, b, a), got {len(values)}")
            fog.color = tuple(min(max(float(v), 0.0), 1.0) for v in values[:4])
        elif pname == GL_FOG_MODE:
            if int(values[0]) not in FOG_MODES:
                return self.errors.record("GL_INVALID_ENUM", f"{function}(GL_FOG_MODE, {values[0]})")
            fog.mode = int(values[0])
        elif pname == GL_FOG_DENSITY:
            if values[0] < 0:
                return self.errors.record("GL_INVALID_VALUE", f"{function}: a negative GL_FOG_DENSITY")
            fog.density = float(values[0])
        elif pname == GL_FOG_START:
            fog.start = float(values[0])
        elif pname == GL_FOG_END:
            fog.end = float(values[0])
        elif pname == GL_FOG_INDEX:
            fog.index = float(values[0])  # colour-index mode only: kept for glGet, no effect in RGBA
        elif pname == GL_FOG_COORD_SRC:
            if int(values[0]) != GL_FRAGMENT_DEPTH:
                raise unsupported(function, "GL_FOG_COORD_SRC other than GL_FRAGMENT_DEPTH")
        else:
            return self.errors.record("GL_INVALID_ENUM", f"{function}(pname {pname})")
        fog.touch()

    @command()
    def glFogf(self, pname, param) -> None:
        self._fog("glFogf", pname, (param,))

    @command()
    def glFogi(self, pname, param) -> None:
        self._fog("glFogi", pname, (param,))

    @command()
    def glFogfv(self, pname, params) -> None:
        self._fog("glFogfv", pname, tuple(float(v) for v in params))

    @command()
    def glFogiv(self, pname, params) -> None:
        values = tuple(params)
        if pname == GL_FOG_COLOR:  # integer colours map [-2^31, 2^31 - 1] onto [-1, 1]
            values = tuple(max(int(v) / INT_MAX, -1.0) for v in values)
        self._fog("glFogiv", pname, tuple(float(v) for v in values))

    @command()
    def glHint(self, target, mode) -> None:
        """Every hint is accepted and kept; none changes a picture (Mesa's llvmpipe fogs per
        fragment whatever GL_FOG_HINT says, tests/gl/test_fog.py measures it)."""
        if target not in HINT_TARGETS or mode not in HINT_MODES:
            return self.errors.record("GL_INVALID_ENUM", f"glHint({target}, {mode})")
        self.state.hints[int(target)] = int(mode)
