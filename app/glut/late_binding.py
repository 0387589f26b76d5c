"""The program's `OpenGL.GL`, `OpenGL.GLU` and `OpenGL.GLUT`: PyOpenGL's own modules with every GL,
GLU and GLUT function replaced by a late-bound stand-in.

`from OpenGL.GL import *` copies names once, when the program is imported; the stand-in it copies
looks the call up at each call in the session that is current then (the program's `gl` namespace and
its GLUT runtime), so the same script runs on the emulation and on Mesa. Constants, ctypes types and
helpers (`GL_TRIANGLES`, `GLfloat_4`, `as_8_bit`) are PyOpenGL's own objects.

A call the current namespace lacks raises NotImplementedError naming the call and the program's
file and line, never a silent no-op; `if not glUseProgram:` asks the current namespace, as
PyOpenGL's `bool(function)` asks the driver."""

from __future__ import annotations

import re
import sys
import types
from pathlib import Path

from app.glut.shader_helpers import EMULATED_HELPERS
from app.oracle.pyopengl_platform import choose_osmesa

FUNCTION_NAME = re.compile(r"(glu?t?|gle)[A-Z]")
REPLACED = ("OpenGL.GL", "OpenGL.GLU", "OpenGL.GLUT", "OpenGL.GLE")  # GLE: the tubing library

_sessions: list = []  # the innermost is current: a program's code runs inside `Session.active()`


class NoSession(RuntimeError):
    pass


def current():
    if not _sessions:
        raise NoSession("a GL call outside the program's callbacks: no GL context is current")
    return _sessions[-1]


def current_or_none():
    return _sessions[-1] if _sessions else None


def push(session) -> None:
    _sessions.append(session)


def pop(session) -> None:
    assert _sessions and _sessions[-1] is session
    _sessions.pop()


class GLFunction:
    """One GL/GLU/GLUT entry point, bound at call time."""

    __slots__ = ("__name__", "__qualname__", "real_name", "origin", "_session", "_target")

    def __init__(self, name: str, real_name: str | None = None, origin: str = "OpenGL.GL"):
        self.__name__ = self.__qualname__ = name
        self.real_name = real_name  # PyOpenGL's alias target: glTranslate is glTranslated
        self.origin = origin  # the PyOpenGL module it stands in for (OpenGL.GL.ARB.multitexture …)
        self._session = self._target = None  # the last session's binding: a call is one check

    def __call__(self, *args, **kwargs):
        session = _sessions[-1] if _sessions else current()
        if session is not self._session:
            self._target, self._session = session.resolve(self), session
        return self._target(*args, **kwargs)

    def __bool__(self) -> bool:
        session = current_or_none()
        return session is None or session.has(self)

    def __repr__(self) -> str:
        return f"<late-bound {self.__name__}>"


class HelperFunction:
    """A PyOpenGL helper written on PyOpenGL's own GL calls (`OpenGL.GL.shaders.compileShader`):
    real on the native pipeline; on the emulation it would call PyOpenGL with no context, so it is
    refused by name."""

    __slots__ = ("__name__", "qualified", "real")

    def __init__(self, qualified: str, real):
        self.__name__ = real.__name__
        self.qualified = qualified
        self.real = real

    def __call__(self, *args, **kwargs):
        session = current()
        if session.native:
            return self.real(*args, **kwargs)
        emulated = EMULATED_HELPERS.get(self.qualified)
        if emulated is not None:
            return emulated(session.gl, *args, **kwargs)
        raise NotImplementedError(session.missing_message(self.qualified))


def pyopengl_module(name: str) -> types.ModuleType:
    """PyOpenGL's own module `name` (imported with the OSMesa platform chosen, as the oracle needs)."""
    choose_osmesa()
    __import__(name)
    return sys.modules[name]


_replacements: dict[str, types.ModuleType] = {}


def replacement(name: str) -> types.ModuleType:
    """The stand-in for PyOpenGL module `name` (OpenGL.GL, OpenGL.GL.shaders, OpenGL.GLUT, …),
    built once per process: its stand-ins are session-independent."""
    module = _replacements.get(name)
    if module is None:
        module = _replacements[name] = _build(name, pyopengl_module(name))
    return module


def _build(name: str, real: types.ModuleType) -> types.ModuleType:
    module = types.ModuleType(name, real.__doc__)
    module.__file__ = getattr(real, "__file__", None)
    if hasattr(real, "__path__"):
        module.__path__ = []  # a package: submodules are imported through the hook, not found here
    for attr in dir(real):
        if attr.startswith("__"):
            continue
        value = getattr(real, attr)
        if callable(value) and not isinstance(value, type) and FUNCTION_NAME.match(attr):
            target = getattr(value, "__name__", attr)
            alias = target if isinstance(target, str) and target != attr else None
            value = GLFunction(attr, alias, name)
        elif isinstance(value, types.FunctionType) and value.__module__.startswith(REPLACED):
            value = HelperFunction(f"{name.rsplit('.', 1)[-1]}.{attr}", value)
        elif isinstance(value, types.ModuleType) and value.__name__.startswith(
            tuple(r + "." for r in REPLACED)
        ):
            continue  # a submodule: `from OpenGL.GL import shaders` goes through the hook
        setattr(module, attr, value)
    if hasattr(real, "__all__"):
        module.__all__ = list(real.__all__)
    return module


def is_replaced(name: str) -> bool:
    return any(name == r or name.startswith(r + ".") for r in REPLACED)


class OpenGLPackage(types.ModuleType):
    """What `import OpenGL.GL` binds to `OpenGL` in the program: PyOpenGL's package with the GL, GLU
    and GLUT attributes replaced; other attributes (OpenGL.ERROR_CHECKING = False) are PyOpenGL's."""

    def __init__(self):
        super().__init__("OpenGL")
        object.__setattr__(self, "_real", pyopengl_module("OpenGL"))

    def __getattr__(self, attr):
        full = f"OpenGL.{attr}"
        if is_replaced(full):
            return replacement(full)
        return getattr(object.__getattribute__(self, "_real"), attr)

    def __setattr__(self, attr, value):
        if attr.isupper():
            # A configuration flag (OpenGL.ERROR_CHECKING = False): PyOpenGL read its configuration
            # when the application imported it, so the flag is kept here for the program to read back.
            object.__setattr__(self, attr, value)
            return
        setattr(object.__getattribute__(self, "_real"), attr, value)


def program_frame(files: set[str]):
    """The innermost frame running the program's own code (its file or a module beside it)."""
    frame = sys._getframe(1)
    while frame is not None:
        if frame.f_code.co_filename in files:
            return frame
        frame = frame.f_back
    return None


def place(files: set[str]) -> str:
    frame = program_frame(files)
    return f"{Path(frame.f_code.co_filename).name}:{frame.f_lineno}" if frame else "the program"
