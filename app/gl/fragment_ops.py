"""The per-fragment operations of app/gl/fragment_ops_state.py handed to the driver before a draw.
Blending goes through moderngl's enable flags; the scissor box and the write masks are kept on the
moderngl framebuffer (which the window's compositor does not share) and given to the driver per
draw; polygon offset and the blend colour, which moderngl does not model as GL 1.x has them (one
offset switch per polygon mode), are raw calls, made only when their values change.

Per draw the inputs are one tuple compared with the last draw's (`_inputs`): consecutive draws of a
scene mostly share every value, and then no moderngl or driver call is made at all (a gluSphere per
object under its own matrix paid about 6 µs of such calls, measured). The tuple holds the bound
framebuffer's own scissor and masks too, so whatever re-binds or clears it (moderngl applies a
framebuffer's values when it is bound) makes the next draw set everything again. Line width and
polygon mode are the driver's alone and kept here likewise; `forget` and `leave` drop it all."""

from __future__ import annotations

import moderngl

from app.enums import GL
from app.gl.clip_planes import CLIP_PLANE_CAPS

GL_BLEND, GL_SCISSOR_TEST = GL["GL_BLEND"], GL["GL_SCISSOR_TEST"]
OFFSET_CAPS = (GL["GL_POLYGON_OFFSET_FILL"], GL["GL_POLYGON_OFFSET_LINE"], GL["GL_POLYGON_OFFSET_POINT"])
GL_COLOR_LOGIC_OP, GL_STENCIL_TEST = GL["GL_COLOR_LOGIC_OP"], GL["GL_STENCIL_TEST"]
FRAGMENT_CAPS = {
    GL_STENCIL_TEST,
    GL_BLEND,
    GL_SCISSOR_TEST,
    GL["GL_ALPHA_TEST"],
    GL["GL_POLYGON_STIPPLE"],
    GL_COLOR_LOGIC_OP,
    *OFFSET_CAPS,
}
APPLIED_CAPS = frozenset({*FRAGMENT_CAPS, *CLIP_PLANE_CAPS})  # the switches `apply` reads
GL_FRONT_AND_BACK = GL["GL_FRONT_AND_BACK"]


def changes_fragments(state) -> bool:
    """Whether a per-fragment operation here could change what a pixel rectangle writes (so it
    cannot be copied straight into the colour buffer)."""
    enabled = state.enabled
    return (
        GL_BLEND in enabled
        or GL_SCISSOR_TEST in enabled
        or GL["GL_ALPHA_TEST"] in enabled
        or GL_COLOR_LOGIC_OP in enabled
        or GL_STENCIL_TEST in enabled
        or not all(state.fragment.color_mask)
    )


class FragmentOpsDriver:
    def __init__(self, ctx: moderngl.Context, driver) -> None:
        self.ctx = ctx
        self.driver = driver
        self._raw: tuple | None = None  # the offset and blend colour last given to the driver
        self._depth_range: tuple | None = None  # glDepthRange as last given to the driver
        self._inputs: tuple | None = None  # what `apply` last read (module docstring)
        self._line_width: float | None = None
        self._polygon_mode: int | None = None

    def line_width(self, width: float) -> None:
        if width != self._line_width:
            self.driver.glLineWidth(width)
            self._line_width = width

    def polygon_mode(self, mode: int) -> None:
        """glPolygonMode for both faces (core profiles accept no other)."""
        if mode != self._polygon_mode:
            self.driver.glPolygonMode(GL_FRONT_AND_BACK, mode)
            self._polygon_mode = mode

    def flags(self, state) -> int:
        """The moderngl enable flag the state adds (blending)."""
        return moderngl.BLEND if GL_BLEND in state.enabled else 0

    def apply(self, state, polygons: bool) -> None:
        """After `enable_only`: the blend functions, scissor, masks and (for `polygons`) offset."""
        ops, ctx, enabled = state.fragment, self.ctx, state.enabled
        fbo = ctx.fbo
        mglo = fbo.mglo
        inputs = (
            polygons,
            fbo,
            mglo.scissor,
            mglo.color_mask,
            mglo.depth_mask,
            enabled & APPLIED_CAPS,
            ops.blend_src,
            ops.blend_dst,
            ops.blend_equation,
            ops.blend_color,
            ops.scissor,
            ops.color_mask,
            ops.depth_mask,
            ops.polygon_offset,
            ops.logic_op,
            ops.stencil_func,
            ops.stencil_ops,
            ops.stencil_write_mask,
            state.depth_range,
            state.width,
            state.height,
        )
        if inputs == self._inputs:
            return
        self._apply(state, polygons)
        self._inputs = (*inputs[:2], mglo.scissor, mglo.color_mask, mglo.depth_mask, *inputs[5:])

    def _apply(self, state, polygons: bool) -> None:
        ops, ctx, enabled = state.fragment, self.ctx, state.enabled
        if GL_BLEND in enabled:
            (src_rgb, src_alpha), (dst_rgb, dst_alpha) = ops.blend_src, ops.blend_dst
            ctx.blend_func = (src_rgb, dst_rgb, src_alpha, dst_alpha)
            ctx.blend_equation = ops.blend_equation
        # moderngl applies a framebuffer's scissor and masks when it is bound (`use`), not when
        # they are set: they are set for its later binds and given to the driver for this draw.
        fbo, driver = ctx.fbo, self.driver
        # Geometry maps its depth through glDepthRange; a pixel rectangle's quad lies at the raster
        # position's window z, which glRasterPos mapped already.
        depth_range = state.depth_range if polygons else (0.0, 1.0)
        if depth_range != self._depth_range:
            driver.glDepthRange(*depth_range)
            self._depth_range = depth_range
        scissor = (ops.scissor or (0, 0, state.width, state.height)) if GL_SCISSOR_TEST in enabled else None
        fbo.scissor = scissor
        fbo.color_mask = ops.color_mask
        fbo.depth_mask = ops.depth_mask
        if scissor is None:
            driver.glDisable(GL_SCISSOR_TEST)
        else:
            driver.glEnable(GL_SCISSOR_TEST)
            driver.glScissor(*scissor)
        driver.glColorMask(*ops.color_mask)
        driver.glDepthMask(ops.depth_mask)
        offsets = tuple(polygons and cap in enabled for cap in OFFSET_CAPS)
        # The geometry program writes one clip distance per enabled plane; a pixel rectangle none.
        planes = sum(cap in enabled for cap in CLIP_PLANE_CAPS) if polygons else 0
        logic = ops.logic_op if GL_COLOR_LOGIC_OP in enabled else None  # it replaces blending
        stencil = (
            (ops.stencil_func, ops.stencil_ops, ops.stencil_write_mask)
            if GL_STENCIL_TEST in enabled
            else None
        )
        raw = (offsets, ops.polygon_offset if any(offsets) else None, ops.blend_color, planes, logic, stencil)
        if raw != self._raw:
            if stencil is None:
                self.driver.glDisable(GL_STENCIL_TEST)
            else:
                self.driver.glEnable(GL_STENCIL_TEST)
                self.driver.glStencilFunc(*ops.stencil_func)
                self.driver.glStencilOp(*ops.stencil_ops)
                self.driver.glStencilMask(ops.stencil_write_mask)
            if logic is None:
                self.driver.glDisable(GL_COLOR_LOGIC_OP)
            else:
                self.driver.glEnable(GL_COLOR_LOGIC_OP)
                self.driver.glLogicOp(logic)
            for i, cap in enumerate(CLIP_PLANE_CAPS):  # GL_CLIP_DISTANCEi has GL_CLIP_PLANEi's value
                (self.driver.glEnable if i < planes else self.driver.glDisable)(cap)
            for cap, on in zip(OFFSET_CAPS, offsets, strict=True):
                (self.driver.glEnable if on else self.driver.glDisable)(cap)
            if any(offsets):
                self.driver.glPolygonOffset(*ops.polygon_offset)
            self.driver.glBlendColor(*ops.blend_color)
            self._raw = raw

    def forget(self) -> None:
        self._raw = None
        self._depth_range = None
        self._inputs = None
        self._line_width = self._polygon_mode = None

    def leave(self, fbo) -> None:
        """The driver's state back to what other drawing on the context expects (the window's
        compositor blits and draws after `finish`): no scissor, full masks, and none of the
        switches moderngl does not know about. The next draw sets everything again."""
        d = self.driver
        fbo.scissor = None
        fbo.color_mask = (True,) * 4
        fbo.depth_mask = True
        d.glDisable(GL_SCISSOR_TEST)
        d.glColorMask(1, 1, 1, 1)
        d.glDepthMask(1)
        d.glStencilMask(0xFFFFFFFF)
        d.glDepthRange(0.0, 1.0)
        self._depth_range = (0.0, 1.0)
        for cap in (*OFFSET_CAPS, *CLIP_PLANE_CAPS, GL_COLOR_LOGIC_OP, GL_STENCIL_TEST):
            d.glDisable(cap)
        self._raw = None
        self._inputs = None
        self._line_width = self._polygon_mode = None  # the compositor sets its own (ctx.wireframe)
