"""A program calling what the emulation lacks (glPassThrough, a feedback-mode call): it must stop, naming the call and line."""

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glPassThrough(1.0)
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glFlush()


glutInit()
glutCreateWindow("missing")
glutDisplayFunc(display)
glutMainLoop()
