"""Texture units (GL 1.3 §2.7, §3.8.16; ARB_multitexture): each unit has its own bound texture,
environment, glTexGen state, texture matrix stack, current texture coordinate, texture-coordinate
array and enables (GL_TEXTURE_2D, GL_TEXTURE_GEN_S/T). glActiveTexture picks the unit the texture
calls, glMatrixMode(GL_TEXTURE) and glEnable change; glClientActiveTexture the one
glTexCoordPointer and glEnableClientState(GL_TEXTURE_COORD_ARRAY) change.

The emulation has UNITS units and reports that many as GL_MAX_TEXTURE_UNITS (Mesa's llvmpipe
reports 8). A textured vertex carries unit 0's coordinate alone while only unit 0 textures, else
every unit's, 4 floats a unit (app/gl/batch.py's _TEX and _MULTI layouts).

Unit 0's enables stay in `State.enabled`, where everything that predates the units reads them;
the other units keep theirs in `TextureUnit.enabled` (`unit_enables`)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from app.enums import GL
from app.gl.matrix_stack import MatrixStack
from app.gl.texgen_state import TexGen
from app.gl.texture_combine import Combine

UNITS = 2
GL_TEXTURE0 = GL["GL_TEXTURE0"]
UNIT_ENUMS = {GL_TEXTURE0 + i: i for i in range(UNITS)}
# The units a program may name that the emulation does not have (Mesa's 8, and GL's 32 names).
OTHER_UNIT_ENUMS = set(range(GL_TEXTURE0 + UNITS, GL_TEXTURE0 + 32))
# What glEnable switches per texture unit (GL_TEXTURE_1D, r and q too, for whoever enables them).
UNIT_CAPS = {
    GL[name] for name in ("GL_TEXTURE_1D", "GL_TEXTURE_2D", *(f"GL_TEXTURE_GEN_{c}" for c in "STRQ"))
}
GL_TEXTURE_2D = GL["GL_TEXTURE_2D"]
TEXTURING_CAPS = {GL_TEXTURE_2D, GL["GL_TEXTURE_1D"]}  # either textures a unit (2D wins)
START_TEXCOORD = (0.0, 0.0, 0.0, 1.0)


@dataclass
class TextureUnit:
    """One texture unit's state, with GL's initial values."""

    bound: int = 0  # the GL_TEXTURE_2D binding
    bound_1d: int = 0  # the GL_TEXTURE_1D binding
    env_mode: int = GL["GL_MODULATE"]
    env_color: tuple = (0.0, 0.0, 0.0, 0.0)  # GL_TEXTURE_ENV_COLOR, GL_BLEND's constant
    texgen: TexGen = field(default_factory=TexGen)
    matrix: MatrixStack = field(default_factory=lambda: MatrixStack(10))
    enabled: set = field(default_factory=set)  # units 1 and up: their capabilities (unit 0: State.enabled)
    combine: Combine = field(default_factory=Combine)  # GL_COMBINE's state (app/gl/texture_combine.py)


def unit_enables(state, unit: int) -> set:
    """The set holding unit `unit`'s texture capabilities."""
    return state.enabled if unit == 0 else state.textures.units[unit].enabled


def enables_for(state, cap) -> set:
    """The set glEnable(cap) changes: the active unit's for a texture capability."""
    if cap in UNIT_CAPS:
        return unit_enables(state, state.textures.active)
    return state.enabled


def textured_units(state) -> tuple[int, ...]:
    """The units with GL_TEXTURE_2D or GL_TEXTURE_1D enabled."""
    return tuple(u for u in range(UNITS) if TEXTURING_CAPS & unit_enables(state, u))


def any_unit_textured(state) -> bool:
    """GL_TEXTURE_2D or 1D on a unit other than 0 (unit 0's are in `state.enabled`)."""
    return any(TEXTURING_CAPS & unit.enabled for unit in state.textures.units[1:])


# glGet* answers about the units (app/gl/state_calls.py's QUERIES takes them in).
UNIT_QUERIES = {
    GL["GL_ACTIVE_TEXTURE"]: lambda s: GL_TEXTURE0 + s.textures.active,
    GL["GL_CLIENT_ACTIVE_TEXTURE"]: lambda s: GL_TEXTURE0 + s.textures.client_active,
    GL["GL_MAX_TEXTURE_UNITS"]: lambda s: UNITS,
    GL["GL_MAX_TEXTURE_COORDS"]: lambda s: UNITS,
    GL["GL_CURRENT_TEXTURE_COORDS"]: lambda s: np.array(s.current.texcoords[s.textures.active], np.float64),
}
