"""freeglut's solids for the native pipeline. glutInit needs an X display (tests start Xvfb).

freeglut is initialised once per process and holds one X connection; its own GLUT_INIT_STATE says
whether that happened. `shutdown()` closes the connection (glutExit) so an X server can go away
without freeglut's atexit handler hitting Xlib's fatal-IO exit at the end of the process."""

from __future__ import annotations

import os

from app.oracle.pyopengl_platform import choose_osmesa


def function(name: str):
    choose_osmesa()
    from OpenGL import GLUT

    if not GLUT.glutGet(GLUT.GLUT_INIT_STATE):
        if not os.environ.get("DISPLAY"):
            raise RuntimeError("freeglut's glutInit needs an X display: set DISPLAY (e.g. start Xvfb)")
        GLUT.glutInit()
    return getattr(GLUT, name)


def shutdown() -> None:
    choose_osmesa()
    from OpenGL import GLUT, platform

    if GLUT.glutGet(GLUT.GLUT_INIT_STATE):
        platform.PLATFORM.GLUT.glutExit()  # PyOpenGL does not wrap freeglut's glutExit
        # PyOpenGL's glutInit runs once per process (OpenGL/GLUT/special.py keeps a flag): clear it,
        # or the next glutInit after this glutExit does nothing and freeglut exits the process
        # ("called without first calling 'glutInit'").
        from OpenGL.GLUT import special

        special.INITIALIZED = False
