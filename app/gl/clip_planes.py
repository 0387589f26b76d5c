"""glClipPlane's six planes (GL 2.1 §2.12), kept in eye space as GL transforms them when they are
given, and what the shader gets: the enabled ones in plane order, one vec4 each, each vertex's
gl_ClipDistance being the plane's dot product with its eye position (Mesa's ffvertex_prog.c
clips in eye space the same way)."""

from __future__ import annotations

import struct
from dataclasses import dataclass, field

import numpy as np

from app.enums import GL

MAX_CLIP_PLANES = 6
CLIP_PLANE_CAPS = tuple(GL["GL_CLIP_PLANE0"] + i for i in range(MAX_CLIP_PLANES))


@dataclass
class ClipPlanes:
    eye: list[tuple[float, float, float, float]] = field(
        default_factory=lambda: [(0.0, 0.0, 0.0, 0.0)] * MAX_CLIP_PLANES
    )

    def set(self, index: int, equation, modelview: np.ndarray) -> None:
        """The plane (a, b, c, d) in object space, taken to eye space by the inverse modelview:
        (a' b' c' d') = (a b c d) M^-1."""
        try:
            inverse = np.linalg.inv(modelview)
        except np.linalg.LinAlgError:
            inverse = np.linalg.pinv(modelview)
        self.eye[index] = tuple(float(v) for v in np.asarray(equation, dtype=np.float64) @ inverse)


def enabled_planes(enabled) -> tuple[int, ...]:
    return tuple(i for i, cap in enumerate(CLIP_PLANE_CAPS) if cap in enabled)


def plane_block(state) -> bytes:
    """The enabled planes, in plane order, as float32 vec4s (`u_clip_plane`)."""
    values = [v for i in enabled_planes(state.enabled) for v in state.clip_planes.eye[i]]
    return struct.pack(f"{len(values)}f", *values)


def inside(state, eye: np.ndarray) -> bool:
    """Whether an eye-space point is on the kept side of every enabled plane (glRasterPos)."""
    return all(float(np.dot(state.clip_planes.eye[i], eye)) >= 0.0 for i in enabled_planes(state.enabled))
