"""The program's own `import` statements, and only those: the program runs with a `__builtins__` of
its own whose `__import__` hands out the stand-in OpenGL modules and the virtual `time`. PyOpenGL's
imports of itself, numpy's, and the application's never pass through here, so the native path runs
on PyOpenGL untouched. Modules and packages beside the program (`import mouseInteractor`, `from
shapes.square import paint`, and their relative imports) are loaded with the same builtins, since
they too call GL; they are kept per program, not in sys.modules."""

from __future__ import annotations

import builtins
import importlib.machinery
import importlib.util
import types
from pathlib import Path

from app.glut.late_binding import OpenGLPackage, is_replaced, place, replacement


class ProgramImports:
    def __init__(self, folder: Path, time_module: types.ModuleType, files: set[str]):
        self.folder = folder
        self.time_module = time_module
        self.files = files  # grows with each module loaded from beside the program
        self.package = None
        self.helpers: dict[str, types.ModuleType] = {}
        self.builtins = dict(vars(builtins), __import__=self.hooked_import)

    def hooked_import(self, name, globals=None, locals=None, fromlist=(), level=0):
        if level > 0:  # `from .colour import RED` inside a package beside the program
            package = (globals or {}).get("__package__") or ""
            absolute = importlib.util.resolve_name("." * level + name, package) if name else package
            if absolute.split(".")[0] in self.helpers:
                module = self.local(absolute)
                self._from_list(module, fromlist)
                return module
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
            if name.split(".")[:2] in (["OpenGL", "Tk"], ["OpenGL", "GLX"], ["OpenGL", "WGL"]):
                # Another windowing toolkit's window would open beside ours and wait for its own
                # main loop, so it is refused by name.
                raise NotImplementedError(
                    f"{name} ({place(self.files)}): programs run in GLUT's window; {name} is not supported"
                )
            if name == "time":
                return self.time_module
            if self.is_local(name):
                module = self.local(name)
                if not fromlist:
                    return self.helpers[name.split(".")[0]]
                self._from_list(module, fromlist)
                return module
        return builtins.__import__(name, globals, locals, fromlist, level)

    def opengl(self) -> OpenGLPackage:
        if self.package is None:
            self.package = OpenGLPackage()
        return self.package

    def is_local(self, name: str) -> bool:
        top = name.split(".")[0]
        if top in self.helpers:
            return True
        spec = importlib.machinery.PathFinder.find_spec(top, [str(self.folder)])
        return spec is not None and (spec.origin or "").endswith(".py")

    def local(self, name: str) -> types.ModuleType:
        """A module or package from beside the program, loaded with the program's builtins and kept
        here (not in sys.modules: another program's `shapes` is another module)."""
        if name in self.helpers:
            return self.helpers[name]
        parent_name, _, child = name.rpartition(".")
        parent = self.local(parent_name) if parent_name else None
        path = getattr(parent, "__path__", None) if parent else [str(self.folder)]
        spec = importlib.machinery.PathFinder.find_spec(name, path) if path is not None else None
        if spec is None:
            raise ModuleNotFoundError(f"No module named {name!r} beside the program", name=name)
        module = importlib.util.module_from_spec(spec)
        module.__builtins__ = self.builtins
        self.helpers[name] = module
        self.files.add(spec.origin)
        if parent is not None:
            setattr(parent, child, module)
        spec.loader.exec_module(module)
        return module

    def _from_list(self, module: types.ModuleType, fromlist) -> None:
        for item in fromlist or ():
            if item != "*" and not hasattr(module, item) and hasattr(module, "__path__"):
                sub = f"{module.__name__}.{item}"
                if importlib.machinery.PathFinder.find_spec(sub, module.__path__) is not None:
                    self.local(sub)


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
