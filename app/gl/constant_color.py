"""Whether a draw's primitives each carry one colour on all their vertices: then the colour is a flat
input of the generated shader (the key's `constant_color`, app/gl/shader_key.py) rather than one
llvmpipe interpolates per fragment. Interpolating equal values gives that value, so the picture is
the same (tests/gl/test_constant_color.py holds it to Mesa's smooth shading), and the fragments cost
less: a glColor per glBegin, the way teaching programs colour their shapes, is the common case.

Only the draws that can gain are looked at: unlit (lit vertices get their colours from the lighting),
smooth, a layout whose vertices carry a colour. The look is one comparison of the whole draw's colours
with its first (about 2 µs for a few quads, 20 µs for 2,000 vertices) and, where they differ but the
draw is small, one per primitive; a large draw of several colours is taken as varying, as checking
each of its triangles would cost more than its interpolation."""

from __future__ import annotations

import numpy as np

from app.enums import GL
from app.gl.batch import LIT_LAYOUTS, MATERIAL_LAYOUTS
from app.gl.primitives import LINES, POINTS

GL_LIGHTING, GL_SMOOTH = GL["GL_LIGHTING"], GL["GL_SMOOTH"]
COLOR_COLUMNS = slice(4, 8)  # after the position in every layout that carries a colour
# Above this many vertices a draw of several colours is not checked primitive by primitive.
PER_PRIMITIVE_LIMIT = 512


def may_gain(state, layout: str) -> bool:
    """Whether the state and layout leave the colour interpolated: unlit, smooth, no GLSL program,
    vertices that carry a colour."""
    return (
        GL_LIGHTING not in state.enabled
        and state.shade_model == GL_SMOOTH
        and state.glsl_program is None
        and layout not in LIT_LAYOUTS
        and layout not in MATERIAL_LAYOUTS
    )


def primitives_share_color(kind: str, vertices: np.ndarray, indices: np.ndarray) -> bool:
    """Whether every primitive of the draw (`indices` into `vertices`, three a triangle, two a line,
    one a point) has one colour at all its corners."""
    if kind == POINTS:
        return True
    colors = vertices[:, COLOR_COLUMNS]
    if not len(colors):
        return True
    first = colors[0]
    if (colors[-1] == first).all() and (colors == first).all():
        return True
    if len(vertices) > PER_PRIMITIVE_LIMIT:
        return False
    corners = colors[indices].reshape(-1, 2 if kind == LINES else 3, 4)
    return bool((corners[:, 1:] == corners[:, :1]).all())
