"""The window: one scene or several (the scene browser) in a resizable glfw core-profile window.

Frames are drawn by the emulation into its offscreen framebuffer and copied to the window, so the
window shows exactly the pixels a headless render produces; the window's own layers (help, the
parameter panel, the status line, errors) go over that copy, never into the scene's framebuffer
(app/scene/compositor.py). The keys are split once, in app/scene/window_keys.py: function keys,
Tab, Esc and Ctrl combinations are the window's, every other key is the scene's.

Each scene starts on a fresh GL context, as its own program would: no state (lighting, depth test,
matrices) leaks from the scene before it. Switching scenes keeps the window's size (each scene
reshapes to it); F11 goes back to the size the window had. A pixel-exact scene (`pixel_exact =
True`, raster-copy) is drawn at its own size and shown at the largest whole zoom that fits,
centred (F4 switches to filling the window instead). A scene that can do long work a piece at a
time (ray tracing) is told it runs in a window (`in_window = True`) so it draws progress instead of
freezing the window. An exception in a scene's callback keeps the last good frame on screen with
the error written over it; the window keeps running, and F5 (or saving the scene's file) reloads it.

A scene may also act on the window itself, as a GLUT program does (app/glut/program_scene.py):
`window_title` (glutSetWindowTitle) names the window, `fullscreen` (glutFullScreen) is followed
when it changes, `exited` (sys.exit, glutLeaveMainLoop) closes the window (in the browser it says
so and the other scenes stay), `redrew` False (its main loop turned without displaying) keeps an
error on screen, and `path` is the file F5 and the watch for saves read.
"""

from __future__ import annotations

import inspect
import os
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import glfw

from app.scene import labels
from app.scene.base import Scene
from app.scene.display_loss import install_display_loss_handler
from app.scene.panel import ParameterPanel
from app.scene.text_size import TextSize
from app.scene.window_input import WindowInput
from app.scene.window_layers import WindowLayers
from app.scene.window_recording import WindowRecording

TITLE_EVERY_S = 0.25  # the title's frame time is for reading, not for every frame
WATCH_EVERY_S = 0.5  # how often the scene's file is looked at for a change on disk


class SceneStartError(Exception):
    """A scene that cannot even be made (its class's __init__ fails): no window opens."""


@dataclass
class SceneEntry:
    """A scene the window can show: its class, its `--set` values, and how to load it again (F5)."""

    cls: type[Scene]
    values: dict = field(default_factory=dict)
    reload: Callable[[], type[Scene]] | None = None


@dataclass
class WindowOptions:
    size: tuple[int, int] | None = None  # --size: the window's first size (else the first scene's)
    screenshot: str | None = None  # --screenshot FILE: F12 writes this file
    out: str = "."  # --out DIR: numbered screenshots and recordings
    record_format: str = ".gif"
    status: bool = False
    panel: bool = False


class WindowApp(WindowInput, WindowLayers, WindowRecording):
    def __init__(self, entries: list[SceneEntry], options: WindowOptions | None = None):
        from app.context.window import core_context_for, create_window
        from app.gl.emulator import EmulatedGL
        from app.scene.compositor import Compositor

        self.options = options or WindowOptions()
        self.entries = entries
        self.scenes = []
        for entry in entries:
            try:
                self.scenes.append(self.instantiate(entry))
            except Exception as exc:  # noqa: BLE001 - a scene file's own __init__: said in one line
                raise SceneStartError(f"{entry.cls.name}: {one_line(exc)}") from None
        self.index = 0
        width, height = self.options.size or self.scene.size
        self.window = create_window(width, height, self.scene.name)
        install_display_loss_handler()
        self.core = core_context_for(self.window, "glfw")
        self.compositor = Compositor(self.core.ctx)
        self.new_gl = EmulatedGL
        self.gl = None
        self.started = time.perf_counter()
        self.frame_ms = 0.0
        self.title_at = 0.0
        self.watch_at = 0.0
        self.source_files: dict[int, tuple] = {}  # scene index -> (class, its file)
        self.text = TextSize()
        self.panel = ParameterPanel()
        self.show_panel = self.options.panel
        self.show_status = self.options.status
        self.show_help = False
        self.fill_window = False  # F4: a pixel-exact scene fills the window instead of a whole zoom
        self.init_layers()
        self.init_input()
        self.init_recording()
        glfw.set_key_callback(self.window, self.on_key)
        glfw.set_char_callback(self.window, self.on_char)
        glfw.set_mouse_button_callback(self.window, self.on_mouse_button)
        glfw.set_cursor_pos_callback(self.window, self.on_cursor)
        glfw.set_scroll_callback(self.window, self.on_scroll)
        glfw.set_framebuffer_size_callback(self.window, lambda _w, w, h: self.reshape(w, h))
        self.start_scene()

    # --- scenes -------------------------------------------------------------------------------
    @property
    def scene(self) -> Scene:
        return self.scenes[self.index]

    @property
    def browsing(self) -> bool:
        return len(self.scenes) > 1

    @staticmethod
    def instantiate(entry: SceneEntry, values: dict | None = None) -> Scene:
        scene = entry.cls(**(entry.values if values is None else values))
        scene.in_window = True
        return scene

    @property
    def zoomed(self) -> bool:
        return bool(getattr(self.scene, "pixel_exact", False)) and not self.fill_window

    def scene_size(self, window: tuple[int, int]) -> tuple[int, int]:
        """The scene's framebuffer: its own size when shown at a whole zoom, else the window's."""
        if self.zoomed:
            return tuple(self.scene.size)
        return max(window[0], 1), max(window[1], 1)

    def start_scene(self) -> None:
        """A fresh emulated context for the scene, then its init and reshape, as glutMainLoop does."""
        if self.gl is not None:
            self.gl.release()
        self.release_last_good()
        window = glfw.get_framebuffer_size(self.window)
        # checked: a GL error the scene makes is shown with its call and line (docs/errors.md)
        self.gl = self.new_gl(self.core, self.scene_size(window), checked=True)
        self.reset_input()
        self.error = None
        self.scene_fullscreen = False  # the scene's last fullscreen request (F11 may differ since)
        self.exit_told = False
        self.watched = self.source_mtime()
        self.guard("init", self.scene.init, self.gl)
        self.reshape(*window)

    def switch_to(self, index: int) -> None:
        """Another scene in the same window, at the window's size (no resize)."""
        self.index = index % len(self.scenes)
        self.panel = ParameterPanel()
        self.start_scene()
        glfw.set_window_title(self.window, self.title())

    def reshape(self, width: int, height: int) -> None:
        if width <= 0 or height <= 0:  # minimised: keep the last frame, draw nothing
            return
        size = self.scene_size((width, height))
        if size != self.gl.size:
            self.gl.resize(size)
        self.invalidate_layers()
        self.guard("reshape", self.scene.reshape, self.gl, *size)

    def reload(self, why: str = "F5") -> None:
        """Load the scene's file again and start the new class with the values shown now; a file
        that does not load leaves the running scene as it is, with the reason on screen."""
        entry = self.entries[self.index]
        if entry.reload is None:
            self.say(f"{self.scene.name} has no file to reload")
            return
        try:
            cls = entry.reload()
            values = {k: v for k, v in self.scene.values.items() if k in cls.params}
            scene = self.instantiate(SceneEntry(cls), values)
        except Exception as exc:  # noqa: BLE001 - the student's file: any error is shown, none ends the window
            # The catalog's ProgramError already says where and what, in the user's words.
            self.error = str(exc) if type(exc).__name__ == "ProgramError" else one_line(exc)
            self.watched = self.source_mtime()
            print(f"reload failed: {self.error}", file=sys.stderr, flush=True)
            return
        self.entries[self.index] = SceneEntry(cls, entry.values, entry.reload)
        self.scenes[self.index] = scene
        self.start_scene()
        self.say(f"reloaded {scene.name} ({why})")

    def source_file(self) -> str | None:
        """The scene's file, found while its module is loaded and remembered: a failed reload
        unloads the module, and the file must still be watched for the fix."""
        cls = type(self.scene)
        if self.source_files.get(self.index, (None,))[0] is not cls:
            # A GLUT program's class is made in app/glut: its file is its `path`, not the module's.
            path = str(cls.path) if getattr(cls, "is_program", False) else None
            try:
                path = path or inspect.getsourcefile(cls)
            except TypeError:
                path = None
            previous = self.source_files.get(self.index, (None, None))[1]
            self.source_files[self.index] = (cls, path or previous)
        return self.source_files[self.index][1]

    def source_mtime(self) -> float | None:
        path = self.source_file()
        try:
            return os.stat(path).st_mtime if path else None
        except OSError:
            return None

    def watch_source(self, now: float) -> None:
        if now - self.watch_at < WATCH_EVERY_S or self.entries[self.index].reload is None:
            return
        self.watch_at = now
        mtime = self.source_mtime()
        if mtime is not None and mtime != self.watched:
            self.watched = mtime
            self.reload("changed on disk")

    def guard(self, what: str, call, *args) -> bool:
        """Run a scene callback; an exception becomes the error shown over the last good frame."""
        try:
            call(*args)
        except Exception as exc:  # noqa: BLE001 - the scene's code: the window outlives its errors
            message = f"{what}: {one_line(exc)}"
            if message != self.error:
                print(f"{self.scene.name}: {message}", file=sys.stderr, flush=True)
            self.error = message
            return False
        return True

    def set_text_scale(self, grow: bool) -> None:
        self.text.grow() if grow else self.text.shrink()
        labels.text_scale = self.text.scale
        self.invalidate_layers()
        self.say(f"text {self.text.pixels(glfw.get_framebuffer_size(self.window)[1])} px")

    # --- fullscreen ---------------------------------------------------------------------------
    def current_monitor(self):
        """The monitor holding most of the window (glfw only knows a fullscreen window's monitor)."""
        x, y = glfw.get_window_pos(self.window)
        w, h = glfw.get_window_size(self.window)
        best, best_area = glfw.get_primary_monitor(), -1
        for monitor in glfw.get_monitors() or ():
            mx, my = glfw.get_monitor_pos(monitor)
            mode = glfw.get_video_mode(monitor)
            overlap_w = min(x + w, mx + mode.size.width) - max(x, mx)
            overlap_h = min(y + h, my + mode.size.height) - max(y, my)
            area = max(overlap_w, 0) * max(overlap_h, 0)
            if area > best_area:
                best, best_area = monitor, area
        return best

    def toggle_fullscreen(self) -> None:
        if self.windowed_geometry is None:
            monitor = self.current_monitor()
            mode = glfw.get_video_mode(monitor)
            self.windowed_geometry = (*glfw.get_window_pos(self.window), *glfw.get_window_size(self.window))
            glfw.set_window_monitor(
                self.window, monitor, 0, 0, mode.size.width, mode.size.height, mode.refresh_rate
            )
        else:
            x, y, w, h = self.windowed_geometry
            self.windowed_geometry = None
            glfw.set_window_monitor(self.window, None, x, y, w, h, 0)

    def redrew(self) -> bool:
        return bool(getattr(self.scene, "redrew", True))

    def follow_scene(self) -> None:
        """What the scene asked of the window in its last frame: fullscreen, or the end."""
        wanted = getattr(self.scene, "fullscreen", None)
        if wanted is not None and bool(wanted) != self.scene_fullscreen:
            self.scene_fullscreen = bool(wanted)
            if self.scene_fullscreen != (self.windowed_geometry is not None):
                self.toggle_fullscreen()
        if getattr(self.scene, "exited", False) and not self.exit_told:
            self.exit_told = True
            if self.browsing:  # the other scenes stay: the last frame with the news
                self.say(f"{self.scene.name} exited: Tab for the next scene, F5 to start it again")
            else:
                glfw.set_window_should_close(self.window, True)

    def title(self) -> str:
        name = getattr(self.scene, "window_title", None) or self.scene.name
        where = f" [{self.index + 1}/{len(self.scenes)}, Tab: next]" if self.browsing else ""
        zoom = f" — zoom {self.frame_zoom}x" if self.zoomed else ""
        return f"{name}{where}{zoom} — {self.frame_ms:.1f} ms/frame — F1: help, F2: parameters"

    # --- frames -------------------------------------------------------------------------------
    def draw_frame(self) -> None:
        started = time.perf_counter()
        self.watch_source(started)
        drawn = self.guard("idle", self.scene.idle, started - self.started) and self.guard(
            "display", self.scene.display, self.gl
        )
        self.gl.finish()
        if drawn and (self.error or "").startswith(("display", "idle")) and not self.redrew():
            drawn = False  # a GLUT turn that did not display: the error's frame stays on screen
        if drawn:
            self.keep_last_good()
        self.follow_scene()
        self.compose(drawn)
        now = time.perf_counter()
        self.frame_ms = 0.9 * self.frame_ms + 0.1 * (now - started) * 1000
        if now - self.title_at >= TITLE_EVERY_S:
            self.title_at = now
            glfw.set_window_title(self.window, self.title())

    def run(self) -> None:
        try:
            while not glfw.window_should_close(self.window):
                width, height = glfw.get_framebuffer_size(self.window)
                if width <= 0 or height <= 0:
                    glfw.wait_events_timeout(0.1)  # minimised: nothing to draw, nothing to spin for
                    continue
                self.draw_frame()
                self.after_frame()
                self.compose_message()
                glfw.swap_buffers(self.window)
                glfw.poll_events()
        finally:
            self.finish_recording()
            self.release_layers()
            self.gl.release()
            self.compositor.release()
            self.core.release()
            glfw.terminate()


def one_line(exc: BaseException) -> str:
    """`Type: message (file:line)` of the innermost frame of the scene's own code; a program's
    error (app/glut/errors.py) already says `file:line: Type: message`, and is told as it is."""
    if type(exc).__name__ == "ProgramError" and str(exc).strip():
        return str(exc).strip().splitlines()[0]
    tb = exc.__traceback__
    where = ""
    while tb is not None:
        code = tb.tb_frame.f_code
        if "site-packages" not in code.co_filename and f"{os.sep}app{os.sep}" not in code.co_filename:
            where = f" ({os.path.basename(code.co_filename)}:{tb.tb_lineno})"
        tb = tb.tb_next
    text = str(exc).strip().splitlines()[0] if str(exc).strip() else ""
    return f"{type(exc).__name__}: {text}{where}" if text else f"{type(exc).__name__}{where}"


def has_display() -> bool:
    return sys.platform in ("darwin", "win32") or bool(
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    )
