"""The batch stage, immediate mode's sink for assembled primitives (app/gl/assembly.py): primitives
of one kind and layout collect in a `Batch` (app/gl/batch.py) and go to the draw stage
(app/gl/drawing.py) as one draw when state that a draw needs changes (every state-changing entry
point flushes first, app/gl/commands.py), at read-back, or early when the batch is large.

A batch this large is drawn and flushed to the rasteriser at the next glEnd rather than at the
frame's end: llvmpipe then fills it on its threads while the program's Python makes the next
vertices, instead of after all of them. Measured on the lecture's immediate 32×32 sphere (2112
vertices, 512², three interleaved runs): 2.83–3.31 -> 2.76–3.02 ms filling the view and
1.76–1.81 -> 1.46–1.56 ms at 64 px across; 512 and 1600 gain less, as each flush's tile loads and
stores cost more than the overlap brings, or the overlap shrinks."""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl.batch import (
    BASIC,
    BASIC_MULTI,
    BASIC_TEX,
    LAYOUTS,
    LIT,
    LIT_MULTI,
    LIT_TEX,
    MATERIAL_LAYOUTS,
    TEXTURED,
    Batch,
)
from app.gl.clip_planes import enabled_planes
from app.gl.constant_color import may_gain, primitives_share_color
from app.gl.line_stipple import stipple_lines, stipple_on, stipple_outlines
from app.gl.polygon_edges import corner_flags
from app.gl.primitives import LINES, POINTS, TRIANGLES
from app.gl.shader_key import DrawShape
from app.gl.texture_units import any_unit_textured
from app.gl.vertex_stream import VertexStream

EARLY_DRAW_VERTICES = 1024
# The shape of each batch's draw, by (kind, layout): made once, not per flush.
SHAPES = {
    (kind, layout): DrawShape(
        kind, material_per_vertex=layout in MATERIAL_LAYOUTS, texcoords=layout in TEXTURED
    )
    for kind in (TRIANGLES, LINES, POINTS)
    for layout in LAYOUTS
}
# The same where each primitive's vertices share one colour (app/gl/constant_color.py).
CONSTANT_COLOR_SHAPES = {where: shape._replace(constant_color=True) for where, shape in SHAPES.items()}
GL_LIGHTING, GL_COLOR_MATERIAL = GL["GL_LIGHTING"], GL["GL_COLOR_MATERIAL"]
GL_TEXTURE_2D, GL_TEXTURE_1D = GL["GL_TEXTURE_2D"], GL["GL_TEXTURE_1D"]
GL_FILL, GL_LINE, GL_POINT = GL["GL_FILL"], GL["GL_LINE"], GL["GL_POINT"]
GL_POLYGON_STIPPLE = GL["GL_POLYGON_STIPPLE"]


class DrawBatch:
    def __init__(self, ctx, driver, state, draw) -> None:
        self.ctx = ctx
        self.driver = driver
        self.state = state
        self.draw = draw
        self.batch = Batch()
        self.stream = VertexStream(ctx)
        self.divert = None  # the render-mode pipeline outside GL_RENDER (app/gl/render_mode_pipeline.py)

    # --- the sink's side: what primitive assembly asks and hands over ---------------------
    def layout_for(self, state) -> str:
        """LIT where the colour is read by no variant: lit, and no colour material; the _TEX
        variant where texturing is on on unit 0 alone, _MULTI on another unit too, so the vertices carry their texture coordinates."""
        if state.glsl_program is not None:
            return BASIC_TEX  # a GLSL program may read gl_Color and gl_MultiTexCoord0 in any state
        enabled = state.enabled
        units = (
            2
            if any_unit_textured(state)
            else 1
            if GL_TEXTURE_2D in enabled or GL_TEXTURE_1D in enabled
            else 0
        )
        if units == 0 and self.divert is not None and self.divert.render_mode.wants_texture:
            units = 1  # feedback reports each vertex's texture coordinate, texturing or not
        if GL_LIGHTING in enabled and GL_COLOR_MATERIAL not in enabled:
            return (LIT, LIT_TEX, LIT_MULTI)[units]
        return (BASIC, BASIC_TEX, BASIC_MULTI)[units]

    def wants_edge_flags(self, state) -> bool:
        """Line mode on either face: polygons are then drawn as their outlines (or, outside
        GL_RENDER, reported as their outlines or corners)."""
        if self.divert is not None:
            return GL_LINE in state.polygon_mode or GL_POINT in state.polygon_mode
        return GL_LINE in state.polygon_mode

    def add(
        self, kind: str, layout: str, vertices: list, indices: np.ndarray, clipped=None, edges=None
    ) -> None:
        """One primitive's vertices (a flat list of floats) and its indices into them, provoking vertex
        last; `clipped`: other indices for when Mesa would clip the draw (smooth GL_QUADS); `edges`:
        the polygon's edge flags for both (app/gl/polygon_edges.py), where line mode needs them."""
        if self.divert is not None:
            return self.divert.add(kind, layout, vertices, indices, clipped, edges)
        batch = self.batch
        if not batch.add((kind, layout), vertices, indices, clipped, edges):
            self.flush()
            batch.add((kind, layout), vertices, indices, clipped, edges)
        if batch.count >= EARLY_DRAW_VERTICES and batch.divisible:
            self.flush()
            self.draw.flushed()
            self.driver.glFlush()

    # --- the draw -----------------------------------------------------------------------
    def _takes_pipeline(self, vertices: np.ndarray) -> bool:
        return takes_pipeline(vertices, self.state)

    def flush(self) -> None:
        if self.divert is not None:
            return self.divert.flush()
        taken = self.batch.take(self._takes_pipeline)
        if taken is None:
            return
        (kind, layout), vertices, indices, edges = taken
        if kind == LINES and stipple_on(self.state):
            return self.draw_stippled(layout, vertices, indices)
        if kind == TRIANGLES and stipple_on(self.state) and GL_LINE in self.state.polygon_mode:
            flags = None if edges is None else corner_flags(edges)
            return self.draw_stippled(layout, vertices, indices, flags)
        shape = draw_shape(kind, layout, vertices, indices, self.state)
        program = self.draw.program(shape)
        index_size = self.stream.upload(vertices, indices, layout)
        outlines = None
        if edges is not None:

            def outlines():
                corners = self.ctx.buffer(vertices[indices.reshape(-1)])
                return self.draw.outlines(shape, layout, corners, corner_flags(edges))

        vao = self.stream.array_for(program, layout, index_size)
        self.draw.draw(kind, vao, len(indices), outlines)

    def draw_stippled(
        self, layout: str, vertices: np.ndarray, indices: np.ndarray, outline=False, reset=None
    ) -> None:
        """Lines under GL_LINE_STIPPLE, or with `outline` (its edge flags, one a corner, or None) the
        outlines of triangles in GL_LINE mode: their drawn pieces (app/gl/line_stipple.py) as plain
        lines; display lists and GLUT's wire solids draw theirs through here too (`reset`: where
        the counter restarts, where the indices cannot tell)."""
        if outline is False:
            pieces = stipple_lines(vertices, indices, self.state, layout, reset)
        else:
            pieces = stipple_outlines(vertices, indices, outline, self.state, layout)
        if not len(pieces):
            return
        order = np.arange(len(pieces), dtype=np.uint32)
        program = self.draw.program(draw_shape(LINES, layout, pieces, order, self.state))
        index_size = self.stream.upload(pieces, order, layout)
        vao = self.stream.array_for(program, layout, index_size)
        self.draw.draw(LINES, vao, len(order), stippled=True)

    def release(self) -> None:
        self.stream.release()


def draw_shape(kind: str, layout: str, vertices: np.ndarray, indices: np.ndarray, state) -> DrawShape:
    """The shape of a draw of `vertices` by `indices`: with a flat colour where each primitive's
    vertices share one and the state would interpolate it."""
    if may_gain(state, layout) and primitives_share_color(kind, vertices, indices):
        return CONSTANT_COLOR_SHAPES[kind, layout]
    return SHAPES[kind, layout]


def takes_pipeline(vertices: np.ndarray, state) -> bool:
    """Whether Mesa sends the draw through its draw pipeline, which splits quads its own way:
    a face in line or point mode (its unfilled stage), the polygon stipple (its stipple stage,
    measured), or a vertex to clip."""
    front, back = state.polygon_mode
    if front != GL_FILL or back != GL_FILL or GL_POLYGON_STIPPLE in state.enabled:
        return True
    return takes_clipping(vertices, state)


def takes_clipping(vertices: np.ndarray, state) -> bool:
    """Whether any vertex lies outside the view volume, which sends Mesa's whole draw through its
    clipping pipeline (-w <= x, y, z <= w in clip coordinates; positions are each layout's first 4)."""
    clip = vertices[:, :4].astype(np.float64) @ state.clip_from_object().T
    w = clip[:, 3:4]
    if np.any(np.abs(clip[:, :3]) > w) or np.any(w <= 0):
        return True
    planes = enabled_planes(state.enabled)  # the user's clip planes clip in the same pipeline
    if not planes:
        return False
    eye = vertices[:, :4].astype(np.float64) @ state.modelview.top.T
    return bool(np.any(eye @ np.array([state.clip_planes.eye[i] for i in planes]).T < 0.0))
