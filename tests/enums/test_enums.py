"""app/enums/gl.tsv is PyOpenGL's GL_ constants, name for name and value for value, and the emulated
path runs without importing PyOpenGL at all (it costs most of a cold start; only the oracle needs it)."""

from __future__ import annotations

import subprocess
import sys
from importlib import resources

from app.enums import GL


def pyopengl_constants() -> dict[str, int]:
    from app.oracle.pyopengl_platform import choose_osmesa

    choose_osmesa()
    import OpenGL.GL

    return {
        name: int(value)
        for name in dir(OpenGL.GL)
        if name.startswith("GL_") and isinstance(value := getattr(OpenGL.GL, name), int)
    }


def test_the_table_is_pyopengls_constants():
    theirs = pyopengl_constants()
    assert sorted(set(theirs) - set(GL)) == [], "names PyOpenGL has and gl.tsv lacks"
    assert sorted(set(GL) - set(theirs)) == [], "names in gl.tsv that PyOpenGL does not have"
    assert {name: value for name, value in GL.items() if theirs[name] != value} == {}


def test_the_table_names_each_constant_once():
    lines = resources.files("app.enums").joinpath("gl.tsv").read_text().splitlines()
    assert len(lines) == len(GL)
    assert GL["GL_LIGHT0"] == 0x4000 and GL["GL_POLYGON"] == 0x0009  # two the lectures use, by hand


# Opens a context, draws a lit GLUT sphere and reads it back, all emulated; then lists any PyOpenGL
# module that got imported on the way.
EMULATED_FRAME = """
import sys
from app.scene.offscreen import open_headless
import app.gl.emulator

with open_headless((8, 8)) as gl:
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glutSolidSphere(0.8, 8, 8)
    assert gl.read_image()[4, 4, :3].any(), "the sphere was not drawn"
print(sorted(m for m in sys.modules if m == "OpenGL" or m.startswith("OpenGL.")))
"""


def test_the_emulated_path_imports_no_pyopengl():
    done = subprocess.run(
        [sys.executable, "-c", EMULATED_FRAME], capture_output=True, text=True, timeout=120, check=False
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"
