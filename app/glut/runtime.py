"""GLUT as the program sees it: one window, its callbacks, timers, menus and the main loop, played on
the virtual clock. The adapter (program_scene.py) delivers the window's events and turns the loop.

One turn of the main loop is freeglut's order (fg_main.c, glutMainLoopEvent then the idle call):
events, due timers, the display callback if a redisplay is pending, then the idle callback."""

from __future__ import annotations

from dataclasses import dataclass, field

from app.glut.clock import VirtualClock
from app.glut.late_binding import replacement
from app.glut.menus import Menu, MenuCalls


class MainLoopEntered(BaseException):
    """Raised by glutMainLoop to unwind the program's main(): the adapter takes over the loop.
    A BaseException, so a program's own `except Exception:` does not swallow it."""


class ProgramExited(BaseException):
    """glutLeaveMainLoop, glutDestroyWindow of the last window, or sys.exit() in a callback."""


@dataclass
class Window:
    title: str
    size: tuple[int, int]
    callbacks: dict = field(default_factory=dict)
    redisplay: bool = True  # a new window is exposed: its first turn displays
    shown: bool = False
    fullscreen: bool = False
    menus: dict = field(default_factory=dict)  # GLUT button -> menu id


class GlutRuntime(MenuCalls):
    def __init__(self, size: tuple[int, int]):
        self.glut = replacement("OpenGL.GLUT")  # PyOpenGL's constants, by their GLUT names
        self.clock = VirtualClock()
        self.size = size  # the framebuffer's size: the window is as large as the picture
        self.display_mode = 0
        self.displayed = False  # whether the last turn called the display callback
        self.windows: dict[int, Window] = {}
        self.window_id = 0
        self.idle = None
        self.timers: list = []  # [due s, order, callback, value]
        self.timer_order = 0
        self.menus: dict[int, Menu] = {}
        self.menu_id = 0
        self.mouse_at = (0, 0)
        self.modifiers = 0
        self.initialised = False

    # --- what the adapter calls ----------------------------------------------------------
    @property
    def window(self) -> Window | None:
        return self.windows.get(self.window_id)

    def main_window(self) -> Window | None:
        return next(iter(self.windows.values()), None)

    def callback(self, name: str):
        window = self.main_window()
        return window.callbacks.get(name) if window else None

    def turn(self, advance: bool = True) -> None:
        """One turn of glutMainLoop after the events: timers, display, idle; then the clock moves
        on 1/60 s (`advance`; the window sets the clock to the wall clock instead)."""
        self.displayed = False
        now = self.clock.now + 1e-9
        due = sorted(t for t in self.timers if t[0] <= now)
        for timer in due:
            self.timers.remove(timer)
            timer[2](timer[3])
        window = self.main_window()
        if window is not None and window.redisplay:
            window.redisplay = False
            display = window.callbacks.get("display")
            if display is None:
                raise RuntimeError("glutMainLoop: the window has no display callback (glutDisplayFunc)")
            self.window_id = next(iter(self.windows))
            display()
            self.displayed = True
        if self.idle is not None:
            self.idle()
        if advance:
            self.clock.advance()

    # --- initialisation and windows ----------------------------------------------------
    def glutInit(self, *args):
        self.initialised = True
        argv = args[0] if args and isinstance(args[0], (list, tuple)) else list(args)
        return list(argv)

    def glutInitDisplayMode(self, mode):
        self.display_mode = int(mode)

    def glutInitWindowSize(self, width, height):
        pass  # the picture's size rules (the scene's default size is read from the source)

    def glutInitWindowPosition(self, x, y):
        pass

    def glutCreateWindow(self, title=b""):
        if self.windows:
            raise NotImplementedError(
                "glutCreateWindow: a second window; programs run in one window (the first one)"
            )
        title = title.decode("latin-1") if isinstance(title, bytes) else str(title)
        number = len(self.windows) + 1
        self.windows[number] = Window(title, self.size)
        self.window_id = number
        return number

    def glutCreateSubWindow(self, *args):
        raise NotImplementedError("glutCreateSubWindow: subwindows are not supported; one window only")

    def glutDestroyWindow(self, number):
        self.windows.pop(int(number), None)
        if not self.windows:
            raise ProgramExited

    def glutSetWindow(self, number):
        if int(number) not in self.windows:
            raise ValueError(f"glutSetWindow({number}): no such window")
        self.window_id = int(number)

    def glutGetWindow(self):
        return self.window_id

    def glutSetWindowTitle(self, title):
        if self.window:
            self.window.title = title.decode("latin-1") if isinstance(title, bytes) else str(title)

    glutSetIconTitle = glutSetWindowTitle

    def glutFullScreen(self):
        if self.window:
            self.window.fullscreen = True  # headless pictures keep their size; F11 in the window

    def glutLeaveFullScreen(self):
        if self.window:
            self.window.fullscreen = False

    def glutFullScreenToggle(self):
        if self.window:
            self.window.fullscreen = not self.window.fullscreen

    def glutReshapeWindow(self, width, height):
        pass  # the window's size is the viewer's (and --size's), as a tiling window manager's

    def glutPositionWindow(self, x, y):
        pass

    def _ignored(self, *args):
        return None

    glutShowWindow = glutHideWindow = glutIconifyWindow = glutPopWindow = glutPushWindow = _ignored
    glutSetCursor = glutWarpPointer = glutIgnoreKeyRepeat = glutSetKeyRepeat = _ignored
    glutSetOption = glutInitDisplayString = glutReportErrors = _ignored

    def glutPostRedisplay(self):
        if self.window:
            self.window.redisplay = True

    def glutPostWindowRedisplay(self, number):
        if int(number) in self.windows:
            self.windows[int(number)].redisplay = True

    def glutSwapBuffers(self):
        pass  # the framebuffer is what the window and the headless picture show

    def glutMainLoop(self):
        raise MainLoopEntered

    def glutMainLoopEvent(self):
        pass

    def glutLeaveMainLoop(self):
        raise ProgramExited

    def glutExit(self):
        raise ProgramExited

    # --- callbacks ---------------------------------------------------------------------
    def _register(name):
        def register(self, callback=None, *rest):
            if self.window is None:
                raise RuntimeError(f"glut{name[0].upper()}{name[1:]}Func before glutCreateWindow")
            self.window.callbacks[name] = callback or None

        return register

    glutDisplayFunc = _register("display")
    glutReshapeFunc = _register("reshape")
    glutKeyboardFunc = _register("keyboard")
    glutKeyboardUpFunc = _register("keyboard_up")
    glutSpecialFunc = _register("special")
    glutSpecialUpFunc = _register("special_up")
    glutMouseFunc = _register("mouse")
    glutMotionFunc = _register("motion")
    glutPassiveMotionFunc = _register("passive_motion")
    glutVisibilityFunc = _register("visibility")
    glutWindowStatusFunc = _register("window_status")
    glutEntryFunc = _register("entry")
    glutCloseFunc = _register("close")
    glutWMCloseFunc = glutCloseFunc
    glutMouseWheelFunc = _register("mouse_wheel")
    del _register

    def glutIdleFunc(self, callback=None):
        self.idle = callback or None

    def glutTimerFunc(self, milliseconds, callback, value=0):
        self.timer_order += 1
        self.timers.append([self.clock.now + int(milliseconds) / 1000.0, self.timer_order, callback, value])

    # --- state -------------------------------------------------------------------------
    def glutGet(self, what):
        g = self.glut
        window = self.window
        width, height = window.size if window else self.size
        double = bool(self.display_mode & int(g.GLUT_DOUBLE))
        values = {
            g.GLUT_WINDOW_WIDTH: width,
            g.GLUT_WINDOW_HEIGHT: height,
            g.GLUT_INIT_WINDOW_WIDTH: self.size[0],
            g.GLUT_INIT_WINDOW_HEIGHT: self.size[1],
            g.GLUT_WINDOW_X: 0,
            g.GLUT_WINDOW_Y: 0,
            g.GLUT_INIT_WINDOW_X: 0,
            g.GLUT_INIT_WINDOW_Y: 0,
            g.GLUT_SCREEN_WIDTH: 1280,
            g.GLUT_SCREEN_HEIGHT: 1024,
            g.GLUT_ELAPSED_TIME: self.clock.elapsed_ms(),
            g.GLUT_WINDOW_DOUBLEBUFFER: int(double),
            g.GLUT_WINDOW_RGBA: 1,
            g.GLUT_WINDOW_DEPTH_SIZE: 24,
            g.GLUT_WINDOW_STENCIL_SIZE: 0,
            g.GLUT_WINDOW_NUM_SAMPLES: 0,
            g.GLUT_WINDOW_BUFFER_SIZE: 32,
            g.GLUT_WINDOW_RED_SIZE: 8,
            g.GLUT_WINDOW_GREEN_SIZE: 8,
            g.GLUT_WINDOW_BLUE_SIZE: 8,
            g.GLUT_WINDOW_ALPHA_SIZE: 8,
            g.GLUT_DISPLAY_MODE_POSSIBLE: 1,
            g.GLUT_INIT_DISPLAY_MODE: self.display_mode,
            g.GLUT_INIT_STATE: int(self.initialised),
            g.GLUT_WINDOW_PARENT: 0,
            g.GLUT_WINDOW_NUM_CHILDREN: 0,
            g.GLUT_MENU_NUM_ITEMS: len(self.menus[self.menu_id].entries) if self.menu_id in self.menus else 0,
            g.GLUT_WINDOW_CURSOR: 0,
        }
        if int(what) not in values:
            raise NotImplementedError(f"glutGet({what}) is not supported; it answers {len(values)} queries")
        return values[int(what)]

    def glutGetModifiers(self):
        return self.modifiers

    def glutDeviceGet(self, what):
        return 0

    def glutLayerGet(self, what):
        return 0

    def glutExtensionSupported(self, name):
        return 0
