"""glClear, glEnable and friends, glShadeModel, point and line size, glGet*, glGetError."""

from __future__ import annotations

import numpy as np

from app.enums import GL, extensions
from app.gl import transforms
from app.gl.client_arrays import ARRAYS as CLIENT_ARRAYS
from app.gl.clip_planes import CLIP_PLANE_CAPS, MAX_CLIP_PLANES
from app.gl.commands import IMMEDIATE, command, unsupported
from app.gl.evaluator_state import EVALUATOR_CAPS, EVALUATOR_QUERIES
from app.gl.fragment_ops import FRAGMENT_CAPS
from app.gl.glsl_objects import GLSL_QUERIES
from app.gl.glu_nurbs_calls import NURBS_CAPS
from app.gl.lighting import LIGHTING_CAPABILITIES
from app.gl.line_stipple import LINE_STIPPLE_CAPS, LINE_STIPPLE_QUERIES
from app.gl.state_queries import NAMESPACE_QUERIES, UNIMPLEMENTED_CAPS, to_integers
from app.gl.texture_units import UNIT_QUERIES, enables_for

# Capabilities the emulation implements.
CAPABILITIES = {
    GL["GL_DEPTH_TEST"],
    GL["GL_CULL_FACE"],
    GL["GL_TEXTURE_2D"],
    GL["GL_TEXTURE_1D"],
    GL["GL_TEXTURE_GEN_S"],
    GL["GL_TEXTURE_GEN_T"],
    GL["GL_FOG"],
    GL["GL_DITHER"],  # kept for glIsEnabled and the attribute stacks; no effect on 8-bit colour
    *FRAGMENT_CAPS,
    *CLIP_PLANE_CAPS,
    *LIGHTING_CAPABILITIES,
    *EVALUATOR_CAPS,
    *LINE_STIPPLE_CAPS,
    *NURBS_CAPS,
}
FACES = (GL["GL_FRONT"], GL["GL_BACK"], GL["GL_FRONT_AND_BACK"])
POLYGON_MODES = (GL["GL_FILL"], GL["GL_LINE"], GL["GL_POINT"])
DEPTH_FUNCS = {
    GL[f"GL_{n}"] for n in ("NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS")
}


def _raster_color(s) -> np.ndarray:
    if s.raster.lit:  # GL lit it; the emulation keeps the unlit colour (app/gl/state.py)
        raise unsupported("glGet", "GL_CURRENT_RASTER_COLOR of a raster position set with GL_LIGHTING on")
    return np.array(s.raster.color)


# glGet* answers: pname -> the value from the state (built once, not per call).
QUERIES = {
    GL["GL_MODELVIEW_MATRIX"]: lambda s: transforms.to_gl(s.modelview.top, np.float64),
    GL["GL_PROJECTION_MATRIX"]: lambda s: transforms.to_gl(s.projection.top, np.float64),
    GL["GL_TEXTURE_MATRIX"]: lambda s: transforms.to_gl(s.texture.top, np.float64),
    GL["GL_TEXTURE_BINDING_2D"]: lambda s: s.textures.bound,
    GL["GL_TEXTURE_BINDING_1D"]: lambda s: s.textures.bound_1d,
    GL["GL_VIEWPORT"]: lambda s: np.array(s.viewport, dtype=np.float64),
    GL["GL_DEPTH_RANGE"]: lambda s: np.array(s.depth_range),
    GL["GL_CURRENT_COLOR"]: lambda s: np.array(s.current.color),
    GL["GL_CURRENT_NORMAL"]: lambda s: np.array(s.current.normal),
    GL["GL_COLOR_CLEAR_VALUE"]: lambda s: np.array(s.clear_color),
    GL["GL_DEPTH_CLEAR_VALUE"]: lambda s: s.clear_depth,
    GL["GL_CURRENT_RASTER_POSITION"]: lambda s: np.array(s.raster.window + (s.raster.clip_w,)),
    GL["GL_CURRENT_RASTER_POSITION_VALID"]: lambda s: float(s.raster.valid),
    GL["GL_CURRENT_RASTER_COLOR"]: lambda s: _raster_color(s),
    GL["GL_MATRIX_MODE"]: lambda s: s.matrix_mode,
    GL["GL_MODELVIEW_STACK_DEPTH"]: lambda s: s.modelview.depth,
    GL["GL_PROJECTION_STACK_DEPTH"]: lambda s: s.projection.depth,
    GL["GL_MAX_MODELVIEW_STACK_DEPTH"]: lambda s: s.modelview.max_depth,
    GL["GL_MAX_PROJECTION_STACK_DEPTH"]: lambda s: s.projection.max_depth,
    GL["GL_MAX_TEXTURE_STACK_DEPTH"]: lambda s: s.texture.max_depth,
    GL["GL_SHADE_MODEL"]: lambda s: s.shade_model,
    GL["GL_POINT_SIZE"]: lambda s: s.point_size,
    GL["GL_LINE_WIDTH"]: lambda s: s.line_width,
    GL["GL_ZOOM_X"]: lambda s: s.zoom[0],
    GL["GL_ZOOM_Y"]: lambda s: s.zoom[1],
    GL["GL_DEPTH_FUNC"]: lambda s: s.depth_func,
    GL["GL_FRONT_FACE"]: lambda s: s.front_face,
    GL["GL_CULL_FACE_MODE"]: lambda s: s.cull_face,
    GL["GL_POLYGON_MODE"]: lambda s: np.array(s.polygon_mode, dtype=np.float64),
    GL["GL_LIGHT_MODEL_AMBIENT"]: lambda s: np.array(s.lighting.model_ambient),
    GL["GL_LIGHT_MODEL_TWO_SIDE"]: lambda s: float(s.lighting.two_side),
    GL["GL_LIGHT_MODEL_LOCAL_VIEWER"]: lambda s: float(s.lighting.local_viewer),
    GL["GL_LIGHT_MODEL_COLOR_CONTROL"]: lambda s: (
        GL["GL_SEPARATE_SPECULAR_COLOR"] if s.lighting.separate_specular else GL["GL_SINGLE_COLOR"]
    ),
    GL["GL_COLOR_MATERIAL_FACE"]: lambda s: s.lighting.color_material_face,
    GL["GL_COLOR_MATERIAL_PARAMETER"]: lambda s: s.lighting.color_material_mode,
    GL["GL_MAX_LIGHTS"]: lambda s: 8,
    GL["GL_FOG_MODE"]: lambda s: s.fog.mode,
    GL["GL_FOG_DENSITY"]: lambda s: s.fog.density,
    GL["GL_FOG_START"]: lambda s: s.fog.start,
    GL["GL_FOG_END"]: lambda s: s.fog.end,
    GL["GL_FOG_INDEX"]: lambda s: s.fog.index,
    GL["GL_FOG_COLOR"]: lambda s: np.array(s.fog.color),
    GL["GL_FOG_COORD_SRC"]: lambda s: GL["GL_FRAGMENT_DEPTH"],
    GL["GL_MAX_CLIP_PLANES"]: lambda s: MAX_CLIP_PLANES,
    **UNIT_QUERIES,
    GL["GL_BLEND_SRC"]: lambda s: s.fragment.blend_src[0],
    GL["GL_BLEND_DST"]: lambda s: s.fragment.blend_dst[0],
    GL["GL_ALPHA_TEST_FUNC"]: lambda s: s.fragment.alpha_func,
    GL["GL_ALPHA_TEST_REF"]: lambda s: s.fragment.alpha_ref,
    GL["GL_BLEND_SRC_RGB"]: lambda s: s.fragment.blend_src[0],
    GL["GL_BLEND_SRC_ALPHA"]: lambda s: s.fragment.blend_src[1],
    GL["GL_BLEND_DST_RGB"]: lambda s: s.fragment.blend_dst[0],
    GL["GL_BLEND_DST_ALPHA"]: lambda s: s.fragment.blend_dst[1],
    GL["GL_BLEND_EQUATION_RGB"]: lambda s: s.fragment.blend_equation[0],
    GL["GL_BLEND_EQUATION_ALPHA"]: lambda s: s.fragment.blend_equation[1],
    GL["GL_BLEND_COLOR"]: lambda s: np.array(s.fragment.blend_color),
    GL["GL_SCISSOR_BOX"]: lambda s: np.array(
        s.fragment.scissor or (0, 0, s.width, s.height), dtype=np.float64
    ),
    GL["GL_COLOR_WRITEMASK"]: lambda s: np.array(s.fragment.color_mask, dtype=np.float64),
    GL["GL_DEPTH_WRITEMASK"]: lambda s: float(s.fragment.depth_mask),
    GL["GL_LOGIC_OP_MODE"]: lambda s: s.fragment.logic_op,
    GL["GL_STENCIL_FUNC"]: lambda s: s.fragment.stencil_func[0],
    GL["GL_STENCIL_REF"]: lambda s: s.fragment.stencil_func[1],
    GL["GL_STENCIL_FAIL"]: lambda s: s.fragment.stencil_ops[0],
    GL["GL_STENCIL_PASS_DEPTH_FAIL"]: lambda s: s.fragment.stencil_ops[1],
    GL["GL_STENCIL_PASS_DEPTH_PASS"]: lambda s: s.fragment.stencil_ops[2],
    GL["GL_STENCIL_CLEAR_VALUE"]: lambda s: s.fragment.clear_stencil,
    GL["GL_STENCIL_BITS"]: lambda s: 8,
    GL["GL_POLYGON_OFFSET_FACTOR"]: lambda s: s.fragment.polygon_offset[0],
    GL["GL_POLYGON_OFFSET_UNITS"]: lambda s: s.fragment.polygon_offset[1],
}
QUERIES.update(
    {
        GL[f"GL_{name}_HINT"]: (lambda target: lambda s: s.hints.get(target, GL["GL_DONT_CARE"]))(
            GL[f"GL_{name}_HINT"]
        )
        for name in ("PERSPECTIVE_CORRECTION", "POINT_SMOOTH", "LINE_SMOOTH", "POLYGON_SMOOTH", "FOG")
    }
)
QUERIES.update(EVALUATOR_QUERIES)

QUERIES.update(LINE_STIPPLE_QUERIES)
QUERIES.update(GLSL_QUERIES)


def _pixel_store_query(direction: str, name: str):
    return lambda s: getattr(getattr(s, direction.lower()), name.lower())


QUERIES.update(
    {
        GL[f"GL_{direction}_{name}"]: _pixel_store_query(direction, name)
        for direction in ("PACK", "UNPACK")
        for name in ("ALIGNMENT", "ROW_LENGTH", "SKIP_PIXELS", "SKIP_ROWS")
    }
)


class StateCalls:
    capabilities = CAPABILITIES
    shade_models = (GL["GL_FLAT"], GL["GL_SMOOTH"], extensions.PHONG)

    @command()
    def glClearColor(self, r, g, b, a) -> None:
        self.state.clear_color = tuple(min(max(float(v), 0.0), 1.0) for v in (r, g, b, a))

    @command()
    def glClearDepth(self, depth) -> None:
        self.state.clear_depth = min(max(float(depth), 0.0), 1.0)

    glClearDepthf = glClearDepth

    @command()
    def glClear(self, mask) -> None:
        color, depth = bool(mask & GL["GL_COLOR_BUFFER_BIT"]), bool(mask & GL["GL_DEPTH_BUFFER_BIT"])
        if mask & ~(GL["GL_COLOR_BUFFER_BIT"] | GL["GL_DEPTH_BUFFER_BIT"] | GL["GL_STENCIL_BUFFER_BIT"]):
            return self.errors.record("GL_INVALID_VALUE", f"glClear mask {mask:#x}")
        if self.render_mode.mode != GL["GL_RENDER"]:  # Mesa clears in GL_RENDER only (main/clear.c)
            return
        ops = self.state.fragment
        scissor = (ops.scissor or (0, 0, *self.size)) if GL["GL_SCISSOR_TEST"] in self.state.enabled else None
        depth = depth and ops.depth_mask
        if mask & GL["GL_STENCIL_BUFFER_BIT"]:
            if depth and scissor is None and ops.stencil_write_mask & 0xFF == 0xFF:
                # the whole stencil buffer to one value: cleared with the depth, below, in one clear
                self.framebuffer.stencil_value = ops.clear_stencil & 0xFF
            else:
                self.framebuffer.clear_stencil(ops.clear_stencil, ops.stencil_write_mask, scissor)
                self.draw.fragment_ops.forget()  # the driver's stencil write mask was the clear's
        if color or depth:
            color_mask = ops.color_mask if color else (False,) * 4
            self.framebuffer.clear(color_mask, depth, self.state, scissor)

    @command()
    def glEnable(self, cap) -> None:
        self._set_capability("glEnable", cap, True)

    @command()
    def glDisable(self, cap) -> None:
        self._set_capability("glDisable", cap, False)

    def _set_capability(self, function: str, cap, on: bool) -> None:
        if cap not in self.capabilities:
            if cap in GL.values():
                raise unsupported(function, f"capability {cap}")
            return self.errors.record("GL_INVALID_ENUM", f"{function}({cap})")
        if cap in LIGHTING_CAPABILITIES:
            if cap == GL["GL_COLOR_MATERIAL"] and not on and cap in self.state.enabled:
                self.state.lighting.take_tracked_color(self.state.current.color)  # it keeps the last one
            self.state.lighting.touch()  # which lights are uploaded, and in what order
        enabled = enables_for(self.state, cap)  # a texture capability: the active unit's
        (enabled.add if on else enabled.discard)(int(cap))

    @command()
    def glFrontFace(self, mode) -> None:
        if mode not in (GL["GL_CW"], GL["GL_CCW"]):
            return self.errors.record("GL_INVALID_ENUM", f"glFrontFace({mode})")
        self.state.front_face = int(mode)

    @command()
    def glCullFace(self, mode) -> None:
        if mode not in FACES:
            return self.errors.record("GL_INVALID_ENUM", f"glCullFace({mode})")
        self.state.cull_face = int(mode)

    @command()
    def glPolygonMode(self, face, mode) -> None:
        if face not in FACES or mode not in POLYGON_MODES:
            return self.errors.record("GL_INVALID_ENUM", f"glPolygonMode({face}, {mode})")
        front, back = self.state.polygon_mode
        if face != GL["GL_BACK"]:
            front = int(mode)
        if face != GL["GL_FRONT"]:
            back = int(mode)
        self.state.polygon_mode = (front, back)

    @command(flush=False, compiled=IMMEDIATE)
    def glIsEnabled(self, cap) -> bool:
        if cap in CLIENT_ARRAYS:  # vertex arrays: client state (app/gl/client_arrays.py)
            return self.client_arrays.is_enabled(int(cap), self.state.textures.client_active)
        if cap in self.capabilities:
            return int(cap) in enables_for(self.state, cap)
        if cap in UNIMPLEMENTED_CAPS:  # never changed: glEnable of one raises
            return UNIMPLEMENTED_CAPS[cap]
        self.errors.record("GL_INVALID_ENUM", f"glIsEnabled({cap})")
        return False

    @command()
    def glDepthFunc(self, func) -> None:
        if func not in DEPTH_FUNCS:
            return self.errors.record("GL_INVALID_ENUM", f"glDepthFunc({func})")
        self.state.depth_func = int(func)

    @command()
    def glShadeModel(self, mode) -> None:
        if mode not in self.shade_models:
            return self.errors.record("GL_INVALID_ENUM", f"glShadeModel({mode})")
        self.state.shade_model = int(mode)

    @command()
    def glPointSize(self, size) -> None:
        if size <= 0:
            return self.errors.record("GL_INVALID_VALUE", "glPointSize must be positive")
        self.state.point_size = float(size)

    @command()
    def glLineWidth(self, width) -> None:
        if width <= 0:
            return self.errors.record("GL_INVALID_VALUE", "glLineWidth must be positive")
        self.state.line_width = float(width)

    @command(compiled=IMMEDIATE)
    def glFlush(self) -> None:
        self.driver.glFlush()  # moderngl has no flush of its own
        self.draw.flushed()

    @command(compiled=IMMEDIATE)
    def glFinish(self) -> None:
        self.ctx.finish()
        self.draw.flushed()

    def glGetError(self) -> int:
        # Between glBegin and glEnd Mesa answers 0 and records GL_INVALID_OPERATION for the call
        # itself, keeping an error already pending (measured: tests/gl/test_error_model.py), so
        # `while glGetError(): pass` ends there too.
        if self.assembly.mode is not None:
            self.errors.record("GL_INVALID_OPERATION", "glGetError between glBegin and glEnd")
            return 0
        return self.errors.take()

    # --- glGet* ----------------------------------------------------------------------
    def _query(self, function: str, pname) -> np.ndarray | float | None:
        """The value as glGetDoublev gives it; None (and GL_INVALID_ENUM) for a number that is no
        GL enum; a GL enum the emulation does not answer raises NotImplementedError."""
        if pname in self.capabilities:
            return float(int(pname) in enables_for(self.state, pname))
        if pname in CLIENT_ARRAYS:
            return float(self.client_arrays.is_enabled(int(pname), self.state.textures.client_active))
        query = QUERIES.get(pname)
        if query is not None:
            return query(self.state)
        query = NAMESPACE_QUERIES.get(pname)
        if query is not None:
            return query(self)
        if pname in UNIMPLEMENTED_CAPS:
            return float(UNIMPLEMENTED_CAPS[pname])
        if pname in GL.values():
            raise unsupported(function, f"pname {pname}")
        self.errors.record("GL_INVALID_ENUM", f"{function}({pname})")
        return None

    @command(flush=False, compiled=IMMEDIATE)
    def glGetDoublev(self, pname):
        value = self._query("glGetDoublev", pname)
        if value is None or isinstance(value, np.ndarray):
            return value
        return np.float64(value)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetFloatv(self, pname):
        value = self._query("glGetFloatv", pname)
        if value is None:
            return None
        return value.astype(np.float32) if isinstance(value, np.ndarray) else np.float32(value)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetIntegerv(self, pname):
        value = self._query("glGetIntegerv", pname)
        return None if value is None else to_integers(int(pname), value)

    @command(flush=False, compiled=IMMEDIATE)
    def glGetBooleanv(self, pname):
        value = self._query("glGetBooleanv", pname)
        if value is None:
            return None
        return (value != 0).astype(np.uint8) if isinstance(value, np.ndarray) else np.uint8(value != 0)
