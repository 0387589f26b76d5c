"""A program's own mistakes, told as its own file and line: no traceback of the application."""

from __future__ import annotations

import traceback
from pathlib import Path


class ProgramError(Exception):
    """A spec or a program file that cannot give a scene, or a program that failed; the message is
    one line for the user (the command line prints it and exits 2)."""


def user_error(exc: BaseException, files) -> str:
    """The user's own place and message: the innermost frame in one of their files, or a syntax
    error's line. `files` is a path or a set of paths (a program and the modules beside it)."""
    if isinstance(exc, SyntaxError):
        return f"{exc.filename}:{exc.lineno}: {type(exc).__name__}: {exc.msg}"
    wanted = {str(Path(f).resolve()) for f in ([files] if isinstance(files, (str, Path)) else files)}
    frames = [f for f in traceback.extract_tb(exc.__traceback__) if str(Path(f.filename).resolve()) in wanted]
    where = f"{frames[-1].filename}:{frames[-1].lineno}: " if frames else f"{sorted(wanted)[0]}: "
    return f"{where}{type(exc).__name__}: {exc}"


def user_place(exc: BaseException, files) -> str | None:
    """`file.py:line` of the innermost frame of the user's own code, or None."""
    wanted = {str(Path(f).resolve()) for f in files}
    frames = [f for f in traceback.extract_tb(exc.__traceback__) if str(Path(f.filename).resolve()) in wanted]
    return f"{Path(frames[-1].filename).name}:{frames[-1].lineno}" if frames else None
