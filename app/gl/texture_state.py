"""Texture objects and the texture environment (GL 1.1 §3.8): the names, what each 2D texture holds
and how it is sampled; each texture unit's bound name and glTexEnv's mode (app/gl/texture_units.py).
GL_TEXTURE_2D only.

A texture's image lives in a moderngl texture of the image's size. Its *base internal format*
("rgb", "rgba", "luminance", "luminance_alpha", "alpha", "intensity") decides which of the
fragment's components the environment replaces (GL 1.1 table 3.22), so it shapes the shader key;
the sampler parameters are set on the GL texture itself."""

from __future__ import annotations

from dataclasses import dataclass, field

from app.enums import GL
from app.gl.texture_formats import BASE_OF
from app.gl.texture_units import UNITS, TextureUnit

# Base internal formats by the internalformat argument (1–4 are GL 1.0's component counts).
BASE_FORMATS = BASE_OF
# Which RGBA component of the uploaded image each base format keeps, as a texture swizzle over it.
BASE_SWIZZLES = {
    "rgb": "RGB1",
    "rgba": "RGBA",
    "luminance": "RRR1",
    "luminance_alpha": "RRRA",
    "alpha": "000A",
    "intensity": "RRRR",
}
GL_NEAREST, GL_LINEAR = GL["GL_NEAREST"], GL["GL_LINEAR"]
MIPMAP_FILTERS = {GL[f"GL_{a}_MIPMAP_{b}"] for a in ("NEAREST", "LINEAR") for b in ("NEAREST", "LINEAR")}
ENV_MODES = {
    GL["GL_MODULATE"]: "modulate",
    GL["GL_REPLACE"]: "replace",
    GL["GL_DECAL"]: "decal",
    GL["GL_BLEND"]: "blend",
    GL["GL_ADD"]: "add",
    GL["GL_COMBINE"]: "combine",  # app/gl/texture_combine.py
}


@dataclass
class TextureObject:
    """One texture name's state: its level-0 image (None before glTexImage2D) and its parameters."""

    texture: object = None  # moderngl.Texture of the image's size
    width: int = 0
    height: int = 0
    base: str = "rgba"
    upload_format: int = GL[
        "GL_RGBA"
    ]  # the core format its image was uploaded in (app/gl/raster.py's UPLOAD)
    min_filter: int = GL["GL_NEAREST_MIPMAP_LINEAR"]
    mag_filter: int = GL_LINEAR
    wrap_s: int = GL["GL_REPEAT"]
    wrap_t: int = GL["GL_REPEAT"]
    levels: dict = field(default_factory=dict)  # level >= 1 -> (width, height, upload format, base)
    core_format: int = GL["GL_RGBA8"]  # its storage on the core profile (app/gl/texture_formats.py)
    internal_format: int = 1  # as the caller named it, for glGetTexLevelParameter
    border_color: tuple = (0.0, 0.0, 0.0, 0.0)
    one_d: bool | None = None  # a GL_TEXTURE_1D object (an image of height 1), once first bound

    def level_size(self, level: int) -> tuple[int, int] | None:
        """(width, height) of an image level, None where it has none."""
        if self.texture is None:
            return None
        if level == 0:
            return self.width, self.height
        defined = self.levels.get(level)
        return None if defined is None else defined[:2]

    def mipmap_top(self) -> int:
        """The last level of a full mipmap chain of level 0's size (its 1×1 level)."""
        return max(self.width, self.height, 1).bit_length() - 1

    def complete(self) -> bool:
        """Whether sampling it is defined (GL 1.1 §3.8.9): an image, and under a mipmap min filter
        every level down to 1×1, each half the size of the one before, in level 0's format."""
        if self.texture is None:
            return False
        if self.min_filter not in MIPMAP_FILTERS:
            return True
        width, height = self.width, self.height
        for level in range(1, self.mipmap_top() + 1):
            width, height = max(1, width // 2), max(1, height // 2)
            if self.levels.get(level) != (width, height, self.upload_format, self.base):
                return False
        return True

    def release(self) -> None:
        if self.texture is not None:
            self.texture.release()
            self.texture = None
        self.levels = {}


def _unit_field(name: str) -> property:
    """One of the active unit's fields (app/gl/texture_units.py), read and set as the calls name it."""
    return property(
        lambda self: getattr(self.units[self.active], name),
        lambda self, value: setattr(self.units[self.active], name, value),
    )


@dataclass
class TextureState:
    objects: dict[int, TextureObject] = field(default_factory=dict)  # glGenTextures' names and bound ones
    default: TextureObject = field(default_factory=TextureObject)  # texture 0
    next_name: int = 1
    units: list[TextureUnit] = field(default_factory=lambda: [TextureUnit() for _ in range(UNITS)])
    active: int = 0  # glActiveTexture's unit
    client_active: int = 0  # glClientActiveTexture's unit
    # glPrioritizeTextures' values by name (generated names too, which Mesa makes objects at once),
    # kept for glGetTexParameter only
    priorities: dict = field(default_factory=dict)
    proxies: dict = field(default_factory=dict)  # (proxy target, level) -> (width, height, internal format)
    # GL_TEXTURE_1D's default texture; `selected_1d` says which target the texture call being run
    # names (app/gl/texture_calls.py sets it), so that `current` is its object.
    default_1d: TextureObject = field(default_factory=lambda: TextureObject(one_d=True))
    selected_1d: bool = False

    # The active unit's bindings, environment and glTexGen state: what the texture calls change.
    bound = _unit_field("bound")
    bound_1d = _unit_field("bound_1d")
    env_mode = _unit_field("env_mode")
    env_color = _unit_field("env_color")
    texgen = _unit_field("texgen")

    @property
    def current(self) -> TextureObject:
        return self.bound_object(self.active, self.selected_1d)

    def bound_object(self, unit: int, one_d: bool = False) -> TextureObject:
        """The texture bound to unit `unit`'s GL_TEXTURE_1D (`one_d`) or GL_TEXTURE_2D."""
        if one_d:
            bound = self.units[unit].bound_1d
            return self.objects[bound] if bound else self.default_1d
        bound = self.units[unit].bound
        return self.objects[bound] if bound else self.default

    def release(self) -> None:
        for texture in (*self.objects.values(), self.default, self.default_1d):
            texture.release()
