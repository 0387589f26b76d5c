"""Which key belongs to whom: the application's reserved keys, and the names scenes receive.

The window keeps function keys, Tab, Esc and Ctrl combinations for itself; a scene (or a GLUT
program) gets every letter, digit and punctuation character as typed (space arrives as " ", as
GLUT's keyboard callback delivers it) and the arrows and page keys by name ("left", "page_up"), as
GLUT's special callback does. So a key a scene lists can never be taken by the window, and a
window key works the same in every scene.
"""

from __future__ import annotations

import glfw

# What the help shows for the application's keys, in the order it shows them.
APP_KEYS = {
    "F1": "help (also h or ? where the scene does not use them)",
    "F2": "parameter panel: Up/Down select, Left/Right change, Enter types a value",
    "F3": "status line",
    "F4": "pixel zoom (whole pixels, centred) / fill the window",
    "F5": "reload the scene's file (also when it changes on disk)",
    "F11": "fullscreen",
    "F12": "screenshot",
    "Ctrl+R": "start / stop recording",
    "Ctrl+plus/minus": "larger / smaller text",
    "Tab": "next scene (Shift+Tab back, Ctrl+1-9 by number)",
    "Esc": "quit",
}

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

FUNCTION_KEYS = {
    glfw.KEY_F1: "help",
    glfw.KEY_F2: "panel",
    glfw.KEY_F3: "status",
    glfw.KEY_F4: "zoom",
    glfw.KEY_F5: "reload",
    glfw.KEY_F11: "fullscreen",
    glfw.KEY_F12: "screenshot",
    glfw.KEY_ESCAPE: "quit",
}
CTRL_KEYS = {
    glfw.KEY_R: "record",
    glfw.KEY_EQUAL: "text_larger",  # + without shift on most keyboards
    glfw.KEY_KP_ADD: "text_larger",
    glfw.KEY_MINUS: "text_smaller",
    glfw.KEY_KP_SUBTRACT: "text_smaller",
}
DIGIT_KEYS = {getattr(glfw, f"KEY_{n}"): n for n in range(1, 10)}


def app_action(key: int, mods: int) -> str | None:
    """The application's action for a key press, or None when the key belongs to the scene.
    Scene numbers come back as "scene:N" (1-based), Tab as "next" / "previous"."""
    if key in FUNCTION_KEYS:
        return FUNCTION_KEYS[key]
    if key == glfw.KEY_TAB:
        return "previous" if mods & glfw.MOD_SHIFT else "next"
    if mods & glfw.MOD_CONTROL:
        if key in DIGIT_KEYS:
            return f"scene:{DIGIT_KEYS[key]}"
        return CTRL_KEYS.get(key)
    return None


def help_character(k: str, scene_keys) -> bool:
    """`h` and `?` open the window's help unless the scene lists them as keys of its own."""
    return k in ("h", "?") and k not in scene_keys


def modifier_names(mods: int) -> frozenset[str]:
    """glfw's modifier bits as GLUT's names."""
    names = {glfw.MOD_SHIFT: "shift", glfw.MOD_CONTROL: "ctrl", glfw.MOD_ALT: "alt"}
    return frozenset(name for bit, name in names.items() if mods & bit)
