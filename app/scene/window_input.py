"""The window's input: its own keys first (app/scene/window_keys.py), then the parameter panel's
(while it is open: arrows and Enter, and the typing of a value), then the scene's.

Mouse positions reach the scene in its own framebuffer's pixels (origin top-left, as GLUT's mouse
callback gives them): on a HiDPI screen the window's and the framebuffer's pixels differ, and a
pixel-exact scene shown at a whole zoom is offset and scaled. A click on the open panel is the
panel's (a slider's position, a choice's arrow, a row) and never reaches the scene.
"""

from __future__ import annotations

import glfw

from app.scene.window_keys import SPECIAL_KEYS, app_action, help_character, modifier_names

PANEL_KEYS = {glfw.KEY_UP: ("select", -1), glfw.KEY_DOWN: ("select", 1), glfw.KEY_LEFT: ("change", -1)}
PANEL_KEYS[glfw.KEY_RIGHT] = ("change", 1)


class WindowInput:
    def init_input(self) -> None:
        self.buttons: set[int] = set()  # held mouse buttons: motion is a drag while any is held
        self.panel_grab = None  # the slider row a press on the panel holds, while the button is down
        self.windowed_geometry = None

    def reset_input(self) -> None:
        self.buttons.clear()
        self.panel_grab = None

    # --- keys ---------------------------------------------------------------------------------
    def on_key(self, window, key, scancode, action, mods) -> None:
        if action not in (glfw.PRESS, glfw.REPEAT):
            return
        if self.panel.typing is not None and self.typing_key(key):
            return
        what = app_action(key, mods)
        if what is not None:
            if action == glfw.PRESS or what.startswith("text_"):
                self.app_key(what)
            return
        if self.show_panel and key in PANEL_KEYS:
            method, delta = PANEL_KEYS[key]
            getattr(self.panel, method)(self.scene, delta)
            self.invalidate_layers()
            return
        if self.show_panel and key in (glfw.KEY_ENTER, glfw.KEY_KP_ENTER) and action == glfw.PRESS:
            self.panel.start_typing(self.scene)
            self.invalidate_layers()
            return
        if key in SPECIAL_KEYS:
            self.scene_key(SPECIAL_KEYS[key])  # held arrows repeat, as GLUT's special callback does

    def typing_key(self, key: int) -> bool:
        """Enter, Esc and Backspace while a value is typed; the characters come through on_char."""
        if key in (glfw.KEY_ENTER, glfw.KEY_KP_ENTER):
            self.panel.commit(self.scene)
        elif key == glfw.KEY_ESCAPE:
            self.panel.cancel()
        elif key == glfw.KEY_BACKSPACE:
            self.panel.backspace()
        else:
            return False
        self.invalidate_layers()
        return True

    def app_key(self, what: str) -> None:
        if what == "quit":
            glfw.set_window_should_close(self.window, True)
        elif what in ("next", "previous"):
            if self.browsing:
                self.switch_to(self.index + (1 if what == "next" else -1))
        elif what.startswith("scene:"):
            number = int(what.split(":")[1])
            if number <= len(self.scenes):
                self.switch_to(number - 1)
        elif what == "help":
            self.toggle_help()
        elif what == "panel":
            self.show_panel = not self.show_panel
            self.panel.cancel()
            self.invalidate_layers()
        elif what == "status":
            self.show_status = not self.show_status
        elif what == "zoom":
            if not getattr(self.scene, "pixel_exact", False):
                self.say(f"{self.scene.name} is drawn at the window's size: no pixel zoom")
                return
            self.fill_window = not self.fill_window
            self.reshape(*glfw.get_framebuffer_size(self.window))
            self.say("filling the window" if self.fill_window else "whole pixels, centred")
        elif what == "reload":
            self.reload()
        elif what == "fullscreen":
            self.toggle_fullscreen()
        elif what == "screenshot":
            self.screenshot_pending = True  # taken after the next frame is composed, before the swap
        elif what == "record":
            self.toggle_recording()
        elif what in ("text_larger", "text_smaller"):
            self.set_text_scale(what == "text_larger")

    def toggle_help(self) -> None:
        self.show_help = not self.show_help
        self.invalidate_layers()
        if self.show_help:
            self.print_help()

    def on_char(self, window, codepoint) -> None:
        k = chr(codepoint)
        if self.panel.typing is not None:
            self.panel.type_text(k)
            self.invalidate_layers()
        elif help_character(k, self.scene.keys):
            self.toggle_help()
        else:
            self.scene_key(k)

    def scene_key(self, k: str) -> None:
        if self.guard("key", self.scene.key, k):
            self.invalidate_layers()  # the panel and status line show what the key changed

    # --- the mouse ----------------------------------------------------------------------------
    def on_mouse_button(self, window, button, action, mods) -> None:
        x, y = self.to_framebuffer(*glfw.get_cursor_pos(window))
        if action == glfw.PRESS and button == glfw.MOUSE_BUTTON_LEFT and self.panel_click(x, y):
            return
        if action != glfw.PRESS and self.panel_grab is not None:
            self.panel_grab = None
            return
        if action == glfw.PRESS:
            self.buttons.add(button)
        elif button in self.buttons:
            self.buttons.discard(button)
        else:
            return  # a release whose press went to the panel
        self.scene.modifiers = modifier_names(mods)
        self.guard("mouse", self.scene.mouse, button, 1 if action == glfw.PRESS else 0, *self.to_scene(x, y))
        self.invalidate_layers()

    def on_cursor(self, window, x, y) -> None:
        fx, fy = self.to_framebuffer(x, y)
        if self.panel_grab is not None:
            self.panel_slide(self.panel_grab, fx)
        elif self.buttons:
            self.guard("drag", self.scene.drag, *self.to_scene(fx, fy))
        else:
            self.guard("move", self.scene.move, *self.to_scene(fx, fy))

    def on_scroll(self, window, dx, dy) -> None:
        self.guard("scroll", self.scene.scroll, dy)
        self.invalidate_layers()

    def to_framebuffer(self, x: float, y: float) -> tuple[float, float]:
        """Window (screen) coordinates to framebuffer pixels: they differ on HiDPI screens."""
        win_w, win_h = glfw.get_window_size(self.window)
        fb_w, fb_h = glfw.get_framebuffer_size(self.window)
        return x * fb_w / max(win_w, 1), y * fb_h / max(win_h, 1)

    def to_scene(self, x: float, y: float) -> tuple[float, float]:
        """Framebuffer pixels (top-left origin) to the scene's own, through a whole-pixel zoom."""
        left, bottom, width, height = self.frame_place
        zoom = self.frame_zoom
        _, fb_h = glfw.get_framebuffer_size(self.window)
        top = fb_h - (bottom + height)
        return (x - left) / zoom, (y - top) / zoom

    # --- the panel under the mouse ------------------------------------------------------------
    def panel_click(self, x: float, y: float) -> bool:
        place = self.panel_hit(x, y)
        if place is None:
            return False
        if place is True:
            return True  # on the panel, between rows: nothing to change, but not the scene's
        names = list(self.scene.params)
        self.panel.selected = names.index(place.name)
        px = x - self.panel_origin[0]
        if place.slider and place.slider[0] - 8 <= px <= place.slider[1] + 8:
            self.panel_grab = place
            self.panel_slide(place, x)
            return True
        if place.choice and place.choice[0] <= px <= place.choice[1]:
            middle = (place.choice[0] + place.choice[1]) / 2
            self.panel.change(self.scene, -1 if px < middle else 1)
        elif place.toggle:
            self.panel.change(self.scene, 1)
        self.panel_grab = True  # the release belongs to the panel too
        self.invalidate_layers()
        return True

    def panel_slide(self, place, x: float) -> None:
        if place is True or not place.slider:
            return
        x0, x1 = place.slider
        fraction = (x - self.panel_origin[0] - x0) / max(x1 - x0, 1)
        if self.panel.set_fraction(self.scene, place.name, fraction):
            self.invalidate_layers()

    def panel_hit(self, x: float, y: float):
        """The panel row under (x, y), True on the panel between rows, None off the panel."""
        picture = self.panel_picture if self.show_panel else None
        if picture is None:
            return None
        ox, oy = self.panel_origin
        height, width = picture.image.shape[:2]
        if not (ox <= x < ox + width and oy <= y < oy + height):
            return None
        for place in picture.rows:
            if place.top <= y - oy < place.bottom:
                return place
        return True
