"""An X display for the native pipeline when the command line asks for it: Mesa's GLUT solids are
freeglut's, and freeglut's glutInit needs one. Without DISPLAY a private Xvfb serves the command
(as `compare` does); without Xvfb either, one line says what is missing."""

from __future__ import annotations

from contextlib import ExitStack, contextmanager

from app.cli.args import CliError


@contextmanager
def native_display(fixed_function: str):
    """app/programs/running.py's display for the native pipeline, with its failure as one CliError."""
    from app.programs.running import native_display as display

    with ExitStack() as stack:
        try:
            stack.enter_context(display(fixed_function))
        except RuntimeError as exc:  # no DISPLAY and no Xvfb to make one
            raise CliError(f"--fixed-function native needs an X display for freeglut: {exc}") from None
        yield
