"""What the window draws over the scene's frame: help, the parameter panel, the status line, the
last error, and a short message after a key (a screenshot saved, a recording started).

Each layer is a pillow picture made again only when what it shows changes (`invalidate_layers`),
or, for the status line, a few times a second (its frame time moves); pictures are put on the
window by the compositor. The last frame a scene drew without an exception is kept in a texture of
its own: when the next one fails, that frame is shown with the error over it.
"""

from __future__ import annotations

import sys
import time

import glfw

from app.scene.compositor import integer_zoom
from app.scene.help_picture import help_picture
from app.scene.panel_picture import draw_panel
from app.scene.status_line import driver_name, status_picture, status_text
from app.scene.window_keys import APP_KEYS

MESSAGE_S = 3.0  # how long a message stays up
STATUS_EVERY_S = 0.5
ERROR_BACKGROUND = (120, 20, 20, 235)
MESSAGE_BACKGROUND = (20, 22, 30, 230)


class WindowLayers:
    def init_layers(self) -> None:
        self.help_picture = None
        self.panel_picture = None
        self.panel_origin = (0, 0)
        self.status = (0.0, None)  # (made at, picture)
        self.message = ("", 0.0)
        self.error = None
        self.error_picture = None
        self.last_good = None  # (texture, framebuffer) of the last frame drawn without an exception
        self.frame_place = (0, 0, 1, 1)
        self.frame_zoom = 1
        self.message_bottom = 0
        self.driver = driver_name(self.core.ctx)

    def invalidate_layers(self) -> None:
        self.help_picture = None
        self.panel_picture = None
        self.status = (0.0, None)
        self.error_picture = None

    def say(self, text: str) -> None:
        """A message on screen for a few seconds, and on the terminal."""
        self.message = (text, time.perf_counter())
        print(text, file=sys.stderr, flush=True)

    def help_lines(self) -> list[str]:
        scene = self.scene
        page = f" (page {scene.page})" if scene.page else ""
        lines = [f"{scene.name}{page}: {scene.summary()}"]
        lines += [f"{key:>10}  {what}" for key, what in scene.keys.items()]
        keys = dict(APP_KEYS)
        if not self.browsing:
            keys.pop("Tab")
        lines += [f"{key:>10}  {what}" for key, what in keys.items()]
        return lines

    def print_help(self) -> None:
        for line in self.help_lines():
            print(line, flush=True)

    # --- the last good frame ------------------------------------------------------------------
    def keep_last_good(self) -> None:
        ctx, size = self.core.ctx, self.gl.size
        if self.last_good is None or self.last_good[0].size != size:
            self.release_last_good()
            texture = ctx.texture(size, 4)
            self.last_good = (texture, ctx.framebuffer([texture]))
        ctx.copy_framebuffer(self.last_good[1], self.gl.fbo)
        if self.error is not None and self.error.startswith(("display", "idle")):
            self.error = None  # the scene draws again: its error is history
            self.error_picture = None

    def release_last_good(self) -> None:
        if self.last_good is not None:
            for item in reversed(self.last_good):
                item.release()
            self.last_good = None

    # --- putting it together ------------------------------------------------------------------
    def compose(self, drawn: bool) -> None:
        ctx = self.core.ctx
        screen = ctx.screen
        width, height = glfw.get_framebuffer_size(self.window)
        if drawn or self.last_good is None:
            source, texture = self.gl.fbo, self.gl.color_texture
        else:
            texture, source = self.last_good
        zoom = integer_zoom(self.gl.size, (width, height)) if self.zoomed else 1
        self.frame_zoom = zoom
        self.frame_place = self.compositor.frame(screen, source, texture, zoom, (width, height))
        text_px = self.text.pixels(height)
        if self.show_help:
            if self.help_picture is None:
                scene = self.scene
                page = f" (page {scene.page})" if scene.page else ""
                heading = f"{scene.name}{page}: {scene.summary()}"
                self.help_picture = help_picture(
                    heading, scene.keys, width, height, self.browsing, self.text.scale
                )
            margin = max(height // 40, 2)
            self.compositor.image(screen, "help", self.help_picture, margin, margin)
        if self.show_panel:
            if self.panel_picture is None:
                self.panel_picture = draw_panel(self.panel, self.scene, width, height, text_px)
            image = self.panel_picture.image
            margin = max(text_px // 2, 2)
            self.panel_origin = (max(width - image.shape[1] - margin, 0), margin)
            self.compositor.image(screen, "panel", image, *self.panel_origin)
        bottom = height
        if self.show_status:
            picture = self.status_strip(width, text_px)
            bottom -= picture.shape[0]
            self.compositor.image(screen, "status", picture, 0, bottom)
        if self.error is not None:
            text = f"{self.scene.name}: {self.error}  (F5 reloads)"
            picture = text_strip(text, width, text_px, ERROR_BACKGROUND)
            bottom -= picture.shape[0]
            self.compositor.image(screen, "error", picture, 0, bottom)
        self.message_bottom = bottom
        self.gl.fbo.use()  # the scene draws into its own framebuffer again next frame

    def compose_message(self) -> None:
        """The last message ("saved …"), after screenshots and recordings have read the frame:
        it is for the person at the keyboard, not for the slides."""
        text, at = self.message
        if not text or time.perf_counter() - at >= MESSAGE_S:
            return
        screen = self.core.ctx.screen
        width, height = glfw.get_framebuffer_size(self.window)
        picture = text_strip(text, width, self.text.pixels(height), MESSAGE_BACKGROUND)
        self.compositor.image(screen, "message", picture, 0, self.message_bottom - picture.shape[0])
        self.gl.fbo.use()

    def status_strip(self, width: int, text_px: int):
        made, picture = self.status
        now = time.perf_counter()
        if picture is None or now - made > STATUS_EVERY_S or picture.shape[1] != width:
            extra = f"REC {self.recording_name()}" if self.recording is not None else ""
            zoom = self.frame_zoom if self.zoomed else None
            text = status_text(self.scene, self.frame_ms, "emulated", self.driver, zoom, extra)
            picture = status_picture(text, width, text_px, self.recording is not None)
            self.status = (now, picture)
        return picture

    def release_layers(self) -> None:
        self.release_last_good()

    def window_size(self) -> tuple[int, int]:
        return glfw.get_framebuffer_size(self.window)


_strips: dict = {}


def text_strip(text: str, width: int, text_px: int, background):
    """A one-line strip, remembered for the last few texts (the error and message repeat each frame)."""
    key = (text, width, text_px, background)
    if key not in _strips:
        if len(_strips) > 8:
            _strips.clear()
        _strips[key] = status_picture(text, width, text_px, background=background)
    return _strips[key]
