"""Two texture units through ARB_multitexture's names, as programs of PyOpenGL's time wrote it:
glInitMultitextureARB, glActiveTextureARB, glMultiTexCoord2fARB and GL_TEXTUREn_ARB from
OpenGL.GL.ARB.multitexture, a checkerboard modulated by a turning stripe texture added on unit 1."""

import sys

from OpenGL.GL import *
from OpenGL.GL.ARB.multitexture import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0


def image(size, pick):
    return bytes(v for y in range(size) for x in range(size) for v in pick(x, y))


def texture(name, size, pick, env):
    glBindTexture(GL_TEXTURE_2D, name)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, image(size, pick))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, env)
    glEnable(GL_TEXTURE_2D)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glActiveTextureARB(GL_TEXTURE1_ARB)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glRotatef(angle, 0.0, 0.0, 1.0)  # only unit 1's coordinates turn
    glMatrixMode(GL_MODELVIEW)
    glBegin(GL_QUADS)
    for (x, y), (s, t) in zip(
        ((-0.8, -0.8), (0.8, -0.8), (0.8, 0.8), (-0.8, 0.8)), ((0, 0), (1, 0), (1, 1), (0, 1)), strict=True
    ):
        glColor3f(0.5 + 0.5 * s, 0.7, 1.0 - 0.5 * t)
        glMultiTexCoord2fARB(GL_TEXTURE0_ARB, 2.0 * s, 2.0 * t)
        glMultiTexCoord2fARB(GL_TEXTURE1_ARB, s, t)
        glVertex2f(x, y)
    glEnd()
    glutSwapBuffers()


def turn(value):
    global angle
    angle += 3.0
    glutPostRedisplay()
    glutTimerFunc(40, turn, value + 1)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(64, 64)
glutCreateWindow(b"multitexture")
if not glInitMultitextureARB():
    raise SystemExit("no GL_ARB_multitexture")
glActiveTextureARB(GL_TEXTURE0_ARB)
texture(1, 8, lambda x, y: (255, 255, 255) if (x + y) % 2 else (90, 60, 30), GL_MODULATE)
glActiveTextureARB(GL_TEXTURE1_ARB)
texture(2, 4, lambda x, y: (0, 40 * x, 0), GL_ADD)
glutDisplayFunc(display)
glutTimerFunc(40, turn, 0)
glutMainLoop()
