"""The texturing stage (GL 1.1 §3.8): what of the texture state shapes the shader key, the `#define`s
of the `TEXTURE` block in shaders/fixed_function.glsl, and what a draw binds and uploads for it.

The key reads, with GL_TEXTURE_2D on and the bound texture complete: the environment mode, the
texture's base internal format (which components the environment takes from the texture, GL 1.1
table 3.22), per axis whether GL_CLAMP must be emulated in the shader, and glTexGen's modes for s
and t (app/gl/texgen_state.py). GL_CLAMP samples the
border colour half-way at the edge under GL_LINEAR, which no core wrap mode does: the coordinate
is clamped to [0, 1] in the shader and the sampler clamps to the border. Under GL_NEAREST it picks
the edge texel, as GL_CLAMP_TO_EDGE does, and needs nothing in the shader."""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl import transforms
from app.gl.texture_state import ENV_MODES

GL_TEXTURE_2D, GL_CLAMP, GL_LINEAR = GL["GL_TEXTURE_2D"], GL["GL_CLAMP"], GL["GL_LINEAR"]
GL_NORMALIZE, GL_RESCALE_NORMAL = GL["GL_NORMALIZE"], GL["GL_RESCALE_NORMAL"]
HAS_COLOR = {"rgb", "rgba", "luminance", "luminance_alpha", "intensity"}
HAS_ALPHA = {"rgba", "luminance_alpha", "alpha", "intensity"}


def texture_inputs(state) -> tuple | None:
    """(env mode, base format, clamp s, clamp t, generated s, generated t, normalize), or None where
    no texturing happens."""
    if GL_TEXTURE_2D not in state.enabled:
        return None
    textures = state.textures
    texture = textures.current
    if not texture.complete():
        return None  # GL: as if texturing were disabled (GL 1.1 §3.8.9)
    linear = texture.mag_filter == GL_LINEAR
    if GL_CLAMP in (texture.wrap_s, texture.wrap_t) and texture.min_filter != texture.mag_filter:
        raise NotImplementedError(
            "glTexParameter: GL_CLAMP with different min and mag filters is not supported by the"
            " emulation (GL_CLAMP with both GL_NEAREST or both GL_LINEAR is)"
        )
    generated = textures.texgen.inputs(state.enabled)
    sphere = "sphere" in generated
    if sphere and GL_RESCALE_NORMAL in state.enabled:
        raise NotImplementedError(
            "glTexGen: GL_SPHERE_MAP with GL_RESCALE_NORMAL is not supported by the emulation"
        )
    return (
        ENV_MODES[textures.env_mode],
        texture.base,
        texture.wrap_s == GL_CLAMP and linear,
        texture.wrap_t == GL_CLAMP and linear,
        *generated,
        sphere and GL_NORMALIZE in state.enabled,
    )


def texture_field(inputs: tuple | None, texcoords: bool) -> tuple:
    """The key's `texture` field: () or `texture_inputs`' tuple and whether the texcoord is a uniform."""
    if inputs is None:
        return ()
    mode, base = inputs[0], inputs[1]
    if mode == "decal" and base not in ("rgb", "rgba"):
        raise NotImplementedError(
            f"glTexEnv: GL_DECAL on a {base} texture is not supported by the emulation (GL leaves it "
            "undefined; GL_RGB and GL_RGBA textures are)"
        )
    return (*inputs, not texcoords)


def texture_defines(field: tuple) -> list[tuple[str, str]]:
    if not field:
        return []
    mode, base, clamp_s, clamp_t, gen_s, gen_t, normalize, uniform = field
    out = [("TEXTURE", "1"), (f"TEXTURE_{mode.upper()}", "1")]
    for axis, gen in (("S", gen_s), ("T", gen_t)):
        if gen is not None:
            out += [("TEXGEN", "1"), (f"TEXGEN_{axis}_{gen.upper()}", "1")]
    if "sphere" in (gen_s, gen_t):
        out.append(("TEXGEN_SPHERE", "1"))
    flags = {
        "TEXTURE_HAS_COLOR": base in HAS_COLOR,
        "TEXTURE_HAS_ALPHA": base in HAS_ALPHA,
        "TEXTURE_INTENSITY": base == "intensity",  # GL_ADD and GL_BLEND treat its alpha as a colour
        "TEXTURE_CLAMP_S": clamp_s,
        "TEXTURE_CLAMP_T": clamp_t,
        "TEXCOORD_UNIFORM": uniform,
        "TEXGEN_NORMALIZE": normalize,
    }
    return list(dict.fromkeys(out + [(name, "1") for name, on in flags.items() if on]))


def prepare_draw(program, state, field: tuple) -> None:
    """Bind the texture to unit 0 and write the texture matrix (and the current texture coordinate
    where the vertices do not carry one: display lists and GLUT solids)."""
    if not field:
        return
    state.textures.current.texture.use(0)
    program["u_texture_matrix"].write(transforms.to_gl(state.texture.top, np.float32).tobytes())
    if field[7]:
        program["u_texcoord"].value = tuple(float(v) for v in state.current.texcoord)
    if field[4] is not None or field[5] is not None:
        upload_texgen(program, state)
    if field[0] == "blend" and "u_texture_env_color" in program:  # unused on an alpha texture
        program["u_texture_env_color"].value = state.textures.env_color


def upload_texgen(program, state) -> None:
    """The planes, the modelview and its normal matrix that glTexGen's vertex code reads."""
    texgen = state.textures.texgen
    modelview = state.modelview.top
    for name, value in (
        ("u_texgen_object", np.array(texgen.object_planes, np.float32)),
        ("u_texgen_eye", np.array(texgen.eye_planes, np.float32)),
        ("u_texgen_modelview", transforms.to_gl(modelview, np.float32)),
        ("u_texgen_normal_matrix", np.ascontiguousarray(np.linalg.inv(modelview[:3, :3]), np.float32)),
    ):
        if name in program:
            uniform = program[name]
            if name in ("u_texgen_object", "u_texgen_eye"):
                # A plane array the compiler cut to the planes the variant reads: with only s's
                # plane read (index 0) the array has one element, and two would not fit
                value = value[: uniform.array_length]
            uniform.write(value.tobytes())
