"""The emulated context's framebuffer: a colour texture and a depth buffer, which headless runs read
back and the window blits to its screen (app/scene/window.py)."""

from __future__ import annotations

import moderngl
import numpy as np


class Framebuffer:
    def __init__(self, ctx: moderngl.Context, size: tuple[int, int]) -> None:
        self.ctx = ctx
        self.fbo: moderngl.Framebuffer | None = None
        self.resize(size)

    def resize(self, size: tuple[int, int]) -> None:
        """A new, cleared framebuffer of `size`."""
        self.release()
        self.size = size
        self.color_texture = self.ctx.texture(size, 4)
        self.depth_buffer = self.ctx.depth_renderbuffer(size)
        self.fbo = self.ctx.framebuffer([self.color_texture], self.depth_buffer)
        self.fbo.use()
        self.fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)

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
        self.fbo = None
