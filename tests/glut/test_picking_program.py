"""Picking in an unmodified PyOpenGL + GLUT program: the Red Book's picksquare.c, whose mouse
callback selects with gluPickMatrix around the pointer (GL_SELECT, app/gl/render_mode.py) and
recolours the square it hits; the clicks are replayed as the window delivers them, and the frame
after them is compared with Mesa's."""

from __future__ import annotations

import textwrap

import numpy as np

from app.glut.program_scene import program_scene_class
from app.oracle.metrics import compare
from app.scene.headless import render_scene

PICKSQUARE = textwrap.dedent(
    """
    import os
    import sys
    from OpenGL.GL import *
    from OpenGL.GLU import *
    from OpenGL.GLUT import *

    board = [[0] * 3 for _ in range(3)]
    picked = []

    def draw_squares(mode):
        for i in range(3):
            if mode == GL_SELECT:
                glLoadName(i)
            for j in range(3):
                if mode == GL_SELECT:
                    glPushName(j)
                glColor3f(i / 3.0, j / 3.0, board[i][j] / 3.0)
                glRecti(i, j, i + 1, j + 1)
                if mode == GL_SELECT:
                    glPopName()

    def process_hits(hits):
        for record in hits:
            i, j = record.names
            picked.append((i, j, record.near, record.far))
            with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "picks.txt"), "a") as out:
                out.write(f"{i} {j} {record.near!r} {record.far!r}\\n")
            board[i][j] = (board[i][j] + 1) % 3

    def pick_squares(button, state, x, y):
        if button != GLUT_LEFT_BUTTON or state != GLUT_DOWN:
            return
        viewport = glGetIntegerv(GL_VIEWPORT)
        glSelectBuffer(512)
        glRenderMode(GL_SELECT)
        glInitNames()
        glPushName(0)
        glMatrixMode(GL_PROJECTION)
        glPushMatrix()
        glLoadIdentity()
        gluPickMatrix(x, viewport[3] - y, 5.0, 5.0, viewport)
        gluOrtho2D(0.0, 3.0, 0.0, 3.0)
        draw_squares(GL_SELECT)
        glMatrixMode(GL_PROJECTION)
        glPopMatrix()
        glFlush()
        process_hits(glRenderMode(GL_RENDER))
        glutPostRedisplay()

    def display():
        glClear(GL_COLOR_BUFFER_BIT)
        draw_squares(GL_RENDER)
        glFlush()

    def reshape(w, h):
        glViewport(0, 0, w, h)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluOrtho2D(0.0, 3.0, 0.0, 3.0)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()

    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
    glutInitWindowSize(48, 48)
    glutCreateWindow(b"picksquare")
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMouseFunc(pick_squares)
    glutMainLoop()
    """
)

# Two clicks inside squares (0, 2) and (1, 1) (window coordinates, origin top-left), one on the
# corner of four squares, where the 5×5 pick region hits all four.
CLICKS = [[(8, 8)], [(24, 24)], [(24, 24)], [(32, 16)]]


def test_picksquare_clicks_recolour_the_squares_mesa_recolours(tmp_path):
    frames, picks = {}, {}
    for fixed_function in ("emulated", "native"):
        folder = tmp_path / fixed_function
        folder.mkdir()
        path = folder / "picksquare.py"
        path.write_text(PICKSQUARE)
        scene = program_scene_class(path)()
        frames[fixed_function] = render_scene(scene, (48, 48), fixed_function=fixed_function, drags=CLICKS)
        picks[fixed_function] = (folder / "picks.txt").read_text().splitlines()
    assert picks["emulated"] == picks["native"]  # names and depths, as the program printed them
    assert [line.split()[:2] for line in picks["native"]][:3] == [["0", "2"], ["1", "1"], ["1", "1"]]
    assert len(picks["native"]) == 3 + 4
    metrics = compare(frames["emulated"], frames["native"])
    assert metrics["match"] == 1.0, metrics
    before = render_scene(program_scene_class(tmp_path / "native" / "picksquare.py")(), (48, 48))
    assert not np.array_equal(before, frames["emulated"])  # the clicks changed the board
