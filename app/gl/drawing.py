"""Every geometry draw goes through here — the glBegin/glEnd batch, display lists and GLUT meshes:
pick the shader variant for the current state, upload the uniforms that changed, set the
per-fragment state (depth, culling, facing, polygon mode) and draw.

glPolygonMode with different front and back modes draws twice, once per facing, with culling
selecting the faces (core profiles only accept GL_FRONT_AND_BACK)."""

from __future__ import annotations

from dataclasses import dataclass, replace

import moderngl
import numpy as np

from app.enums import GL
from app.gl.batch import BASIC, MODES, WITH_MATERIAL, vertex_array
from app.gl.lighting import shader_key
from app.gl.polygon_edges import corner_flags
from app.gl.primitives import POINTS, TRIANGLES
from app.gl.programs import stage_source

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
# A batch this large is drawn and flushed to the rasteriser at the next glEnd rather than at the
# frame's end: llvmpipe then fills it on its threads while the program's Python makes the next
# vertices, instead of after all of them. Measured on the lecture's immediate 32×32 sphere (2112
# vertices, 512², three interleaved runs): 2.83–3.31 -> 2.76–3.02 ms filling the view and
# 1.76–1.81 -> 1.46–1.56 ms at 64 px across; 512 and 1600 gain less, as each flush's tile loads
# and stores cost more than the overlap brings, or the overlap shrinks.
EARLY_DRAW_VERTICES = 1024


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


class DrawCalls:
    # --- the glBegin/glEnd batch ---------------------------------------------------------
    def _batch_add(
        self, kind: str, vertices: list, indices: np.ndarray, layout: str = BASIC, clipped=None, edges=None
    ) -> None:
        """One primitive's vertices (a flat list of floats) and its indices into them, provoking vertex
        last; `clipped`: other indices for when Mesa would clip the draw (smooth GL_QUADS); `edges`:
        the polygon's edge flags for both (app/gl/polygon_edges.py), where line mode needs them."""
        batch = self._batch
        if not batch.add((kind, layout), vertices, indices, clipped, edges):
            self._flush()
            batch.add((kind, layout), vertices, indices, clipped, edges)
        if batch.count >= EARLY_DRAW_VERTICES and batch.divisible:
            self._flush()
            self._driver.glFlush()

    def _draw_takes_pipeline(self, vertices: np.ndarray) -> bool:
        """Whether Mesa sends the draw through its draw pipeline, which splits quads its own way:
        a face in line or point mode (its unfilled stage), or a vertex to clip."""
        front, back = self.state.polygon_mode
        return front != GL["GL_FILL"] or back != GL["GL_FILL"] or self._draw_is_clipped(vertices)

    def _draw_is_clipped(self, vertices: np.ndarray) -> bool:
        """Whether any vertex lies outside the view volume, which sends Mesa's whole draw through its
        clipping pipeline (-w <= x, y, z <= w in clip coordinates; positions are each layout's first 4)."""
        clip = vertices[:, :4].astype(np.float64) @ self.state.clip_from_object().T
        w = clip[:, 3:4]
        return bool(np.any(np.abs(clip[:, :3]) > w) or np.any(w <= 0))

    def _flush(self) -> None:
        taken = self._batch.take(self._draw_takes_pipeline)
        if taken is None:
            return
        (kind, layout), vertices, indices, edges = taken
        per_vertex = layout == WITH_MATERIAL
        program = self._geometry_program(per_vertex, False, kind)
        index_size = self._stream.upload(vertices, indices, layout)
        outlines = None
        if edges is not None:

            def outlines():
                corners = vertices[indices.reshape(-1)]
                return self._outline_arrays(per_vertex, layout, self.ctx.buffer(corners), corner_flags(edges))

        vao = self._stream.array_for(program, layout, index_size)
        self._draw(kind, program, vao, len(indices), outlines)

    def _outline_arrays(self, per_vertex: bool, layout: str, corners, flags: np.ndarray) -> Outlines:
        """What draws line-mode polygons as their outlines: the geometry-stage program and a vertex
        array over `corners` (a buffer made for this draw, three vertices a triangle) with the edge
        flags beside them."""
        program = self._geometry_program(per_vertex, False, TRIANGLES, polygon_lines=True)
        flag_buffer = self.ctx.buffer(flags)
        vao = vertex_array(self.ctx, program, corners, layout, extra=[(flag_buffer, "1f", "in_edge_flag")])
        return Outlines(program, vao, len(flags), [vao, flag_buffer, corners])

    # --- one draw ------------------------------------------------------------------------
    def _geometry_program(
        self, material_per_vertex: bool, color_uniform: bool, kind: str, polygon_lines: bool = False
    ) -> moderngl.Program:
        """The program for the current state; with `polygon_lines`, its variant with the geometry
        stage that draws polygons as their outlines."""
        s = self.state
        lit = s.lighting
        points = kind == POINTS
        # Everything `shader_key` reads, as versions and a few values: the key and its program are
        # looked up, not rebuilt, while none of it changes (a material value is not in it, only
        # whether shininess is 0, which selects Mesa's quirk).
        stamp = (
            lit.light_version,
            s.shade_model,
            s.point_size if points else None,
            material_per_vertex,
            color_uniform,
            points,
            lit.front.shininess == 0.0,
            lit.back.shininess == 0.0,
            polygon_lines,
        )
        found = self._programs_by_stamp.get(stamp)
        if found is None:
            if len(self._programs_by_stamp) > 256:  # stamps age: versions only grow
                self._programs_by_stamp.clear()
            key = shader_key(s, material_per_vertex, color_uniform, points)
            if polygon_lines:
                key = replace(key, polygon_lines=True)
            found = self._programs_by_stamp[stamp] = (key, self.programs.get(key.variant()))
        key, program = found
        self._keys_used[key] = None
        self._uniforms.upload(program, s, key.lighting, s.color if color_uniform else None)
        return program

    def _draw(self, kind: str, program, vao: moderngl.VertexArray, count: int, outlines=None) -> None:
        """`outlines() -> Outlines`, given where the triangles are polygons' (quads, quad
        strips, polygons): what draws the line-mode faces without the triangulation's diagonals."""
        s = self.state
        front, back = s.polygon_mode
        culling = GL["GL_CULL_FACE"] in s.enabled
        if kind == TRIANGLES and outlines is not None and GL["GL_LINE"] in (front, back):
            drawn = outlines()
            try:
                return self._draw_outlined(vao, count, drawn)
            finally:
                drawn.release()
        if kind != TRIANGLES or front == back:
            self._apply_fragment_state(polygons=True)
            if kind == TRIANGLES:
                self._driver.glPolygonMode(GL["GL_FRONT_AND_BACK"], front)
            vao.render(MODES[kind], vertices=count)
            return
        for mode, keep in ((front, GL["GL_FRONT"]), (back, GL["GL_BACK"])):
            if culling and s.cull_face in (keep, GL["GL_FRONT_AND_BACK"]):
                continue
            self._apply_fragment_state(polygons=True)
            self.ctx.enable(moderngl.CULL_FACE)
            self.ctx.cull_face = "back" if keep == GL["GL_FRONT"] else "front"
            self._driver.glPolygonMode(GL["GL_FRONT_AND_BACK"], mode)
            vao.render(MODES[kind], vertices=count)
        self._driver.glPolygonMode(GL["GL_FRONT_AND_BACK"], GL["GL_FILL"])

    def _draw_outlined(self, vao: moderngl.VertexArray, count: int, drawn: Outlines) -> None:
        """The faces in line mode as their polygons' outlines (one geometry-stage pass for both), the
        others filled or as points, each with culling choosing it; culled faces draw nothing."""
        s = self.state
        culling = GL["GL_CULL_FACE"] in s.enabled
        line_faces = 0
        for bit, (mode, keep) in enumerate(zip(s.polygon_mode, (GL["GL_FRONT"], GL["GL_BACK"]), strict=True)):
            if culling and s.cull_face in (keep, GL["GL_FRONT_AND_BACK"]):
                continue
            if mode == GL["GL_LINE"]:
                line_faces |= 1 << bit
                continue
            self._apply_fragment_state(polygons=True)
            self.ctx.enable(moderngl.CULL_FACE)
            self.ctx.cull_face = "back" if keep == GL["GL_FRONT"] else "front"
            self._driver.glPolygonMode(GL["GL_FRONT_AND_BACK"], mode)
            vao.render(moderngl.TRIANGLES, vertices=count)
        self._driver.glPolygonMode(GL["GL_FRONT_AND_BACK"], GL["GL_FILL"])
        if line_faces:
            drawn.program["u_line_faces"].value = line_faces
            drawn.program["u_front_ccw"].value = s.front_face == GL["GL_CCW"]
            self._apply_fragment_state(polygons=True)  # culling, if on, cannot touch lines
            drawn.vao.render(moderngl.TRIANGLES, vertices=drawn.count)

    def _apply_fragment_state(self, polygons: bool) -> None:
        s, ctx = self.state, self.ctx
        ctx.viewport = s.viewport if polygons else (0, 0, s.width, s.height)
        flags = moderngl.PROGRAM_POINT_SIZE
        if GL["GL_DEPTH_TEST"] in s.enabled:
            flags |= moderngl.DEPTH_TEST
            ctx.depth_func = DEPTH_FUNC_BY_ENUM[s.depth_func]
        if polygons and GL["GL_CULL_FACE"] in s.enabled:
            flags |= moderngl.CULL_FACE
            ctx.cull_face = CULL_FACES[s.cull_face]
        # Facing also picks two-sided lighting's colour (gl_FrontFacing), so it is always set.
        ctx.front_face = "ccw" if s.front_face == GL["GL_CCW"] else "cw"
        ctx.enable_only(flags)
        if polygons:
            self._driver.glLineWidth(s.line_width)
        else:
            self._driver.glPolygonMode(GL["GL_FRONT_AND_BACK"], GL["GL_FILL"])

    # --- what `python -m app shader SCENE` prints ------------------------------------------
    def generated_shaders(self) -> list[tuple[str, str, str, str | None]]:
        """(key, vertex source, fragment source, geometry source or None) of every geometry program
        this context has drawn with since the last call of `reset_generated_shaders` (or since it
        was made)."""
        self._flush()
        out = []
        for key in self._keys_used:
            variant = key.variant()
            out.append(
                (
                    repr(key),
                    stage_source(variant, "VERTEX_SHADER"),
                    stage_source(variant, "FRAGMENT_SHADER"),
                    stage_source(variant, "GEOMETRY_SHADER") if variant.geometry else None,
                )
            )
        return out

    def reset_generated_shaders(self) -> None:
        self._flush()
        self._keys_used.clear()
