"""Rendering what a snapshot check is given: a program (scene file, GLUT program, shipped scene
name) headless, on the virtual clock, with scripted keys and drags.

Determinism: the clock is virtual (turn k of the main loop is at (k - 1)/60 s), randomness is seeded
before the program is imported, and the program runs in its own folder so relative data files load
the same from wherever the tests run.
"""

from __future__ import annotations

import contextlib
import random
from collections.abc import Mapping, Sequence
from pathlib import Path

FRAME_SECONDS = 1 / 60  # one turn of the main loop on the virtual clock
SEED = 0


class SnapshotInputError(ValueError):
    """What the check was given cannot be rendered; the message is one line for the user."""


def is_program_path(spec: str) -> bool:
    return spec.endswith(".py") or ".py:" in spec


def not_a_program(spec: str, base: Path | None) -> str | None:
    """The one-line complaint for a file that exists but cannot be a program (not a .py)."""
    path = Path(spec) if base is None else base / spec
    if not is_program_path(spec) and (path.exists() or "/" in spec or "." in spec):
        return (
            f"{spec} is not a program; accepted: a .py scene file or GLUT program, path.py:scene, "
            "or a shipped scene name (datorgrafik list)"
        )
    return None


def resolve_spec(spec, base: Path | None) -> str:
    """A program path relative to `base` (the test file's folder; default the working folder),
    made absolute; a shipped scene name as it is."""
    spec = str(spec)
    if not is_program_path(spec):
        return spec
    base = Path.cwd() if base is None else base
    path, colon, name = spec.partition(".py:")
    path = Path(path + ".py" if colon else path)
    if not path.is_absolute():
        path = base / path
    return f"{path.resolve()}{':' + name if colon else ''}"


def key_schedule(keys, frames: int) -> dict[int, list[str]]:
    """Which keys are pressed before which frame is displayed.

    "ab" presses a then b before frame 1 (one key per character); ["left", "space"] names keys as the
    window does; {1: "d", 10: ["left"]} presses them before the frames given (1 .. frames)."""
    if keys is None or keys == "":
        return {}
    if not isinstance(keys, Mapping):
        keys = {1: keys}
    schedule = {}
    for frame, pressed in keys.items():
        if not isinstance(frame, int) or isinstance(frame, bool) or not 1 <= frame <= frames:
            raise SnapshotInputError(f"keys: frame {frame!r} is not one of the frames 1..{frames}")
        if isinstance(pressed, str):
            schedule[frame] = list(pressed)
        elif isinstance(pressed, Sequence) and all(isinstance(k, str) and k for k in pressed):
            schedule[frame] = list(pressed)
        else:
            raise SnapshotInputError(
                f"keys: {pressed!r} is neither a string (one key per character) nor a list of key names"
            )
    return schedule


def check_size(size) -> tuple[int, int] | None:
    if size is None:
        return None
    if isinstance(size, str):
        parts = size.lower().split("x")
    else:
        parts = list(size) if isinstance(size, Sequence) else [size]
    try:
        width, height = (int(p) for p in parts)
    except (TypeError, ValueError):
        raise SnapshotInputError(f"size {size!r} is not (width, height) or 'WxH'") from None
    if not (1 <= width <= 8192 and 1 <= height <= 8192):
        raise SnapshotInputError(f"size {size!r} is out of range; each side 1..8192")
    return width, height


def scene_values(cls, values) -> dict:
    """`set={...}` as the scene's typed values; text is parsed as `--set name=value` is."""
    parsed = {}
    for name, value in (values or {}).items():
        if name not in cls.params:
            raise SnapshotInputError(cls.unknown_param_message(name))
        param = cls.params[name]
        try:
            if isinstance(value, str) and param.kind is not str:
                value = param.parse(name, value)
            elif isinstance(value, list):
                value = tuple(value)
            param.check(name, value)
        except ValueError as exc:
            raise SnapshotInputError(str(exc)) from None
        parsed[name] = value
    return parsed


def render_program(
    spec,
    base: Path | None = None,
    size=None,
    frames: int = 1,
    keys=None,
    values=None,
    drags=(),
    fixed_function: str = "emulated",
    backend: str = "auto",
):
    """The last of `frames` frames of the program `spec` names, as an (h, w, 4) uint8 array."""
    from app.programs.catalog import ProgramError, find_scene
    from app.scene.headless import render_scene

    if not isinstance(frames, int) or isinstance(frames, bool) or frames < 1:
        raise SnapshotInputError(f"frames must be a whole number >= 1, not {frames!r}")
    schedule = key_schedule(keys, frames)
    size = check_size(size)
    if complaint := not_a_program(str(spec), base):
        raise SnapshotInputError(complaint)
    spec = resolve_spec(spec, base)
    folder = Path(spec.partition(".py:")[0]).parent if is_program_path(spec) else None
    with contextlib.chdir(folder) if folder and folder.is_dir() else contextlib.nullcontext():
        seed_randomness()
        try:
            cls = find_scene(spec)
        except ProgramError as exc:
            raise SnapshotInputError(str(exc)) from None
        try:
            scene = cls(**scene_values(cls, values))
        except ValueError as exc:
            raise SnapshotInputError(str(exc)) from None
        size = size or tuple(cls.size)
        if fixed_function == "native" and not cls.native_can_draw(scene.values):
            raise SnapshotInputError(
                f"{cls.name!r} with these parameters needs the emulation: Mesa's fixed-function "
                "pipeline has no per-fragment Phong shading or R·V specular"
            )
        if frames == 1 and not schedule:
            return render_scene(scene, size, backend, fixed_function, drags=drags)
        return play(scene, size, frames, schedule, drags, fixed_function, backend)


def play(scene, size, frames: int, schedule: dict, drags, fixed_function: str, backend: str):
    """The main loop, turn by turn, through the scene's GLUT-style callbacks. Turn 1 is what
    `render_scene` does (init, reshape, the drags, display); every later turn k calls idle at
    (k - 1)/60 s, then display. Keys scheduled for a turn are pressed just before its display."""
    import app
    from app.scene.headless import replay_drag

    width, height = size
    with app.headless((width, height), backend=backend, fixed_function=fixed_function) as gl:
        scene.init(gl)
        scene.reshape(gl, width, height)
        for frame in range(1, frames + 1):
            if frame > 1:
                scene.idle((frame - 1) * FRAME_SECONDS)
            else:
                for drag in drags:
                    replay_drag(scene, drag)
            for key in schedule.get(frame, ()):
                scene.key(key)
            scene.display(gl)
        return gl.read_image()


def seed_randomness() -> None:
    """The same program draws the same picture: Python's and numpy's global generators are seeded."""
    import numpy as np

    random.seed(SEED)
    np.random.seed(SEED)
