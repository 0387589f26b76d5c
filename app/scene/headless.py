"""Running a scene headless: init, reshape, optional time and drags, display, read back.

`started_scene` is the one place that opens a headless context for a scene and brings it to where a
window would be before its first frame (init, then reshape to the framebuffer's size); the renders,
the benchmarks and `shader` display from there."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from app.scene.base import Scene
from app.scene.offscreen import open_headless


def start_scene(scene: Scene, gl, width: int, height: int) -> None:
    """What a window does before its first frame: the scene's init, then its reshape to the size."""
    scene.init(gl)
    scene.reshape(gl, width, height)


@contextmanager
def started_scene(
    scene: Scene, size=None, backend="auto", fixed_function="emulated", checked=True
) -> Iterator:
    """A headless `gl` of `size` (default the scene's own) with `scene` started in it; the caller
    displays, times or reads back, and the context closes (its GL error state checked) on leaving.
    Scenes run checked: a GL error raises GLError naming the call and the scene's line."""
    width, height = size or scene.size
    with open_headless((width, height), backend, fixed_function, checked=checked) as gl:
        start_scene(scene, gl, width, height)
        yield gl


def render_scene(
    scene: Scene, size=None, backend="auto", fixed_function="emulated", time=None, drags=()
) -> np.ndarray:
    with started_scene(scene, size, backend, fixed_function) as gl:
        if time is not None:
            scene.idle(time)
        for drag in drags:
            replay_drag(scene, drag)
        scene.display(gl)
        return gl.read_image()


@dataclass(frozen=True)
class Drag:
    """One press–move…–release of the left button, with the modifier keys held (GLUT's
    glutGetModifiers: "shift", "ctrl", "alt")."""

    points: tuple[tuple[float, float], ...]
    modifiers: frozenset[str] = frozenset()


def replay_drag(scene: Scene, drag) -> None:
    """One press, moves, release, exactly as the window's mouse callbacks deliver them.
    `drag` is a `Drag` or a plain sequence of (x, y) points."""
    points = drag.points if isinstance(drag, Drag) else drag
    scene.modifiers = drag.modifiers if isinstance(drag, Drag) else frozenset()
    (x0, y0), *rest = points
    scene.mouse(0, 1, x0, y0)
    for x, y in rest:
        scene.drag(x, y)
    x1, y1 = points[-1]
    scene.mouse(0, 0, x1, y1)
    scene.modifiers = frozenset()
