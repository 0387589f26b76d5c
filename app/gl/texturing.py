"""The texturing stage (GL 1.1 §3.8, GL 1.3 §3.8.16 for several texture units): what of the texture
state shapes the shader key, the `#define`s of the `TEXTURE` blocks in shaders/fixed_function.glsl,
and what a draw binds and uploads for them.

The key reads, for each unit (app/gl/texture_units.py) with GL_TEXTURE_2D or GL_TEXTURE_1D on and
its bound texture complete: the environment mode, the texture's base internal format (which
components the environment takes from the texture, GL 1.1 table 3.22), per axis whether GL_CLAMP
must be emulated in the shader, glTexGen's modes for s and t (app/gl/texgen_state.py), whether the
texture is 1D and whether a mipmap filter needs Mesa's level of detail (TEXTURE_LOD in the shader). The units apply in order,
each environment taking the one before's result as the fragment's colour. GL_CLAMP samples the
border colour half-way at the edge under GL_LINEAR, which no core wrap mode does: the coordinate
is clamped to [0, 1] in the shader and the sampler clamps to the border. Under GL_NEAREST it picks
the edge texel, as GL_CLAMP_TO_EDGE does, and needs nothing in the shader."""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl import transforms
from app.gl.texture_combine import combine_defines
from app.gl.texture_state import ENV_MODES, MIPMAP_FILTERS
from app.gl.texture_units import UNITS, unit_enables

GL_TEXTURE_2D, GL_CLAMP, GL_LINEAR = GL["GL_TEXTURE_2D"], GL["GL_CLAMP"], GL["GL_LINEAR"]
GL_TEXTURE_1D = GL["GL_TEXTURE_1D"]
GL_NEAREST_MIPMAP_LINEAR = GL["GL_NEAREST_MIPMAP_LINEAR"]
TEXTURE_TARGETS = frozenset((GL_TEXTURE_1D, GL_TEXTURE_2D))  # what makes a unit texture at all
GL_NORMALIZE, GL_RESCALE_NORMAL = GL["GL_NORMALIZE"], GL["GL_RESCALE_NORMAL"]
# The shader's constants for modes, base formats and glTexGen modes (ENV_*, BASE_*, GEN_* there).
ENV_NUMBERS = {"replace": 1, "modulate": 2, "decal": 3, "blend": 4, "add": 5, "combine": 6}
BASE_NUMBERS = {"rgb": 1, "rgba": 2, "luminance": 3, "luminance_alpha": 4, "alpha": 5, "intensity": 6}
GEN_NUMBERS = {None: 0, "object": 1, "eye": 2, "sphere": 3}


def unit_inputs(state, unit: int) -> tuple | None:
    """(env mode, base format, clamp s, clamp t, generated s, generated t, normalize, GL_COMBINE's
    part or None, 1D, mipmapped) of one unit, or None where it does not texture. GL_TEXTURE_2D wins
    over GL_TEXTURE_1D (GL 1.1 §3.8.10); a 1D texture is an image of height 1 sampled at t = 0.5,
    so that only s moves it and picks its level."""
    enabled = unit_enables(state, unit)
    if GL_TEXTURE_2D in enabled:
        one_d = False
    elif GL_TEXTURE_1D in enabled:
        one_d = True
    else:
        return None
    textures = state.textures
    texture = textures.bound_object(unit, one_d)
    if not texture.complete():
        return None  # GL: as if the unit's texturing were disabled (GL 1.1 §3.8.9)
    linear = texture.mag_filter == GL_LINEAR
    if GL_CLAMP in (texture.wrap_s, texture.wrap_t) and texture.min_filter != texture.mag_filter:
        raise NotImplementedError(
            "glTexParameter: GL_CLAMP with different min and mag filters is not supported by the"
            " emulation (GL_CLAMP with both GL_NEAREST or both GL_LINEAR is)"
        )
    settings = textures.units[unit]
    generated = settings.texgen.inputs(enabled)
    sphere = "sphere" in generated
    if sphere and GL_RESCALE_NORMAL in state.enabled:
        raise NotImplementedError(
            "glTexGen: GL_SPHERE_MAP with GL_RESCALE_NORMAL is not supported by the emulation"
        )
    mode = ENV_MODES[settings.env_mode]
    return (
        mode,
        texture.base,
        texture.wrap_s == GL_CLAMP and linear,
        texture.wrap_t == GL_CLAMP and linear and not one_d,
        *generated,
        sphere and GL_NORMALIZE in state.enabled,
        settings.combine.inputs() if mode == "combine" else None,
        one_d,
        # Mesa's rows pair into quads as the emulation's do only in a window of even height
        lod_path(texture.min_filter) if state.height % 2 == 0 else 0,
    )


# How the shader takes Mesa's level of detail (the TEXTURE_LOD block of shaders/fixed_function.glsl):
# 0 not at all (no mipmap filter), LOD_EXPLICIT a lookup at the LOD queried, LOD_BIASED the lookup's
# own LOD biased onto it. An explicit LOD is the cheaper (one query, not two) and gives Mesa's pixels
# under three filters; under GL_NEAREST_MIPMAP_LINEAR its blend of the two levels rounds 1/255 apart
# from Mesa's on every quad, the biased lookup only where the two rows' LODs differ.
LOD_EXPLICIT, LOD_BIASED = 1, 2


def lod_path(min_filter: int) -> int:
    if min_filter not in MIPMAP_FILTERS:
        return 0
    return LOD_BIASED if min_filter == GL_NEAREST_MIPMAP_LINEAR else LOD_EXPLICIT


def texture_inputs(state) -> tuple | None:
    """Each unit's `unit_inputs`, or None where no unit textures. Read per draw: with no texture
    target enabled on any unit (most draws) the answer is None without asking each unit."""
    if state.enabled.isdisjoint(TEXTURE_TARGETS):
        for settings in state.textures.units[1:]:
            if not settings.enabled.isdisjoint(TEXTURE_TARGETS):
                break
        else:
            return None
    units = tuple(unit_inputs(state, unit) for unit in range(UNITS))
    return units if any(u is not None for u in units) else None


def texture_field(inputs: tuple | None, texcoords: bool) -> tuple:
    """The key's `texture` field: () or (each unit's inputs or None, whether the texcoords are uniforms)."""
    if inputs is None:
        return ()
    for unit in inputs:
        if unit is not None and unit[0] == "decal" and unit[1] not in ("rgb", "rgba"):
            raise NotImplementedError(
                f"glTexEnv: GL_DECAL on a {unit[1]} texture is not supported by the emulation (GL "
                "leaves it undefined; GL_RGB and GL_RGBA textures are)"
            )
    return (inputs, not texcoords)


def texture_defines(field: tuple) -> list[tuple[str, str]]:
    if not field:
        return []
    units, uniform = field
    out = [("TEXTURE", "1")]
    modes, flags = [], {"TEXCOORD_UNIFORM": uniform}
    for n, unit in enumerate(units):
        if unit is None:
            continue
        mode, base, clamp_s, clamp_t, gen_s, gen_t, normalize, combine, one_d, mipmapped = unit
        out += [
            (f"TEXTURE{n}", "1"),
            (f"TEXTURE{n}_MODE", str(ENV_NUMBERS[mode])),
            (f"TEXTURE{n}_BASE", str(BASE_NUMBERS[base])),
            (f"TEXTURE{n}_CLAMP_S", "true" if clamp_s else "false"),
            (f"TEXTURE{n}_CLAMP_T", "true" if clamp_t else "false"),
            (f"TEXGEN{n}_S", str(GEN_NUMBERS[gen_s])),
            (f"TEXGEN{n}_T", str(GEN_NUMBERS[gen_t])),
            (f"TEXTURE{n}_1D", "true" if one_d else "false"),
            (f"TEXTURE{n}_LOD", str(mipmapped)),
        ]
        if combine is not None:
            out += combine_defines(n, combine)
        modes.append(mode)
        flags["TEXGEN"] = flags.get("TEXGEN", False) or (gen_s, gen_t) != (None, None)
        flags["TEXGEN_SPHERE"] = flags.get("TEXGEN_SPHERE", False) or "sphere" in (gen_s, gen_t)
        flags["TEXGEN_NORMALIZE"] = flags.get("TEXGEN_NORMALIZE", False) or normalize
        flags["TEXTURE_LOD"] = flags.get("TEXTURE_LOD", False) or bool(mipmapped)
    out += [(f"TEXTURE_{mode.upper()}", "1") for mode in dict.fromkeys(modes)]
    return out + [(name, "1") for name, on in flags.items() if on]


def prepare_draw(program, state, field: tuple) -> None:
    """Bind each unit's texture to its own texture unit and write the texture matrices (and the
    current texture coordinates where the vertices do not carry them: display lists and GLUT solids)."""
    if not field:
        return
    units, uniform = field
    textures = state.textures
    matrices = np.zeros((UNITS, 4, 4), np.float32)
    texgen = False
    for n, unit in enumerate(units):
        if unit is None:
            continue
        textures.bound_object(n, unit[8]).texture.use(n)
        if f"u_texture{n}" in program:  # a later unit may replace all of it: the sampler is then gone
            program[f"u_texture{n}"].value = n
        matrices[n] = transforms.to_gl(textures.units[n].matrix.top, np.float32)
        texgen = texgen or unit[4] is not None or unit[5] is not None
    _write_array(program, "u_texture_matrix", matrices)
    if uniform:
        _write_array(program, "u_texcoord", np.array(state.current.texcoords, np.float32))
    if texgen:
        upload_texgen(program, state)
    if "u_texture_env_color" in program:  # a unit blends, or combines with GL_CONSTANT
        colors = np.array([u.env_color for u in textures.units], np.float32)
        _write_array(program, "u_texture_env_color", colors)
    if "u_texture_combine_scale" in program:
        scales = np.array([u.combine.scales for u in textures.units], np.float32)
        _write_array(program, "u_texture_combine_scale", scales)


def _write_array(program, name: str, values: np.ndarray) -> None:
    """A uniform array's elements, as many as the compiled program kept (it drops unused tails)."""
    if name in program:
        uniform = program[name]
        uniform.write(np.ascontiguousarray(values[: uniform.array_length]).tobytes())


def upload_texgen(program, state) -> None:
    """The planes of every unit, the modelview and its normal matrix that glTexGen's vertex code reads."""
    units = state.textures.units
    modelview = state.modelview.top
    objects = np.array([plane for unit in units for plane in unit.texgen.object_planes], np.float32)
    eyes = np.array([plane for unit in units for plane in unit.texgen.eye_planes], np.float32)
    _write_array(program, "u_texgen_object", objects)
    _write_array(program, "u_texgen_eye", eyes)
    for name, value in (
        ("u_texgen_modelview", transforms.to_gl(modelview, np.float32)),
        ("u_texgen_normal_matrix", np.ascontiguousarray(np.linalg.inv(modelview[:3, :3]), np.float32)),
    ):
        if name in program:
            # With only GL_TEXTURE_GEN_S on, the compiler keeps only the first plane of each array.
            uniform = program[name]
            program[name].write(value.tobytes()[: uniform.array_length * uniform.dimension * 4])
