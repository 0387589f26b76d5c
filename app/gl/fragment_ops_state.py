"""The per-fragment operations' state (GL 2.1 §4.1): alpha test, scissor, blending, the write masks
and polygon offset. The draw stage hands it to the driver (app/gl/fragment_ops.py), where a core
profile has each natively; only the alpha test is code, a discard in the fragment shader."""

from __future__ import annotations

import struct
from dataclasses import dataclass

from app.enums import GL


@dataclass
class FragmentOps:
    alpha_func: int = GL["GL_ALWAYS"]
    alpha_ref: float = 0.0
    scissor: tuple[int, int, int, int] | None = None  # None: the window, until glScissor is called
    blend_src: tuple[int, int] = (GL["GL_ONE"], GL["GL_ONE"])  # (rgb, alpha)
    blend_dst: tuple[int, int] = (GL["GL_ZERO"], GL["GL_ZERO"])
    blend_equation: tuple[int, int] = (GL["GL_FUNC_ADD"], GL["GL_FUNC_ADD"])
    blend_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    color_mask: tuple[bool, bool, bool, bool] = (True, True, True, True)
    depth_mask: bool = True
    polygon_offset: tuple[float, float] = (0.0, 0.0)  # (factor, units)
    logic_op: int = GL["GL_COPY"]
    stencil_func: tuple[int, int, int] = (GL["GL_ALWAYS"], 0, 0xFFFFFFFF)  # (func, ref, value mask)
    stencil_ops: tuple[int, int, int] = (GL["GL_KEEP"],) * 3  # (sfail, dpfail, dppass)
    stencil_write_mask: int = 0xFFFFFFFF
    clear_stencil: int = 0
    # glPolygonStipple's 32 rows, bottom row first, each a 32-bit word whose most significant bit
    # is the leftmost pixel (as `u_stipple` in fixed_function.glsl reads it); all set by default.
    polygon_stipple: bytes = struct.pack("32I", *([0xFFFFFFFF] * 32))
