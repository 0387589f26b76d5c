"""`bench viewer`: how responsive the arcball viewer is — frames per second at 800x600 while a
scripted drag turns the object, for every object and shading mode, emulated vs Mesa's native pipeline.

A frame is what the window does per frame minus the blit and the swap: one mouse motion event
(the arcball's gluUnProject, sphere intersection and quaternion) and the scene's display(), then a
finish (ctx.finish / glFinish) before the clock is read. Both run headless (EGL or OSMesa for the
emulation, OSMesa's compatibility profile for native): the window's blit of the finished frame is the
same for every case and is left out. Each case opens its own context, warms up (shader variants
compiled, GLUT meshes uploaded), then times REPEATS frames; rows follow the schema of app/bench/harness.py with
`ratio` = emulated / native ms. Native has no per-fragment Phong, so the Phong rows compare the
emulation's Phong with its own Gouraud instead (`ratio` = the price of Phong shading). The native
GLUT solids need an X display (freeglut's glutInit), as everywhere else.
"""

from __future__ import annotations

import itertools
import math

from app.bench.harness import measure, row
from app.scene.headless import started_scene

SIZE = (800, 600)
WARMUP = 5
REPEATS = 30
DRAG_POINTS = 64  # one turn of the scripted drag; frames walk along it and wrap
TARGET_FPS = 60.0  # the project's target for the teapot with Gouraud shading on llvmpipe


def drag_path(size=SIZE, n=DRAG_POINTS) -> list[tuple[float, float]]:
    """A circle about the window's centre through the ball's inside and its rim: every frame turns."""
    width, height = size
    radius = 0.3 * min(width, height)
    return [
        (
            width / 2 + radius * math.cos(2 * math.pi * i / n),
            height / 2 + radius * math.sin(2 * math.pi * i / n),
        )
        for i in range(n)
    ]


def time_viewer(object_name: str, shading: str, fixed_function: str, repeats=REPEATS) -> list[float]:
    """Milliseconds per frame of the viewer during the scripted drag."""
    from scenes import all_scenes

    scene = all_scenes()["arcball"](object=object_name, shading=shading)
    path = drag_path()
    with started_scene(scene, SIZE, fixed_function=fixed_function) as gl:
        scene.mouse(0, 1, *path[0])  # the press; every frame is then one motion event of the drag
        points = itertools.cycle(path[1:] + path[:1])

        def frame() -> None:
            scene.drag(*next(points))
            scene.display(gl)

        finish = gl.finish if fixed_function == "emulated" else gl.glFinish
        samples = measure(frame, finish, repeats=repeats, warmup=WARMUP)
        scene.mouse(0, 0, *path[0])
    return samples


def fps(ms: float) -> float:
    return 1000.0 / ms if ms > 0 else float("inf")


def bench_viewer(objects=None, shadings=None, repeats=REPEATS) -> list[dict]:
    from scenes.arcball_viewer import OBJECTS, SHADINGS

    rows = []
    for object_name in objects or OBJECTS:
        for shading in shadings or SHADINGS:
            emulated = time_viewer(object_name, shading, "emulated", repeats)
            if shading == "phong":
                samples = {
                    "emulated": emulated,
                    "emulated-gouraud": time_viewer(object_name, "gouraud", "emulated"),
                }
                reference = "emulated-gouraud"
            else:
                samples = {
                    "emulated": emulated,
                    "native": time_viewer(object_name, shading, "native", repeats),
                }
                reference = "native"
            result = row(
                f"{object_name} {shading}",
                reference,
                samples,
                object=object_name,
                shading=shading,
                size=list(SIZE),
            )
            result["fps"] = {method: fps(ms) for method, ms in result["ms"].items()}
            if object_name == "teapot" and shading == "gouraud":
                result["target_fps"] = TARGET_FPS
                result["meets_target"] = result["fps"]["emulated"] >= TARGET_FPS
            rows.append(result)
    return rows
