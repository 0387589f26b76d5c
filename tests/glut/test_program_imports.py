"""How a program's imports are served: every spelling of importing OpenGL gets the late-bound
stand-ins, a module beside the program too, PyOpenGL's own objects stay PyOpenGL's, and helpers
that would call PyOpenGL without a context are refused by name on the emulation."""

from __future__ import annotations

import textwrap

import pytest

from app.programs.catalog import find_scene
from app.programs.events import parse_events
from app.programs.frames import render_frames

MAIN = """
glutInit()
glutInitWindowSize(8, 8)
glutCreateWindow(b"t")
glutDisplayFunc(display)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
"""


def run(tmp_path, body: str, frames=1, fixed_function="emulated", keys=None, files=None):
    for name, text in (files or {}).items():
        (tmp_path / name).write_text(textwrap.dedent(text))
    path = tmp_path / "program.py"
    path.write_text(textwrap.dedent(body) + MAIN)
    scene = find_scene(str(path))()
    image = render_frames(
        scene, (8, 8), fixed_function=fixed_function, frames=frames, events=parse_events(keys)
    )
    return image, scene.runtime.callback("display").__globals__


def test_import_opengl_gl_and_from_opengl_import_gl_are_the_stand_ins(tmp_path):
    image, names = run(
        tmp_path,
        """
        import OpenGL
        import OpenGL.GL
        import OpenGL.GLUT.freeglut
        from OpenGL import GLUT as glut

        leave = OpenGL.GLUT.freeglut.glutLeaveMainLoop

        OpenGL.ERROR_CHECKING = False  # read back by the program; PyOpenGL's own configuration stays
        from OpenGL.GLUT import glutInit, glutInitWindowSize, glutCreateWindow, glutDisplayFunc
        from OpenGL.GLUT import glutIdleFunc, glutPostRedisplay, glutMainLoop

        def display():
            OpenGL.GL.glClearColor(0.0, 1.0, 0.0, 1.0)
            OpenGL.GL.glClear(OpenGL.GL.GL_COLOR_BUFFER_BIT)
            glut.glutSwapBuffers()
        """,
    )
    assert tuple(image[0, 0]) == (0, 255, 0, 255)
    import OpenGL

    assert names["OpenGL"].ERROR_CHECKING is False and OpenGL.ERROR_CHECKING is True
    assert bool(names["leave"]) and "late-bound glutLeaveMainLoop" in repr(names["leave"])


def test_pyopengls_constants_types_and_helpers_are_its_own(tmp_path):
    import OpenGL.GL as real

    _, names = run(
        tmp_path,
        """
        from OpenGL.GL import *
        from OpenGL.GLUT import *

        shaders_found = bool(glUseProgram)
        clear_found = bool(glClear)

        def display():
            glClear(GL_COLOR_BUFFER_BIT)
        """,
    )
    assert names["GLfloat_4"] is real.GLfloat_4 and names["as_8_bit"] is real.as_8_bit
    assert names["GL_TRIANGLES"] is real.GL_TRIANGLES
    assert names["clear_found"] is True and names["shaders_found"] is True  # GLSL program objects


def test_a_module_beside_the_program_draws_with_the_stand_ins(tmp_path):
    image, _ = run(
        tmp_path,
        """
        from OpenGL.GLUT import *
        import painter

        def display():
            painter.paint()
        """,
        files={
            "painter.py": """
            from OpenGL.GL import *

            def paint():
                glClearColor(0.0, 0.0, 1.0, 1.0)
                glClear(GL_COLOR_BUFFER_BIT)
            """
        },
    )
    assert tuple(image[0, 0]) == (0, 0, 255, 255)


def test_a_package_beside_the_program_with_relative_imports_draws_with_the_stand_ins(tmp_path):
    (tmp_path / "shapes").mkdir()
    image, names = run(
        tmp_path,
        """
        from OpenGL.GLUT import *
        import shapes.square
        from shapes import colour

        def display():
            shapes.square.paint()
        """,
        files={
            "shapes/__init__.py": "",
            "shapes/colour.py": "MAGENTA = (1.0, 0.0, 1.0, 1.0)\n",
            "shapes/square.py": """
            from OpenGL.GL import *
            from .colour import MAGENTA

            def paint():
                glClearColor(*MAGENTA)
                glClear(GL_COLOR_BUFFER_BIT)
            """,
        },
    )
    assert tuple(image[0, 0]) == (255, 0, 255, 255)
    assert names["colour"].MAGENTA == (1.0, 0.0, 1.0, 1.0)
    import sys

    assert "shapes" not in sys.modules  # another program's `shapes` is another package


def test_the_shader_helpers_run_on_the_emulation_and_fail_as_pyopengls(tmp_path):
    """OpenGL.GL.shaders' compileShader and compileProgram are the emulation's own there
    (app/glut/shader_helpers.py); a compile error is PyOpenGL's ShaderCompilationError with the log."""
    from OpenGL.GL.shaders import ShaderCompilationError

    _, names = run(
        tmp_path,
        """
        from OpenGL.GL import *
        from OpenGL.GLUT import *
        from OpenGL.GL import shaders

        def display():
            global program, failure
            program = shaders.compileProgram(
                shaders.compileShader("void main() { gl_Position = gl_Vertex; }", GL_VERTEX_SHADER),
                shaders.compileShader("void main() { gl_FragColor = vec4(1.0); }", GL_FRAGMENT_SHADER),
            )
            try:
                shaders.compileShader("void main() { nothing; }", GL_FRAGMENT_SHADER)
            except shaders.ShaderCompilationError as error:
                failure = error
        """,
    )
    assert int(names["program"]) > 0
    assert isinstance(names["failure"], ShaderCompilationError)
    assert "`nothing' undeclared" in names["failure"].args[0]


def test_elapsed_time_and_time_follow_the_turns(tmp_path):
    _, names = run(
        tmp_path,
        """
        import time
        from OpenGL.GL import *
        from OpenGL.GLUT import *

        seen = []
        start = time.time()

        def display():
            seen.append((glutGet(GLUT_ELAPSED_TIME), round(time.time() - start, 6), time.perf_counter()))
            time.sleep(10)  # returns at once: the clock moves by turns
            glClear(GL_COLOR_BUFFER_BIT)
        """,
        frames=4,
    )
    assert [ms for ms, _, _ in names["seen"]] == [0, 16, 33, 50]
    assert [s for _, s, _ in names["seen"]] == pytest.approx([0, 1 / 60, 2 / 60, 3 / 60], abs=1e-5)


def test_an_exception_in_a_callback_is_the_programs_own_line(tmp_path):
    from app.glut.errors import ProgramError

    with pytest.raises(ProgramError, match=r"program\.py:6: ZeroDivisionError"):
        run(
            tmp_path,
            """
            from OpenGL.GL import *
            from OpenGL.GLUT import *

            def display():
                1 / 0
            """,
        )


def test_a_key_is_a_press_then_a_release(tmp_path):
    path = tmp_path / "keys.py"
    path.write_text(
        textwrap.dedent(
            """
            from OpenGL.GL import *
            from OpenGL.GLUT import *

            seen = []

            def display():
                glClear(GL_COLOR_BUFFER_BIT)

            glutInit()
            glutCreateWindow(b"keys")
            glutDisplayFunc(display)
            glutKeyboardFunc(lambda key, x, y: seen.append(("down", key)))
            glutKeyboardUpFunc(lambda key, x, y: seen.append(("up", key)))
            glutSpecialFunc(lambda key, x, y: seen.append(("special", key)))
            glutSpecialUpFunc(lambda key, x, y: seen.append(("special up", key)))
            glutMainLoop()
            """
        )
    )
    scene = find_scene(str(path))()
    render_frames(scene, (8, 8), events=parse_events("a left"))
    seen = scene.runtime.callback("display").__globals__["seen"]
    assert seen == [("down", b"a"), ("up", b"a"), ("special", 100), ("special up", 100)]
