"""Scripted input for headless runs: `--keys "a b @30 left menu=2 click=40,50 move=10,10"`.

Tokens are separated by spaces; `@N` sends the tokens after it just
before frame N is drawn (the default is frame 1, after reshape). A token is
  a character            `a`, `Q`, `+` (a program's keyboard callback gets it as bytes)
  a named key            space enter tab esc backspace delete; left right up down page_up
                         page_down home end insert f1…f12 (the special callback)
  menu=N                 the N-th entry of the program's attached menus (as the window lists them)
  click=X,Y[,BUTTON]     a press and release (left, middle or right; window pixels, top-left origin)
  move=X,Y               the pointer moved with no button held (passive motion)
Each bad token is named in one line with what is accepted."""

from __future__ import annotations

from dataclasses import dataclass

NAMED_CHARACTERS = {
    "space": " ",
    "enter": "\r",
    "tab": "\t",
    "esc": "\x1b",
    "backspace": "\b",
    "delete": "\x7f",
}
SPECIAL_NAMES = "left right up down page_up page_down home end insert".split() + [
    f"f{n}" for n in range(1, 13)
]
BUTTONS = {"left": 0, "right": 1, "middle": 2}  # the window's (glfw's) numbering
ACCEPTED = (
    "a character, space/enter/tab/esc/backspace/delete, left/right/up/down/page_up/page_down/home/end/"
    "insert/f1..f12, menu=N, click=X,Y[,left|middle|right], move=X,Y, @FRAME"
)


class EventError(ValueError):
    pass


@dataclass(frozen=True)
class Event:
    kind: str  # key, menu, click, move
    value: object

    def apply(self, scene) -> None:
        if self.kind == "key":
            scene.key(self.value)
        elif self.kind == "menu":
            if not hasattr(scene, "menu"):
                raise EventError(f"menu={self.value}: scene {scene.name!r} has no menus (GLUT programs do)")
            scene.menu(self.value)
        elif self.kind == "click":
            x, y, button = self.value
            scene.mouse(button, 1, x, y)
            scene.mouse(button, 0, x, y)
        elif self.kind == "move":
            if hasattr(scene, "move"):
                scene.move(*self.value)


def parse_events(text: str | None) -> dict[int, list[Event]]:
    """frame number -> the events sent before it, in order."""
    events: dict[int, list[Event]] = {}
    frame = 1
    for token in (text or "").split():
        if token.startswith("@") and len(token) > 1:
            if not token[1:].isdigit() or int(token[1:]) < 1:
                raise EventError(f"--keys {token!r}: a frame is @N with N >= 1")
            frame = int(token[1:])
            continue
        events.setdefault(frame, []).append(parse_event(token))
    return events


def parse_event(token: str) -> Event:
    if len(token) == 1:
        return Event("key", token)
    lowered = token.lower()
    if lowered in NAMED_CHARACTERS:
        return Event("key", NAMED_CHARACTERS[lowered])
    if lowered in SPECIAL_NAMES:
        return Event("key", lowered)
    name, sep, value = token.partition("=")
    try:
        if sep and name == "menu":
            if int(value) < 1:
                raise ValueError
            return Event("menu", int(value))
        if sep and name in ("click", "move"):
            parts = value.split(",")
            x, y = float(parts[0]), float(parts[1])
            if name == "move" and len(parts) == 2:
                return Event("move", (x, y))
            if name == "click" and len(parts) in (2, 3):
                button = BUTTONS[parts[2]] if len(parts) == 3 else 0
                return Event("click", (x, y, button))
    except (ValueError, IndexError, KeyError):
        pass
    raise EventError(f"--keys token {token!r} is not one of: {ACCEPTED}")
