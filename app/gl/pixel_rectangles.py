"""The pixel-rectangle stage behind glDrawPixels, glCopyPixels and glReadPixels (app/gl/raster.py):
the upload textures it keeps between calls, the window-space quad that draws a zoomed rectangle as
Mesa draws it, the luminance target for GL_LUMINANCE reads and the scratch targets of copies."""

from __future__ import annotations

import math

import moderngl
import numpy as np

from app.enums import GL
from app.gl.programs import Variant

TEXTURE_KINDS = {  # kind -> (components, moderngl dtype, internal format)
    "unorm8": (4, "f1", None),
    "snorm8": (4, "f1", GL["GL_RGBA8_SNORM"]),
    "float": (4, "f4", None),
    # RGB bytes keep three components: the driver stores them as given (no expansion to RGBA).
    "rgb_unorm8": (3, "f1", None),
    "rgb_snorm8": (3, "f1", GL["GL_RGB8_SNORM"]),
}
# Upload textures kept between glDrawPixels calls, least recently used released first: 32 MiB holds
# a scene's labels many times over, or a few full-window float images.
PIXEL_TEXTURE_BYTES = 32 * 2**20
GL_TEXTURE_2D = GL["GL_TEXTURE_2D"]


class PixelRectangles:
    def __init__(self, ctx: moderngl.Context, driver, state, programs, draw, framebuffer) -> None:
        self.ctx = ctx
        self.driver = driver
        self.state = state
        self.programs = programs
        self.draw = draw
        self.framebuffer = framebuffer
        # Upload textures by (kind, width, height), least recently used first, and glCopyPixels'
        # scratch targets by ("copy", width, height).
        self.textures: dict = {}
        self._empty_arrays: dict[int, moderngl.VertexArray] = {}
        self._luminance: tuple[moderngl.Texture, moderngl.Framebuffer] | None = None

    def texture(self, kind: str, width: int, height: int) -> moderngl.Texture:
        """A persistent upload texture of exactly width x height: Mesa samples a texture of the
        image's own size, and the same size gives the same texel at every interpolated
        coordinate. `kind` picks the storage the driver converts into cheaply: "unorm8" for
        GL_UNSIGNED_BYTE, "snorm8" for GL_BYTE (a plain byte copy; the sampler maps c to c/127
        as Mesa's own texture for it does), "float" for the rest."""
        key = (kind, width, height)
        texture = self.textures.pop(key, None)  # put back last: the most recently used
        if texture is None:
            components, dtype, internal = TEXTURE_KINDS[kind]
            texture = self.ctx.texture((width, height), components, dtype=dtype, internal_format=internal)
            texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
            self._make_room(_texture_bytes(texture))
        self.textures[key] = texture
        return texture

    def _make_room(self, incoming: int) -> None:
        """Release the least recently used upload textures until `incoming` more bytes fit the budget:
        a scene's labels are a few dozen sizes drawn every frame, and making a texture per label per
        frame cost more than the label's upload."""
        textures = [(key, t) for key, t in self.textures.items() if key[0] in TEXTURE_KINDS]
        total = incoming + sum(_texture_bytes(t) for _, t in textures)
        for key, texture in textures:
            if total <= PIXEL_TEXTURE_BYTES:
                break
            total -= _texture_bytes(texture)
            self.textures.pop(key).release()

    def copy_target(self, width: int, height: int) -> CopyTarget:
        key = ("copy", width, height)
        scratch = self.textures.get(key)
        if scratch is None:
            scratch = self.textures[key] = CopyTarget(self.ctx, width, height)
        return scratch

    def write_into_framebuffer(self, width: int, height: int, fmt, gl_type, pointer) -> None:
        """The image written into the colour buffer's texture at the rounded raster position, clipped
        to the window: the clipped-off rows and columns are skipped with the unpack parameters."""
        s = self.state
        x, y, _ = s.raster.window
        x0, y0 = math.floor(x + 0.5), math.floor(y + 0.5)  # as `draw_rectangle` rounds it
        left, bottom = max(x0, 0), max(y0, 0)
        right, top = min(x0 + width, s.width), min(y0 + height, s.height)
        if right <= left or top <= bottom:
            return
        unpack = s.unpack
        store = dict(unpack.items())
        store[GL["GL_UNPACK_ROW_LENGTH"]] = unpack.row_length or width
        store[GL["GL_UNPACK_SKIP_PIXELS"]] = unpack.skip_pixels + (left - x0)
        store[GL["GL_UNPACK_SKIP_ROWS"]] = unpack.skip_rows + (bottom - y0)
        self.bind_for_upload(self.framebuffer.color_texture)
        for pname, value in store.items():
            self.driver.glPixelStorei(pname, value)
        self.driver.glTexSubImage2D(
            GL_TEXTURE_2D, 0, left, bottom, right - left, top - bottom, fmt, gl_type, pointer
        )
        self.reset_client_store("UNPACK")

    def copy_by_blits(self, x: int, y: int, width: int, height: int) -> None:
        """An unzoomed copy with no fragment operations is two framebuffer blits (plain memory
        copies in the driver): the source into a scratch target first, so overlaps behave, then
        to the rounded raster position. GL clips both rectangles to the framebuffers."""
        s = self.state
        scratch = self.copy_target(width, height)
        rx, ry, _ = s.raster.window
        x0, y0 = math.floor(rx + 0.5), math.floor(ry + 0.5)
        blit = self.driver.glBlitFramebuffer
        bind = self.driver.glBindFramebuffer
        self.framebuffer.fbo.scissor = None  # blits are scissored; this path runs with the test off
        self.driver.glDisable(GL["GL_SCISSOR_TEST"])
        bind(GL["GL_READ_FRAMEBUFFER"], self.framebuffer.fbo.glo)
        bind(GL["GL_DRAW_FRAMEBUFFER"], scratch.fbo.glo)
        blit(x, y, x + width, y + height, 0, 0, width, height, GL["GL_COLOR_BUFFER_BIT"], GL["GL_NEAREST"])
        bind(GL["GL_READ_FRAMEBUFFER"], scratch.fbo.glo)
        bind(GL["GL_DRAW_FRAMEBUFFER"], self.framebuffer.fbo.glo)
        blit(
            0, 0, width, height, x0, y0, x0 + width, y0 + height, GL["GL_COLOR_BUFFER_BIT"], GL["GL_NEAREST"]
        )
        self.framebuffer.fbo.use()

    def upload(self, texture: moderngl.Texture, width: int, height: int, fmt, gl_type, pointer) -> None:
        """The caller's pixels into `texture`, unpacked by the driver with the GL_UNPACK_* state."""
        self.bind_for_upload(texture)
        for pname, value in self.state.unpack.items():
            self.driver.glPixelStorei(pname, value)
        self.driver.glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, fmt, gl_type, pointer)
        self.reset_client_store("UNPACK")

    def copy_into(self, texture: moderngl.Texture, x: int, y: int, width: int, height: int) -> None:
        """The colour buffer's rectangle into `texture` (glCopyPixels' source, read whole first)."""
        self.framebuffer.fbo.use()
        self.bind_for_upload(texture)
        self.driver.glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, x, y, width, height)

    def read(self, x, y, width, height, fmt, gl_type, pointer, store, luminance: bool = False) -> None:
        """glReadPixels into `pointer`, packed by the driver with `store`; `luminance` reads the
        (R + G + B, A) target instead of the colour buffer."""
        source = self.luminance_framebuffer() if luminance else self.framebuffer.fbo
        source.use()
        for pname, value in store.items():
            self.driver.glPixelStorei(pname, value)
        self.driver.glReadPixels(int(x), int(y), width, height, fmt, gl_type, pointer)
        self.reset_client_store("PACK")
        self.framebuffer.fbo.use()

    def pack_texels(self, texels: np.ndarray, internal: int, fmt, gl_type, pointer, store) -> None:
        """(height, width, 4) float32 `texels` packed into `pointer` as `fmt` and `gl_type` with the
        GL_PACK_* items of `store`, by the driver's own glGetTexImage from a scratch texture of
        `internal` format: one with the bits the texels were stored in, so that the driver converts
        them as it converts the stored ones (an 8-bit value to GL_INT replicates its bits)."""
        height, width = texels.shape[:2]
        scratch = self.ctx.texture((width, height), 4, dtype="f1")
        try:
            self.bind_for_upload(scratch)
            self.driver.glPixelStorei(GL["GL_UNPACK_ALIGNMENT"], 4)
            data = np.ascontiguousarray(texels, np.float32)
            rgba, float_type = GL["GL_RGBA"], GL["GL_FLOAT"]
            self.driver.glTexImage2D(
                GL_TEXTURE_2D, 0, internal, width, height, 0, rgba, float_type, data.ctypes.data
            )
            for pname, value in store.items():
                self.driver.glPixelStorei(pname, value)
            self.driver.glGetTexImage(GL_TEXTURE_2D, 0, fmt, gl_type, pointer)
            self.reset_client_store("PACK")
        finally:
            scratch.release()

    def bind_for_upload(self, texture: moderngl.Texture) -> None:
        self.driver.glActiveTexture(GL["GL_TEXTURE0"])
        self.driver.glBindTexture(GL["GL_TEXTURE_2D"], texture.glo)

    def draw_rectangle(self, texture: moderngl.Texture, width: int, height: int) -> None:
        """`texture`'s first width x height texels at the raster position, zoomed."""
        s = self.state
        zx, zy = s.zoom
        if zx == 0 or zy == 0:
            return
        program = self.programs.get(Variant("pixel_rectangle.glsl"))
        x, y, z = s.raster.window
        # Mesa rounds the raster position to a pixel first ("to satisfy conformance tests"), then
        # spans the zoomed rectangle and converts it to clip space in single precision.
        x0, y0 = np.float32(math.floor(x + 0.5)), np.float32(math.floor(y + 0.5))
        x1, y1 = x0 + np.float32(width * zx), y0 + np.float32(height * zy)
        fw, fh = np.float32(s.width), np.float32(s.height)
        one, two = np.float32(1.0), np.float32(2.0)
        rect = (x0 / fw * two - one, y0 / fh * two - one, x1 / fw * two - one, y1 / fh * two - one)
        program["u_rect"].value = tuple(float(v) for v in rect)
        program["u_depth"].value = float(np.float32(z) * two - one)
        program["u_max_coord"].value = (width / texture.width, height / texture.height)
        texture.use(0)
        self.draw.fragment_state(polygons=False)
        self._attribute_free_array(program).render(moderngl.TRIANGLE_STRIP, vertices=4)

    def draw_bitmap(self, mask: np.ndarray, x0: int, y0: int) -> None:
        """glBitmap's fragments: `mask` ((height, width) booleans, row 0 at the bottom) with its
        lower left corner on window pixel (x0, y0), in the raster colour at the raster depth;
        unzoomed, as GL never zooms a bitmap."""
        s = self.state
        height, width = mask.shape
        texture = self.texture("unorm8", width, height)
        rgba = np.repeat(mask.astype(np.uint8)[:, :, None] * np.uint8(255), 4, axis=2)
        texture.write(rgba.tobytes(), alignment=1)
        program = self.programs.get(Variant("pixel_rectangle.glsl", (("BITMAP", "1"),)))
        fw, fh = np.float32(s.width), np.float32(s.height)
        one, two = np.float32(1.0), np.float32(2.0)
        x1, y1 = np.float32(x0 + width), np.float32(y0 + height)
        rect = (
            np.float32(x0) / fw * two - one,
            np.float32(y0) / fh * two - one,
            x1 / fw * two - one,
            y1 / fh * two - one,
        )
        program["u_rect"].value = tuple(float(v) for v in rect)
        program["u_depth"].value = float(np.float32(s.raster.window[2]) * two - one)
        program["u_max_coord"].value = (width / texture.width, height / texture.height)
        program["u_color"].value = tuple(float(v) for v in s.raster.color)
        texture.use(0)
        self.draw.fragment_state(polygons=False)
        self._attribute_free_array(program).render(moderngl.TRIANGLE_STRIP, vertices=4)

    def luminance_framebuffer(self) -> moderngl.Framebuffer:
        """The colour buffer as (L = R + G + B, A) in a float target, for GL_LUMINANCE reads."""
        size = self.framebuffer.size
        if self._luminance is None:
            texture = self.ctx.texture(size, 4, dtype="f4")
            self._luminance = (texture, self.ctx.framebuffer([texture]))
        program = self.programs.get(Variant("luminance.glsl"))
        program["u_color"].value = 0
        self._luminance[1].use()
        self.ctx.viewport = (0, 0, *size)
        self.ctx.enable_only(moderngl.NOTHING)
        self.framebuffer.color_texture.use(0)
        self._attribute_free_array(program).render(moderngl.TRIANGLE_STRIP, vertices=4)
        return self._luminance[1]

    def reset_client_store(self, prefix: str) -> None:
        """moderngl sets the alignments itself but assumes the other parameters are zero."""
        for name in ("ROW_LENGTH", "SKIP_PIXELS", "SKIP_ROWS"):
            self.driver.glPixelStorei(GL[f"GL_{prefix}_{name}"], 0)
        self.driver.glPixelStorei(GL[f"GL_{prefix}_ALIGNMENT"], 4)

    def _attribute_free_array(self, program: moderngl.Program) -> moderngl.VertexArray:
        vao = self._empty_arrays.get(program.glo)
        if vao is None:
            vao = self._empty_arrays[program.glo] = self.ctx.vertex_array(program, [])
        return vao

    def forget_luminance(self) -> None:
        """The framebuffer changed size: the luminance target is made again when needed."""
        if self._luminance is not None:
            for item in self._luminance:
                item.release()
            self._luminance = None

    def release(self) -> None:
        """Vertex arrays go before the programs they name (the program cache is released after)."""
        for vao in self._empty_arrays.values():
            vao.release()
        self._empty_arrays.clear()
        if self._luminance is not None:
            self._luminance[1].release()
            self._luminance[0].release()
            self._luminance = None
        for texture in self.textures.values():
            texture.release()
        self.textures.clear()


def _texture_bytes(texture: moderngl.Texture) -> int:
    return texture.width * texture.height * texture.components * int(texture.dtype[1])


class CopyTarget:
    """A scratch colour target for glCopyPixels' source rectangle."""

    def __init__(self, ctx: moderngl.Context, width: int, height: int):
        self.texture = ctx.texture((width, height), 4)
        self.fbo = ctx.framebuffer([self.texture])

    def release(self) -> None:
        self.fbo.release()
        self.texture.release()
