"""The draw stage: every geometry draw goes through here — the glBegin/glEnd batch, display lists and
GLUT meshes. `program` picks the shader variant for the current state (app/gl/program_selection.py)
and uploads the uniforms that changed (app/gl/lighting_uniforms.py); `draw` sets the per-fragment
state (depth, culling, facing, polygon mode) and draws.

glPolygonMode with different front and back modes draws twice, once per facing, with culling
selecting the faces (core profiles only accept GL_FRONT_AND_BACK). Quads and polygons in line mode
are drawn by a geometry-stage variant that leaves out their triangulation's diagonals (`Outlines`)."""

from __future__ import annotations

from dataclasses import dataclass

import moderngl

from app.enums import GL
from app.gl.batch import MODES, vertex_array
from app.gl.clip_planes import CLIP_PLANE_CAPS
from app.gl.commands import unsupported
from app.gl.fragment_ops import FragmentOpsDriver
from app.gl.glsl_drawing import user_program
from app.gl.lighting_uniforms import UniformCache
from app.gl.line_stipple import stipple_on
from app.gl.primitives import LINES, TRIANGLES
from app.gl.program_selection import ProgramSelection
from app.gl.shader_key import DrawShape
from app.gl.texturing import prepare_draw

# With this many vertices drawn since the last flush (draws' index counts), the next draw first
# hands the queued work to llvmpipe's rasteriser threads (glFlush): they fill in the frame's first
# objects while the program's Python issues the next, instead of after all of them. Measured, nine
# lit fogged gluSpheres of 720 triangles (1,230–2,160 indices a draw once their hidden faces are
# left out): 0.99 -> 0.68 × Mesa's time at 2,048, 0.82 × at 4,096, 0.90 × at 8,192. A flush costs
# a wake-up of the threads, so it waits for this much work, and it comes before a draw, never
# after the frame's last one, where nothing would overlap it.
FLUSH_AFTER_VERTICES = 2048
DEPTH_FUNCS = {
    "NEVER": "0",
    "LESS": "<",
    "EQUAL": "==",
    "LEQUAL": "<=",
    "GREATER": ">",
    "NOTEQUAL": "!=",
    "GEQUAL": ">=",
    "ALWAYS": "1",
}
DEPTH_FUNC_BY_ENUM = {GL[f"GL_{name}"]: symbol for name, symbol in DEPTH_FUNCS.items()}
CULL_FACES = {GL["GL_FRONT"]: "front", GL["GL_BACK"]: "back", GL["GL_FRONT_AND_BACK"]: "front_and_back"}
GL_FRONT, GL_BACK, GL_LINE, GL_FILL = GL["GL_FRONT"], GL["GL_BACK"], GL["GL_LINE"], GL["GL_FILL"]
GL_FRONT_AND_BACK, GL_CULL_FACE = GL["GL_FRONT_AND_BACK"], GL["GL_CULL_FACE"]
GL_POLYGON_STIPPLE, GL_POINT = GL["GL_POLYGON_STIPPLE"], GL["GL_POINT"]
GL_STENCIL_TEST = GL["GL_STENCIL_TEST"]


@dataclass
class Outlines:
    """A geometry-stage program drawing polygons' outlines, its vertex array and vertex count, and
    the GL objects made for this one draw."""

    program: moderngl.Program
    vao: moderngl.VertexArray
    count: int
    owned: list

    def release(self) -> None:
        for item in self.owned:
            item.release()


class Draw:
    def __init__(self, ctx: moderngl.Context, driver, state, selection: ProgramSelection) -> None:
        self.ctx = ctx
        self.driver = driver
        self.state = state
        self.selection = selection
        self.uniforms = UniformCache()
        self.fragment_ops = FragmentOpsDriver(ctx, driver)
        self.queued = 0  # vertices drawn since the work last went to the rasteriser
        self.framebuffer = None  # whose stencil content a stencil-tested draw makes unknown

    def program(self, shape: DrawShape) -> moderngl.Program:
        """The program for `shape` in the current state, its uniforms brought up to date."""
        if self.state.glsl_program is not None:  # glUseProgram: the program's, not ours
            return user_program(self.ctx, self.state, shape)
        key, program = self.selection.select(self.state, shape)
        color = self.state.current.color if shape.color_uniform else None
        self.uniforms.upload(program, self.state, key.lighting, color)
        prepare_draw(program, self.state, key.texture)
        return program

    def outlines(self, shape: DrawShape, layout: str, corners, flags) -> Outlines:
        """What draws line-mode polygons as their outlines: the geometry-stage program and a vertex
        array over `corners` (a buffer made for this draw, three vertices a triangle) with the edge
        flags (one float a corner) beside them."""
        if any(cap in self.state.enabled for cap in CLIP_PLANE_CAPS):
            # GL draws the edges clipping adds to a polygon in line mode; the geometry stage sees
            # only the polygon's own edges, before clipping.
            raise unsupported("glPolygonMode", "GL_LINE on quads or polygons with a clip plane enabled")
        program = self.program(shape._replace(kind=TRIANGLES, polygon_lines=True))
        flag_buffer = self.ctx.buffer(flags)
        vao = vertex_array(self.ctx, program, corners, layout, extra=[(flag_buffer, "1f", "in_edge_flag")])
        return Outlines(program, vao, len(flags), [vao, flag_buffer, corners])

    def draw(
        self, kind: str, vao: moderngl.VertexArray, count: int, outlines=None, stippled: bool = False
    ) -> None:
        """`outlines() -> Outlines`, given where the triangles are polygons' (quads, quad
        strips, polygons): what draws the line-mode faces without the triangulation's diagonals.
        `stippled`: the lines are already GL_LINE_STIPPLE's pieces (app/gl/line_stipple.py)."""
        if self.queued >= FLUSH_AFTER_VERTICES:
            self.flushed()
            self.driver.glFlush()
        self._draw(kind, vao, count, outlines, stippled)
        self.queued += count

    def flushed(self) -> None:
        """The queued draws went to the rasteriser (a glFlush, or the frame's end)."""
        self.queued = 0

    def _draw(self, kind: str, vao: moderngl.VertexArray, count: int, outlines, stippled: bool) -> None:
        s = self.state
        front, back = s.polygon_mode
        if (
            stipple_on(s)
            and not stippled
            and (kind == LINES or kind == TRIANGLES and GL_LINE in (front, back))
        ):
            # Lines and outlines reach here cut into pieces from the batch, lists and wire solids.
            what = "these lines" if kind == LINES else "GLUT solids in GL_LINE mode"
            raise unsupported("glEnable", f"GL_LINE_STIPPLE on {what}")
        culling = GL_CULL_FACE in s.enabled
        if (
            kind == TRIANGLES
            and front != back
            and GL_FILL in (front, back)
            and GL_POLYGON_STIPPLE in s.enabled
        ):
            # One program draws both passes; it would stipple the outlines or points too.
            raise unsupported("glPolygonMode", "front and back in different modes with GL_POLYGON_STIPPLE")
        if kind == TRIANGLES and outlines is not None and GL_LINE in (front, back):
            drawn = outlines()
            try:
                return self._draw_outlined(vao, count, drawn)
            finally:
                drawn.release()
        if kind != TRIANGLES or front == back:
            self.fragment_state(polygons=True)
            if kind == TRIANGLES:
                self.fragment_ops.polygon_mode(front)
            vao.render(MODES[kind], vertices=count)
            return
        for mode, keep in ((front, GL_FRONT), (back, GL_BACK)):
            if culling and s.cull_face in (keep, GL_FRONT_AND_BACK):
                continue
            self.fragment_state(polygons=True)
            self.ctx.enable(moderngl.CULL_FACE)
            self.ctx.cull_face = "back" if keep == GL_FRONT else "front"
            self.fragment_ops.polygon_mode(mode)
            vao.render(MODES[kind], vertices=count)
        self.fragment_ops.polygon_mode(GL_FILL)

    def _draw_outlined(self, vao: moderngl.VertexArray, count: int, drawn: Outlines) -> None:
        """The faces in line mode as their polygons' outlines (one geometry-stage pass for both), the
        others filled or as points, each with culling choosing it; culled faces draw nothing."""
        s = self.state
        culling = GL_CULL_FACE in s.enabled
        line_faces = 0
        for bit, (mode, keep) in enumerate(zip(s.polygon_mode, (GL_FRONT, GL_BACK), strict=True)):
            if culling and s.cull_face in (keep, GL_FRONT_AND_BACK):
                continue
            if mode == GL_LINE:
                line_faces |= 1 << bit
                continue
            self.fragment_state(polygons=True)
            self.ctx.enable(moderngl.CULL_FACE)
            self.ctx.cull_face = "back" if keep == GL_FRONT else "front"
            self.fragment_ops.polygon_mode(mode)
            vao.render(moderngl.TRIANGLES, vertices=count)
        self.fragment_ops.polygon_mode(GL_FILL)
        if line_faces:
            drawn.program["u_line_faces"].value = line_faces
            drawn.program["u_front_ccw"].value = s.front_face == GL["GL_CCW"]
            self.fragment_state(polygons=True)  # culling, if on, cannot touch lines
            drawn.vao.render(moderngl.TRIANGLES, vertices=drawn.count)

    def fragment_state(self, polygons: bool) -> None:
        """Depth test, culling, facing and the per-fragment operations for geometry (`polygons`),
        or for a pixel rectangle (the whole window, fill mode, no culling, no polygon offset)."""
        s, ctx = self.state, self.ctx
        ctx.viewport = s.viewport if polygons else (0, 0, s.width, s.height)
        flags = moderngl.PROGRAM_POINT_SIZE
        if s.glsl_program is not None and polygons:
            # A GLSL program's points have glPointSize's size: GL ignores the program's gl_PointSize
            # without GL_VERTEX_PROGRAM_POINT_SIZE (which the emulation does not offer).
            flags, ctx.point_size = 0, s.point_size
        elif polygons and GL_POINT in s.polygon_mode:
            # The fixed-function shader writes gl_PointSize for points only (its POINT_SNAP); polygons
            # rasterised as points take glPointSize's size from the context instead.
            flags, ctx.point_size = 0, s.point_size
        if GL["GL_DEPTH_TEST"] in s.enabled:
            flags |= moderngl.DEPTH_TEST
            ctx.depth_func = DEPTH_FUNC_BY_ENUM[s.depth_func]
        if GL_STENCIL_TEST in s.enabled and self.framebuffer is not None:
            self.framebuffer.stencil_value = None  # the draw may write it (app/gl/framebuffer.py)
        if polygons and GL_CULL_FACE in s.enabled:
            flags |= moderngl.CULL_FACE
            ctx.cull_face = CULL_FACES[s.cull_face]
        # Facing also picks two-sided lighting's colour (gl_FrontFacing), so it is always set.
        ctx.front_face = "ccw" if s.front_face == GL["GL_CCW"] else "cw"
        ctx.enable_only(flags | self.fragment_ops.flags(s))
        self.fragment_ops.apply(s, polygons)
        if polygons:
            self.fragment_ops.line_width(s.line_width)
        else:
            self.fragment_ops.polygon_mode(GL_FILL)

    def release(self) -> None:
        self.uniforms.clear()
        self.selection.release()
