"""Putting pictures on the window: the scene's frame at a whole-pixel zoom, and the window's own
text (help, panel, status line, errors) over it.

The window's overlays are drawn here, on the target framebuffer after the scene's frame is copied
in, never through the scene's `gl`: the scene's GL state, its framebuffer's size and its pixels stay
exactly what a headless render of it has. The same code composes into an offscreen framebuffer,
so a headless picture of the window (the README's) is made by the code the window runs.
"""

from __future__ import annotations

import moderngl
import numpy as np

from app.gl.programs import Variant, stage_source

BACKGROUND = (0.12, 0.12, 0.14)  # around a zoomed picture: dark, so the picture's edge shows


class Compositor:
    def __init__(self, ctx: moderngl.Context) -> None:
        self.ctx = ctx
        variant = Variant("window_layer.glsl")
        self.program = ctx.program(
            vertex_shader=stage_source(variant, "VERTEX_SHADER"),
            fragment_shader=stage_source(variant, "FRAGMENT_SHADER"),
        )
        self.vao = ctx.vertex_array(self.program, [])
        self.textures: dict[str, tuple[int, moderngl.Texture]] = {}  # layer name -> (id of image, texture)
        self.pictures: dict[str, np.ndarray] = {}
        self.size = (1, 1)

    def frame(self, target, source, texture, zoom: int, size=None) -> tuple:
        """The scene's frame on `target` (`size` pixels: a window's default framebuffer does not
        know it was resized): copied as is when it fills the target at zoom 1, else centred at
        `zoom` on a dark background. Returns where it went: (x, y, width, height)."""
        self.size = tw, th = tuple(size or target.size)
        sw, sh = source.size
        if zoom == 1 and (sw, sh) == (tw, th):
            self.ctx.scissor = None  # a blit is scissored too: the scene's glScissor must not crop it
            self.ctx.copy_framebuffer(target, source)
            return 0, 0, tw, th
        target.use()
        self.ctx.viewport = (0, 0, tw, th)
        self.ctx.scissor = None
        target.clear(*BACKGROUND, 1.0)
        x, y = (tw - sw * zoom) // 2, (th - sh * zoom) // 2
        self._draw(texture, x, y, sw * zoom, sh * zoom, zoom, blend=False)
        return x, y, sw * zoom, sh * zoom

    def image(self, target: moderngl.Framebuffer, name: str, rgba: np.ndarray, x: int, top: int) -> None:
        """An RGBA picture (row 0 at the top, alpha blended) with its top-left corner at window pixel
        (x, top) counted from the top-left, as the mouse counts, on the target of the last `frame`.
        The texture is remade only when `rgba` is a different array from the last one drawn under
        `name`."""
        height, width = rgba.shape[:2]
        if width == 0 or height == 0:
            return
        known = self.textures.get(name)
        if known is None or known[0] != id(rgba) or known[1].size != (width, height):
            if known is not None:
                known[1].release()
            texture = self.ctx.texture((width, height), 4, np.ascontiguousarray(rgba[::-1]).tobytes())
            self.textures[name] = (id(rgba), texture)
            self.pictures[name] = rgba  # held, so no other array can take its id while it is shown
        texture = self.textures[name][1]
        target.use()
        tw, th = self.size
        self.ctx.viewport = (0, 0, tw, th)
        self._draw(texture, x, th - top - height, width, height, 1, blend=True)

    def _draw(self, texture, x: int, y: int, width: int, height: int, zoom: int, blend: bool) -> None:
        tw, th = self.size
        self.program["u_rect"].value = (
            2.0 * x / tw - 1.0,
            2.0 * y / th - 1.0,
            2.0 * (x + width) / tw - 1.0,
            2.0 * (y + height) / th - 1.0,
        )
        self.program["u_origin"].value = (float(x), float(y))
        self.program["u_zoom"].value = int(zoom)
        texture.use(0)
        self.program["u_picture"].value = 0
        # The scene's glPolygonMode(GL_LINE) is the driver's state still: the layers are filled.
        self.ctx.wireframe = False
        if blend:
            self.ctx.enable_only(moderngl.BLEND)
            # Colour blended, alpha kept: a screenshot of the window stays opaque.
            self.ctx.blend_func = (
                moderngl.SRC_ALPHA,
                moderngl.ONE_MINUS_SRC_ALPHA,
                moderngl.ZERO,
                moderngl.ONE,
            )
        else:
            self.ctx.enable_only(moderngl.NOTHING)
        self.vao.render(moderngl.TRIANGLE_STRIP, vertices=4)
        self.ctx.enable_only(moderngl.NOTHING)

    def release(self) -> None:
        for _id, texture in self.textures.values():
            texture.release()
        self.textures.clear()
        self.pictures.clear()
        self.vao.release()
        self.program.release()


def integer_zoom(picture: tuple[int, int], window: tuple[int, int]) -> int:
    """The largest whole zoom at which `picture` fits in `window` (at least 1)."""
    return max(1, min(window[0] // max(picture[0], 1), window[1] // max(picture[1], 1)))
