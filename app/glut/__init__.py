"""Unmodified PyOpenGL + GLUT programs as scenes.

A program's `from OpenGL.GL import *` gets this package's stand-ins (late_binding.py): every GL call
goes to whichever `gl` namespace is current, emulated or native, so the same script runs on both.
GLUT's window, callbacks and main loop are played by runtime.py on a virtual clock (clock.py);
program_scene.py turns the whole into an `app.scene.base.Scene`."""
