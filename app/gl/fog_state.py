"""GL's fog state (GL 2.1 §3.10) and the four numbers the fragment shader computes the factor from,
packed as Mesa's STATE_FOG_PARAMS_OPTIMIZED (prog_statevars.c) so that the arithmetic, and with it
the rounding, is Mesa's: linear fog is one multiply-add, exp and exp2 one exp2."""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass

from app.enums import GL

GL_LINEAR, GL_EXP, GL_EXP2 = GL["GL_LINEAR"], GL["GL_EXP"], GL["GL_EXP2"]
FOG_MODES = {GL_LINEAR: "linear", GL_EXP: "exp", GL_EXP2: "exp2"}
ONE_OVER_SQRT_LN2 = 1.0 / math.sqrt(math.log(2.0))


@dataclass
class Fog:
    mode: int = GL_EXP
    density: float = 1.0
    start: float = 0.0
    end: float = 1.0
    color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    index: float = 0.0
    _packed: bytes | None = None

    def touch(self) -> None:
        self._packed = None

    def packed(self) -> bytes:
        """(linear scale, linear offset, exp scale, exp2 scale) then the colour, as 8 float32: the
        factor is clamp(z * x + y) for GL_LINEAR, 2^-(z * z') for GL_EXP and 2^-((z * w)^2) for
        GL_EXP2, z being the fragment's |eye z|. Built once per change."""
        if self._packed is None:
            scale = 1.0 if self.end == self.start else -1.0 / (self.end - self.start)
            self._packed = struct.pack(
                "8f",
                scale,
                self.end * -scale,
                self.density * math.log2(math.e),
                self.density * ONE_OVER_SQRT_LN2,
                *self.color,
            )
        return self._packed
