"""Raster operations as GL 1.x specifies them (sections 2.13 and 3.6, 4.3): the raster
position, glDrawPixels, glCopyPixels and glReadPixels.

Pixel data goes to and from the driver untouched, with the caller's pixel-store state, so the
unpacking, packing and type conversions are Mesa's own. What core profiles lack (luminance and
single-channel formats on upload) is mapped with texture swizzles; the rectangle itself is a
window-space quad sampled with the spec's zoom rule, as Mesa's own glDrawPixels draws it."""

from __future__ import annotations

import ctypes
from dataclasses import replace

import numpy as np

from app.enums import GL
from app.gl import clip_planes
from app.gl.commands import IMMEDIATE, command, unsupported
from app.gl.fragment_ops import changes_fragments
from app.gl.pixel_store import COMPONENTS, TYPES, readable_pointer, set_store, writable_pointer
from app.gl.state import RasterPosition
from app.gl.texturing import texture_inputs

TEXTURE_KIND_BY_TYPE = {GL["GL_UNSIGNED_BYTE"]: "unorm8", GL["GL_BYTE"]: "snorm8"}
# A signed byte (indexed by its bits) as the 8-bit colour buffer stores it: c/127, −128 as −1,
# clamped to [0, 1], times 255 rounded. No value falls near a rounding tie (k·255/127 is never
# within 0.003 of a half), so float precision cannot move one.
_SIGNED = np.arange(256) - 256 * (np.arange(256) >= 128)
SIGNED_TO_BUFFER = np.rint(np.clip(np.maximum(_SIGNED / 127.0, -1.0), 0.0, 1.0) * 255.0).astype(np.uint8)
SIGNED_TO_BUFFER.setflags(write=False)
# Upload format and swizzle for each glDrawPixels format, on a core profile.
UPLOAD = {
    GL["GL_RGBA"]: (GL["GL_RGBA"], "RGBA"),
    GL["GL_RGB"]: (GL["GL_RGB"], "RGB1"),
    GL["GL_RED"]: (GL["GL_RED"], "R001"),
    GL["GL_GREEN"]: (GL["GL_RED"], "0R01"),
    GL["GL_BLUE"]: (GL["GL_RED"], "00R1"),
    GL["GL_ALPHA"]: (GL["GL_RED"], "000R"),
    GL["GL_LUMINANCE"]: (GL["GL_RED"], "RRR1"),
    GL["GL_LUMINANCE_ALPHA"]: (GL["GL_RG"], "RRRG"),
}
STORE_NAMES = {
    GL[f"GL_{d}_{n}"]
    for d in ("PACK", "UNPACK")
    for n in ("ALIGNMENT", "ROW_LENGTH", "SKIP_PIXELS", "SKIP_ROWS")
}
NO_EFFECT_ON_2D = {GL[f"GL_{d}_{n}"] for d in ("PACK", "UNPACK") for n in ("SKIP_IMAGES", "IMAGE_HEIGHT")}
UNSUPPORTED_STORE = {GL[f"GL_{d}_{n}"] for d in ("PACK", "UNPACK") for n in ("SWAP_BYTES", "LSB_FIRST")}
READ_DIRECT = (GL["GL_RGB"], GL["GL_RGBA"], GL["GL_RED"], GL["GL_GREEN"], GL["GL_BLUE"], GL["GL_ALPHA"])
LUMINANCE_READ = {GL["GL_LUMINANCE"]: GL["GL_RED"], GL["GL_LUMINANCE_ALPHA"]: GL["GL_RG"]}


class RasterCalls:
    # --- the raster position ---------------------------------------------------------
    @command()
    def glRasterPos4d(self, x, y, z, w) -> None:
        """Every spelling of glRasterPos comes here (app/gl/entry_points.py). GL 2.13 in single precision, step by step as Mesa does it (object -> eye -> clip ->
        window), so that a position on a pixel boundary rounds the same way."""
        s = self.state
        if s.glsl_program is not None:  # GL runs the position through the program's vertex shader
            raise unsupported("glRasterPos", "a GLSL program in use")
        f4 = np.float32
        eye = s.modelview.top.astype(f4) @ np.array([x, y, z, w], dtype=f4)
        clip = s.projection.top.astype(f4) @ eye
        cw = clip[3]
        old = s.raster
        if not clip_planes.inside(s, eye):  # the user's planes clip the raster position too
            s.raster = replace(old, valid=False)
            return
        # Mesa's clip test: -w <= x, y, z <= w (so w = 0 with x = y = z = 0 is inside).
        if not bool(np.all(np.abs(clip[:3]) <= cw)):
            s.raster = replace(old, valid=False)
            return
        ndc = clip[:3] * (f4(1.0) / cw if cw != 0 else f4(1.0))
        vx, vy, vw, vh = s.viewport
        near, far = s.depth_range
        half_w, half_h = f4(vw) / f4(2), f4(vh) / f4(2)
        half_d = (f4(far) - f4(near)) / f4(2)
        window = (
            float(ndc[0] * half_w + (half_w + f4(vx))),
            float(ndc[1] * half_h + (half_h + f4(vy))),
            float(ndc[2] * half_d + (f4(far) + f4(near)) / f4(2)),
        )
        lit = GL["GL_LIGHTING"] in s.enabled
        distance = float(np.sqrt(eye[:3] @ eye[:3]))  # in float32, as Mesa's
        texcoord = None
        if GL["GL_TEXTURE_GEN_S"] not in s.enabled and GL["GL_TEXTURE_GEN_T"] not in s.enabled:
            transformed = s.texture.top.astype(f4) @ np.array(s.current.texcoord, dtype=f4)
            texcoord = tuple(float(v) for v in transformed)
        s.raster = RasterPosition(
            window=window,
            clip_w=float(cw),
            valid=True,
            color=s.current.color,
            lit=lit,
            distance=distance,
            texcoord=texcoord,
        )
        if self.render_mode.mode == GL["GL_SELECT"]:  # a valid raster position is a hit (main/rastpos.c)
            self.render_mode.hit(window[2], window[2])

    @command()
    def glWindowPos3d(self, x, y, z) -> None:
        near, far = self.state.depth_range
        depth = near + min(max(float(z), 0.0), 1.0) * (far - near)
        self.state.raster = RasterPosition(
            window=(float(x), float(y), depth),
            valid=True,
            color=self.state.current.color,
            texcoord=tuple(float(v) for v in self.state.current.texcoord),  # untransformed (GL 1.4)
        )
        if self.render_mode.mode == GL["GL_SELECT"]:
            self.render_mode.hit(depth, depth)

    # --- glPixelStore, glPixelZoom -----------------------------------------------------
    @command(flush=False, compiled=IMMEDIATE)
    def glPixelStorei(self, pname, value) -> None:
        for store in (self.state.pack, self.state.unpack):
            if set_store(store, pname, value):
                return
        if pname in STORE_NAMES:
            return self.errors.record("GL_INVALID_VALUE", f"glPixelStorei({pname}, {value})")
        if pname in NO_EFFECT_ON_2D:
            # Only 3D images use these; glDrawPixels / glReadPixels never do (PyOpenGL sets them).
            if value < 0:
                return self.errors.record("GL_INVALID_VALUE", f"glPixelStorei({pname}, {value})")
            return
        if pname in UNSUPPORTED_STORE:
            if not value:
                return
            raise unsupported("glPixelStorei", f"pname {pname} = {value}")
        return self.errors.record("GL_INVALID_ENUM", f"glPixelStorei pname {pname}")

    glPixelStoref = glPixelStorei

    @command(flush=False)
    def glPixelZoom(self, x, y) -> None:
        self.state.zoom = (float(x), float(y))

    @command(flush=False)
    def glPixelTransferf(self, pname, value) -> None:
        raise unsupported("glPixelTransfer", f"pname {pname} = {value}")

    glPixelTransferi = glPixelTransferf

    # --- glDrawPixels -------------------------------------------------------------------
    def _check_pixel_args(self, function: str, width, height, fmt, gl_type, formats) -> bool:
        if fmt not in formats or gl_type not in TYPES:
            if fmt in COMPONENTS or gl_type in TYPES:
                self.errors.record("GL_INVALID_ENUM", f"{function} format {fmt} / type {gl_type}")
                return False
            raise unsupported(function, f"format {fmt} / type {gl_type}")
        if width < 0 or height < 0:
            self.errors.record("GL_INVALID_VALUE", f"{function} with a negative size")
            return False
        return True

    @command()
    def glDrawPixels(self, width, height, fmt, gl_type, data) -> None:
        if not self._check_pixel_args("glDrawPixels", width, height, fmt, gl_type, UPLOAD):
            return
        self._refuse_shaded_rectangles("glDrawPixels")
        needed = self.state.unpack.bytes_needed(width, height, fmt, gl_type)
        pointer, keep_alive = readable_pointer(data, gl_type, needed, "glDrawPixels")
        if self.render_mode.mode != GL["GL_RENDER"]:  # a token in feedback, nothing in selection
            return self.render_mode_pipeline.raster_token(GL["GL_DRAW_PIXEL_TOKEN"])
        if not self.state.raster.valid or width == 0 or height == 0:
            return
        if self._draws_pixels_directly(fmt, gl_type):
            if gl_type == GL["GL_BYTE"]:
                # Each byte converts on its own, wherever it sits: so the whole span at once.
                keep_alive = np.take(SIGNED_TO_BUFFER, keep_alive.view(np.uint8).reshape(-1)[:needed])
                pointer, gl_type = keep_alive.ctypes.data_as(ctypes.c_void_p), GL["GL_UNSIGNED_BYTE"]
            return self.pixels.write_into_framebuffer(width, height, fmt, gl_type, pointer)
        upload_format, swizzle = UPLOAD[fmt]
        kind = TEXTURE_KIND_BY_TYPE.get(gl_type, "float")
        if fmt == GL["GL_RGB"] and kind != "float":
            kind = "rgb_" + kind
        texture = self.pixels.texture(kind, width, height)
        self.pixels.upload(texture, width, height, upload_format, gl_type, pointer)
        del keep_alive
        texture.swizzle = swizzle
        self.pixels.draw_rectangle(texture, width, height)

    def _refuse_shaded_rectangles(self, function: str) -> None:
        """GL fogs a pixel rectangle by the raster position's distance, alpha-tests it and
        textures it with the raster position's texture coordinate; the pixel-rectangle program
        does none of it, so those states are refused rather than ignored; so is a GLSL program in
        use, whose fragment shader GL runs on the rectangle's fragments."""
        if self.state.glsl_program is not None:
            raise unsupported(function, "a GLSL program in use")
        for cap in ("GL_FOG", "GL_ALPHA_TEST"):
            if GL[cap] in self.state.enabled:
                raise unsupported(function, f"{cap} enabled")
        if texture_inputs(self.state) is not None:
            raise unsupported(function, "GL_TEXTURE_2D enabled with a complete texture bound")

    def _draws_pixels_directly(self, fmt, gl_type) -> bool:
        """Whether the image can go straight into the colour buffer: unzoomed, each pixel lands on
        one window pixel; without the depth test no fragment operation applies; and RGB or RGBA
        bytes convert to the 8-bit buffer as the fragments would (c/255 stored back as c, a
        missing alpha as 1). An upload then replaces a texture and a drawn quad: 0.16 against
        0.85 ms for 400×300 RGB. Signed bytes go through `SIGNED_TO_BUFFER` first (Mesa's own
        conversion of them into an 8-bit texture is slower than the quad: 1.66 against 0.92 ms)."""
        return (
            self.state.zoom == (1.0, 1.0)
            and GL["GL_DEPTH_TEST"] not in self.state.enabled
            and not changes_fragments(self.state)
            and gl_type in (GL["GL_UNSIGNED_BYTE"], GL["GL_BYTE"])
            and fmt in (GL["GL_RGBA"], GL["GL_RGB"])
        )

    # --- glCopyPixels -------------------------------------------------------------------
    @command()
    def glCopyPixels(self, x, y, width, height, kind) -> None:
        if kind != GL["GL_COLOR"]:
            if kind in (GL["GL_DEPTH"], GL["GL_STENCIL"]):
                raise unsupported("glCopyPixels", "GL_DEPTH / GL_STENCIL")
            return self.errors.record("GL_INVALID_ENUM", f"glCopyPixels type {kind}")
        if width < 0 or height < 0:
            return self.errors.record("GL_INVALID_VALUE", "glCopyPixels with a negative size")
        s = self.state
        if self.render_mode.mode != GL["GL_RENDER"]:  # a token in feedback, nothing in selection
            return self.render_mode_pipeline.raster_token(GL["GL_COPY_PIXEL_TOKEN"])
        self._refuse_shaded_rectangles("glCopyPixels")
        if not s.raster.valid or width == 0 or height == 0:
            return
        if s.zoom == (1.0, 1.0) and GL["GL_DEPTH_TEST"] not in s.enabled and not changes_fragments(s):
            return self.pixels.copy_by_blits(int(x), int(y), width, height)
        # Reading the whole source first is what makes overlapping copies behave.
        texture = self.pixels.texture("unorm8", width, height)
        self.pixels.copy_into(texture, int(x), int(y), width, height)
        texture.swizzle = "RGBA"
        self.pixels.draw_rectangle(texture, width, height)

    # --- glReadPixels -------------------------------------------------------------------
    @command(compiled=IMMEDIATE)
    def glReadPixels(self, x, y, width, height, fmt, gl_type, array=None, outputType=None):  # noqa: N803
        read_formats = READ_DIRECT + tuple(LUMINANCE_READ) + (GL["GL_DEPTH_COMPONENT"],)
        if not self._check_pixel_args("glReadPixels", width, height, fmt, gl_type, read_formats):
            return None
        store = self.state.pack
        if array is None:
            # PyOpenGL's own array: tightly packed rows (it reads at GL_PACK_ALIGNMENT 1).
            store = replace(store, alignment=1)
        needed = store.bytes_needed(width, height, fmt, gl_type)
        result = array
        if array is None:
            result = np.empty(max(needed, 1), dtype=np.uint8)
        pointer = writable_pointer(result, needed, "glReadPixels")
        if fmt in LUMINANCE_READ:
            self.pixels.read(
                x, y, width, height, LUMINANCE_READ[fmt], gl_type, pointer, store, luminance=True
            )
        else:
            self.pixels.read(x, y, width, height, fmt, gl_type, pointer, store)
        if array is not None:
            return array  # PyOpenGL hands back the array it wrote into
        return like_pyopengl(result, width, height, fmt, gl_type, store)


def like_pyopengl(raw: np.ndarray, width, height, fmt, gl_type, pack):
    """PyOpenGL returns bytes for GL_UNSIGNED_BYTE and a (width, height, components) array otherwise."""
    tight = pack.row_length == 0 and pack.skip_pixels == 0 and pack.skip_rows == 0
    size = np.dtype(TYPES[gl_type]).itemsize
    row = width * COMPONENTS[fmt] * size
    if not tight or (row % pack.alignment and size < pack.alignment):
        return raw.tobytes()
    if gl_type == GL["GL_UNSIGNED_BYTE"]:
        return raw[: row * height].tobytes()
    values = raw[: row * height].view(TYPES[gl_type])
    return (
        values.reshape(width, height, COMPONENTS[fmt])
        if COMPONENTS[fmt] > 1
        else values.reshape(width, height)
    )
