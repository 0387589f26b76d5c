"""The emulated context's framebuffer: a colour texture and a depth buffer with 8 stencil bits, which
headless runs read back and the window blits to its screen (app/scene/window.py).

moderngl has no depth-stencil buffer: the framebuffer is made with moderngl's depth renderbuffer
(so that moderngl's depth mask and clears keep working), and a packed GL_DEPTH24_STENCIL8
renderbuffer made through the driver is then attached in its place, for depth and stencil both."""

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


class Framebuffer:
    def __init__(self, ctx: moderngl.Context, size: tuple[int, int], driver) -> None:
        self.ctx = ctx
        self.driver = driver
        self.fbo: moderngl.Framebuffer | None = None
        self._depth_stencil = None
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

    def clear(self, color_mask: tuple[bool, ...], depth: bool, state, scissor=None) -> None:
        """glClear of the colour channels `color_mask` lets through and the depth buffer (`depth`),
        to the state's clear values, inside the `scissor` box (x, y, w, h) if one is given."""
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
