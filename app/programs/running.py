"""What a headless run of a program needs around it."""

from __future__ import annotations

from contextlib import nullcontext


def native_display(fixed_function: str):
    """Mesa's GLUT solids are freeglut's, whose glutInit needs an X display: a private Xvfb when
    there is none (app/oracle/virtual_display.py); nothing for the emulation."""
    if fixed_function != "native":
        return nullcontext()
    from app.oracle.virtual_display import virtual_display

    return virtual_display()
