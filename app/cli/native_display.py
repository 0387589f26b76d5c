"""An X display for the native pipeline when the command line asks for it: Mesa's GLUT solids are
freeglut's, and freeglut's glutInit needs one. Without DISPLAY a private Xvfb serves the command
(as `compare` does); without Xvfb either, one line says what is missing."""

from __future__ import annotations

from contextlib import contextmanager

from app.cli.args import CliError


@contextmanager
def native_display(fixed_function: str):
    if fixed_function != "native":
        yield
        return
    from app.oracle.virtual_display import virtual_display

    try:
        display = virtual_display()
        display.__enter__()
    except RuntimeError as exc:
        raise CliError(f"--fixed-function native needs an X display for freeglut: {exc}") from None
    try:
        yield
    except BaseException as exc:
        if not display.__exit__(type(exc), exc, exc.__traceback__):
            raise
    else:
        display.__exit__(None, None, None)
