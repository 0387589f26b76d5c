"""What a run of a program needs around it: its own folder, its own error lines, an X display."""

from __future__ import annotations

import os
import sys
from contextlib import contextmanager, nullcontext
from pathlib import Path

from app.glut.errors import ProgramError, user_error

PROGRAM_MODULE_PREFIX = "datorgrafik_program_"  # scene files' modules (app/programs/catalog.py)


def native_display(fixed_function: str):
    """Mesa's GLUT solids are freeglut's, whose glutInit needs an X display: a private Xvfb when
    there is none (app/oracle/virtual_display.py); nothing for the emulation."""
    if fixed_function != "native":
        return nullcontext()
    from app.oracle.virtual_display import virtual_display

    return virtual_display()


def scene_file(cls) -> Path | None:
    """The file a scene class was loaded from by path (app/programs/catalog.py), else None."""
    if not cls.__module__.startswith(PROGRAM_MODULE_PREFIX):
        return None
    path = getattr(sys.modules.get(cls.__module__), "__file__", None)
    return Path(path).resolve() if path else None


@contextmanager
def user_code(scene):
    """A scene file runs in its own folder (its data files load from beside it), and its own failure
    (an exception in its display, say) is its file:line: message, a ProgramError; the shipped
    scenes' and the application's failures stay tracebacks."""
    path = scene_file(type(scene))
    if path is None:
        yield
        return
    saved = os.getcwd()
    os.chdir(Path(path).resolve().parent)
    try:
        yield
    except (NotImplementedError, ProgramError):
        raise
    except Exception as exc:
        raise ProgramError(user_error(exc, Path(path).resolve())) from exc
    finally:
        os.chdir(saved)
