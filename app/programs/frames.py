"""Headless runs of N frames: a scene or a GLUT program, with scripted input, each frame's picture
handed to `on_frame` (for --frames-dir) and the last returned.

Frame 1 is the first frame shown after init and reshape. A GLUT program turns its main loop once a
frame (app/glut/program_scene.py); a scene is told the time (n - 1)/60 s before frame n, so both
animate on the same 1/60 s virtual clock."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

import app
from app.programs.events import Event
from app.scene.base import Scene
from app.scene.headless import replay_drag

FRAME_S = 1.0 / 60.0


def render_frames(
    scene: Scene,
    size=None,
    backend="auto",
    fixed_function="emulated",
    frames: int = 1,
    events: dict[int, list[Event]] | None = None,
    drags=(),
    time: float | None = None,
    on_frame: Callable[[int, np.ndarray], None] | None = None,
    inspect: Callable[[object], None] | None = None,
) -> np.ndarray:
    """The last frame; `on_frame(n, image)` sees each, `inspect(gl)` the namespace at the end."""
    if frames < 1:
        raise ValueError(f"frames must be at least 1, not {frames}")
    width, height = size or scene.size
    program = getattr(scene, "is_program", False)
    # checked, as the window runs them: a GL error raises GLError naming the call and the line
    with app.headless((width, height), backend, fixed_function, checked=True) as gl:
        scene.init(gl)
        scene.reshape(gl, width, height)
        if time is not None and not program:
            scene.idle(time)
        for drag in drags:
            replay_drag(scene, drag)
        image = None
        for n in range(1, frames + 1):
            for event in (events or {}).get(n, ()):
                event.apply(scene)
            if not program and n > 1:
                scene.idle((time or 0.0) + (n - 1) * FRAME_S)
            scene.display(gl)
            if on_frame is not None or n == frames:
                image = gl.read_image()
            if on_frame is not None:
                on_frame(n, image)
        if inspect is not None:
            inspect(gl)
        return image


def render_spec(
    spec: str, size=None, frames: int = 1, keys: str | None = None, fixed_function="emulated", backend="auto"
) -> np.ndarray:
    """A scene name, scene file or GLUT program (`find_scene`'s spec) rendered headless: frame
    `frames` with `keys` scripted (app/programs/events.py), in the file's own folder, with an X
    display for Mesa's GLUT solids. What the snapshot plugin and tests call with a path."""
    from app.programs.catalog import find_scene
    from app.programs.events import parse_events
    from app.programs.running import native_display, user_code

    scene = find_scene(spec)()
    with native_display(fixed_function), user_code(scene):
        return render_frames(scene, size, backend, fixed_function, frames=frames, events=parse_events(keys))
