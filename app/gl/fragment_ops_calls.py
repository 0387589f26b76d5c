"""glAlphaFunc, glBlendFunc(Separate), glBlendEquation(Separate), glBlendColor, glScissor,
glColorMask, glDepthMask and glPolygonOffset: the state of app/gl/fragment_ops_state.py."""

from __future__ import annotations

import struct

import numpy as np

from app.enums import GL
from app.gl.commands import command, unsupported

COMPARISONS = {
    GL[f"GL_{n}"] for n in ("NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS")
}
BLEND_FACTORS = {
    GL[f"GL_{n}"]
    for n in (
        "ZERO",
        "ONE",
        "SRC_COLOR",
        "ONE_MINUS_SRC_COLOR",
        "DST_COLOR",
        "ONE_MINUS_DST_COLOR",
        "SRC_ALPHA",
        "ONE_MINUS_SRC_ALPHA",
        "DST_ALPHA",
        "ONE_MINUS_DST_ALPHA",
        "CONSTANT_COLOR",
        "ONE_MINUS_CONSTANT_COLOR",
        "CONSTANT_ALPHA",
        "ONE_MINUS_CONSTANT_ALPHA",
        "SRC_ALPHA_SATURATE",
    )
}
STENCIL_OPS = {
    GL[f"GL_{n}"] for n in ("KEEP", "ZERO", "REPLACE", "INCR", "DECR", "INVERT", "INCR_WRAP", "DECR_WRAP")
}
LOGIC_OPS = {GL["GL_CLEAR"] + i for i in range(16)}  # GL_CLEAR ... GL_SET, consecutive
BLEND_EQUATIONS = {
    GL[f"GL_{n}"] for n in ("FUNC_ADD", "FUNC_SUBTRACT", "FUNC_REVERSE_SUBTRACT", "MIN", "MAX")
}


def _unit(value) -> float:
    return min(max(float(value), 0.0), 1.0)


class FragmentOpsCalls:
    @command()
    def glAlphaFunc(self, func, ref) -> None:
        if func not in COMPARISONS:
            return self.errors.record("GL_INVALID_ENUM", f"glAlphaFunc({func})")
        self.state.fragment.alpha_func, self.state.fragment.alpha_ref = int(func), _unit(ref)

    @command()
    def glBlendFunc(self, sfactor, dfactor) -> None:
        self._blend_func("glBlendFunc", sfactor, dfactor, sfactor, dfactor)

    @command()
    def glBlendFuncSeparate(self, src_rgb, dst_rgb, src_alpha, dst_alpha) -> None:
        self._blend_func("glBlendFuncSeparate", src_rgb, dst_rgb, src_alpha, dst_alpha)

    def _blend_func(self, function: str, src_rgb, dst_rgb, src_alpha, dst_alpha) -> None:
        factors = (src_rgb, dst_rgb, src_alpha, dst_alpha)
        if any(f not in BLEND_FACTORS for f in factors):
            return self.errors.record("GL_INVALID_ENUM", f"{function}{factors}")
        ops = self.state.fragment
        ops.blend_src, ops.blend_dst = (int(src_rgb), int(src_alpha)), (int(dst_rgb), int(dst_alpha))

    @command()
    def glBlendEquation(self, mode) -> None:
        self._blend_equation("glBlendEquation", mode, mode)

    @command()
    def glBlendEquationSeparate(self, mode_rgb, mode_alpha) -> None:
        self._blend_equation("glBlendEquationSeparate", mode_rgb, mode_alpha)

    def _blend_equation(self, function: str, rgb, alpha) -> None:
        if rgb not in BLEND_EQUATIONS or alpha not in BLEND_EQUATIONS:
            return self.errors.record("GL_INVALID_ENUM", f"{function}({rgb}, {alpha})")
        self.state.fragment.blend_equation = (int(rgb), int(alpha))

    @command()
    def glBlendColor(self, red, green, blue, alpha) -> None:
        self.state.fragment.blend_color = tuple(_unit(v) for v in (red, green, blue, alpha))

    @command()
    def glScissor(self, x, y, width, height) -> None:
        if width < 0 or height < 0:
            return self.errors.record("GL_INVALID_VALUE", "glScissor with a negative width or height")
        self.state.fragment.scissor = (int(x), int(y), int(width), int(height))

    @command()
    def glColorMask(self, red, green, blue, alpha) -> None:
        self.state.fragment.color_mask = tuple(bool(v) for v in (red, green, blue, alpha))

    @command()
    def glDepthMask(self, flag) -> None:
        self.state.fragment.depth_mask = bool(flag)

    @command()
    def glPolygonStipple(self, mask) -> None:
        """The 32×32 pattern, 4 bytes a row from the bottom, the first byte's high bit leftmost
        (GL_UNPACK_LSB_FIRST false); rows are 4 bytes, so every GL_UNPACK_ALIGNMENT reads alike."""
        unpack = self.state.unpack
        if unpack.row_length or unpack.skip_pixels or unpack.skip_rows:
            raise unsupported(
                "glPolygonStipple", "GL_UNPACK_ROW_LENGTH / SKIP_PIXELS / SKIP_ROWS other than 0"
            )
        data = bytes(np.asarray(mask, dtype=np.uint8).reshape(-1)) if not isinstance(mask, bytes) else mask
        if len(data) < 128:
            raise ValueError(
                f"glPolygonStipple: the mask needs 128 bytes (32 rows of 32 bits), got {len(data)}"
            )
        rows = [int.from_bytes(data[4 * i : 4 * i + 4], "big") for i in range(32)]
        self.state.fragment.polygon_stipple = struct.pack("32I", *rows)

    @command()
    def glStencilFunc(self, func, ref, mask) -> None:
        if func not in COMPARISONS:
            return self.errors.record("GL_INVALID_ENUM", f"glStencilFunc({func})")
        self.state.fragment.stencil_func = (int(func), int(ref), int(mask) & 0xFFFFFFFF)

    @command()
    def glStencilOp(self, sfail, dpfail, dppass) -> None:
        if any(op not in STENCIL_OPS for op in (sfail, dpfail, dppass)):
            return self.errors.record("GL_INVALID_ENUM", f"glStencilOp({sfail}, {dpfail}, {dppass})")
        self.state.fragment.stencil_ops = (int(sfail), int(dpfail), int(dppass))

    @command()
    def glStencilMask(self, mask) -> None:
        self.state.fragment.stencil_write_mask = int(mask) & 0xFFFFFFFF

    @command()
    def glClearStencil(self, s) -> None:
        self.state.fragment.clear_stencil = int(s)

    @command()
    def glLogicOp(self, opcode) -> None:
        if opcode not in LOGIC_OPS:
            return self.errors.record("GL_INVALID_ENUM", f"glLogicOp({opcode})")
        self.state.fragment.logic_op = int(opcode)

    @command()
    def glPolygonOffset(self, factor, units) -> None:
        self.state.fragment.polygon_offset = (float(factor), float(units))
