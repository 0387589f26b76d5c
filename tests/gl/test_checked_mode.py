"""The checked mode (docs/errors.md): off in the plain `app.headless` API, where GL errors wait for
glGetError; on for scenes and programs the CLI and the window run, where a recorded error raises
GLError naming the call, the error and the user's file and line — the same on both pipelines."""

from __future__ import annotations

import inspect

import pytest

import app
from app.enums.gl_error import GLError
from app.scene.headless import render_scene


def _line_of(marker: str) -> int:
    lines = inspect.getsource(inspect.getmodule(_line_of)).splitlines()
    return next(i for i, text in enumerate(lines, 1) if text.endswith(marker))


@pytest.mark.parametrize("fixed_function", ("emulated", "native"))
def test_checked_raises_naming_the_call_the_error_and_the_line(fixed_function):
    with app.headless((8, 8), fixed_function=fixed_function, checked=True) as gl:
        with pytest.raises(GLError) as caught:
            gl.glEnable(0x1234)  # marker: enable
        with pytest.raises(GLError) as popped:
            gl.glPopMatrix()  # marker: pop
        with pytest.raises(GLError) as ortho:
            gl.gluOrtho2D(0.0, 0.0, -1.0, 1.0)  # marker: ortho
        assert gl.glGetError() == 0  # raised, not left pending
    where = f"{__file__}:{_line_of('# marker: enable')}: glEnable: GL_INVALID_ENUM"
    assert str(caught.value).startswith(where)
    assert caught.value.err == gl.GL_INVALID_ENUM and caught.value.call == "glEnable"
    assert str(popped.value).startswith(
        f"{__file__}:{_line_of('# marker: pop')}: glPopMatrix: GL_STACK_UNDERFLOW"
    )
    assert ortho.value.err == gl.GL_INVALID_VALUE
    assert str(ortho.value).startswith(f"{__file__}:{_line_of('# marker: ortho')}: glu")


def test_unchecked_records_for_glgeterror():
    with app.headless((8, 8)) as gl:
        gl.glEnable(0x1234)
        gl.glPopMatrix()  # dropped: the first error sticks
        gl.gluOrtho2D(0.0, 0.0, -1.0, 1.0)
        assert gl.glGetError() == gl.GL_INVALID_ENUM
        assert gl.glGetError() == 0


def test_gluortho2d_degenerate_records_glortho_invalid_value_as_libglu():
    """libGLU's gluOrtho2D is glOrtho(l, r, b, t, -1, 1): Mesa records GL_INVALID_VALUE."""
    results = {}
    for fixed_function in ("emulated", "native"):
        with app.headless((8, 8), fixed_function=fixed_function) as gl:
            try:
                gl.gluOrtho2D(1.0, 1.0, 0.0, 1.0)
                code = gl.glGetError()
            except Exception as exc:  # PyOpenGL's own GLError natively (its ERROR_CHECKING)
                code = getattr(exc, "err", None)
            results[fixed_function] = code
    assert results == {"emulated": 0x0501, "native": 0x0501}


class _BadScene:
    """A scene whose display makes a GL error: run as the CLI runs scenes, checked."""

    size = (8, 8)

    def init(self, gl):
        pass

    def reshape(self, gl, width, height):
        pass

    def display(self, gl):
        gl.glMatrixMode(0x1234)  # marker: scene


def test_scenes_run_checked():
    with pytest.raises(GLError, match=rf"{_line_of('# marker: scene')}: glMatrixMode: GL_INVALID_ENUM"):
        render_scene(_BadScene())
