"""The shape of a lecture program: GLUT-style callbacks on a class, with typed parameters.

A scene subclasses `Scene`, sets `name` (kebab-case), `size` (default window size), `params`
(name -> `Param`) and a docstring saying what the viewer sees and which lecture page it shows.
The same object runs in a window, headless, on the emulation and on Mesa's native pipeline.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Param:
    """A named, typed scene parameter; `choices` limits the accepted values.

    Numbers (and each number of a tuple) must be finite unless `finite=False` says the parameter
    gives NaN or infinity a meaning, and must lie within `minimum` .. `maximum` where given: the
    values GL itself would refuse (a negative attenuation, a shininess outside 0..128) are refused
    here, before either pipeline sees them, so both behave the same."""

    default: Any
    help: str = ""
    choices: tuple = ()
    minimum: float | None = None
    maximum: float | None = None
    finite: bool = True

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
        if self.kind in (bool, str):
            return
        parts = tuple(value) if isinstance(value, tuple | list) else (value,)
        if (self.kind is tuple) != isinstance(value, tuple | list) or len(parts) != len(
            self.default if self.kind is tuple else (value,)
        ):
            raise ValueError(f"parameter {name!r} takes {self.describe()}, not {shown(value)}")
        for number in parts:
            wanted = numbers.Integral if self.kind is int else numbers.Real
            if not isinstance(number, wanted) or isinstance(number, bool):
                raise ValueError(f"parameter {name!r} takes {self.describe()}, not {shown(value)}")
            if self.finite and not math.isfinite(number):
                raise ValueError(f"parameter {name!r} takes {self.describe()}, not {shown(value)}")
            if (self.minimum is not None and number < self.minimum) or (
                self.maximum is not None and number > self.maximum
            ):
                raise ValueError(f"parameter {name!r} takes {self.describe()}, not {shown(value)}")

    def describe(self) -> str:
        if self.choices:
            return "one of " + ", ".join(map(str, self.choices))
        if self.kind is tuple:
            what = f"{len(self.default)} comma-separated {'finite ' if self.finite else ''}numbers"
            return what + self.range_text(" each")
        names = {bool: "on/off", int: "an integer", float: "a finite number" if self.finite else "a number"}
        return names.get(self.kind, "text" if self.kind is str else self.kind.__name__) + self.range_text("")

    def range_text(self, each: str) -> str:
        low, high = self.minimum, self.maximum
        if low is not None and high is not None:
            return f"{each} from {low:g} to {high:g}"
        if low is not None:
            return f"{each} at least {low:g}"
        if high is not None:
            return f"{each} at most {high:g}"
        return ""


class LightPositionParam(Param):
    """A GL_POSITION x, y, z, w: w = 0 is a direction, which needs x, y, z not all 0 (GL leaves the
    light's direction undefined, and Mesa and the emulation resolve it differently); any other w is
    a point at x/w, y/w, z/w, and a w so small that GL's single precision makes it 0 (or the point
    overflows) is refused the same way. Components within ±1000 (`minimum`/`maximum`)."""

    SMALLEST_W = 1e-6

    def check(self, name: str, value: Any) -> None:
        super().check(name, value)
        *xyz, w = value
        if w == 0 and not any(xyz):
            raise ValueError(
                f"parameter {name!r} takes a direction (w = 0) that is not 0,0,0, not {shown(value)}"
            )
        if w != 0 and abs(w) < self.SMALLEST_W:
            raise ValueError(
                f"parameter {name!r} takes w = 0 (a direction) or |w| at least {self.SMALLEST_W:g}, "
                f"not {shown(value)}"
            )


def shown(value: Any) -> str:
    """A value as it is typed on the command line: 1,0,0 for a tuple, nan for a float."""
    if isinstance(value, tuple | list):
        return ",".join(f"{v:g}" if isinstance(v, float) else str(v) for v in value)
    return f"{value:g}" if isinstance(value, float) else repr(value)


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

    def move(self, x: int, y: int) -> None:
        """The pointer moved with no button held (GLUT's passive motion)."""
        pass

    def scroll(self, dy: float) -> None:
        """The mouse wheel: dy notches, positive away from the user (glfw's sign)."""
        pass
