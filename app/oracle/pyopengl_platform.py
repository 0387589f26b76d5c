"""PyOpenGL picks its platform once, at its first import: the native oracle needs OSMesa's. Whatever
imports OpenGL for the oracle calls `choose_osmesa()` first (an explicit call, not an import done for
its side effect)."""

from __future__ import annotations

import ctypes.util
import os
import sys


def choose_osmesa() -> None:
    if sys.platform.startswith("linux") and ctypes.util.find_library("OSMesa"):
        os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
    # PyOpenGL 4 reads errors through a GL_KHR_debug callback it installs per context it knows. The
    # oracle opens and destroys many OSMesa contexts, and after the first one the checker was seen
    # reading that callback's flag in contexts that never had the callback: no error was raised
    # (tests/gl/test_checked_mode.py after any earlier native test). glGetError after each call
    # serves every context alike.
    os.environ.setdefault("PYOPENGL_ERROR_DEBUG_OUTPUT", "0")
