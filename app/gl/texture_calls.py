"""glGenTextures, glBindTexture, glDeleteTextures, glIsTexture, glTexImage2D (mipmap levels too),
glTexSubImage2D, glCopyTexImage2D, glCopyTexSubImage2D, glTexParameter, glTexEnv (GL 1.1 §3.8) and
gluBuild2DMipmaps (app/gl/mipmaps.py), on the texture state of app/gl/texture_state.py.

glTexImage2D hands the caller's bytes to the driver with the GL_UNPACK_* state, as glDrawPixels
does (app/gl/pixel_rectangles.py), so unpacking is Mesa's own. A core profile has no luminance or
alpha formats: the image is uploaded in the components its format has, and a texture swizzle
makes what the shader samples the base internal format's (L, L, L, 1), (0, 0, 0, A), ... ."""

from __future__ import annotations

import ctypes

import numpy as np

from app.enums import GL
from app.gl.commands import IMMEDIATE, command, unsupported
from app.gl.glu_scaling import nearest_power, scale_ubyte, scale_ushort, user_bytes
from app.gl.mipmaps import glu_levels, unpacked
from app.gl.pixel_store import COMPONENTS, TYPES, PixelStore, readable_pointer
from app.gl.raster import UPLOAD
from app.gl.texture_combine import PNAMES as COMBINE_PNAMES
from app.gl.texture_combine import SCALES as COMBINE_SCALES
from app.gl.texture_formats import core_internal_format
from app.gl.texture_state import BASE_FORMATS, BASE_SWIZZLES, ENV_MODES, MIPMAP_FILTERS, TextureObject

GL_TEXTURE_2D, GL_UNSIGNED_BYTE = GL["GL_TEXTURE_2D"], GL["GL_UNSIGNED_BYTE"]
GL_NEAREST, GL_LINEAR, GL_CLAMP = GL["GL_NEAREST"], GL["GL_LINEAR"], GL["GL_CLAMP"]
FILTERS = {GL_NEAREST, GL_LINEAR} | MIPMAP_FILTERS
WRAPS = {
    GL["GL_REPEAT"],
    GL_CLAMP,
    GL["GL_CLAMP_TO_EDGE"],
    GL["GL_MIRRORED_REPEAT"],
    GL["GL_CLAMP_TO_BORDER"],
}
GL_TEXTURE_1D = GL["GL_TEXTURE_1D"]
OTHER_TARGETS = {GL.get("GL_TEXTURE_3D", -1)}
PNAMES = {
    GL["GL_TEXTURE_MIN_FILTER"]: ("min_filter", FILTERS),
    GL["GL_TEXTURE_MAG_FILTER"]: ("mag_filter", {GL_NEAREST, GL_LINEAR}),
    GL["GL_TEXTURE_WRAP_S"]: ("wrap_s", WRAPS),
    GL["GL_TEXTURE_WRAP_T"]: ("wrap_t", WRAPS),
}
PACKING = ("ALIGNMENT", "ROW_LENGTH", "SKIP_PIXELS", "SKIP_ROWS")
GL_CLAMP_TO_BORDER, GL_CLAMP_TO_EDGE = GL["GL_CLAMP_TO_BORDER"], GL["GL_CLAMP_TO_EDGE"]
# The sized core format of each upload format, for the mipmap levels the driver defines.
SIZED = {
    GL["GL_RED"]: GL["GL_R8"],
    GL["GL_RG"]: GL["GL_RG8"],
    GL["GL_RGB"]: GL["GL_RGB8"],
    GL["GL_RGBA"]: GL["GL_RGBA8"],
}


def core_border(color: tuple, swizzle: str) -> tuple:
    """The border colour of a core texture whose swizzle gives the base format's components: each
    stored channel holds the component the swizzle first shows it as, so that the swizzled border
    is GL's (luminance takes red, GL 1.1 §3.8)."""
    out = [0.0, 0.0, 0.0, 0.0]
    for component, channel in reversed(list(zip(color, swizzle, strict=True))):
        if channel in "RGBA":
            out["RGBA".index(channel)] = component
    return tuple(out)


def _swizzled(color: tuple, swizzle: str) -> tuple:
    return tuple(float(c) if c in "01" else color["RGBA".index(c)] for c in swizzle)


GLU_INVALID_ENUM, GLU_INVALID_VALUE = 100900, 100901
# Types whose halving app/gl/mipmaps.py has (libGLU's halveImage_ushort and halveImage_float)
HALVED_TYPES = {GL["GL_UNSIGNED_SHORT"], GL["GL_FLOAT"]}


def _padded(image: np.ndarray, store: PixelStore, fmt) -> np.ndarray:
    """A tightly packed level as long as GL reads it under `store`'s alignment: libGLU hands GL
    such a level and GL reads past its end when its rows are not aligned (zeros here)."""
    height, width = image.shape[:2]
    flat = np.ascontiguousarray(image).reshape(-1).view(np.uint8)
    gl_type = {np.dtype(v): k for k, v in TYPES.items()}[image.dtype]
    needed = store.bytes_needed(width, height, fmt, gl_type)
    return np.concatenate([flat, np.zeros(max(needed - flat.size, 0), np.uint8)])


def _combined_swizzle(upload: str, base: str) -> str:
    """The swizzle giving the base format's components of an image uploaded with swizzle `upload`."""
    return "".join(c if c in "01" else upload["RGBA".index(c)] for c in BASE_SWIZZLES[base])


class TextureCalls:
    def _check_target(self, function: str, target, one_d: bool = False) -> bool:
        """Whether `target` is GL_TEXTURE_2D, or GL_TEXTURE_1D where `one_d` allows it; the texture
        state's `current` is then that target's texture."""
        textures = self.state.textures
        textures.selected_1d = False
        if target == GL_TEXTURE_2D:
            return True
        if target == GL_TEXTURE_1D and one_d:
            textures.selected_1d = True
            return True
        if target in OTHER_TARGETS:
            raise unsupported(function, f"target {target} (GL_TEXTURE_1D and GL_TEXTURE_2D are)")
        self.errors.record("GL_INVALID_ENUM", f"{function} target {target}")
        return False

    @command(flush=False, compiled=IMMEDIATE)
    def glGenTextures(self, n):
        if n < 0:
            return self.errors.record("GL_INVALID_VALUE", f"glGenTextures({n})")
        textures = self.state.textures
        names = list(range(textures.next_name, textures.next_name + int(n)))
        textures.next_name += int(n)
        # PyOpenGL's glGenTextures(1) gives the one name; more come as an array.
        return names[0] if n == 1 else np.array(names, dtype=np.uint32)

    @command()
    def glBindTexture(self, target, texture) -> None:
        if not self._check_target("glBindTexture", target, one_d=True):
            return
        name = int(texture)
        textures = self.state.textures
        one_d = textures.selected_1d
        if name and name not in textures.objects:
            textures.objects[name] = TextureObject(one_d=one_d)
            textures.next_name = max(textures.next_name, name + 1)
        if name and textures.objects[name].one_d is None:
            textures.objects[name].one_d = one_d
        if name and textures.objects[name].one_d != one_d:
            return self.errors.record(
                "GL_INVALID_OPERATION", f"glBindTexture: texture {name} has another target"
            )
        if one_d:
            textures.bound_1d = name
        else:
            textures.bound = name

    @command()
    def glDeleteTextures(self, *args) -> None:
        """PyOpenGL's glDeleteTextures(names) and C's glDeleteTextures(n, names)."""
        textures_ = args[-1]
        names = [int(textures_)] if np.isscalar(textures_) else [int(n) for n in np.ravel(textures_)]
        if len(args) == 2:
            names = names[: int(args[0])]
        textures = self.state.textures
        for name in names:
            texture = textures.objects.pop(name, None) if name else None
            if texture is not None:
                texture.release()
            for unit in textures.units if name else ():
                if unit.bound == name:
                    unit.bound = 0  # GL binds the default texture in its place, on every unit
                if unit.bound_1d == name:
                    unit.bound_1d = 0

    @command(flush=False, compiled=IMMEDIATE)
    def glIsTexture(self, texture) -> bool:
        return int(texture) in self.state.textures.objects

    @command()
    def glTexImage2D(self, target, level, internalformat, width, height, border, fmt, gl_type, pixels):
        proxy = target == GL["GL_PROXY_TEXTURE_2D"]
        if proxy or self._check_target("glTexImage2D", target):
            self._tex_image(
                "glTexImage2D",
                proxy,
                target,
                level,
                internalformat,
                width,
                height,
                border,
                fmt,
                gl_type,
                pixels,
            )

    @command()
    def glTexImage1D(self, target, level, internalformat, width, border, fmt, gl_type, pixels):
        """A 1D image is a 2D one of height 1, sampled at its middle row (app/gl/texturing.py)."""
        proxy = target == GL["GL_PROXY_TEXTURE_1D"]
        if proxy or (target == GL_TEXTURE_1D and self._check_target("glTexImage1D", target, one_d=True)):
            self._tex_image(
                "glTexImage1D", proxy, target, level, internalformat, width, 1, border, fmt, gl_type, pixels
            )
        elif target != GL_TEXTURE_1D:
            self.errors.record("GL_INVALID_ENUM", f"glTexImage1D target {target}")

    def _tex_image(
        self, function, proxy, target, level, internalformat, width, height, border, fmt, gl_type, pixels
    ):
        base = BASE_FORMATS.get(int(internalformat))
        if base is None:
            return self.errors.record(
                "GL_INVALID_VALUE",
                f"{function} internalformat {internalformat} (1–4, GL_RGB, GL_RGBA, ...)",
            )
        if fmt not in UPLOAD or fmt not in COMPONENTS or not self._check_type(function, gl_type):
            return self.errors.record("GL_INVALID_ENUM", f"{function} format {fmt}, type {gl_type}")
        if level < 0 or width < 0 or height < 0 or border not in (0, 1):
            return self.errors.record(
                "GL_INVALID_VALUE", f"{function} level {level}, size {width}x{height}, border {border}"
            )
        if border:
            raise unsupported(function, "border 1 (border 0 is)")
        if proxy:
            return self.proxy_image(target, int(level), int(internalformat), int(width), int(height))
        if level > 0:
            return self._define_level(int(level), base, int(width), int(height), fmt, gl_type, pixels)
        made = self._define_image(base, int(width), int(height), fmt, int(internalformat), gl_type)
        if made is not None:
            texture = self.state.textures.current
            self._specify(texture, 0, int(width), int(height), fmt, gl_type, pixels, function)

    def _check_type(self, function: str, gl_type) -> bool:
        """Whether `gl_type` is one of glDrawPixels' types; the packed GL 1.2 ones are refused by name."""
        if gl_type in TYPES:
            return True
        if gl_type in GL.values() and gl_type != GL["GL_BITMAP"]:
            raise unsupported(function, f"type {gl_type} (GL_UNSIGNED_BYTE, GL_BYTE, ..., GL_FLOAT are)")
        return False

    def _define_image(self, base: str, width: int, height: int, fmt, internal, gl_type=GL_UNSIGNED_BYTE):
        """A new level-0 image of the bound texture, in the components `fmt` has; None when empty."""
        texture = self.state.textures.current
        upload_format, upload_swizzle = UPLOAD[fmt]
        core = core_internal_format(internal, upload_format, fmt, gl_type)
        texture.internal_format = internal
        same = (texture.width, texture.height, texture.upload_format, texture.core_format) == (
            width,
            height,
            upload_format,
            core,
        )
        if texture.texture is not None and same and width and height:
            # The same storage: the other mipmap levels stay, as GL keeps them.
            texture.base = base
            texture.texture.swizzle = _combined_swizzle(upload_swizzle, base)
            self._apply_parameters(texture)
            return texture.texture
        texture.release()
        texture.width, texture.height, texture.base = width, height, base
        if width == 0 or height == 0:
            return None  # an empty image: the texture is incomplete, as GL has it
        components = {GL["GL_RED"]: 1, GL["GL_RG"]: 2, GL["GL_RGB"]: 3, GL["GL_RGBA"]: 4}[upload_format]
        made = self.ctx.texture((width, height), components, dtype="f1")
        made.swizzle = _combined_swizzle(upload_swizzle, base)
        texture.texture, texture.upload_format, texture.core_format = made, upload_format, core
        self._specify(texture, 0, width, height, fmt, GL_UNSIGNED_BYTE, None, "glTexImage2D")
        self._apply_parameters(texture)
        return made

    def _specify(self, texture, level, width, height, fmt, gl_type, pixels, function, store=None) -> None:
        """glTexImage2D of one level of `texture` in its core storage, the caller's pixels unpacked
        by the driver with `store` (the GL_UNPACK_* state by default); None pixels allocate."""
        store = self.state.unpack if store is None else store
        pointer = holder = None
        if pixels is not None:
            needed = store.bytes_needed(width, height, fmt, gl_type)
            pointer, holder = readable_pointer(pixels, gl_type, needed, function)
        self.pixels.bind_for_upload(texture.texture)
        for pname, value in store.items():
            self.driver.glPixelStorei(pname, value)
        self.driver.glTexImage2D(
            GL_TEXTURE_2D, level, texture.core_format, width, height, 0, UPLOAD[fmt][0], gl_type, pointer
        )
        self.pixels.reset_client_store("UNPACK")
        del holder

    def _define_level(self, level: int, base: str, width: int, height: int, fmt, gl_type, pixels, store=None):
        """Mipmap level `level` of the bound texture, in the storage level 0 has (`store`: the
        GL_UNPACK_* state to unpack with, the context's by default)."""
        texture = self.state.textures.current
        upload_format = UPLOAD[fmt][0]
        if texture.texture is None or upload_format != texture.upload_format:
            raise unsupported(
                "glTexImage2D", f"level {level} before level 0, or in another format than level 0's"
            )
        self._specify(texture, level, width, height, fmt, gl_type, pixels, "glTexImage2D", store)
        texture.levels[level] = (width, height, upload_format, base)
        self._apply_parameters(texture)

    def _upload(
        self,
        made,
        x: int,
        y: int,
        width: int,
        height: int,
        fmt,
        gl_type,
        pixels,
        function: str,
        level: int = 0,
    ) -> None:
        """The caller's pixels into the rectangle at (x, y), unpacked by the driver (GL_UNPACK_*)."""
        needed = self.state.unpack.bytes_needed(width, height, fmt, gl_type)
        pointer, _holder = readable_pointer(pixels, gl_type, needed, function)
        pixels_stage = self.pixels
        pixels_stage.bind_for_upload(made)
        for pname, value in self.state.unpack.items():
            self.driver.glPixelStorei(pname, value)
        self.driver.glTexSubImage2D(
            GL_TEXTURE_2D, level, x, y, width, height, UPLOAD[fmt][0], gl_type, pointer
        )
        pixels_stage.reset_client_store("UNPACK")

    @command()
    def glTexSubImage2D(self, target, level, xoffset, yoffset, width, height, fmt, gl_type, pixels):
        if self._check_target("glTexSubImage2D", target):
            self._tex_sub_image(
                "glTexSubImage2D", level, xoffset, yoffset, width, height, fmt, gl_type, pixels
            )

    @command()
    def glTexSubImage1D(self, target, level, xoffset, width, fmt, gl_type, pixels):
        if target != GL_TEXTURE_1D:
            return self.errors.record("GL_INVALID_ENUM", f"glTexSubImage1D target {target}")
        self._check_target("glTexSubImage1D", target, one_d=True)
        self._tex_sub_image("glTexSubImage1D", level, xoffset, 0, width, 1, fmt, gl_type, pixels)

    def _tex_sub_image(self, function, level, xoffset, yoffset, width, height, fmt, gl_type, pixels):
        if fmt not in UPLOAD or fmt not in COMPONENTS:
            return self.errors.record("GL_INVALID_ENUM", f"{function} format {fmt}")
        texture = self.state.textures.current
        if texture.texture is None:
            return self.errors.record("GL_INVALID_OPERATION", f"{function} on a texture without an image")
        x, y, width, height = int(xoffset), int(yoffset), int(width), int(height)
        if level < 0 or x < 0 or y < 0 or width < 0 or height < 0:
            return self.errors.record("GL_INVALID_VALUE", f"{function} at {x}, {y} size {width}x{height}")
        size = texture.level_size(int(level))
        if size is None:
            return self.errors.record("GL_INVALID_OPERATION", f"{function}: level {level} has no image")
        if x + width > size[0] or y + height > size[1]:
            return self.errors.record("GL_INVALID_VALUE", f"{function}: the rectangle leaves the texture")
        if not self._check_type(function, gl_type):
            return self.errors.record("GL_INVALID_ENUM", f"{function} type {gl_type}")
        if UPLOAD[fmt][0] != texture.upload_format:
            raise unsupported(
                function, f"format {fmt} on an image given in another format (the image's own is)"
            )
        if width and height:
            self._upload(texture.texture, x, y, width, height, fmt, gl_type, pixels, function, int(level))

    @command()
    def glCopyTexImage2D(self, target, level, internalformat, x, y, width, height, border) -> None:
        if self._check_target("glCopyTexImage2D", target):
            self._copy_tex_image("glCopyTexImage2D", level, internalformat, x, y, width, height, border)

    @command()
    def glCopyTexImage1D(self, target, level, internalformat, x, y, width, border) -> None:
        if target != GL_TEXTURE_1D:
            return self.errors.record("GL_INVALID_ENUM", f"glCopyTexImage1D target {target}")
        self._check_target("glCopyTexImage1D", target, one_d=True)
        self._copy_tex_image("glCopyTexImage1D", level, internalformat, x, y, width, 1, border)

    def _copy_tex_image(self, function, level, internalformat, x, y, width, height, border) -> None:
        base = BASE_FORMATS.get(int(internalformat))
        if base is None or level < 0 or width < 0 or height < 0 or border not in (0, 1):
            return self.errors.record("GL_INVALID_VALUE", f"{function} arguments")
        if border:
            raise unsupported(function, "border 1 (border 0 is)")
        if level > 0:
            return self._copy_level(function, int(level), base, int(x), int(y), int(width), int(height))
        made = self._define_image(base, int(width), int(height), GL["GL_RGBA"], int(internalformat))
        if made is not None:
            self.pixels.copy_into(made, int(x), int(y), int(width), int(height))

    def _copy_level(self, function, level, base, x, y, width, height) -> None:
        """Mipmap level `level` copied from the colour buffer, in the storage level 0 has."""
        texture = self.state.textures.current
        if texture.texture is None or texture.upload_format != GL["GL_RGBA"]:
            raise unsupported(
                function, f"level {level} before level 0, or beside a level 0 given in fewer components"
            )
        self.framebuffer.fbo.use()
        self.pixels.bind_for_upload(texture.texture)
        self.driver.glCopyTexImage2D(GL_TEXTURE_2D, level, texture.core_format, x, y, width, height, 0)
        texture.levels[level] = (width, height, texture.upload_format, base)
        self._apply_parameters(texture)

    @command()
    def glCopyTexSubImage2D(self, target, level, xoffset, yoffset, x, y, width, height) -> None:
        if self._check_target("glCopyTexSubImage2D", target):
            self._copy_tex_sub_image("glCopyTexSubImage2D", level, xoffset, yoffset, x, y, width, height)

    @command()
    def glCopyTexSubImage1D(self, target, level, xoffset, x, y, width) -> None:
        if target != GL_TEXTURE_1D:
            return self.errors.record("GL_INVALID_ENUM", f"glCopyTexSubImage1D target {target}")
        self._check_target("glCopyTexSubImage1D", target, one_d=True)
        self._copy_tex_sub_image("glCopyTexSubImage1D", level, xoffset, 0, x, y, width, 1)

    def _copy_tex_sub_image(self, function, level, xoffset, yoffset, x, y, width, height) -> None:
        texture = self.state.textures.current
        if texture.texture is None:
            return self.errors.record("GL_INVALID_OPERATION", f"{function} on a texture without an image")
        size = texture.level_size(int(level)) if level >= 0 else None
        if size is None:
            return self.errors.record("GL_INVALID_OPERATION", f"{function}: level {level} has no image")
        xo, yo, width, height = int(xoffset), int(yoffset), int(width), int(height)
        if xo < 0 or yo < 0 or width < 0 or height < 0 or xo + width > size[0] or yo + height > size[1]:
            return self.errors.record("GL_INVALID_VALUE", f"{function}: the rectangle leaves the texture")
        if width and height:
            self.framebuffer.fbo.use()
            self.pixels.bind_for_upload(texture.texture)
            self.driver.glCopyTexSubImage2D(GL_TEXTURE_2D, int(level), xo, yo, int(x), int(y), width, height)

    def _apply_parameters(self, texture: TextureObject) -> None:
        """The sampler state of the GL texture, from GL 1.x's parameters (texturing.py explains GL_CLAMP)."""
        if texture.texture is None:
            return
        driver = self.driver
        self.pixels.bind_for_upload(texture.texture)
        mipmapped = texture.min_filter in MIPMAP_FILTERS and texture.complete()
        minify = texture.min_filter if texture.min_filter not in MIPMAP_FILTERS or mipmapped else GL_NEAREST
        driver.glTexParameteri(GL_TEXTURE_2D, GL["GL_TEXTURE_MIN_FILTER"], minify)
        top = texture.mipmap_top() if mipmapped else 0
        driver.glTexParameteri(GL_TEXTURE_2D, GL["GL_TEXTURE_MAX_LEVEL"], top)
        driver.glTexParameteri(GL_TEXTURE_2D, GL["GL_TEXTURE_MAG_FILTER"], texture.mag_filter)
        linear = texture.mag_filter == GL_LINEAR
        clamp = GL_CLAMP_TO_BORDER if linear else GL_CLAMP_TO_EDGE
        # a 1D texture's one row is sampled at t = 0.5: its edge, never its border, whatever GL_WRAP_T says
        wrap_t = GL_CLAMP_TO_EDGE if texture.one_d else texture.wrap_t
        for pname, wrap in (("GL_TEXTURE_WRAP_S", texture.wrap_s), ("GL_TEXTURE_WRAP_T", wrap_t)):
            driver.glTexParameteri(GL_TEXTURE_2D, GL[pname], clamp if wrap == GL_CLAMP else wrap)
        swizzle = texture.texture.swizzle
        border = core_border(texture.border_color, swizzle)
        wraps = (texture.wrap_s,) if texture.one_d else (texture.wrap_s, texture.wrap_t)
        if (GL_CLAMP_TO_BORDER in wraps or (GL_CLAMP in wraps and linear)) and _swizzled(
            border, swizzle
        ) != _swizzled(texture.border_color, BASE_SWIZZLES[texture.base]):
            raise unsupported(
                "glTexParameter",
                f"a GL_TEXTURE_BORDER_COLOR on a {texture.base} texture given in fewer components (one"
                " given in GL_RGB or GL_RGBA pixels, or of a luminance, alpha or intensity format, is)",
            )
        driver.glTexParameterfv(GL_TEXTURE_2D, GL["GL_TEXTURE_BORDER_COLOR"], (ctypes.c_float * 4)(*border))

    def apply_texture_parameters(self, texture: TextureObject) -> None:
        """The texture's sampler state given to the driver again (glPopAttrib's GL_TEXTURE_BIT)."""
        self._apply_parameters(texture)

    @command()
    def glTexParameteri(self, target, pname, param) -> None:
        if not self._check_target("glTexParameter", target, one_d=True):
            return
        if pname not in PNAMES:
            if pname in GL.values():
                raise unsupported("glTexParameter", f"pname {pname}")
            return self.errors.record("GL_INVALID_ENUM", f"glTexParameter pname {pname}")
        field, accepted = PNAMES[pname]
        if int(param) not in accepted:
            return self.errors.record("GL_INVALID_ENUM", f"glTexParameter({pname}, {param})")
        texture = self.state.textures.current
        setattr(texture, field, int(param))
        self._apply_parameters(texture)

    def glTexParameterf(self, target, pname, param) -> None:
        self.glTexParameteri(target, pname, int(param))

    def _border_color(self, target, params) -> None:
        if not self._check_target("glTexParameter", target, one_d=True):
            return
        values = [float(v) for v in np.ravel(params)[:4]]
        if len(values) != 4:
            raise ValueError(f"glTexParameterfv: GL_TEXTURE_BORDER_COLOR takes 4 values, not {len(values)}")
        texture = self.state.textures.current
        texture.border_color = tuple(min(max(v, 0.0), 1.0) for v in values)  # GL 1.x clamps it
        self._apply_parameters(texture)

    @command()
    def glTexParameterfv(self, target, pname, params) -> None:
        if pname == GL["GL_TEXTURE_BORDER_COLOR"]:
            return self._border_color(target, params)
        self.glTexParameteri(target, pname, int(np.ravel(params)[0]))

    def glTexParameteriv(self, target, pname, params) -> None:
        if pname == GL["GL_TEXTURE_BORDER_COLOR"]:  # integers map to [-1, 1] as GL 1.1 table 2.9
            params = [int(v) / 2147483647.0 for v in np.ravel(params)]
        self.glTexParameterfv(target, pname, params)

    @command()
    def glTexEnvi(self, target, pname, param) -> None:
        if target == GL["GL_TEXTURE_ENV"] and (pname in COMBINE_PNAMES or pname in COMBINE_SCALES):
            combine = self.state.textures.units[self.state.textures.active].combine
            refused = combine.set(int(pname), int(param)) if pname in COMBINE_PNAMES else None
            if pname in COMBINE_SCALES:
                refused = combine.set_scale(int(pname), float(param))
            if refused:
                self.errors.record(refused, f"glTexEnv({pname}, {param})")
            return
        if target != GL["GL_TEXTURE_ENV"] or pname != GL["GL_TEXTURE_ENV_MODE"]:
            if target == GL["GL_TEXTURE_ENV"] and pname in GL.values():
                raise unsupported(
                    "glTexEnv", f"pname {pname} (GL_TEXTURE_ENV_MODE, GL_TEXTURE_ENV_COLOR are)"
                )
            return self.errors.record("GL_INVALID_ENUM", f"glTexEnv({target}, {pname})")
        if int(param) not in ENV_MODES:
            return self.errors.record("GL_INVALID_ENUM", f"glTexEnv mode {param}")
        self.state.textures.env_mode = int(param)

    @command()
    def glTexEnvfv(self, target, pname, params) -> None:
        if target == GL["GL_TEXTURE_ENV"] and pname == GL["GL_TEXTURE_ENV_COLOR"]:
            values = tuple(float(v) for v in np.ravel(params)[:4])
            if len(values) != 4:
                raise ValueError(f"glTexEnvfv: GL_TEXTURE_ENV_COLOR takes 4 values, not {len(values)}")
            self.state.textures.env_color = tuple(min(max(v, 0.0), 1.0) for v in values)
            return
        first = np.ravel(params)[0]
        self.glTexEnvi(target, pname, float(first) if pname in COMBINE_SCALES else int(first))

    def glTexEnvf(self, target, pname, param) -> None:
        self.glTexEnvi(target, pname, float(param) if pname in COMBINE_SCALES else int(param))

    @command()
    def gluBuild1DMipmaps(self, target, internalformat, width, fmt, gl_type, data) -> int:
        """libGLU's levels of a 1D image: widened to 16 bits (b·257), scaled to the nearest power of
        two and halved by its `scale_internal`, each uploaded as GL_UNSIGNED_SHORT (app/gl/glu_scaling.py)."""
        if target != GL_TEXTURE_1D:
            return GLU_INVALID_ENUM
        self._check_target("gluBuild1DMipmaps", target, one_d=True)
        width = int(width)
        if width < 1:
            return GLU_INVALID_VALUE
        if gl_type != GL_UNSIGNED_BYTE or fmt not in UPLOAD or fmt not in COMPONENTS:
            raise unsupported("gluBuild1DMipmaps", f"format {fmt}, type {gl_type} (GL_UNSIGNED_BYTE is)")
        base = BASE_FORMATS.get(int(internalformat))
        if base is None:
            return GL["GL_INVALID_VALUE"]
        wide = unpacked(data, width, 1, COMPONENTS[fmt], self.state.unpack).astype(np.uint16) * np.uint16(257)
        new_width = nearest_power(width)
        if new_width != width:
            wide = scale_ushort(wide, new_width, 1)
        store = PixelStore("UNPACK", alignment=2)  # libGLU's, for its 16-bit rows
        ushort = GL["GL_UNSIGNED_SHORT"]
        if self._define_image(base, new_width, 1, fmt, int(internalformat), ushort) is None:
            return 0
        self._specify(
            self.state.textures.current, 0, new_width, 1, fmt, ushort, wide, "gluBuild1DMipmaps", store
        )
        level = 0
        while new_width > 1:
            level, new_width = level + 1, new_width // 2
            wide = scale_ushort(wide, new_width, 1)
            self._define_level(level, base, new_width, 1, fmt, ushort, wide, store)
        return 0

    @command()
    def gluBuild2DMipmaps(self, target, internalformat, width, height, fmt, gl_type, data) -> int:
        """Level 0 from the caller's data, then every level down to 1×1 as libGLU halves them
        (app/gl/mipmaps.py); 0, as GLU returns on success."""
        if not self._check_target("gluBuild2DMipmaps", target):
            return GL["GL_INVALID_ENUM"]
        width, height = int(width), int(height)
        if width < 1 or height < 1:
            return GLU_INVALID_VALUE
        new_width, new_height = nearest_power(width), nearest_power(height)
        halvable = gl_type in HALVED_TYPES and (new_width, new_height) == (width, height)
        if (gl_type != GL_UNSIGNED_BYTE and not halvable) or fmt not in UPLOAD or fmt not in COMPONENTS:
            raise unsupported(
                "gluBuild2DMipmaps",
                f"format {fmt}, type {gl_type}, {width}x{height} (GL_UNSIGNED_BYTE is, and"
                " GL_UNSIGNED_SHORT and GL_FLOAT with sides that are powers of two)",
            )
        base = BASE_FORMATS.get(int(internalformat))
        if base is None:
            return GL["GL_INVALID_VALUE"]
        components = COMPONENTS[fmt]
        # libGLU uploads the levels it makes tightly packed, under the caller's alignment
        packed = PixelStore("UNPACK", alignment=self.state.unpack.alignment)
        if (new_width, new_height) == (width, height):
            made = self._define_image(base, width, height, fmt, int(internalformat), gl_type)
            self._specify(
                self.state.textures.current, 0, width, height, fmt, gl_type, data, "gluBuild2DMipmaps"
            )
            image = unpacked(data, width, height, components, self.state.unpack, TYPES[gl_type])
        else:
            flat, row_bytes = user_bytes(data, width, components, self.state.unpack)
            image = scale_ubyte(flat, row_bytes, width, height, components, new_width, new_height)
            made = self._define_image(base, new_width, new_height, fmt, int(internalformat), gl_type)
            pixels = _padded(image, packed, fmt)
            self._specify(
                self.state.textures.current,
                0,
                new_width,
                new_height,
                fmt,
                gl_type,
                pixels,
                "gluBuild2DMipmaps",
                packed,
            )
        del made
        for level, pixels in enumerate(glu_levels(image), start=1):
            height_l, width_l = pixels.shape[:2]
            self._define_level(
                level, base, width_l, height_l, fmt, gl_type, _padded(pixels, packed, fmt), packed
            )
        return 0
