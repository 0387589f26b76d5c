"""freeglut's bitmap fonts: two lines in two fonts and colours, one behind a quad (depth test)."""

from OpenGL.GL import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glColor3f(1.0, 1.0, 0.0)
    glRasterPos2f(-0.9, 0.3)
    for character in b"Hello, GL!":
        glutBitmapCharacter(GLUT_BITMAP_HELVETICA_18, character)
    glColor3f(0.2, 0.8, 1.0)
    glRasterPos3f(-0.9, -0.5, 0.5)
    for character in "Wq8|_~":
        glutBitmapCharacter(GLUT_BITMAP_8_BY_13, ord(character))
    glColor3f(0.5, 0.5, 0.5)
    glBegin(GL_QUADS)  # in front of the second line's right half: the depth test hides it
    glVertex3f(-0.6, -0.7, 0.0)
    glVertex3f(0.9, -0.7, 0.0)
    glVertex3f(0.9, -0.2, 0.0)
    glVertex3f(-0.6, -0.2, 0.0)
    glEnd()
    glFlush()


glutInit()
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(120, 60)
glutCreateWindow("text")
glEnable(GL_DEPTH_TEST)
glutDisplayFunc(display)
glutMainLoop()
