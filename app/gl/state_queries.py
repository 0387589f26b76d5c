"""What glGet* and glIsEnabled answer beyond the state tables' own `QUERIES` (app/gl/state_calls.py):
the queries that read a stage rather than `State` (the attribute stacks, display lists, client
arrays), how each value converts to glGetIntegerv's integers, and glIsEnabled of the GL 1.x–2.1
capabilities the emulation does not implement (their initial values: nothing can have changed
them, since glEnable of one raises NotImplementedError).

Conversions, as Mesa's get.c makes them: a colour, a normal or a depth value (`NORMALIZED`) maps
[-1, 1] linearly onto the whole int range (2147483647 · x, truncated); other floats round to the
nearest integer, halves away from zero; glGetBooleanv is "not zero"."""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl.attribute_stack import MAX_DEPTH
from app.gl.client_arrays import COLOR_ARRAY, NORMAL_ARRAY, TEXTURE_COORD_ARRAY, VERTEX_ARRAY
from app.gl.commands import unsupported
from app.gl.display_lists import MAX_LIST_NESTING


def _pointer_query(array: int, attribute: str, default: int):
    def query(gl):
        pointer = gl.client_arrays.pointers.get(array)
        return default if pointer is None else getattr(pointer, attribute)

    return query


def _list_being_compiled(attribute: str):
    def query(gl):
        compiling = gl.lists.compiling or gl.lists.suspended  # glGet runs outside the list
        return 0 if compiling is None else getattr(compiling, attribute)

    return query


def _raster_texcoord(raster) -> np.ndarray:
    if raster.texcoord is None:
        raise unsupported(
            "glGet", "GL_CURRENT_RASTER_TEXTURE_COORDS of a raster position set with glTexGen on"
        )
    return np.array(raster.texcoord, dtype=np.float64)


GL_FLOAT = GL["GL_FLOAT"]
# pname -> the value, read from the namespace.
NAMESPACE_QUERIES = {
    GL["GL_ATTRIB_STACK_DEPTH"]: lambda gl: gl.attributes.depth,
    GL["GL_CLIENT_ATTRIB_STACK_DEPTH"]: lambda gl: gl.client_attributes.depth,
    GL["GL_MAX_ATTRIB_STACK_DEPTH"]: lambda gl: MAX_DEPTH,
    GL["GL_MAX_CLIENT_ATTRIB_STACK_DEPTH"]: lambda gl: MAX_DEPTH,
    GL["GL_TEXTURE_STACK_DEPTH"]: lambda gl: gl.state.texture.depth,
    GL["GL_CURRENT_TEXTURE_COORDS"]: lambda gl: np.array(gl.state.current.texcoord, dtype=np.float64),
    # The masks as far as the 8 stencil bits reach, as Mesa answers them.
    GL["GL_STENCIL_VALUE_MASK"]: lambda gl: gl.state.fragment.stencil_func[2] & 0xFF,
    GL["GL_STENCIL_WRITEMASK"]: lambda gl: gl.state.fragment.stencil_write_mask & 0xFF,
    GL["GL_CURRENT_RASTER_DISTANCE"]: lambda gl: gl.state.raster.distance,
    GL["GL_CURRENT_RASTER_TEXTURE_COORDS"]: lambda gl: _raster_texcoord(gl.state.raster),
    GL["GL_LIST_BASE"]: lambda gl: gl.lists.base,
    GL["GL_LIST_INDEX"]: _list_being_compiled("name"),
    GL["GL_LIST_MODE"]: _list_being_compiled("mode"),
    GL["GL_MAX_LIST_NESTING"]: lambda gl: MAX_LIST_NESTING,
    GL["GL_RGBA_MODE"]: lambda gl: 1,
    GL["GL_INDEX_MODE"]: lambda gl: 0,
    GL["GL_RED_BITS"]: lambda gl: 8,
    GL["GL_GREEN_BITS"]: lambda gl: 8,
    GL["GL_BLUE_BITS"]: lambda gl: 8,
    GL["GL_ALPHA_BITS"]: lambda gl: 8,
    GL["GL_DEPTH_BITS"]: lambda gl: 24,
    GL["GL_VERTEX_ARRAY_SIZE"]: _pointer_query(VERTEX_ARRAY, "size", 4),
    GL["GL_VERTEX_ARRAY_TYPE"]: _pointer_query(VERTEX_ARRAY, "type", GL_FLOAT),
    GL["GL_VERTEX_ARRAY_STRIDE"]: _pointer_query(VERTEX_ARRAY, "stride", 0),
    GL["GL_NORMAL_ARRAY_TYPE"]: _pointer_query(NORMAL_ARRAY, "type", GL_FLOAT),
    GL["GL_NORMAL_ARRAY_STRIDE"]: _pointer_query(NORMAL_ARRAY, "stride", 0),
    GL["GL_COLOR_ARRAY_SIZE"]: _pointer_query(COLOR_ARRAY, "size", 4),
    GL["GL_COLOR_ARRAY_TYPE"]: _pointer_query(COLOR_ARRAY, "type", GL_FLOAT),
    GL["GL_COLOR_ARRAY_STRIDE"]: _pointer_query(COLOR_ARRAY, "stride", 0),
    GL["GL_TEXTURE_COORD_ARRAY_SIZE"]: _pointer_query(TEXTURE_COORD_ARRAY, "size", 4),
    GL["GL_TEXTURE_COORD_ARRAY_TYPE"]: _pointer_query(TEXTURE_COORD_ARRAY, "type", GL_FLOAT),
    GL["GL_TEXTURE_COORD_ARRAY_STRIDE"]: _pointer_query(TEXTURE_COORD_ARRAY, "stride", 0),
}


def _driver_limit(key: str):
    def query(gl):
        value = gl.ctx.info[key]
        return np.array(value, dtype=np.float64) if isinstance(value, tuple) else float(value)

    return query


# Limits the emulation has because its driver has them: what the core context reports (line
# widths and point sizes are drawn by the driver, textures and the viewport are its own).
NAMESPACE_QUERIES.update(
    {
        GL[pname]: _driver_limit(key)
        for pname, key in (
            ("GL_MAX_TEXTURE_SIZE", "GL_MAX_TEXTURE_SIZE"),
            ("GL_MAX_VIEWPORT_DIMS", "GL_MAX_VIEWPORT_DIMS"),
            ("GL_POINT_SIZE_RANGE", "GL_POINT_SIZE_RANGE"),
            ("GL_ALIASED_POINT_SIZE_RANGE", "GL_POINT_SIZE_RANGE"),
            ("GL_POINT_SIZE_GRANULARITY", "GL_POINT_SIZE_GRANULARITY"),
            ("GL_LINE_WIDTH_RANGE", "GL_SMOOTH_LINE_WIDTH_RANGE"),
            ("GL_LINE_WIDTH_GRANULARITY", "GL_SMOOTH_LINE_WIDTH_GRANULARITY"),
            ("GL_ALIASED_LINE_WIDTH_RANGE", "GL_ALIASED_LINE_WIDTH_RANGE"),
            ("GL_SUBPIXEL_BITS", "GL_SUBPIXEL_BITS"),
        )
    }
)
# State the emulation has no call to change (each such call raises NotImplementedError), so it
# keeps GL's initial value; and the buffers it does not have.
CONSTANTS = {
    "GL_EDGE_FLAG": 1.0,  # glEdgeFlag is not emulated
    "GL_AUX_BUFFERS": 0.0,
    "GL_STEREO": 0.0,
    "GL_SAMPLE_BUFFERS": 0.0,
    "GL_SAMPLES": 0.0,
    "GL_ACCUM_RED_BITS": 0.0,
    "GL_ACCUM_GREEN_BITS": 0.0,
    "GL_ACCUM_BLUE_BITS": 0.0,
    "GL_ACCUM_ALPHA_BITS": 0.0,
    "GL_PACK_SWAP_BYTES": 0.0,
    "GL_PACK_LSB_FIRST": 0.0,
    "GL_UNPACK_SWAP_BYTES": 0.0,
    "GL_UNPACK_LSB_FIRST": 0.0,
    "GL_MAP_COLOR": 0.0,  # glPixelTransfer is not emulated
    "GL_MAP_STENCIL": 0.0,
    "GL_INDEX_SHIFT": 0.0,
    "GL_INDEX_OFFSET": 0.0,
    **{f"GL_{c}_SCALE": 1.0 for c in ("RED", "GREEN", "BLUE", "ALPHA", "DEPTH")},
    **{f"GL_{c}_BIAS": 0.0 for c in ("RED", "GREEN", "BLUE", "ALPHA", "DEPTH")},
}
NAMESPACE_QUERIES.update({GL[name]: (lambda v: lambda gl: v)(value) for name, value in CONSTANTS.items()})

# The pnames whose integer query maps [-1, 1] onto the int range (Mesa's TYPE_FLOATN, TYPE_DOUBLEN).
NORMALIZED = {
    GL[name]
    for name in (
        "GL_CURRENT_COLOR",
        "GL_CURRENT_NORMAL",
        "GL_CURRENT_RASTER_COLOR",
        "GL_COLOR_CLEAR_VALUE",
        "GL_DEPTH_CLEAR_VALUE",
        "GL_DEPTH_RANGE",
        "GL_FOG_COLOR",
        "GL_LIGHT_MODEL_AMBIENT",
        "GL_BLEND_COLOR",
        "GL_ALPHA_TEST_REF",
        "GL_MODELVIEW_MATRIX",
        "GL_PROJECTION_MATRIX",
        "GL_TEXTURE_MATRIX",
    )
}

# GL 1.x–2.1 capabilities the emulation does not implement, and their initial values.
UNIMPLEMENTED_CAPS = {GL[name]: False for name in (
    "GL_POINT_SMOOTH", "GL_LINE_SMOOTH", "GL_LINE_STIPPLE", "GL_POLYGON_SMOOTH", "GL_INDEX_LOGIC_OP",
    "GL_AUTO_NORMAL", "GL_TEXTURE_1D", "GL_TEXTURE_3D", "GL_TEXTURE_CUBE_MAP", "GL_TEXTURE_GEN_R",
    "GL_TEXTURE_GEN_Q", "GL_COLOR_SUM", "GL_POINT_SPRITE", "GL_VERTEX_PROGRAM_POINT_SIZE",
    "GL_SAMPLE_ALPHA_TO_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE", "GL_SAMPLE_COVERAGE", "GL_INDEX_ARRAY",
    "GL_EDGE_FLAG_ARRAY", "GL_FOG_COORD_ARRAY", "GL_SECONDARY_COLOR_ARRAY",
    *(f"GL_MAP{n}_{what}" for n in (1, 2) for what in (
        "VERTEX_3", "VERTEX_4", "INDEX", "COLOR_4", "NORMAL",
        "TEXTURE_COORD_1", "TEXTURE_COORD_2", "TEXTURE_COORD_3", "TEXTURE_COORD_4",
    )),
)}  # fmt: skip
# Multisampling starts enabled (GL 2.1 §3.2.1); it changes nothing with one sample a pixel.
UNIMPLEMENTED_CAPS[GL["GL_MULTISAMPLE"]] = True


def to_integers(pname: int, value):
    """glGetIntegerv's answer for a value of glGetDoublev's."""
    array = np.asarray(value, dtype=np.float64)
    if pname in NORMALIZED:
        out = np.trunc(array * 2147483647.0)
    else:
        out = np.where(array >= 0.0, np.floor(array + 0.5), np.ceil(array - 0.5))
    # Out of range, C's float-to-int conversion gives INT_MIN on the machines Mesa runs on
    # (measured: a projection matrix's 1.67 reads -2147483648).
    out = np.where((out > 2147483647.0) | (out < -2147483648.0), -2147483648.0, out).astype(np.int32)
    return out if isinstance(value, np.ndarray) else np.int32(out)
