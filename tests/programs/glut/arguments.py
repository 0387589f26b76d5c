"""The argument kinds PyOpenGL takes for vectors: ctypes arrays, numpy arrays, lists, tuples and
bytes, in lights, materials, colours and vertices (PyOpenGL has no handler for array.array)."""

import numpy
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, GLfloat_4(1.0, 1.0, 1.0, 0.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, numpy.array([0.9, 0.8, 0.7, 1.0], "f"))
    glLightfv(GL_LIGHT0, GL_AMBIENT, numpy.array([0.1, 0.1, 0.2, 1.0]))
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [0.2, 0.6, 0.9, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0)
    glPushMatrix()
    glTranslatef(-0.5, 0.0, 0.0)
    glutSolidSphere(0.4, 24, 12)
    glPopMatrix()
    glDisable(GL_LIGHTING)
    glBegin(GL_TRIANGLES)
    glColor3ubv(b"\xff\x80\x00")
    glVertex3fv(numpy.array([0.2, -0.4, 0.0], "f"))
    glColor3fv([0.0, 1.0, 0.5])
    glVertex3dv([0.9, -0.4, 0.0])
    glColor3fv((GLfloat * 3)(0.5, 0.0, 1.0))
    glVertex2fv((0.55, 0.4))
    glEnd()
    glFlush()


glutInit()
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(64, 48)
glutCreateWindow(b"arguments")
glEnable(GL_DEPTH_TEST)
glutDisplayFunc(display)
glutMainLoop()
