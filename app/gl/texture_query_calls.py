"""What a program can ask of its textures (GL 1.1 §6.1.4, §3.8.5 proxies): glGetTexLevelParameter,
glGetTexParameter, glGetTexImage, glAreTexturesResident and glPrioritizeTextures.

Values are answered as Mesa answers them: an image level never defined reports width 0 and the
internal format GL_RGBA; a proxy image that does not fit (a side above GL_MAX_TEXTURE_SIZE >> level)
reports zeros; priorities are clamped to [0, 1] and every texture is resident. glGetTexImage reads
the stored texels back as floats, gives them the base format's components (GL 1.1 table 6.1:
luminance and intensity come back as red), and has the driver pack them into the caller's format and
type through a scratch texture of the same precision, so the conversions are Mesa's own."""

from __future__ import annotations

import ctypes
from dataclasses import replace

import numpy as np

from app.enums import GL
from app.gl.commands import IMMEDIATE, command, unsupported
from app.gl.pixel_store import COMPONENTS, TYPES, writable_pointer
from app.gl.raster import like_pyopengl

GL_TEXTURE_2D, GL_RGBA = GL["GL_TEXTURE_2D"], GL["GL_RGBA"]
PROXIES = {GL["GL_PROXY_TEXTURE_1D"]: GL["GL_TEXTURE_1D"], GL["GL_PROXY_TEXTURE_2D"]: GL_TEXTURE_2D}
# The components each base format has, as GL 1.1 table 6.1 returns them (red for luminance).
RETURNED = {
    "rgb": "RGB1",
    "rgba": "RGBA",
    "luminance": "R001",
    "luminance_alpha": "R00A",
    "alpha": "000A",
    "intensity": "R001",
}
# glGetTexLevelParameter's component sizes: which base components each one reports.
SIZES = {
    GL["GL_TEXTURE_RED_SIZE"]: ("R", {"rgb", "rgba"}),
    GL["GL_TEXTURE_GREEN_SIZE"]: ("G", {"rgb", "rgba"}),
    GL["GL_TEXTURE_BLUE_SIZE"]: ("B", {"rgb", "rgba"}),
    GL["GL_TEXTURE_ALPHA_SIZE"]: ("A", {"rgba", "luminance_alpha", "alpha"}),
    GL["GL_TEXTURE_LUMINANCE_SIZE"]: ("R", {"luminance", "luminance_alpha"}),
    GL["GL_TEXTURE_INTENSITY_SIZE"]: ("R", {"intensity"}),
}
CORE_SIZES = {
    c: GL[f"GL_TEXTURE_{name}_SIZE"]
    for c, name in zip("RGBA", ("RED", "GREEN", "BLUE", "ALPHA"), strict=True)
}
# The storage of the scratch texture glGetTexImage packs from: the texture's own where it has four
# components or an RGB layout (whose alpha reads as 1, as the base format's does), else four of the
# same size.
SCRATCH = {GL[f"GL_{c}{bits}"]: GL[f"GL_RGBA{bits}"] for c in ("R", "RG") for bits in (8, 16)}
READ_FORMATS = {  # format asked for -> the core format the float texture is packed in
    GL["GL_RGBA"]: GL["GL_RGBA"],
    GL["GL_RGB"]: GL["GL_RGB"],
    GL["GL_RED"]: GL["GL_RED"],
    GL["GL_GREEN"]: GL["GL_GREEN"],
    GL["GL_BLUE"]: GL["GL_BLUE"],
    GL["GL_ALPHA"]: GL["GL_RED"],
    GL["GL_LUMINANCE"]: GL["GL_RED"],
    GL["GL_LUMINANCE_ALPHA"]: GL["GL_RG"],
}


class TextureQueryCalls:
    def _queried(self, function: str, target, level):
        """(texture object, level's (width, height) or None) for a query, or None after an error."""
        textures = self.state.textures
        if target in PROXIES:
            return None, textures.proxies.get((int(target), int(level)))
        if target not in (GL_TEXTURE_2D, GL["GL_TEXTURE_1D"]):
            self.errors.record("GL_INVALID_ENUM", f"{function} target {target}")
            return None
        if level < 0:
            self.errors.record("GL_INVALID_VALUE", f"{function} level {level}")
            return None
        texture = textures.bound_object(textures.active, target == GL["GL_TEXTURE_1D"])
        if texture.texture is None:
            return texture, None
        if level == 0:
            return texture, (texture.width, texture.height)
        defined = texture.levels.get(int(level))
        return texture, None if defined is None else defined[:2]

    @command(flush=False, compiled=IMMEDIATE)
    def glGetTexLevelParameteriv(self, target, level, pname):
        queried = self._queried("glGetTexLevelParameter", target, level)
        if queried is None:
            return None
        texture, size = queried
        if texture is None:  # a proxy: (width, height, internal format) or never asked
            width, height, internal = size if size is not None else (0, 0, GL_RGBA)
            base = None
        else:
            width, height = size if size is not None else (0, 0)
            internal = texture.internal_format if size is not None else GL_RGBA
            base = texture.base if size is not None else None
        if pname == GL["GL_TEXTURE_WIDTH"]:
            return np.int32(width)
        if pname == GL["GL_TEXTURE_HEIGHT"]:
            return np.int32(height)
        if pname == GL["GL_TEXTURE_INTERNAL_FORMAT"]:  # GL_TEXTURE_COMPONENTS, its GL 1.0 name
            return np.int32(internal)
        if pname == GL["GL_TEXTURE_BORDER"]:
            return np.int32(0)
        if pname in SIZES:
            if texture is None:
                raise unsupported("glGetTexLevelParameter", f"pname {pname} of a proxy texture")
            component, bases = SIZES[pname]
            if base not in bases:
                return np.int32(0)
            channel = texture.texture.swizzle["RGBA".index(component)]
            return np.int32(self._core_size(texture, int(level), channel))
        if pname in GL.values():
            raise unsupported("glGetTexLevelParameter", f"pname {pname}")
        self.errors.record("GL_INVALID_ENUM", f"glGetTexLevelParameter pname {pname}")
        return None

    def glGetTexLevelParameterfv(self, target, level, pname):
        value = self.glGetTexLevelParameteriv(target, level, pname)
        return None if value is None else np.float32(value)

    def _core_size(self, texture, level: int, channel: str) -> int:
        if channel not in CORE_SIZES:
            return 0
        size = ctypes.c_int(0)
        self.pixels.bind_for_upload(texture.texture)
        self.driver.glGetTexLevelParameteriv(GL_TEXTURE_2D, level, CORE_SIZES[channel], ctypes.byref(size))
        return size.value

    def proxy_image(self, target, level: int, internal: int, width: int, height: int) -> None:
        """glTexImage on a proxy target: the level is recorded if the driver could hold it, else
        cleared, as Mesa's proxy test answers."""
        limit = self.ctx.info["GL_MAX_TEXTURE_SIZE"] >> level
        fits = width <= limit and height <= limit
        self.state.textures.proxies[(int(target), level)] = (
            (width, height, internal) if fits else (0, 0, GL_RGBA)
        )

    @command(flush=False, compiled=IMMEDIATE)
    def glGetTexParameteriv(self, target, pname):
        values = self._parameter(target, pname)
        if values is None:
            return None
        if pname == GL["GL_TEXTURE_BORDER_COLOR"]:  # GL 1.1 table 2.9's mapping back to integers
            return np.array([int(v * 2147483647.0) for v in values], np.int32)
        return np.int32(values)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetTexParameterfv(self, target, pname):
        values = self._parameter(target, pname)
        if values is None:
            return None
        return np.array(values, np.float32) if isinstance(values, tuple) else np.float32(values)

    def _parameter(self, target, pname):
        if target not in (GL_TEXTURE_2D, GL["GL_TEXTURE_1D"]):
            return self.errors.record("GL_INVALID_ENUM", f"glGetTexParameter target {target}")
        one_d = target == GL["GL_TEXTURE_1D"]
        texture = self.state.textures.bound_object(self.state.textures.active, one_d)
        fields = {
            GL["GL_TEXTURE_MIN_FILTER"]: texture.min_filter,
            GL["GL_TEXTURE_MAG_FILTER"]: texture.mag_filter,
            GL["GL_TEXTURE_WRAP_S"]: texture.wrap_s,
            GL["GL_TEXTURE_WRAP_T"]: texture.wrap_t,
            GL["GL_TEXTURE_BORDER_COLOR"]: texture.border_color,
            GL["GL_TEXTURE_PRIORITY"]: self.state.textures.priorities.get(
                self.state.textures.bound_1d if one_d else self.state.textures.bound, 1.0
            ),
            GL["GL_TEXTURE_RESIDENT"]: 1,
        }
        if pname in fields:
            return fields[pname]
        if pname in GL.values():
            raise unsupported("glGetTexParameter", f"pname {pname}")
        return self.errors.record("GL_INVALID_ENUM", f"glGetTexParameter pname {pname}")

    @command(flush=False, compiled=IMMEDIATE)
    def glAreTexturesResident(self, *args):
        """PyOpenGL's glAreTexturesResident(names) and C's (n, names, residences): all resident."""
        names = np.ravel(args[1] if len(args) > 1 else args[0]).astype(np.uint32)
        if len(args) > 1:
            names = names[: int(args[0])]
        if any(int(name) not in self.state.textures.objects for name in names):
            self.errors.record("GL_INVALID_VALUE", "glAreTexturesResident: a name that is no texture")
            return None
        if len(args) > 2:
            np.asarray(args[2])[...] = 1
            return 1
        return np.ones(len(names), np.uint8)

    @command()
    def glPrioritizeTextures(self, n, textures, priorities) -> None:
        if n < 0:
            return self.errors.record("GL_INVALID_VALUE", f"glPrioritizeTextures({n})")
        names = np.ravel(textures)[: int(n)]
        values = np.ravel(priorities)[: int(n)]
        textures = self.state.textures
        for name, priority in zip(names, values, strict=True):
            if 0 < int(name) < textures.next_name:  # GL ignores name 0 and names never made
                textures.priorities[int(name)] = min(max(float(priority), 0.0), 1.0)

    @command(compiled=IMMEDIATE)
    def glGetTexImage(self, target, level, fmt, gl_type, array=None, outputType=None):  # noqa: N803
        if fmt not in READ_FORMATS or gl_type not in TYPES:
            if fmt in COMPONENTS or gl_type in TYPES:
                return self.errors.record("GL_INVALID_ENUM", f"glGetTexImage format {fmt}, type {gl_type}")
            raise unsupported("glGetTexImage", f"format {fmt}, type {gl_type}")
        if target in PROXIES:
            return self.errors.record("GL_INVALID_ENUM", f"glGetTexImage target {target}")
        queried = self._queried("glGetTexImage", target, level)
        if queried is None:
            return None
        texture, size = queried
        if size is None or 0 in size:
            return b"" if array is None else array
        width, height = size
        store = self.state.pack if array is not None else replace(self.state.pack, alignment=1)
        needed = store.bytes_needed(width, height, fmt, gl_type)
        result = array if array is not None else np.empty(max(needed, 1), dtype=np.uint8)
        pointer = writable_pointer(result, needed, "glGetTexImage")
        self._read_texels(texture, int(level), width, height, fmt, gl_type, pointer, store)
        if array is not None:
            return array
        return like_pyopengl(result, width, height, fmt, gl_type, store)

    def _read_texels(self, texture, level, width, height, fmt, gl_type, pointer, store) -> None:
        stored = np.empty((height, width, 4), np.float32)
        self.pixels.bind_for_upload(texture.texture)
        self.driver.glPixelStorei(GL["GL_PACK_ALIGNMENT"], 4)
        self.driver.glGetTexImage(GL_TEXTURE_2D, level, GL_RGBA, GL["GL_FLOAT"], stored.ctypes.data)
        swizzle = texture.texture.swizzle
        shown = [
            stored[..., "RGBA".index(c)] if c in "RGBA" else np.full((height, width), float(c))
            for c in swizzle
        ]
        returned = [
            shown["RGBA".index(c)] if c in "RGBA" else np.full((height, width), float(c))
            for c in RETURNED[texture.base]
        ]
        if fmt == GL["GL_ALPHA"]:
            returned[0] = returned[3]
        elif fmt == GL["GL_LUMINANCE_ALPHA"]:
            returned[1] = returned[3]
        texels = np.ascontiguousarray(np.stack(returned, axis=-1), np.float32)
        internal = SCRATCH.get(texture.core_format, texture.core_format)
        self.pixels.pack_texels(texels, internal, READ_FORMATS[fmt], gl_type, pointer, store)
