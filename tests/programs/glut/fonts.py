"""Every GLUT bitmap font, every printable character: glutBitmapString with a newline, and
glutBitmapCharacter right-aligned with glutBitmapLength (which PyOpenGL gives an unsigned-byte
array, not bytes)."""

import ctypes

from OpenGL.GL import *
from OpenGL.GLUT import *

FONTS = [
    GLUT_BITMAP_8_BY_13,
    GLUT_BITMAP_9_BY_15,
    GLUT_BITMAP_TIMES_ROMAN_10,
    GLUT_BITMAP_TIMES_ROMAN_24,
    GLUT_BITMAP_HELVETICA_10,
    GLUT_BITMAP_HELVETICA_12,
    GLUT_BITMAP_HELVETICA_18,
]
TEXT = bytes(range(32, 127))


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 420, 0, 520, -1, 1)
    y = 500
    for number, font in enumerate(FONTS):
        glColor3f(1.0, 0.3 + 0.1 * number, 0.2)
        glRasterPos2f(2.5, y)
        glutBitmapString(font, TEXT[:48] + b"\n" + TEXT[48:])
        y -= 2 * glutBitmapHeight(font) + 4
        line = b"width %d" % glutBitmapWidth(font, ord("W"))
        glColor3f(0.3, 1.0, 1.0)
        length = glutBitmapLength(font, (ctypes.c_ubyte * (len(line) + 1)).from_buffer_copy(line + b"\0"))
        glRasterPos2f(418 - length, y + 4)
        for character in line:
            glutBitmapCharacter(font, character)
        y -= 4
    glFlush()


glutInit()
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(420, 520)
glutCreateWindow(b"fonts")
glutDisplayFunc(display)
glutMainLoop()
