"""The window: a scene (or all of them, the scene browser) in a resizable glfw core-profile window.

Frames are drawn by the emulation into its offscreen framebuffer and blitted to the window, so
the window shows exactly the pixels a headless render produces. Esc closes, `s` saves a
screenshot (read back from the window's own framebuffer after the blit), `h` prints the keys and
toggles the help overlay (the scene's own if it lists `h` among its keys, else one drawn here),
F11 toggles fullscreen on the monitor the window is on; every other key, the mouse buttons, the
motion while a button is held and the wheel (`scroll`) go to the scene; keys without a
character go by name ("left", "right", "up", "down", "page_up", …). Resizing calls the
scene's `reshape`.

The browser (`run` without a scene): Tab / Shift+Tab and the number keys switch scenes — a digit
the scene itself lists among its keys (arcball's `2`) goes to the scene instead. Each scene starts
on a fresh GL context, as its own program would: no state (lighting, depth test, matrices) leaks
from the scene before it. The window takes each scene's own size unless `--size` was given."""

from __future__ import annotations

import os
import sys
import time

import glfw
import numpy as np

from app.scene.base import Scene
from app.scene.overlay import draw_help

WINDOW_KEYS = {
    "Esc": "close",
    "s": "save a screenshot",
    "h": "help",
    "F11": "fullscreen",
}
BROWSER_KEYS = {"Tab": "next scene (Shift+Tab back)", "1-9": "scene by number"}
# Keys without a character reach the scene by name (glutSpecialFunc's keys, lower case).
SPECIAL_KEYS = {
    glfw.KEY_LEFT: "left",
    glfw.KEY_RIGHT: "right",
    glfw.KEY_UP: "up",
    glfw.KEY_DOWN: "down",
    glfw.KEY_PAGE_UP: "page_up",
    glfw.KEY_PAGE_DOWN: "page_down",
    glfw.KEY_HOME: "home",
    glfw.KEY_END: "end",
}
TITLE_EVERY_S = 0.25  # the title's frame time is for reading, not for every frame


class WindowApp:
    def __init__(self, scenes: list[Scene], screenshot: str, size=None):
        from app.context.window import core_context_for, create_window
        from app.gl.emulator import EmulatedGL

        self.scenes = scenes
        self.index = 0
        self.screenshot = screenshot
        self.fixed_size = size is not None  # --size given: every scene gets that size
        width, height = size or self.scene.size
        self.window = create_window(width, height, self.scene.name)
        self.core = core_context_for(self.window, "glfw")
        self.new_gl = EmulatedGL
        self.gl = None
        self.started = time.perf_counter()
        self.frame_ms = 0.0
        self.title_at = 0.0
        self.buttons: set[int] = set()  # held mouse buttons: motion is a drag while any is held
        self.windowed_geometry = None
        self.screenshot_pending = False
        self.window_help = False  # the overlay drawn here, for scenes without their own
        self.help_picture = None
        glfw.set_key_callback(self.window, self.on_key)
        glfw.set_char_callback(self.window, self.on_char)
        glfw.set_mouse_button_callback(self.window, self.on_mouse_button)
        glfw.set_cursor_pos_callback(self.window, self.on_cursor)
        glfw.set_scroll_callback(self.window, self.on_scroll)
        glfw.set_framebuffer_size_callback(self.window, lambda _w, w, h: self.reshape(w, h))
        self.start_scene()

    @property
    def scene(self) -> Scene:
        return self.scenes[self.index]

    @property
    def browsing(self) -> bool:
        return len(self.scenes) > 1

    def start_scene(self) -> None:
        """A fresh emulated context for the scene, then its init and reshape, as glutMainLoop does."""
        if self.gl is not None:
            self.gl.release()
        fb_width, fb_height = glfw.get_framebuffer_size(self.window)
        self.gl = self.new_gl(self.core, (max(fb_width, 1), max(fb_height, 1)))
        self.buttons.clear()
        self.window_help = False
        self.help_picture = None
        self.scene.init(self.gl)
        self.reshape(fb_width, fb_height)

    def switch_to(self, index: int) -> None:
        self.index = index % len(self.scenes)
        if not self.fixed_size and self.windowed_geometry is None:
            glfw.set_window_size(self.window, *self.scene.size)  # reshape follows from the callback
        self.start_scene()

    def reshape(self, width: int, height: int) -> None:
        if width <= 0 or height <= 0:  # minimised: keep the last frame, draw nothing
            return
        if (width, height) != self.gl.size:
            self.gl.resize((width, height))
        self.help_picture = None
        self.scene.reshape(self.gl, width, height)

    # --- input ------------------------------------------------------------------------
    def on_key(self, window, key, scancode, action, mods) -> None:
        if key in SPECIAL_KEYS and action in (glfw.PRESS, glfw.REPEAT):
            self.scene.key(SPECIAL_KEYS[key])  # held arrows repeat, as GLUT's special callback does
            return
        if action != glfw.PRESS:
            return
        if key == glfw.KEY_ESCAPE:
            glfw.set_window_should_close(window, True)
        elif key == glfw.KEY_TAB and self.browsing:
            self.switch_to(self.index + (-1 if mods & glfw.MOD_SHIFT else 1))
        elif key == glfw.KEY_F11:
            self.toggle_fullscreen()

    def on_char(self, window, codepoint) -> None:
        k = chr(codepoint)
        if k == "s":
            self.screenshot_pending = True  # taken after the next frame is drawn, before the swap
        elif k == "h":
            self.print_help()
            if "h" in self.scene.keys:
                self.scene.key(k)  # the scene draws its own overlay
            else:
                self.window_help = not self.window_help
        elif self.browsing and k in "123456789" and k not in self.scene.keys:
            if int(k) <= len(self.scenes):
                self.switch_to(int(k) - 1)
        else:
            self.scene.key(k)

    def on_mouse_button(self, window, button, action, mods) -> None:
        x, y = glfw.get_cursor_pos(window)
        if action == glfw.PRESS:
            self.buttons.add(button)
        else:
            self.buttons.discard(button)
        self.scene.modifiers = modifier_names(mods)
        self.scene.mouse(button, 1 if action == glfw.PRESS else 0, *self.to_framebuffer(x, y))

    def on_cursor(self, window, x, y) -> None:
        if self.buttons:
            self.scene.drag(*self.to_framebuffer(x, y))

    def on_scroll(self, window, dx, dy) -> None:
        self.scene.scroll(dy)

    def to_framebuffer(self, x: float, y: float) -> tuple[float, float]:
        """Window (screen) coordinates to framebuffer pixels: they differ on HiDPI screens."""
        win_w, win_h = glfw.get_window_size(self.window)
        fb_w, fb_h = self.gl.size
        return x * fb_w / max(win_w, 1), y * fb_h / max(win_h, 1)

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

    def help_keys(self) -> dict[str, str]:
        return {**WINDOW_KEYS, **(BROWSER_KEYS if self.browsing else {}), **self.scene.keys}

    def print_help(self) -> None:
        print(f"{self.scene.name}: {self.scene.summary()}", flush=True)
        for key, what in self.help_keys().items():
            print(f"  {key:>6}  {what}", flush=True)

    def draw_window_help(self) -> None:
        lines = [f"{self.scene.name}: {self.scene.summary()}"]
        lines += [f"{key:>6}  {what}" for key, what in self.help_keys().items()]
        width, height = self.gl.size
        self.help_picture = draw_help(self.gl, lines, width, height, self.help_picture)

    def title(self) -> str:
        where = f" [{self.index + 1}/{len(self.scenes)}, Tab: next]" if self.browsing else ""
        keys = " ".join(self.scene.keys)
        keys = f" — keys: {keys}" if keys else ""
        return f"{self.scene.name}{where} — {self.frame_ms:.1f} ms/frame — h: help{keys}"

    # --- frames ------------------------------------------------------------------------
    def draw_frame(self) -> None:
        started = time.perf_counter()
        self.scene.idle(started - self.started)
        self.scene.display(self.gl)
        if self.window_help:
            self.draw_window_help()
        self.gl.finish()
        ctx = self.core.ctx
        ctx.copy_framebuffer(ctx.screen, self.gl.fbo)
        now = time.perf_counter()
        self.frame_ms = 0.9 * self.frame_ms + 0.1 * (now - started) * 1000
        if now - self.title_at >= TITLE_EVERY_S:
            self.title_at = now
            glfw.set_window_title(self.window, self.title())

    def save_screenshot(self) -> None:
        """The window's back buffer right after the blit: exactly what the next swap shows."""
        from app.pictures.files import save_png

        ctx = self.core.ctx
        width, height = self.gl.size
        data = ctx.screen.read(viewport=(0, 0, width, height), components=4, alignment=1)
        image = np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1]
        save_png(np.ascontiguousarray(image), self.screenshot)
        print(f"saved {self.screenshot}", file=sys.stderr)

    def run(self) -> None:
        try:
            while not glfw.window_should_close(self.window):
                self.draw_frame()
                if self.screenshot_pending:
                    self.screenshot_pending = False
                    self.save_screenshot()
                glfw.swap_buffers(self.window)
                glfw.poll_events()
        finally:
            self.gl.release()
            self.core.release()
            glfw.terminate()


def modifier_names(mods: int) -> frozenset[str]:
    """glfw's modifier bits as GLUT's names."""
    names = {glfw.MOD_SHIFT: "shift", glfw.MOD_CONTROL: "ctrl", glfw.MOD_ALT: "alt"}
    return frozenset(name for bit, name in names.items() if mods & bit)


def has_display() -> bool:
    return sys.platform in ("darwin", "win32") or bool(
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    )
