"""Where a scene comes from: a shipped scene's name (`scenes/`), or a path to a program file.

`find_scenes(spec)` is what every command that takes a scene calls:
  "raster-copy"            a shipped scene
  "path/to/my_scene.py"    every `Scene` subclass defined in that file, in the file's order
  "path/to/file.py:name"   the one scene called `name` in that file
A spec that names nothing raises `ProgramError` with one line saying what was wrong and what is
accepted.
"""

from __future__ import annotations

import importlib.util
import sys
import traceback
from pathlib import Path

from app.scene.base import Scene


class ProgramError(Exception):
    """A spec or a program file that cannot give a scene; the message is for the user."""


def find_scenes(spec: str) -> list[type[Scene]]:
    path, _, name = spec.partition(".py:")
    if name:
        path += ".py"
    if not path.endswith(".py"):
        return [_shipped(spec)]
    found = scenes_in_file(Path(path))
    if not name:
        return list(found.values())
    if name not in found:
        raise ProgramError(f"{path} has no scene {name!r}; accepted: {', '.join(found)}")
    return [found[name]]


def find_scene(spec: str) -> type[Scene]:
    """The first scene `spec` names (the only one, for a name or `path.py:name`)."""
    return find_scenes(spec)[0]


def _shipped(name: str) -> type[Scene]:
    from scenes import all_scenes

    scenes = all_scenes()
    if name not in scenes:
        raise ProgramError(
            f"unknown scene {name!r}; accepted: {', '.join(scenes)}, or a path to a .py scene file"
        )
    return scenes[name]


def scenes_in_file(path: Path) -> dict[str, type[Scene]]:
    """Every `Scene` subclass the file defines, by name, in definition order. The file is imported by
    its path under a module name of its own, so two files called `scene.py` do not collide."""
    path = Path(path)
    if not path.is_file():
        raise ProgramError(f"no such program file: {path}")
    module = import_file(path)
    found = {
        value.name: value
        for value in vars(module).values()
        if isinstance(value, type)
        and issubclass(value, Scene)
        and value is not Scene
        and value.__module__ == module.__name__
    }
    if not found:
        raise ProgramError(f"{path} defines no Scene subclass (class MyScene(Scene): ...)")
    return found


def import_file(path: Path):
    resolved = path.resolve()
    module_name = f"datorgrafik_program_{abs(hash(str(resolved))):x}"
    spec = importlib.util.spec_from_file_location(module_name, resolved)
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    try:
        spec.loader.exec_module(module)
    except Exception as exc:
        del sys.modules[module_name]
        raise ProgramError(user_error(exc, resolved)) from exc
    return module


def user_error(exc: BaseException, path: Path) -> str:
    """The user's own place and message: the innermost frame in their file, or a syntax error's line."""
    if isinstance(exc, SyntaxError):
        return f"{exc.filename}:{exc.lineno}: {type(exc).__name__}: {exc.msg}"
    frames = [f for f in traceback.extract_tb(exc.__traceback__) if Path(f.filename).resolve() == path]
    where = f"{frames[-1].filename}:{frames[-1].lineno}: " if frames else f"{path}: "
    return f"{where}{type(exc).__name__}: {exc}"
