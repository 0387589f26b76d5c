"""A lit, double-buffered teapot turned by a timer, with keys, a special key and a menu.

Everything the main loop offers: glutTimerFunc, glutGet(GLUT_ELAPSED_TIME), time.time(), keys as
bytes (b"c" toggles the colour), the arrow keys (special), a right-button menu, glutIdleFunc."""

import sys
import time

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0
red = True
tilt = 0.0
started = time.time()
log = []


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslate(0.0, 0.0, -5.0)
    glRotatef(tilt, 1.0, 0.0, 0.0)
    glRotatef(angle, 0.0, 1.0, 0.0)
    colour = GLfloat_4(0.9, 0.2, 0.1, 1.0) if red else GLfloat_4(0.1, 0.3, 0.9, 1.0)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, colour)
    glutSolidTeapot(1.0)
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, width / float(height), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


def turn(value):
    global angle
    angle = glutGet(GLUT_ELAPSED_TIME) * 0.09  # 90 degrees a second, on the program's clock
    log.append(round(time.time() - started, 4))
    glutTimerFunc(50, turn, value + 1)


def idle():
    glutPostRedisplay()


def keyboard(key, x, y):
    global red
    if key == b"c":
        red = not red
    if key == "c":  # a str never matches: PyOpenGL delivers bytes
        raise AssertionError("keys arrive as bytes")
    if key == b"q":
        sys.exit(0)


def special(key, x, y):
    global tilt
    if key == GLUT_KEY_UP:
        tilt += 30.0


def menu(value):
    global red
    red = value == 1
    return 0


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(64, 48)
glutCreateWindow(b"spinning")
if not glutSolidTeapot or not glLightfv:
    raise SystemExit("no teapot")
glEnable(GL_DEPTH_TEST)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glLightfv(GL_LIGHT0, GL_POSITION, GLfloat_4(1.0, 2.0, 3.0, 0.0))
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutSpecialFunc(special)
glutIdleFunc(idle)
glutTimerFunc(50, turn, 0)
glutCreateMenu(menu)
glutAddMenuEntry(b"Red", 1)
glutAddMenuEntry(b"Blue", 2)
glutAttachMenu(GLUT_RIGHT_BUTTON)
glutMainLoop()
