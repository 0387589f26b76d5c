"""The emulated context's framebuffer: a colour texture and a depth buffer with 8 stencil bits, which
headless runs read back and the window blits to its screen (app/scene/window.py).

moderngl has no depth-stencil buffer: the framebuffer is made with moderngl's depth renderbuffer
(so that moderngl's depth mask and clears keep working), and a packed GL_DEPTH24_STENCIL8
renderbuffer made through the driver is then attached in its place, for depth and stencil both.

A clear of the depth alone must keep the stencil bits packed beside it, which llvmpipe does value by
value (read, mask, write), while a clear of both fills the buffer: 54 against 34 µs a frame at
256 × 256 on Mesa's own pipeline, measured. So the framebuffer knows the stencil buffer's one value
while it has one (`stencil_value`: after a full clear, until a draw with the stencil test, the only
other writer, app/gl/drawing.py), and clears the depth together with the stencil, to that same
value, which leaves the picture and every stencil bit as they were."""

from __future__ import annotations

import ctypes

import moderngl
import numpy as np

from app.enums import GL

GL_RENDERBUFFER, GL_FRAMEBUFFER = GL["GL_RENDERBUFFER"], GL["GL_FRAMEBUFFER"]
GL_DEPTH24_STENCIL8, GL_DEPTH_STENCIL_ATTACHMENT = (
    GL["GL_DEPTH24_STENCIL8"],
    GL["GL_DEPTH_STENCIL_ATTACHMENT"],
)
GL_STENCIL_BUFFER_BIT = GL["GL_STENCIL_BUFFER_BIT"]
GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT = GL["GL_COLOR_BUFFER_BIT"], GL["GL_DEPTH_BUFFER_BIT"]
STENCIL_BITS = 0xFF


class Framebuffer:
    def __init__(self, ctx: moderngl.Context, size: tuple[int, int], driver) -> None:
        self.ctx = ctx
        self.driver = driver
        self.fbo: moderngl.Framebuffer | None = None
        self._depth_stencil = None
        self.stencil_value: int | None = 0  # every stencil value where they are all one, else None
        self.resize(size)

    def resize(self, size: tuple[int, int]) -> None:
        """A new, cleared framebuffer of `size`."""
        self.release()
        self.size = size
        self.color_texture = self.ctx.texture(size, 4)
        self.depth_buffer = self.ctx.depth_renderbuffer(size)
        self.fbo = self.ctx.framebuffer([self.color_texture], self.depth_buffer)
        self.fbo.use()
        self._attach_depth_stencil(size)
        self.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        self.clear_stencil(0, 0xFF, None)

    def _attach_depth_stencil(self, size: tuple[int, int]) -> None:
        d = self.driver
        name = ctypes.c_uint(0)
        d.glGenRenderbuffers(1, ctypes.byref(name))
        d.glBindRenderbuffer(GL_RENDERBUFFER, name.value)
        d.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, *size)
        d.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, name.value)
        self._depth_stencil = name

    def clear_stencil(self, value: int, write_mask: int, scissor) -> None:
        """glClear of the stencil buffer to `value` through `write_mask`, inside `scissor` if given."""
        d = self.driver
        self.fbo.scissor = scissor  # applied at once: the framebuffer is bound
        d.glStencilMask(write_mask)
        d.glClearStencil(value)
        d.glClear(GL_STENCIL_BUFFER_BIT)
        self.fbo.scissor = None
        if write_mask & STENCIL_BITS == STENCIL_BITS and scissor is None:
            self.stencil_value = value & STENCIL_BITS
        elif write_mask & STENCIL_BITS:
            self.stencil_value = None

    def clear(self, color_mask: tuple[bool, ...], depth: bool, state, scissor=None) -> None:
        """glClear of the colour channels `color_mask` lets through and the depth buffer (`depth`),
        to the state's clear values, inside the `scissor` box (x, y, w, h) if one is given."""
        if depth and self.stencil_value is not None:
            return self._clear_with_stencil(color_mask, state, scissor)
        fbo = self.fbo
        fbo.color_mask = color_mask
        fbo.depth_mask = depth
        fbo.scissor = None
        fbo.clear(*state.clear_color, depth=state.clear_depth, viewport=scissor)
        fbo.color_mask = (True,) * 4
        fbo.depth_mask = True
        # moderngl's clear leaves the driver's glColorMask/glDepthMask at the masks used for the
        # clear; binding again applies the restored ones (a depth-only clear otherwise masks every
        # later colour write).
        fbo.use()

    def _clear_with_stencil(self, color_mask: tuple[bool, ...], state, scissor) -> None:
        """`clear` with the depth, and the stencil to the one value it already holds (see above)."""
        d, fbo = self.driver, self.fbo
        fbo.scissor = scissor  # applied at once: the framebuffer is bound
        d.glColorMask(*color_mask)
        d.glDepthMask(1)
        d.glStencilMask(STENCIL_BITS)
        d.glClearColor(*state.clear_color)
        d.glClearDepth(state.clear_depth)
        d.glClearStencil(self.stencil_value)
        color = GL_COLOR_BUFFER_BIT if any(color_mask) else 0
        d.glClear(color | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
        fbo.scissor = None
        d.glStencilMask(state.fragment.stencil_write_mask)  # what a stencil-tested draw expects
        fbo.use()  # the colour and depth masks moderngl keeps, as `clear` restores them

    def read(self) -> np.ndarray:
        """The colour buffer as an (h, w, 4) uint8 array, row 0 at the top."""
        width, height = self.size
        data = self.fbo.read(components=4, alignment=1)
        return np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1].copy()

    def release(self) -> None:
        if self.fbo is None:
            return
        self.fbo.release()
        self.color_texture.release()
        self.depth_buffer.release()
        if self._depth_stencil is not None:
            self.driver.glDeleteRenderbuffers(1, ctypes.byref(self._depth_stencil))
            self._depth_stencil = None
        self.fbo = None
