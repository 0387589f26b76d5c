"""N frames of a scene headless, on a virtual clock: animations and drags for slides and tests.

Frame i is drawn at time `start + i / fps` (a scene's `idle(t)`, so an animated scene turns at
its own speed whatever the machine's), and the `--drag`s are spread over the frames: each drag's
path is resampled along its length so the press, the moves and the release land on successive
frames — the arcball turns through the recording as a hand would turn it. Frame 0 is the first
picture after init, reshape and the first events, as `render` draws it.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator

import numpy as np

import app
from app.scene.base import Scene
from app.scene.headless import Drag

Event = Callable[[Scene], None]


def resample(points, count: int) -> list[tuple[float, float]]:
    """`count` points along the polyline `points`, evenly by length, first and last kept."""
    points = [tuple(map(float, p)) for p in points]
    if count <= len(points):
        return points
    lengths = [0.0]
    for (x0, y0), (x1, y1) in zip(points, points[1:], strict=False):
        lengths.append(lengths[-1] + math.hypot(x1 - x0, y1 - y0))
    total = lengths[-1]
    if total == 0.0:
        return points + [points[-1]] * (count - len(points))
    xs = np.interp(np.linspace(0.0, total, count), lengths, [p[0] for p in points])
    ys = np.interp(np.linspace(0.0, total, count), lengths, [p[1] for p in points])
    return list(zip(xs.tolist(), ys.tolist(), strict=True))


def drag_events(drag, count: int) -> list[Event]:
    """One drag as press, moves, release, with at least `count` events."""
    points = drag.points if isinstance(drag, Drag) else drag
    modifiers = drag.modifiers if isinstance(drag, Drag) else frozenset()
    path = resample(points, max(count - 1, 2))

    def press(scene, x=path[0][0], y=path[0][1]) -> None:
        scene.modifiers = modifiers
        scene.mouse(0, 1, x, y)

    def release(scene, x=path[-1][0], y=path[-1][1]) -> None:
        scene.mouse(0, 0, x, y)
        scene.modifiers = frozenset()

    moves = [lambda scene, x=x, y=y: scene.drag(x, y) for x, y in path[1:]]
    return [press, *moves, release]


def events_per_frame(drags, frames: int) -> list[list[Event]]:
    """The drags' events shared out over `frames` frames, in order."""
    plan: list[list[Event]] = [[] for _ in range(frames)]
    if not drags:
        return plan
    share = max(frames // len(drags), 1)
    events = [event for drag in drags for event in drag_events(drag, share)]
    for index, event in enumerate(events):
        plan[min(index * frames // len(events), frames - 1)].append(event)
    return plan


def render_frames(
    scene: Scene,
    size,
    frames: int,
    fps: float,
    backend: str = "auto",
    fixed_function: str = "emulated",
    start: float = 0.0,
    drags=(),
) -> Iterator[np.ndarray]:
    """Yields each frame as an (h, w, 4) uint8 array, row 0 at the top."""
    width, height = size
    plan = events_per_frame(list(drags), frames)
    with app.headless((width, height), backend=backend, fixed_function=fixed_function) as gl:
        scene.init(gl)
        scene.reshape(gl, width, height)
        for index in range(frames):
            scene.idle(start + index / fps)
            for event in plan[index]:
                event(scene)
            scene.display(gl)
            yield gl.read_image()
