"""glGetString: who made the context and what it implements.

GL_VERSION is "1.1 Datorgrafik (emulated on <the driver's renderer and version>)": GL's form,
"<major>.<minor><space><vendor information>", which programs parse by its leading number. 1.1 is
the highest version the emulation implements in full (GL 1.2 adds 3D textures and the BGRA and
packed pixel formats, which it does not have). GL_EXTENSIONS lists only extensions whose every
name the emulation accepts under the core spelling it uses (enum-only extensions whose features
are emulated), plus the project's own (app/enums/extensions.py). A feature that brings an
extension adds its name to `EXTENSIONS`. GL_SHADING_LANGUAGE_VERSION is the GLSL that program objects
(app/gl/glsl_calls.py) take: 1.20, the compatibility language behind the prelude."""

from __future__ import annotations

from app.enums import GL
from app.gl.commands import IMMEDIATE, command

VERSION_NUMBER = "1.1"
VENDOR = "Datorgrafik"
EXTENSIONS = (
    "GL_ARB_multitexture",  # glActiveTextureARB, glMultiTexCoord*ARB: 2 units (app/gl/texture_units.py)
    "GL_ARB_texture_env_combine",  # GL_COMBINE (app/gl/texture_combine.py)
    "GL_ARB_texture_env_dot3",  # GL_DOT3_RGB(A)
    "GL_ARB_texture_mirrored_repeat",  # GL_MIRRORED_REPEAT (app/gl/texture_calls.py)
    "GL_EXT_rescale_normal",  # GL_RESCALE_NORMAL
    "GL_EXT_separate_specular_color",  # GL_LIGHT_MODEL_COLOR_CONTROL
    "GL_EXT_texture_env_add",  # glTexEnv's GL_ADD
    "GL_SGIS_texture_edge_clamp",  # GL_CLAMP_TO_EDGE
    "GL_DATORGRAFIK_phong_shading",  # glShadeModel(PHONG): lighting per fragment
    "GL_DATORGRAFIK_reflect_specular",  # glLightModeli(LIGHT_MODEL_SPECULAR, SPECULAR_REFLECT)
)
# GLSL 1.10/1.20 compatibility source runs behind the emulation's prelude (app/gl/glsl_source.py).
SHADING_LANGUAGE_VERSION: str | None = "1.20"


def strings(driver_info: dict) -> dict[int, bytes]:
    """name -> what glGetString answers, from the core context's own strings."""
    driver = f"{driver_info.get('GL_RENDERER', '?')}, OpenGL {driver_info.get('GL_VERSION', '?')}"
    out = {
        GL["GL_VENDOR"]: VENDOR,
        GL["GL_RENDERER"]: f"{VENDOR} GL 1.x emulation on {driver_info.get('GL_RENDERER', '?')}",
        GL["GL_VERSION"]: f"{VERSION_NUMBER} {VENDOR} (emulated on {driver})",
        GL["GL_EXTENSIONS"]: " ".join(EXTENSIONS),
    }
    if SHADING_LANGUAGE_VERSION is not None:
        out[GL["GL_SHADING_LANGUAGE_VERSION"]] = SHADING_LANGUAGE_VERSION
    return {name: text.encode("ascii", "replace") for name, text in out.items()}


class StringCalls:
    @command(flush=False, compiled=IMMEDIATE)
    def glGetString(self, name) -> bytes | None:
        """Bytes, as PyOpenGL returns them; None and GL_INVALID_ENUM for any other name."""
        text = strings(self.ctx.info).get(name)
        if text is None:
            self.errors.record("GL_INVALID_ENUM", f"glGetString({name})")
        return text
