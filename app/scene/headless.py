"""Running a scene headless: init, reshape, optional time and drags, display, read back."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

import app
from app.scene.base import Scene


def render_scene(
    scene: Scene, size=None, backend="auto", fixed_function="emulated", time=None, drags=()
) -> np.ndarray:
    width, height = size or scene.size
    with app.headless((width, height), backend=backend, fixed_function=fixed_function) as gl:
        scene.init(gl)
        scene.reshape(gl, width, height)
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
