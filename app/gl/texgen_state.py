"""glTexGen's state (GL 1.1 §2.10.4) for s and t: each coordinate's mode and its object and eye
planes (the eye plane as GL stores it, through the inverse modelview at the call)."""

from __future__ import annotations

from dataclasses import dataclass, field

from app.enums import GL

MODES = {GL["GL_OBJECT_LINEAR"]: "object", GL["GL_EYE_LINEAR"]: "eye", GL["GL_SPHERE_MAP"]: "sphere"}
COORDS = {GL["GL_S"]: 0, GL["GL_T"]: 1}
CAPABILITIES = {GL["GL_TEXTURE_GEN_S"]: 0, GL["GL_TEXTURE_GEN_T"]: 1}


@dataclass
class TexGen:
    modes: list = field(default_factory=lambda: [GL["GL_EYE_LINEAR"]] * 2)
    object_planes: list = field(default_factory=lambda: [(1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0)])
    eye_planes: list = field(default_factory=lambda: [(1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0)])

    def inputs(self, enabled: set) -> tuple:
        """(mode of s or None, mode of t or None): what shapes the vertex stage."""
        return tuple(MODES[self.modes[i]] if cap in enabled else None for cap, i in CAPABILITIES.items())
