"""The parameter panel's behaviour: every parameter of the scene, one selected, changed in place.

Up/Down select a parameter, Left/Right change it (a choice cycles, on/off flips, a number steps
within its range), Enter starts typing a value (Enter again sets it, Esc gives up); a slider's
fraction sets a bounded number (the mouse). A value always goes through the parameter's own
`check`, so the panel accepts exactly what `--set` accepts, and it reads the scene's `values` at
every frame: a change made by the scene's own keys shows at once. After a change the scene's
`param_changed(name)` is called where it has one (a scene that builds something from a value at
start, as the arcball builds its ball, rebuilds it there).
"""

from __future__ import annotations

import math

from app.scene.base import Param, Scene

SLIDER_STEPS = 40  # Left/Right across a bounded range in this many steps


def kind_of(param: Param) -> str:
    if param.choices:
        return "choice"
    if param.kind is bool:
        return "bool"
    if param.kind in (int, float):
        return "number"
    return "text"  # tuples and free text: typed


def format_value(value) -> str:
    if isinstance(value, bool):
        return "on" if value else "off"
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, tuple):
        return ", ".join(format_value(v) for v in value)
    return str(value)


def range_text(param: Param) -> str:
    kind = kind_of(param)
    if kind == "choice":
        return f"{len(param.choices)} choices"
    if kind == "bool":
        return "on / off"
    if kind == "number":
        low = "" if param.minimum is None else format_value(param.minimum)
        high = "" if param.maximum is None else format_value(param.maximum)
        return f"{low} .. {high}" if (low or high) else param.describe()
    return param.describe() + " (Enter)"


def nice_step(span: float) -> float:
    """1, 2 or 5 times a power of ten, near `span`: steps that land on readable values."""
    if span <= 0 or not math.isfinite(span):
        return 1.0
    power = 10.0 ** math.floor(math.log10(span))
    return min((m * power for m in (1, 2, 5, 10)), key=lambda s: abs(s - span))


def number_step(param: Param, value: float) -> float:
    if param.kind is int:
        if param.minimum is not None and param.maximum is not None:
            return max(1, int(nice_step((param.maximum - param.minimum) / SLIDER_STEPS)))
        return 1
    if param.minimum is not None and param.maximum is not None:
        return nice_step((param.maximum - param.minimum) / SLIDER_STEPS)
    return nice_step(max(abs(value), 1.0) / 10.0)


class ParameterPanel:
    def __init__(self) -> None:
        self.selected = 0
        self.typing: str | None = None  # the text being typed, while Enter's edit is open
        self.message = ""  # the last refusal (a value out of range, text that is no number)

    def names(self, scene: Scene) -> list[str]:
        return list(scene.params)

    def selected_name(self, scene: Scene) -> str | None:
        names = self.names(scene)
        if not names:
            return None
        self.selected %= len(names)
        return names[self.selected]

    # --- keys ---------------------------------------------------------------------------------
    def select(self, scene: Scene, delta: int) -> None:
        names = self.names(scene)
        if names:
            self.selected = (self.selected + delta) % len(names)
            self.typing = None
            self.message = ""

    def change(self, scene: Scene, delta: int) -> bool:
        """Left (-1) / Right (+1) on the selected parameter; True when the value changed."""
        name = self.selected_name(scene)
        if name is None:
            return False
        param, value = scene.params[name], scene.values[name]
        kind = kind_of(param)
        if kind == "choice":
            choices = list(param.choices)
            index = choices.index(value) if value in choices else -delta
            return self.set(scene, name, choices[(index + delta) % len(choices)])
        if kind == "bool":
            return self.set(scene, name, not value)
        if kind == "number":
            new = value + delta * number_step(param, value)
            new = clamp(param, new)
            return self.set(scene, name, int(round(new)) if param.kind is int else round(new, 10))
        self.message = f"{name}: press Enter and type {param.describe()}"
        return False

    def start_typing(self, scene: Scene) -> None:
        name = self.selected_name(scene)
        if name is not None:
            self.typing = format_value(scene.values[name]).replace(" ", "")
            self.message = ""

    def type_text(self, text: str) -> None:
        if self.typing is not None:
            self.typing += text

    def backspace(self) -> None:
        if self.typing:
            self.typing = self.typing[:-1]

    def cancel(self) -> None:
        self.typing = None
        self.message = ""

    def commit(self, scene: Scene) -> bool:
        name = self.selected_name(scene)
        text, self.typing = self.typing, None
        if name is None or text is None:
            return False
        try:
            value = scene.params[name].parse(name, text)
        except ValueError as exc:
            self.message = str(exc)
            return False
        return self.set(scene, name, value)

    # --- the mouse ----------------------------------------------------------------------------
    def set_fraction(self, scene: Scene, name: str, fraction: float) -> bool:
        """A bounded number at `fraction` (0 left end .. 1 right end) of its slider."""
        param = scene.params[name]
        low, high = param.minimum, param.maximum
        if low is None or high is None:
            return False
        value = low + min(max(fraction, 0.0), 1.0) * (high - low)
        if param.kind is int:
            value = int(round(value))
        else:
            step = number_step(param, value) / 10.0  # a drag lands on tenths of a key's step
            value = clamp(param, round(round(value / step) * step, 10))
        return self.set(scene, name, value)

    # --- the one place a value changes --------------------------------------------------------
    def set(self, scene: Scene, name: str, value) -> bool:
        param = scene.params[name]
        try:
            param.check(name, value)
        except ValueError as exc:
            self.message = str(exc)
            return False
        self.message = ""
        if scene.values.get(name) == value:
            return False
        scene.values[name] = value
        hook = getattr(scene, "param_changed", None)
        if hook is not None:
            hook(name)
        return True


def clamp(param: Param, value: float) -> float:
    if param.minimum is not None:
        value = max(value, param.minimum)
    if param.maximum is not None:
        value = min(value, param.maximum)
    return value
