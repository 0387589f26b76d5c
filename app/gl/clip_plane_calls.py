"""glClipPlane and glGetClipPlane: the planes of app/gl/clip_planes.py; GL_CLIP_PLANEi are
capabilities (app/gl/state_calls.py)."""

from __future__ import annotations

import numpy as np

from app.gl.clip_planes import CLIP_PLANE_CAPS
from app.gl.commands import IMMEDIATE, command


class ClipPlaneCalls:
    @command()
    def glClipPlane(self, plane, equation) -> None:
        if plane not in CLIP_PLANE_CAPS:
            return self.errors.record("GL_INVALID_ENUM", f"glClipPlane({plane})")
        values = tuple(equation)
        if len(values) != 4:
            raise ValueError(f"glClipPlane: the equation needs 4 values (a, b, c, d), got {len(values)}")
        self.state.clip_planes.set(CLIP_PLANE_CAPS.index(plane), values, self.state.modelview.top)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetClipPlane(self, plane):
        if plane not in CLIP_PLANE_CAPS:
            return self.errors.record("GL_INVALID_ENUM", f"glGetClipPlane({plane})")
        return np.array(self.state.clip_planes.eye[CLIP_PLANE_CAPS.index(plane)])
