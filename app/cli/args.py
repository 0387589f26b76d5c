"""Parsing the command line's values: sizes, `--set name=value`, drags. Each failure is one
line naming what was wrong and what is accepted."""

from __future__ import annotations

import argparse
import math
import os

from app.scene.base import Scene


class CliError(Exception):
    """Bad input: printed as one line, exit status 2, no traceback."""


class OneLineParser(argparse.ArgumentParser):
    def error(self, message: str):
        raise CliError(f"{message} (see: {self.prog} --help)")


def parse_size(text: str | None) -> tuple[int, int] | None:
    if text is None:
        return None
    parts = text.lower().split("x")
    try:
        width, height = (int(p) for p in parts)
    except ValueError:
        raise CliError(f"--size {text!r} is not WIDTHxHEIGHT (e.g. 640x480)") from None
    if not (1 <= width <= 8192 and 1 <= height <= 8192):
        raise CliError(f"--size {text!r} is out of range; each side 1..8192")
    return width, height


def parse_time(text: str) -> float:
    """`--time T`: seconds on the animation clock, a finite number (argparse turns the error into one line)."""
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value) or abs(value) > MAX_TIME:
        raise argparse.ArgumentTypeError(f"takes seconds, a finite number within ±{MAX_TIME:g}, not {text!r}")
    return value


MAX_TIME = 1e9  # about 32 years of animation; beyond it float seconds lose the frame's 1/60 s


def parse_settings(scene_class: type[Scene], settings: list[str]) -> dict:
    values = {}
    for item in settings or ():
        name, sep, text = item.partition("=")
        if not sep:
            raise CliError(f"--set {item!r} is not name=value")
        if name not in scene_class.params:
            raise CliError(scene_class.unknown_param_message(name))
        try:
            values[name] = scene_class.params[name].parse(name, text)
        except ValueError as exc:
            raise CliError(str(exc)) from None
    return values


MODIFIERS = ("shift", "ctrl", "alt")
MAX_DRAG = 1e6  # pixels: far beyond any window, still exact in float32


def parse_drag(text: str):
    """`[shift+|ctrl+|alt+…]x0,y0:x1,y1[:x2,y2…]` → a Drag (window pixels, origin top-left)."""
    from app.scene.headless import Drag

    # Modifiers are the words before the path; a "+" after the first digit is an exponent's (1e+3).
    parts = text.split("+")
    words = 0
    while words < len(parts) - 1 and not any(c.isdigit() for c in parts[words]):
        words += 1
    held, path = [m.lower() for m in parts[:words]], "+".join(parts[words:])
    unknown = [m for m in held if m not in MODIFIERS]
    if unknown:
        raise CliError(f"--drag modifier {unknown[0]!r} is not one of {', '.join(MODIFIERS)}")
    try:
        points = tuple(tuple(float(v) for v in point.split(",")) for point in path.split(":"))
    except ValueError:
        points = ()
    if any(not abs(v) <= MAX_DRAG for point in points for v in point):  # NaN and infinity too
        raise CliError(f"--drag {text!r}: each coordinate is a finite number of pixels within ±{MAX_DRAG:g}")
    if len(points) < 2 or any(len(p) != 2 for p in points):
        raise CliError(
            f"--drag {text!r} is not [shift+]x0,y0:x1,y1[:x2,y2...] (window pixels, origin top-left)"
        )
    return Drag(points, frozenset(held))


def check_output_path(path: str, suffix: str = ".png", option: str = "output") -> None:
    """Fail before any work if the file cannot be written; nothing partial is ever left."""
    folder = os.path.dirname(os.path.abspath(path)) or "."
    if not os.path.isdir(folder):
        raise CliError(f"cannot write {path!r}: folder {folder!r} does not exist")
    if not os.access(folder, os.W_OK):
        raise CliError(f"cannot write {path!r}: folder {folder!r} is not writable")
    if os.path.isdir(path):
        raise CliError(f"cannot write {path!r}: it is a folder")
    if not path.lower().endswith(suffix):
        raise CliError(f"{option} {path!r} must be a {suffix} file")
