"""The keyboard callback prints each key it gets and turns the window blue on b"k"."""

from OpenGL.GL import *
from OpenGL.GLUT import *

colour = (1.0, 0.0, 0.0)


def display():
    glClearColor(colour[0], colour[1], colour[2], 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    glutSwapBuffers()


def keyboard(key, x, y):
    global colour
    print(f"keyboard {key!r}", flush=True)
    if key == b"k":
        colour = (0.0, 0.0, 1.0)
    glutPostRedisplay()


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(48, 32)
glutCreateWindow(b"keys")
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
