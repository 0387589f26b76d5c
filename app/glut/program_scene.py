"""An unmodified PyOpenGL + GLUT program as a `Scene`, so the window, `render`, `compare` and the
snapshots take it as they take the shipped scenes.

init(gl) runs the script as `__main__` (in its own folder, with its own `sys.argv`) with the stand-in
OpenGL modules, until glutMainLoop unwinds it; its callbacks are then the scene's:
  reshape(gl, w, h)  the reshape callback (or GLUT's default glViewport), and visibility
  display(gl)        one turn of the main loop: due timers, display if posted, idle (1/60 s a turn
                     headless; in the window, whose idle(t) tells the time, the wall clock)
  key(k)             keyboard with `bytes` (as PyOpenGL delivers them) or special (arrow names …)
  mouse / drag / move / scroll   mouse, motion, passive motion, the wheel (buttons 3 and 4)
  menu(n)            the n-th entry of the attached menus (the window: the menu's button, then 1-9)
sys.exit(), glutLeaveMainLoop() and glutDestroyWindow() in a callback end the program: later turns
draw nothing, and the last frame stays."""

from __future__ import annotations

import ast
import os
import random
import sys
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from app.glut.errors import ProgramError, user_error, user_place
from app.glut.import_hook import ProgramImports
from app.glut.runtime import GlutRuntime, MainLoopEntered, ProgramExited
from app.glut.session import Session
from app.scene.base import Scene

# The window's buttons (glfw: left, right, middle) as GLUT's (left, middle, right).
GLUT_BUTTON = {0: 0, 1: 2, 2: 1}
GLUT_DOWN, GLUT_UP = 0, 1
GLUT_VISIBLE = 1
SPECIAL = {
    **{f"f{n}": n for n in range(1, 13)},
    "left": 100,
    "up": 101,
    "right": 102,
    "down": 103,
    "page_up": 104,
    "page_down": 105,
    "home": 106,
    "end": 107,
    "insert": 108,
}
MODIFIER_BITS = {"shift": 1, "ctrl": 2, "alt": 4}  # GLUT_ACTIVE_SHIFT, _CTRL, _ALT
DEFAULT_SIZE = (300, 300)  # GLUT's window without glutInitWindowSize


class ProgramScene(Scene):
    """A GLUT program (the class made for each file by `program_scene_class`)."""

    path: Path = Path()
    source: str = ""
    is_program = True

    def __init__(self, **values):
        super().__init__(**values)
        self.runtime: GlutRuntime | None = None
        self.session: Session | None = None
        self.files = {str(self.path)}
        self.exited = False
        self.wall_clock: float | None = None
        self.exit_place: str | None = None
        self.menu_open = False
        self.keys = dict(type(self).keys)

    # --- running the program's code ------------------------------------------------------
    @contextmanager
    def running(self):
        """The program's surroundings while its code runs: its session current, its folder the
        working directory, its folder first on sys.path; its failures told as its own lines."""
        saved = os.getcwd(), sys.argv, list(sys.path)
        os.chdir(self.path.parent)
        sys.argv = [str(self.path)]
        sys.path.insert(0, str(self.path.parent))
        activate = getattr(self.session.gl, "activate", None)
        if activate is not None:
            activate()  # a namespace that shares the GL dispatch with the window (native in the window)
        try:
            with self.session:
                yield
        except (ProgramExited, SystemExit) as exc:
            self.exited = True
            self.exit_place = user_place(exc, self.files)
        except MainLoopEntered:
            raise
        except NotImplementedError as exc:
            where = user_place(exc, self.files)
            text = str(exc)
            if where and self.path.name not in text:
                text = f"{text} ({where})"
            raise NotImplementedError(text).with_traceback(exc.__traceback__) from None
        except ProgramError:
            raise
        except Exception as exc:
            raise ProgramError(user_error(exc, self.files)) from exc
        finally:
            os.chdir(saved[0])
            sys.argv = saved[1]
            sys.path[:] = saved[2]

    def init(self, gl) -> None:
        size = tuple(getattr(gl, "size", None) or (gl.width, gl.height))
        self.runtime = GlutRuntime(size)
        imports = ProgramImports(self.path.parent, self.runtime.clock.time_module(), self.files)
        self.session = Session(gl, self.runtime, self.files)
        namespace = {
            "__name__": "__main__",
            "__file__": str(self.path),
            "__builtins__": imports.builtins,
            "__package__": None,
        }
        code = compile(self.source, str(self.path), "exec")
        random.seed(0)  # programs that scatter things at random scatter them alike on both pipelines
        np.random.seed(0)
        entered = False
        try:
            with self.running():
                exec(code, namespace)
        except MainLoopEntered:
            entered = True
        if not entered:
            self._stopped_before_main_loop()
        if self.runtime.main_window() is None:
            raise ProgramError(f"{self.path}: glutMainLoop() without a window (glutCreateWindow)")
        items = self.runtime.menu_items()
        if items:
            self.keys["menu"] = "its button, then 1-9: " + ", ".join(
                f"{n} {label}" for n, (label, *_rest) in enumerate(items[:9], 1)
            )

    def _stopped_before_main_loop(self):
        if not self.exited:
            raise ProgramError(f"{self.path}: the program ran to its end without entering glutMainLoop()")
        where = f" at {self.exit_place}" if self.exit_place else ""
        absent = self.session.found_absent
        if absent and not self.session.native:
            # The program looked for a call (`if not glVertexPointer:`), found it missing and stopped.
            raise NotImplementedError(
                f"{absent[0]} is not emulated yet: the program tested for it and exited{where} "
                "before glutMainLoop(); see `datorgrafik gl-calls`"
            )
        raise ProgramError(f"{self.path}: the program exited{where} without entering glutMainLoop()")

    def reshape(self, gl, width: int, height: int) -> None:
        window = self.runtime.main_window()
        self.runtime.size = window.size = (width, height)
        window.redisplay = True
        with self.running():
            callback = window.callbacks.get("reshape")
            if callback is not None:
                callback(width, height)
            else:
                gl.glViewport(0, 0, width, height)  # freeglut's default reshape
            if not window.shown:
                window.shown = True
                for name in ("visibility", "window_status"):
                    if window.callbacks.get(name) is not None:
                        window.callbacks[name](GLUT_VISIBLE if name == "visibility" else 0)

    def display(self, gl) -> None:
        if self.exited:
            return
        with self.running():
            if self.wall_clock is None:
                self.runtime.turn()
            else:
                self.runtime.clock.now = max(self.runtime.clock.now, self.wall_clock)
                self.runtime.turn(advance=False)

    # --- what the program asks of the window (app/scene/window.py reads these) ---------------
    @property
    def window_title(self) -> str | None:
        """The title of its window: glutCreateWindow's, or glutSetWindowTitle's since."""
        window = self.runtime.main_window() if self.runtime is not None else None
        return window.title if window is not None and window.title else None

    @property
    def redrew(self) -> bool:
        """Whether the last turn called the display callback (most turns of a still picture do not):
        the window's error over the last good frame stays until the program draws again."""
        return bool(self.runtime is not None and getattr(self.runtime, "displayed", False))

    @property
    def fullscreen(self) -> bool:
        """glutFullScreen (True) or glutLeaveFullScreen (False), the latest of them."""
        window = self.runtime.main_window() if self.runtime is not None else None
        return bool(window is not None and window.fullscreen)

    def idle(self, t: float) -> None:
        """The window tells the time before each frame: there the program's clock is the wall
        clock, as under GLUT. Headless runs never call this: their clock is the virtual one."""
        self.wall_clock = t

    # --- events ------------------------------------------------------------------------
    def _call(self, name: str, *args) -> None:
        if self.exited:
            return
        callback = self.runtime.callback(name)
        if callback is not None:
            with self.running():
                callback(*args)

    def key(self, k: str) -> None:
        x, y = self.runtime.mouse_at
        if self.menu_open:
            self.menu_open = False
            if k in "123456789" and len(k) == 1 and int(k) <= len(self.runtime.menu_items()):
                self.menu(int(k))
            return
        # A key is a tap: pressed, then released (the window and --keys report presses only), so a
        # program that tracks held keys with glutKeyboardUpFunc sees it let go.
        if k in SPECIAL:
            self._call("special", SPECIAL[k], x, y)
            self._call("special_up", SPECIAL[k], x, y)
        elif len(k) == 1:
            self._call("keyboard", k.encode("latin-1"), x, y)
            self._call("keyboard_up", k.encode("latin-1"), x, y)

    def mouse(self, button: int, action: int, x: int, y: int) -> None:
        glut_button = GLUT_BUTTON.get(button, button)
        self.runtime.mouse_at = (int(x), int(y))
        self.runtime.modifiers = sum(MODIFIER_BITS[m] for m in self.modifiers if m in MODIFIER_BITS)
        if self.runtime.attached_menu(glut_button) is not None:
            if action:
                self.menu_open = True
                self.print_menu()
            return
        self._call("mouse", glut_button, GLUT_DOWN if action else GLUT_UP, int(x), int(y))

    def drag(self, x: int, y: int) -> None:
        self.runtime.mouse_at = (int(x), int(y))
        self._call("motion", int(x), int(y))

    def move(self, x: int, y: int) -> None:
        """The pointer moved with no button held: the passive motion callback."""
        self.runtime.mouse_at = (int(x), int(y))
        self._call("passive_motion", int(x), int(y))

    def scroll(self, dy: float) -> None:
        x, y = self.runtime.mouse_at
        direction = 1 if dy > 0 else -1
        if self.runtime.callback("mouse_wheel") is not None:
            self._call("mouse_wheel", 0, direction, x, y)
            return
        button = 3 if dy > 0 else 4  # freeglut reports the wheel as buttons 3 and 4
        self._call("mouse", button, GLUT_DOWN, x, y)
        self._call("mouse", button, GLUT_UP, x, y)

    def menu(self, index: int) -> None:
        if self.exited:
            return
        with self.running():
            self.runtime.choose_menu_item(index)

    def print_menu(self) -> None:
        for n, (label, *_rest) in enumerate(self.runtime.menu_items()[:9], 1):
            print(f"  menu {n}: {label}", flush=True)


def is_glut_program(source: str) -> bool:
    """A script that imports OpenGL.GLUT or calls glutMainLoop, and defines no Scene."""
    try:
        tree = ast.parse(source)
    except SyntaxError:
        return "glutMainLoop" in source
    imports_glut = calls_main_loop = False
    for node in ast.walk(tree):
        if isinstance(node, ast.ClassDef) and any(
            getattr(base, "id", getattr(base, "attr", None)) == "Scene" for base in node.bases
        ):
            return False  # a scene file (it may draw GLUT's solids, but it is a Scene)
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("OpenGL.GLUT"):
            imports_glut = True
        elif isinstance(node, ast.Import) and any(a.name.startswith("OpenGL.GLUT") for a in node.names):
            imports_glut = True
        elif isinstance(node, ast.ImportFrom) and node.module == "OpenGL":
            imports_glut |= any(a.name == "GLUT" for a in node.names)
        elif isinstance(node, ast.Name) and node.id == "glutMainLoop":
            calls_main_loop = True
        elif isinstance(node, ast.Attribute) and node.attr == "glutMainLoop":
            calls_main_loop = True
    return imports_glut or calls_main_loop


def program_scene_class(path: Path) -> type[ProgramScene]:
    """The scene class for the GLUT program at `path` (it is not run until `init`)."""
    path = Path(path).resolve()
    source = path.read_text(encoding="utf-8", errors="replace")
    try:
        tree = ast.parse(source, str(path))
    except SyntaxError as exc:
        raise ProgramError(user_error(exc, path)) from None
    docstring = (ast.get_docstring(tree) or "").strip()
    summary = next((line.strip() for line in docstring.splitlines() if line.strip()), "")
    return type(
        f"GlutProgram_{path.stem}",
        (ProgramScene,),
        {
            "__doc__": summary
            if path.name in summary
            else f"{summary or 'A PyOpenGL + GLUT program'} ({path.name})",
            "__module__": __name__,
            "name": path.stem,
            "size": _window_size(tree),
            "path": path,
            "source": source,
            "params": {},
            "keys": {},
        },
    )


def _window_size(tree) -> tuple[int, int]:
    """The program's glutInitWindowSize(w, h), where both are literal numbers."""
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.Call)
            and getattr(node.func, "id", getattr(node.func, "attr", None)) == "glutInitWindowSize"
            and len(node.args) == 2
            and all(isinstance(a, ast.Constant) and isinstance(a.value, (int, float)) for a in node.args)
        ):
            return int(node.args[0].value), int(node.args[1].value)
    return DEFAULT_SIZE
