"""The ray tracer's own speed-against-accuracy chart: error against ms per frame as the recursion
depth grows (page 102: "stop at … too deep a recursion") and as the secondary-ray offset ε moves
(too small: acne, the failure the lecture's "hits" warns of; too large: rays skip thin gaps).

The reference is the CPU tracer (float64) at depth 12 with the documented ε; speed is the GPU
tracer's median over a few frames."""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np

from app.charts import save
from app.oracle.metrics import compare

SCENE = "scenes/raytrace/whitted.toml"
ROOT = Path(__file__).resolve().parents[2]  # SCENE is found from any folder the command runs in
SIZE = (240, 180)
DEPTHS = (0, 1, 2, 3, 4, 5, 6, 8)
EPSILON_FACTORS = (0.0, 1e-4, 1e-2, 1.0, 1e2, 1e3)  # × the documented ε


def _gpu_ms(tracer, scene, repeats: int = 5) -> tuple[float, np.ndarray]:
    from app.raytrace.cpu import to_uint8

    image, _ = tracer.render(scene, stats=False)
    samples = []
    for _ in range(repeats):
        started = time.perf_counter()
        image, _ = tracer.render(scene, stats=False)
        samples.append((time.perf_counter() - started) * 1000.0)
    return statistics.median(samples), to_uint8(image)


def measure(context) -> dict:
    from app.raytrace.cpu import render_cpu, to_uint8
    from app.raytrace.gpu import GpuTracer
    from app.raytrace.scene_file import load_scene

    base = load_scene(ROOT / SCENE).with_overrides(size=SIZE)
    reference, _ = render_cpu(base.with_overrides(max_depth=12), progress=False)
    reference = to_uint8(reference)
    tracer = GpuTracer(context)
    depth_rows = []
    for depth in DEPTHS:
        ms, image = _gpu_ms(tracer, base.with_overrides(max_depth=depth))
        depth_rows.append({"depth": depth, "ms": ms, "rmse": compare(reference, image, flip=False)["rmse"]})
    epsilon = base.render.epsilon
    epsilon_rows = []
    for factor in EPSILON_FACTORS:
        ms, image = _gpu_ms(tracer, base.with_overrides(max_depth=12, epsilon=epsilon * factor))
        error = compare(reference, image, flip=False)
        epsilon_rows.append({"factor": factor, "epsilon": epsilon * factor, "ms": ms, **error})
    return {"depth": depth_rows, "epsilon": epsilon_rows, "documented_epsilon": epsilon}


def chart(data: dict):
    from matplotlib.figure import Figure

    figure = Figure(figsize=(10, 4))
    left = figure.add_subplot(1, 2, 1)
    rows = data["depth"]
    left.plot([r["ms"] for r in rows], [max(r["rmse"], 1e-3) for r in rows], "o-", color="tab:blue")
    for r in rows:
        left.annotate(f"depth {r['depth']}", (r["ms"], max(r["rmse"], 1e-3)), fontsize=7, xytext=(4, 2),
                      textcoords="offset points")  # fmt: skip
    left.set_yscale("log")
    left.set_xlabel("GPU ms per frame")
    left.set_ylabel("RMSE vs CPU tracer at depth 12 (0–255)")
    left.set_title("recursion depth", fontsize=9)
    right = figure.add_subplot(1, 2, 2)
    rows = data["epsilon"]
    factors = [max(r["factor"], 1e-6) for r in rows]
    right.plot(factors, [max(r["rmse"], 1e-3) for r in rows], "o-", color="tab:red", label="RMSE")
    right.plot(factors, [100 * (1 - r["match"]) for r in rows], "s--", color="tab:gray", label="% pixels off")
    right.axvline(
        1.0, color="tab:green", linewidth=1, label=f"documented ε = {data['documented_epsilon']:.2g}"
    )
    right.set_xscale("log")
    right.set_yscale("log")
    right.set_xlabel("ε / documented ε (0 drawn at 1e-6)")
    right.set_title("secondary-ray offset ε: acne below, skipped surfaces above", fontsize=9)
    right.legend(fontsize=7)
    figure.suptitle(f"ray tracer accuracy against speed ({SCENE}, {SIZE[0]}x{SIZE[1]})", fontsize=10)
    figure.tight_layout()
    return figure


def charts(out="out/charts", docs="docs/charts") -> dict:
    from app.context import open_core

    context = open_core("auto")
    try:
        data = measure(context)
    finally:
        context.release()
    return {"raytrace-accuracy": save(chart(data), "raytrace-accuracy", out, docs)}
