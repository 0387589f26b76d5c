"""A program that acts on its window: passive motion turns it green, t renames it, f makes it
fullscreen, x breaks its display, q exits with sys.exit."""

import sys

from OpenGL.GL import *
from OpenGL.GLUT import *

colour = (1.0, 0.0, 0.0)
broken = False


def display():
    if broken:
        raise ZeroDivisionError("the display broke on purpose")
    glClearColor(colour[0], colour[1], colour[2], 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()


def passive(x, y):
    global colour
    print(f"passive {x} {y}", flush=True)
    colour = (0.0, 1.0, 0.0)
    glutPostRedisplay()


def keyboard(key, x, y):
    global broken
    if key == b"t":
        glutSetWindowTitle(b"renamed by the program")
    elif key == b"f":
        glutFullScreen()
    elif key == b"x":
        broken = True
    elif key == b"q":
        sys.exit(0)
    glutPostRedisplay()


def menu(value):
    pass


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(64, 48)
glutCreateWindow(b"window_acts")
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutPassiveMotionFunc(passive)
glutCreateMenu(menu)
glutAddMenuEntry(b"Nothing at all", 1)
glutAttachMenu(GLUT_RIGHT_BUTTON)
glutMainLoop()
