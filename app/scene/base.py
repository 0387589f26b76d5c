"""The shape of a lecture program: GLUT-style callbacks on a class, with typed parameters.

A scene subclasses `Scene`, sets `name` (kebab-case), `size` (default window size), `params`
(name -> `Param`) and a docstring saying what the viewer sees and which lecture page it shows.
The same object runs in a window, headless, on the emulation and on Mesa's native pipeline.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Param:
    """A named, typed scene parameter; `choices` limits the accepted values."""

    default: Any
    help: str = ""
    choices: tuple = ()
    minimum: float | None = None
    maximum: float | None = None

    @property
    def kind(self) -> type:
        return type(self.default)

    def parse(self, name: str, text: str) -> Any:
        """Turn command-line text into a value of this parameter's type, or say what is accepted."""
        kind = self.kind
        try:
            if kind is bool:
                lowered = text.strip().lower()
                if lowered not in ("1", "0", "true", "false", "on", "off", "yes", "no"):
                    raise ValueError
                value = lowered in ("1", "true", "on", "yes")
            elif kind is tuple:
                value = tuple(float(part) for part in text.split(","))
                if len(value) != len(self.default):
                    raise ValueError
            else:
                value = kind(text)
        except ValueError:
            raise ValueError(f"parameter {name!r} takes {self.describe()}, not {text!r}") from None
        self.check(name, value)
        return value

    def check(self, name: str, value: Any) -> None:
        if self.choices and value not in self.choices:
            raise ValueError(
                f"parameter {name!r} takes one of {', '.join(map(str, self.choices))}, not {value!r}"
            )
        if self.minimum is not None and value < self.minimum:
            raise ValueError(f"parameter {name!r} must be at least {self.minimum}, not {value!r}")
        if self.maximum is not None and value > self.maximum:
            raise ValueError(f"parameter {name!r} must be at most {self.maximum}, not {value!r}")

    def describe(self) -> str:
        if self.choices:
            return "one of " + ", ".join(map(str, self.choices))
        if self.kind is tuple:
            return f"{len(self.default)} comma-separated numbers"
        names = {bool: "on/off", int: "an integer", float: "a number", str: "text"}
        return names.get(self.kind, self.kind.__name__)


class Scene:
    """Base class: override the callbacks the program needs."""

    name = "scene"
    page = ""  # the lecture page(s) it illustrates
    size = (400, 300)
    params: dict[str, Param] = {}
    keys: dict[str, str] = {}  # key -> what it does, shown in the window's help
    # Modifier keys held during the current mouse event ("shift", "ctrl", "alt"), as GLUT's
    # glutGetModifiers reports them inside a mouse callback.
    modifiers: frozenset[str] = frozenset()
    # Parameter sets worth looking at: snapshots, differential tests and the docs use them.
    examples: tuple[dict[str, Any], ...] = ({},)

    def __init__(self, **values: Any) -> None:
        merged = {name: param.default for name, param in self.params.items()}
        for name, value in values.items():
            if name not in self.params:
                raise ValueError(self.unknown_param_message(name))
            self.params[name].check(name, value)
            merged[name] = value
        self.values = merged

    @classmethod
    def unknown_param_message(cls, name: str) -> str:
        accepted = ", ".join(sorted(cls.params)) or "none"
        return f"scene {cls.name!r} has no parameter {name!r}; accepted: {accepted}"

    @classmethod
    def summary(cls) -> str:
        return (cls.__doc__ or "").strip().splitlines()[0] if cls.__doc__ else ""

    @classmethod
    def native_can_draw(cls, values: dict[str, Any]) -> bool:
        """False where the scene needs what only the emulation has (per-fragment Phong, R·V)."""
        return True

    def __getitem__(self, name: str) -> Any:
        return self.values[name]

    # GLUT-style callbacks -------------------------------------------------------------
    def init(self, gl) -> None:
        pass

    def reshape(self, gl, width: int, height: int) -> None:
        gl.glViewport(0, 0, width, height)

    def display(self, gl) -> None:
        raise NotImplementedError(f"scene {self.name} has no display()")

    def idle(self, t: float) -> None:
        pass

    def key(self, k: str) -> None:
        pass

    def mouse(self, button: int, action: int, x: int, y: int) -> None:
        pass

    def drag(self, x: int, y: int) -> None:
        pass

    def scroll(self, dy: float) -> None:
        """The mouse wheel: dy notches, positive away from the user (glfw's sign)."""
        pass
