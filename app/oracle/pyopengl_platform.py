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
