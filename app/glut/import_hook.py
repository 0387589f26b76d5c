"""The program's own `import` statements, and only those: the program runs with a `__builtins__` of
its own whose `__import__` hands out the stand-in OpenGL modules and the virtual `time`. PyOpenGL's
imports of itself, numpy's, and the application's never pass through here, so the native path runs
on PyOpenGL untouched. Modules beside the program (`import mouseInteractor`) are loaded with the
same builtins, since they too call GL."""

from __future__ import annotations

import builtins
import importlib.machinery
import types
from pathlib import Path

from app.glut.late_binding import OpenGLPackage, is_replaced, replacement


class ProgramImports:
    def __init__(self, folder: Path, time_module: types.ModuleType, files: set[str]):
        self.folder = folder
        self.time_module = time_module
        self.files = files  # grows with each module loaded from beside the program
        self.package = None
        self.helpers: dict[str, types.ModuleType] = {}
        self.builtins = dict(vars(builtins), __import__=self.hooked_import)

    def hooked_import(self, name, globals=None, locals=None, fromlist=(), level=0):
        if level == 0:
            if is_replaced(name):
                if not fromlist:
                    _link_submodules(name)  # `import OpenGL.GLUT.freeglut`: reachable as attributes
                    return self.opengl()
                module = replacement(name)
                for item in fromlist:
                    sub = f"{name}.{item}"
                    if item != "*" and not hasattr(module, item) and _is_module(sub):
                        setattr(module, item, replacement(sub))
                return module
            if name == "OpenGL":
                return self.opengl()
            if name == "time":
                return self.time_module
            helper = self.helper(name)
            if helper is not None:
                return helper
        return builtins.__import__(name, globals, locals, fromlist, level)

    def opengl(self) -> OpenGLPackage:
        if self.package is None:
            self.package = OpenGLPackage()
        return self.package

    def helper(self, name: str) -> types.ModuleType | None:
        if "." in name:
            return None
        if name in self.helpers:
            return self.helpers[name]
        spec = importlib.machinery.PathFinder.find_spec(name, [str(self.folder)])
        if spec is None or not (spec.origin or "").endswith(".py") or spec.submodule_search_locations:
            return None
        module = types.ModuleType(name)
        module.__file__ = spec.origin
        module.__builtins__ = self.builtins
        self.helpers[name] = module
        self.files.add(spec.origin)
        source = Path(spec.origin).read_text(encoding="utf-8", errors="replace")
        exec(compile(source, spec.origin, "exec"), vars(module))
        return module


def _is_module(name: str) -> bool:
    import importlib.util

    try:
        return importlib.util.find_spec(name) is not None
    except (ImportError, ValueError):
        return False


def _link_submodules(name: str) -> None:
    parts = name.split(".")
    for end in range(3, len(parts) + 1):
        parent, child = ".".join(parts[: end - 1]), ".".join(parts[:end])
        setattr(replacement(parent), parts[end - 1], replacement(child))
