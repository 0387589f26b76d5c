"""The ray-tracing benchmark: whitted.toml at 640×480, depth 5, one ray per pixel, three tracers.

GPU (our GLSL tracer on whatever the context runs on; llvmpipe here), the float64 CPU reference,
and POV-Ray 3.7 on the exported scene with two threads (`+WT2 -A`), timed by its own statistics'
trace time (parsing and file output excluded, as ours exclude the scene-file read). Each method
runs once to warm up (shader compile, POV-Ray's caches), then `repeats` rounds in which the GPU
and POV-Ray runs alternate, so that both see the same load on a shared machine (run one after the
other, a neighbour's burst could land on either alone and swing the ratio twofold); medians are
reported. The row follows the schema of app/bench/harness.py: `ratio` is the GPU tracer's ms / POV-Ray's ms (the
target is <= 0.25), `ratios` the same for each of ours.
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

SCENE = Path(__file__).resolve().parents[2] / "scenes" / "raytrace" / "whitted.toml"
SIZE = (640, 480)
DEPTH = 5


def _ms(function) -> float:
    start = time.perf_counter()
    function()
    return 1000.0 * (time.perf_counter() - start)


def _timed(function, repeats: int) -> list[float]:
    function()  # warm-up
    return [_ms(function) for _ in range(repeats)]


def _interleaved(methods: dict, repeats: int) -> dict[str, list[float]]:
    """{name: [ms per round]}: each method warmed up once, then one run of each per round.
    A method returns None to be timed by the wall clock, or its own time in ms (POV-Ray's)."""
    for function in methods.values():
        function()
    samples: dict[str, list[float]] = {name: [] for name in methods}
    for _ in range(repeats):
        for name, function in methods.items():
            start = time.perf_counter()
            own = function()
            samples[name].append(own if own is not None else 1000.0 * (time.perf_counter() - start))
    return samples


def bench_raytrace(repeats: int = 5, context=None) -> dict:
    """{"rows": [row], "rays_per_second": {method: …}}; `context` a CoreContext (else one is opened)."""
    from app.raytrace.cpu import render_cpu
    from app.raytrace.gpu import GpuTracer
    from app.raytrace.povray import povray_available, render_povray
    from app.raytrace.scene_file import load_scene

    scene = load_scene(SCENE).with_overrides(size=SIZE, max_depth=DEPTH)
    core = None
    if context is None:
        from app.context import open_core

        core = context = open_core("auto")
    try:
        tracer = GpuTracer(context)

        def gpu() -> None:
            tracer.render(scene, stats=False)

        def gpu_stats() -> None:
            tracer.render(scene, stats=True)

        methods = {"gpu": gpu, "gpu+stats": gpu_stats}
        if povray_available():
            methods["povray"] = lambda: 1000.0 * render_povray(scene)[1]  # its own trace time
        samples = _interleaved(methods, repeats)
        _, stats = tracer.render(scene, stats=True)
    finally:
        if core is not None:
            core.release()
    samples["cpu"] = _timed(lambda: render_cpu(scene, progress=False), max(1, repeats // 2))

    totals = stats.totals()
    rays = totals["primary"] + totals["shadow"] + totals["reflected"] + totals["refracted"]
    ms = {method: statistics.median(values) for method, values in samples.items()}
    reference = "povray" if "povray" in ms else "cpu"
    row = {
        "name": f"whitted.toml {SIZE[0]}x{SIZE[1]} depth {DEPTH}",
        "reference": reference,
        "ms": ms,
        "ms_min": {method: min(values) for method, values in samples.items()},
        "ms_max": {method: max(values) for method, values in samples.items()},
        "ratio": ms["gpu"] / ms[reference],
        "ratios": {method: ms[method] / ms[reference] for method in ms if method != reference},
        "rays": rays,
    }
    per_second = {method: rays / (value / 1000.0) for method, value in ms.items()}
    return {"rows": [row], "rays_per_second": per_second}


if __name__ == "__main__":
    import json

    print(json.dumps(bench_raytrace(), indent=2))
