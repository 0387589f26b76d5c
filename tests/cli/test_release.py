"""`EmulatedGL.release()` frees every GL object the namespace made.

A window browsing scenes makes a new emulated namespace per scene on one moderngl context
(app/scene/window.py), so anything release leaves behind accumulates for as long as the window is
open: after each namespace is released the context must hold as many objects of each kind as
after the first.
"""

from __future__ import annotations

import ctypes
import resource

import numpy as np

import app
from app.gl.emulator import EmulatedGL

SIZE = (32, 32)


def draw_everything(gl) -> None:
    """Every path that makes GL objects: the immediate batch (both layouts), GLUT meshes, a display
    list, points, glDrawPixels, glCopyPixels and a luminance read-back."""
    gl.glViewport(0, 0, *SIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-2, 2, -2, 2, -2, 2)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glutSolidSphere(1.0, 8, 8)
    gl.glutSolidCube(0.5)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        gl.glVertex3f(x, y, 0.5)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(0, 0, 0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1.0, 0.0, 0.0, 1.0))
    gl.glVertex3f(1, 0, 0)
    gl.glVertex3f(0, 1, 0)
    gl.glEnd()
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex3f(0, 0, 0)
    gl.glVertex3f(-1, 0, 0)
    gl.glVertex3f(0, -1, 0)
    gl.glEnd()
    gl.glEndList()
    gl.glCallList(name)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(0.5, 0.5, 0)
    gl.glEnd()
    gl.glPointSize(1.0)
    gl.glRasterPos2f(-1.5, -1.5)
    gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.full((4, 4, 4), 200, np.uint8))
    gl.glCopyPixels(0, 0, 4, 4, gl.GL_COLOR)
    gl.glReadPixels(0, 0, 4, 4, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE, np.zeros((4, 4), np.uint8))
    gl.read_image()


IS_OBJECT = {
    "programs": "glIsProgram",
    "shaders": "glIsShader",
    "buffers": "glIsBuffer",
    "vertex arrays": "glIsVertexArray",
    "textures": "glIsTexture",
    "renderbuffers": "glIsRenderbuffer",
    "framebuffers": "glIsFramebuffer",
}


def newest_name(ctx) -> int:
    """The highest name the context has handed out so far, of any kind, as far as a probe shows."""
    program = ctx.program(
        vertex_shader="#version 330 core\nvoid main() { gl_Position = vec4(0.0); }",
        fragment_shader="#version 330 core\nout vec4 f;\nvoid main() { f = vec4(1.0); }",
    )
    buffer = ctx.buffer(reserve=4)
    vao = ctx.vertex_array(program, [])
    texture = ctx.texture((1, 1), 4)
    framebuffer = ctx.framebuffer([texture])
    probes = (framebuffer, texture, vao, buffer, program)
    newest = max(obj.glo for obj in probes)
    for obj in probes:
        obj.release()
    return newest


def live_objects(core, names: range) -> dict[str, int]:
    """How many objects of each kind exist among `names` (glIs*: true only for an object not yet
    deleted). Mesa does not reuse names, so the same fixed range is asked every time."""
    counts = {}
    for kind, function in IS_OBJECT.items():
        is_object = ctypes.CFUNCTYPE(ctypes.c_ubyte, ctypes.c_uint)(core.get_proc_address(function))
        counts[kind] = sum(1 for name in names if is_object(name))
    return counts


def test_release_frees_every_object(core_context, xvfb):
    core_context.make_current()  # earlier tests' contexts (EGL, OSMesa) may be current
    _ = core_context.ctx.error  # and one may have left an error moderngl would report as its own
    names = range(1, newest_name(core_context.ctx) + 1000)  # above all that these cycles make
    seen = []
    for _ in range(4):
        gl = EmulatedGL(core_context, SIZE)
        draw_everything(gl)
        assert len(gl.programs) >= 3
        assert gl.glGetError() == 0
        gl.release()
        gl.release()  # a second release is harmless
        seen.append(live_objects(core_context, names))
    assert seen[1:] == seen[:1] * 3, f"objects accumulate over namespaces (leaked): {seen}"


def _max_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def test_repeated_headless_contexts_stay_bounded(xvfb):
    for _ in range(3):  # warm-up: shader caches, driver allocations made once per process
        with app.headless(SIZE) as gl:
            draw_everything(gl)
    before = _max_rss_mb()
    for _ in range(20):
        with app.headless(SIZE) as gl:
            draw_everything(gl)
    grown = _max_rss_mb() - before
    assert grown < 40.0, f"peak RSS grew {grown:.1f} MB over 20 headless contexts"
