"""A scene that shows every attribute group's state, and one call sequence that changes all of it:
shared by the attribute-stack and the state-query tests (tests/gl/test_attribute_stacks.py,
tests/gl/test_state_queries.py).

`base` sets a state, `disturb` changes every piece of state the emulation keeps (each group's,
app/gl/attribute_groups.py), `draw` draws with what is current: a lit sphere, an unlit quad that
takes the current normal, colour and texture coordinate, points, lines, a bitmap and pixels at
the raster position, and a display list called through glListBase. `draw` sets no state of its
own, not even the matrix mode, so a group that was not restored shows in its picture.

`disturb` sets the current colour, normal and texture coordinate first: Mesa 22.3 gives a colour
set after another state change inside push/pop back at the next state change after the pop (a
bug there, pinned by `test_mesa_brings_back_a_colour_set_after_a_state_change`)."""

from __future__ import annotations

import math
import struct

import numpy as np

CHECKER = np.array(
    [[255, 40, 40, 255] if (i + j) % 2 else [40, 40, 255, 255] for i in range(4) for j in range(4)],
    dtype=np.uint8,
).tobytes()
STIPPLE = struct.pack("32I", *([0xAAAAAAAA, 0x55555555] * 16))
BITMAP = bytes([0xF0, 0, 0, 0, 0x0F, 0, 0, 0] * 4)  # 8×8 bits, rows of 4 bytes (the alignment)


def sphere(gl, radius=0.6, slices=10, stacks=8) -> None:
    for i in range(stacks):
        lat0, lat1 = math.pi * (-0.5 + i / stacks), math.pi * (-0.5 + (i + 1) / stacks)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            lon = 2 * math.pi * j / slices
            for lat in (lat1, lat0):
                x, y, z = math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(radius * x - 0.3, radius * y + 0.2, radius * z)
        gl.glEnd()


def base(gl) -> None:
    gl.glClearColor(0.1, 0.1, 0.15, 1.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    # Two textures: 1 bound (nearest), 2 waiting.
    for name in (1, 2):
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, CHECKER)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    # Lists 1 and 6: glCallLists((1,)) draws one or the other by glListBase.
    for name, color in ((1, (0.9, 0.9, 0.2)), (6, (0.2, 0.9, 0.9))):
        gl.glNewList(name, gl.GL_COMPILE)
        gl.glColor3f(*color)
        gl.glRectf(0.35, -0.75, 0.7, -0.4)
        gl.glEndList()
    gl.glColor3f(0.8, 0.8, 0.8)
    gl.glRasterPos2f(-0.8, -0.8)  # with lighting off: the bitmap's colour is this one
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.8, 0.5, 0.3, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 16.0)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glTexCoord2f(0.1, 0.1)


def _current(gl) -> None:
    gl.glColor4f(0.2, 0.9, 0.3, 0.6)
    gl.glNormal3f(0.0, 0.8, 0.6)
    gl.glTexCoord2f(0.6, 0.35)
    gl.glDisable(gl.GL_LIGHTING)  # an unlit raster colour (glBitmap refuses a lit one)
    gl.glRasterPos2f(0.2, 0.5)
    gl.glEnable(gl.GL_LIGHTING)


def _lighting(gl) -> None:
    gl.glShadeModel(gl.GL_FLAT)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.3, 0.3, 1.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (-1.0, 0.0, 1.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (1.0, 0.2, 0.2, 1.0))
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.5, 0.4, 0.1, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.2, 0.0, 0.3, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 80.0)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)


def _point(gl) -> None:
    gl.glPointSize(4.0)


def _line(gl) -> None:
    gl.glLineWidth(3.0)
    gl.glLineStipple(3, 0x0F0F)


def _polygon(gl) -> None:
    gl.glCullFace(gl.GL_FRONT)
    gl.glFrontFace(gl.GL_CW)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glPolygonOffset(2.0, 4.0)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)


def _polygon_stipple(gl) -> None:
    gl.glPolygonStipple(STIPPLE)


def _color_buffer(gl) -> None:
    gl.glClearColor(0.5, 0.2, 0.1, 1.0)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE)
    gl.glBlendEquation(gl.GL_FUNC_ADD)
    gl.glBlendColor(0.1, 0.2, 0.3, 0.4)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.3)
    gl.glColorMask(1, 0, 1, 1)
    gl.glLogicOp(gl.GL_XOR)
    gl.glDisable(gl.GL_DITHER)


def _depth_buffer(gl) -> None:
    gl.glDepthFunc(gl.GL_GREATER)
    gl.glClearDepth(0.5)
    gl.glDepthMask(0)
    gl.glDisable(gl.GL_DEPTH_TEST)


def _stencil_buffer(gl) -> None:
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0x0F)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_REPLACE)
    gl.glStencilMask(0x3C)
    gl.glClearStencil(1)


def _fog(gl) -> None:
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 2.5)
    gl.glFogf(gl.GL_FOG_END, 3.5)
    gl.glFogf(gl.GL_FOG_DENSITY, 0.7)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.7, 0.6, 0.5, 1.0))


def _texture(gl) -> None:
    """Texture 1's parameters changed, then texture 2 bound, then the environment and texgen."""
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 2)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.3, 0.6, 0.9, 1.0))
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.5, 0.5, 0.0, 0.0))
    gl.glEnable(gl.GL_TEXTURE_GEN_S)


def _transform(gl) -> None:
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.2, 0.0, 0.1))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)


def _viewport(gl) -> None:
    gl.glViewport(4, 2, 20, 24)
    gl.glDepthRange(0.2, 0.9)


def _scissor(gl) -> None:
    gl.glScissor(3, 5, 20, 18)
    gl.glEnable(gl.GL_SCISSOR_TEST)


def _pixel_mode(gl) -> None:
    gl.glPixelZoom(2.0, 1.5)


def _hint(gl) -> None:
    gl.glHint(gl.GL_FOG_HINT, gl.GL_NICEST)
    gl.glHint(gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_FASTEST)


def _list(gl) -> None:
    gl.glListBase(5)


# Each group's changes, in the order `disturb` makes them: the current values first.
DISTURB = {
    "GL_CURRENT_BIT": _current,
    "GL_LIGHTING_BIT": _lighting,
    "GL_POINT_BIT": _point,
    "GL_LINE_BIT": _line,
    "GL_POLYGON_BIT": _polygon,
    "GL_POLYGON_STIPPLE_BIT": _polygon_stipple,
    "GL_COLOR_BUFFER_BIT": _color_buffer,
    "GL_DEPTH_BUFFER_BIT": _depth_buffer,
    "GL_STENCIL_BUFFER_BIT": _stencil_buffer,
    "GL_FOG_BIT": _fog,
    "GL_TEXTURE_BIT": _texture,
    "GL_TRANSFORM_BIT": _transform,
    "GL_VIEWPORT_BIT": _viewport,
    "GL_SCISSOR_BIT": _scissor,
    "GL_PIXEL_MODE_BIT": _pixel_mode,
    "GL_HINT_BIT": _hint,
    "GL_LIST_BIT": _list,
}
# GL_ENABLE_BIT holds the enables every other group changes.
ENABLING = ("GL_LIGHTING_BIT", "GL_POLYGON_BIT", "GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT",
            "GL_STENCIL_BUFFER_BIT", "GL_FOG_BIT", "GL_TEXTURE_BIT", "GL_TRANSFORM_BIT",
            "GL_SCISSOR_BIT")  # fmt: skip


def toggle_enables(gl) -> None:
    """Every capability of the groups flipped from `base`, and nothing else (GL_ENABLE_BIT)."""
    # Not the lights (Mesa's GL_ENABLE_BIT leaves them: test_attribute_stacks.py pins it) nor
    # GL_COLOR_MATERIAL (enabling it sets the material, which GL_ENABLE_BIT does not restore).
    for cap in ("GL_LIGHTING", "GL_DEPTH_TEST", "GL_DITHER"):
        gl.glDisable(getattr(gl, cap))
    for cap in ("GL_CULL_FACE", "GL_POLYGON_OFFSET_FILL",
                "GL_POLYGON_STIPPLE", "GL_BLEND", "GL_ALPHA_TEST", "GL_COLOR_LOGIC_OP",
                "GL_STENCIL_TEST", "GL_FOG", "GL_TEXTURE_2D", "GL_TEXTURE_GEN_T", "GL_CLIP_PLANE3",
                "GL_NORMALIZE", "GL_RESCALE_NORMAL", "GL_SCISSOR_TEST"):  # fmt: skip
        gl.glEnable(getattr(gl, cap))


def disturb(gl, groups=None) -> None:
    """The state of `groups` (names; all by default) changed, in `DISTURB`'s order."""
    for name, change in DISTURB.items():
        if groups is None or name in groups:
            change(gl)


def draw(gl) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)
    sphere(gl)
    gl.glBegin(gl.GL_QUADS)  # the current normal, colour and texture coordinate
    for x, y in ((0.1, 0.1), (0.8, 0.1), (0.8, 0.8), (0.1, 0.8)):
        gl.glVertex3f(x, y, 0.2)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)  # back-facing (clockwise on screen): culling and polygon modes
    for x, y in ((-0.8, 0.2), (-0.4, 0.8), (-0.2, 0.2)):
        gl.glTexCoord2f(x + 1.0, y)
        gl.glVertex3f(x, y, 0.4)
    gl.glEnd()
    gl.glBegin(gl.GL_LINES)
    gl.glVertex3f(-0.8, -0.2, 0.5)
    gl.glVertex3f(0.8, -0.3, 0.5)
    gl.glEnd()
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(-0.5, -0.5, 0.5)
    gl.glVertex3f(0.0, -0.6, 0.5)
    gl.glEnd()
    gl.glCallLists(np.array([1], dtype=np.uint8))
    gl.glBitmap(8, 8, 0.0, 0.0, 9.0, 0.0, BITMAP)
    gl.glDrawPixels(2, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, CHECKER[:16])
