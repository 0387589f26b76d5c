"""`bench scenes`: every lecture scene, emulated against Mesa's native pipeline — ms per frame side by
side in one process and the match fraction (pixels within 2/255) of the two frames."""

from __future__ import annotations


def _frames(scene_class, fixed_function: str, repeats: int, warmup: int):
    from app.bench.harness import measure
    from app.scene.headless import started_scene

    scene = scene_class()
    with started_scene(scene, fixed_function=fixed_function) as gl:
        samples = measure(lambda: scene.display(gl), gl.finish, repeats, warmup)
        return samples, gl.read_image()


def bench_scenes(repeats: int = 10, warmup: int = 2, names=None, rounds: int = 3) -> list[dict]:
    """Every scene, the two pipelines taking turns `rounds` times (a slow spell of the machine then
    falls on both), the match fraction from the last frames."""
    from app.bench.harness import row
    from app.oracle.metrics import compare
    from scenes import all_scenes

    rows = []
    for name, scene_class in all_scenes().items():
        if names and name not in names:
            continue
        try:
            native, emulated = [], []
            for _ in range(rounds):
                samples, native_image = _frames(scene_class, "native", repeats, warmup)
                native += samples
                samples, image = _frames(scene_class, "emulated", repeats, warmup)
                emulated += samples
        except Exception as exc:  # noqa: BLE001 — one broken scene must not hide every other's figures
            # Typical: only the emulation has Phong; native GLUT solids need an X display (xvfb-run);
            # or a bug, which the row records in one line for the chart and the table.
            rows.append({"name": name, "reference": "native", "ms": {}, "ms_min": {}, "ms_max": {},
                         "ratio": float("nan"), "skipped": f"{type(exc).__name__}: {exc}"})  # fmt: skip
            continue
        match = compare(native_image, image, flip=False)["match"]
        rows.append(row(name, "native", {"emulated": emulated, "native": native}, match=match))
    return rows
