"""glActiveTexture, glClientActiveTexture and glMultiTexCoord (GL 1.3 §2.7, §2.8, §3.8.16), with
ARB_multitexture's ARB spellings and PyOpenGL's glInitMultitextureARB, on the units of
app/gl/texture_units.py. glMultiTexCoord is a per-vertex call like glTexCoord: it sets the unit's
current coordinate (app/gl/current.py), also between glBegin and glEnd and while a list compiles."""

from __future__ import annotations

from app.enums import GL
from app.gl.argument_types import checked_numbers
from app.gl.commands import IMMEDIATE, command, unsupported
from app.gl.texture_units import OTHER_UNIT_ENUMS, UNIT_ENUMS, UNITS

SUFFIXES = ("s", "i", "f", "d")


class MultitextureCalls:
    def _unit(self, function: str, texture) -> int | None:
        """The unit `texture` (GL_TEXTUREi) names, or None with GL_INVALID_ENUM recorded."""
        unit = UNIT_ENUMS.get(int(texture))
        if unit is not None:
            return unit
        if int(texture) in OTHER_UNIT_ENUMS:
            raise unsupported(
                function,
                f"texture unit GL_TEXTURE{int(texture) - GL['GL_TEXTURE0']} (GL_TEXTURE0 to GL_TEXTURE{UNITS - 1} are)",
            )
        self.errors.record("GL_INVALID_ENUM", f"{function}({texture}): GL_TEXTURE0 to GL_TEXTURE{UNITS - 1}")
        return None

    @command()
    def glActiveTexture(self, texture) -> None:
        unit = self._unit("glActiveTexture", texture)
        if unit is not None:
            self.state.textures.active = unit

    @command(flush=False, compiled=IMMEDIATE)
    def glClientActiveTexture(self, texture) -> None:
        unit = self._unit("glClientActiveTexture", texture)
        if unit is not None:
            self.state.textures.client_active = unit

    glActiveTextureARB = glActiveTexture
    glClientActiveTextureARB = glClientActiveTexture

    def glInitMultitextureARB(self) -> bool:
        """PyOpenGL's check that ARB_multitexture is there: it is."""
        return True

    def multi_texcoord_refused(self, name: str, texture, values) -> None:
        """What a glMultiTexCoord the fast path turned down does: the error or the refusal."""
        if self._unit(name, texture) is not None:
            raise TypeError(f"{name}: {name[15]} coordinates, not {len(values)}")


def _spelling(name: str, count: int, vector: bool):
    """glMultiTexCoord<count><type>[v]: the unit's current coordinate, padded to (s, t, r, q). It is
    per vertex, so the common case is one dictionary look-up, the number check and one call."""
    pad = (0.0, 0.0, 0.0, 1.0)[count:]

    def call(self, texture, *values):
        if vector and len(values) == 1:
            values = tuple(values[0])
        unit = UNIT_ENUMS.get(texture)
        if unit is None or len(values) != count:
            return self.multi_texcoord_refused(name, texture, values)
        checked_numbers(name, values)
        self.current.set_texcoord(tuple(map(float, values)) + pad, unit)

    call.__name__ = call.__qualname__ = name
    return call


for _count in (1, 2, 3, 4):
    for _suffix in SUFFIXES:
        for _vector in (False, True):
            for _arb in ("", "ARB"):
                _name = f"glMultiTexCoord{_count}{_suffix}{'v' if _vector else ''}{_arb}"
                setattr(MultitextureCalls, _name, _spelling(_name, _count, _vector))
