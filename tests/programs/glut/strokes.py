"""freeglut's stroke fonts: glutStrokeString with a newline and glutStrokeCharacter, scaled into a
small window, with glutStrokeLength and glutStrokeWidth placing the text."""

import ctypes

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0, 1000, 0, 600, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glColor3f(1.0, 0.8, 0.2)
    glTranslatef(10, 480, 0)
    glScalef(0.5, 0.5, 1)
    glutStrokeString(GLUT_STROKE_ROMAN, b"Stroke ROMAN 0123\nabc xyz !?&")
    glLoadIdentity()
    glColor3f(0.3, 0.9, 1.0)
    text = b"Mono 42"
    length = glutStrokeLength(GLUT_STROKE_MONO_ROMAN, (ctypes.c_ubyte * 8).from_buffer_copy(text + b"\0"))
    glTranslatef(990 - 0.6 * length, 60 + glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, ord("M")) * 0.0, 0)
    glScalef(0.6, 0.6, 1)
    for character in text:
        glutStrokeCharacter(GLUT_STROKE_MONO_ROMAN, character)
    glFlush()


glutInit()
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(250, 150)
glutCreateWindow(b"strokes")
glutDisplayFunc(display)
glutMainLoop()
