"""Every geometry draw goes through here — the glBegin/glEnd batch, display lists and GLUT meshes:
pick the shader variant for the current state, upload the uniforms that changed, set the
per-fragment state (depth, culling, facing, polygon mode) and draw.

glPolygonMode with different front and back modes draws twice, once per facing, with culling
selecting the faces (core profiles only accept GL_FRONT_AND_BACK)."""

from __future__ import annotations

import moderngl
import numpy as np

from app.gl.batch import BASIC, MODES, WITH_MATERIAL
from app.gl.constants import GL
from app.gl.lighting import shader_key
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


class DrawCalls:
    # --- the glBegin/glEnd batch ---------------------------------------------------------
    def _batch_add(
        self, kind: str, vertices: list, indices: np.ndarray, layout: str = BASIC, clipped=None
    ) -> None:
        """One primitive's vertices (a flat list of floats) and its indices into them, provoking vertex
        last; `clipped`: other indices for when Mesa would clip the draw (smooth GL_QUADS)."""
        batch = self._batch
        if not batch.add((kind, layout), vertices, indices, clipped):
            self._flush()
            batch.add((kind, layout), vertices, indices, clipped)
        if batch.count >= EARLY_DRAW_VERTICES and batch.divisible:
            self._flush()
            self._driver.glFlush()

    def _draw_is_clipped(self, vertices: np.ndarray) -> bool:
        """Whether any vertex lies outside the view volume, which sends Mesa's whole draw through its
        clipping pipeline (-w <= x, y, z <= w in clip coordinates; positions are each layout's first 4)."""
        clip = vertices[:, :4].astype(np.float64) @ self.state.clip_from_object().T
        w = clip[:, 3:4]
        return bool(np.any(np.abs(clip[:, :3]) > w) or np.any(w <= 0))

    def _flush(self) -> None:
        taken = self._batch.take(self._draw_is_clipped)
        if taken is None:
            return
        (kind, layout), vertices, indices = taken
        program = self._geometry_program(layout == WITH_MATERIAL, False, kind)
        index_size = self._stream.upload(vertices, indices, layout)
        self._draw(kind, program, self._stream.array_for(program, layout, index_size), len(indices))

    # --- one draw ------------------------------------------------------------------------
    def _geometry_program(
        self, material_per_vertex: bool, color_uniform: bool, kind: str
    ) -> moderngl.Program:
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
        )
        found = self._programs_by_stamp.get(stamp)
        if found is None:
            if len(self._programs_by_stamp) > 256:  # stamps age: versions only grow
                self._programs_by_stamp.clear()
            key = shader_key(s, material_per_vertex, color_uniform, points)
            found = self._programs_by_stamp[stamp] = (key, self.programs.get(key.variant()))
        key, program = found
        self._keys_used[key] = None
        self._uniforms.upload(program, s, key.lighting, s.color if color_uniform else None)
        return program

    def _draw(self, kind: str, program, vao: moderngl.VertexArray, count: int) -> None:
        s = self.state
        front, back = s.polygon_mode
        culling = GL["GL_CULL_FACE"] in s.enabled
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
    def generated_shaders(self) -> list[tuple[str, str, str]]:
        """(key, vertex source, fragment source) of every geometry program this context has drawn
        with since the last call of `reset_generated_shaders` (or since it was made)."""
        self._flush()
        out = []
        for key in self._keys_used:
            variant = key.variant()
            out.append(
                (
                    repr(key),
                    stage_source(variant, "VERTEX_SHADER"),
                    stage_source(variant, "FRAGMENT_SHADER"),
                )
            )
        return out

    def reset_generated_shaders(self) -> None:
        self._flush()
        self._keys_used.clear()
