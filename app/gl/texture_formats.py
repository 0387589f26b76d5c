"""The internal formats of glTexImage (GL 1.1 tables 3.15 and 3.16): each one's base format, and
the core-profile internal format that stores its texels with the precision Mesa gives it.

What Mesa (llvmpipe) stores was read back with glGetTexImage and GL_TEXTURE_*_SIZE: the RGB and
RGBA sized formats keep their own bits (GL_RGBA4 and GL_RGBA2 four a component, GL_R3_G3_B2 3-3-2,
GL_RGB5_A1 5-5-5-1, the 12-bit ones 16), and a core profile has every one of them, so they are
passed on as they are. The unsized GL_RGB and GL_RGBA are passed on unsized too, since Mesa picks
their storage from the format and type of the pixels (GL_RGBA with GL_UNSIGNED_SHORT keeps 16 bits)
and does so alike on both profiles. Luminance, alpha and intensity formats, which a core profile
lacks, are stored in 8 bits a component up to 8 requested bits (GL_LUMINANCE4 too), in 16 above;
GL_LUMINANCE4_ALPHA4 alone keeps 4 bits, as GL_RGBA4 does."""

from __future__ import annotations

from app.enums import GL

_SIZED = {
    "rgb": ("GL_R3_G3_B2", "GL_RGB4", "GL_RGB5", "GL_RGB8", "GL_RGB10", "GL_RGB12", "GL_RGB16"),
    "rgba": ("GL_RGBA2", "GL_RGBA4", "GL_RGB5_A1", "GL_RGBA8", "GL_RGB10_A2", "GL_RGBA12", "GL_RGBA16"),
    "alpha": ("GL_ALPHA4", "GL_ALPHA8", "GL_ALPHA12", "GL_ALPHA16"),
    "luminance": ("GL_LUMINANCE4", "GL_LUMINANCE8", "GL_LUMINANCE12", "GL_LUMINANCE16"),
    "luminance_alpha": (
        "GL_LUMINANCE4_ALPHA4",
        "GL_LUMINANCE6_ALPHA2",
        "GL_LUMINANCE8_ALPHA8",
        "GL_LUMINANCE12_ALPHA4",
        "GL_LUMINANCE12_ALPHA12",
        "GL_LUMINANCE16_ALPHA16",
    ),
    "intensity": ("GL_INTENSITY4", "GL_INTENSITY8", "GL_INTENSITY12", "GL_INTENSITY16"),
}
_UNSIZED = {
    1: "luminance",
    2: "luminance_alpha",
    3: "rgb",
    4: "rgba",
    GL["GL_RGB"]: "rgb",
    GL["GL_RGBA"]: "rgba",
    GL["GL_LUMINANCE"]: "luminance",
    GL["GL_LUMINANCE_ALPHA"]: "luminance_alpha",
    GL["GL_ALPHA"]: "alpha",
    GL["GL_INTENSITY"]: "intensity",
}
# internal format -> base internal format ("rgb", "rgba", "luminance", ...)
BASE_OF = {**_UNSIZED, **{GL[name]: base for base, names in _SIZED.items() for name in names}}
# The formats a core profile has, passed to it unchanged.
_PASSED_ON = {GL[name] for base in ("rgb", "rgba") for name in _SIZED[base]}
_WIDE = {GL[f"GL_{n}"] for n in ("ALPHA12", "ALPHA16", "LUMINANCE12", "LUMINANCE16", "INTENSITY12")}
_WIDE |= {GL[f"GL_{n}"] for n in ("INTENSITY16", "LUMINANCE12_ALPHA4", "LUMINANCE12_ALPHA12")}
_WIDE.add(GL["GL_LUMINANCE16_ALPHA16"])
_CHANNELS = {GL["GL_RED"]: "R", GL["GL_RG"]: "RG", GL["GL_RGB"]: "RGB", GL["GL_RGBA"]: "RGBA"}


# Formats whose components differ in size: the pixels of a format whose components the shader's
# swizzle moves (luminance into green and blue, alpha from the red channel) would be stored at the
# size of the channel they were uploaded in, not the one they end up in.
_UNEVEN = {GL["GL_R3_G3_B2"], GL["GL_RGB5_A1"], GL["GL_RGB10_A2"]}
_IN_PLACE = {GL["GL_RGB"], GL["GL_RGBA"], GL["GL_RED"]}
_KEEPS_16_BITS = {GL[f"GL_{name}"] for name in ("RGBA", "LUMINANCE", "LUMINANCE_ALPHA", "ALPHA")}


def core_internal_format(internal: int, upload_format: int, fmt: int, gl_type: int) -> int:
    """The core internal format storing `internal` for pixels of format `fmt` and type `gl_type`,
    uploaded as `upload_format` (GL_RED, GL_RG, GL_RGB or GL_RGBA: app/gl/raster.py's UPLOAD)."""
    internal = int(internal)
    if internal in _UNEVEN and fmt not in _IN_PLACE:
        raise NotImplementedError(
            f"glTexImage2D: internal format {internal} from pixels of format {fmt} is not supported by"
            " the emulation (from GL_RGB, GL_RGBA or GL_RED pixels it is)"
        )
    if internal in _PASSED_ON:
        return internal
    if internal == GL["GL_LUMINANCE4_ALPHA4"]:
        return GL["GL_RGBA4"]
    wide = internal in _WIDE or (
        internal in _KEEPS_16_BITS and internal == fmt and gl_type == GL["GL_UNSIGNED_SHORT"]
    )
    base = BASE_OF[internal]
    channels = {"rgb": "RGB", "rgba": "RGBA"}.get(base, _CHANNELS[upload_format])
    return GL[f"GL_{channels}{16 if wide else 8}"]
