"""A program calling what the emulation lacks (glClearAccum, the accumulation buffer, which it leaves out): it must stop, naming the call and line."""

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glClearAccum(0.0, 0.0, 0.0, 0.0)
    glRectf(-0.5, -0.5, 0.5, 0.5)
    glFlush()


glutInit()
glutCreateWindow("missing")
glutDisplayFunc(display)
glutMainLoop()
