"""Where a scene comes from: a shipped scene's name (`scenes/`), or a path to a program file.

`find_scenes(spec)` is what every command that takes a scene calls:
  "raster-copy"            a shipped scene
  "path/to/my_scene.py"    every `Scene` subclass defined in that file, in the file's order
  "path/to/file.py:name"   the one scene called `name` in that file
  "path/to/program.py"     an unmodified PyOpenGL + GLUT script (no Scene subclass, imports
                           OpenGL.GLUT or calls glutMainLoop): one scene that runs it (app/glut/)
A spec that names nothing raises `ProgramError` with one line saying what was wrong and what is
accepted.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

from app.glut.errors import ProgramError, user_error
from app.glut.program_scene import is_glut_program, program_scene_class
from app.programs.running import PROGRAM_MODULE_PREFIX
from app.scene.base import Scene

__all__ = ["ProgramError", "find_scene", "find_scenes", "scenes_in_file", "user_error"]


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
    source = path.read_text(encoding="utf-8", errors="replace")
    if is_glut_program(source):
        # A script runs at import: it is never imported here, only run by its scene's init.
        cls = program_scene_class(path)
        return {cls.name: cls}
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
    module_name = f"{PROGRAM_MODULE_PREFIX}{abs(hash(str(resolved))):x}"
    spec = importlib.util.spec_from_file_location(module_name, resolved)
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    try:
        spec.loader.exec_module(module)
    except Exception as exc:
        del sys.modules[module_name]
        raise ProgramError(user_error(exc, resolved)) from exc
    return module
