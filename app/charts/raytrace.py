"""The ray tracer's benchmark (when out/bench-raytrace.json exists): ms per frame of each tracer and
rays per second, as `app/bench/raytrace.py` measured them."""

from __future__ import annotations

from app.charts.data import chart_from_suite, title


def chart(document: dict):
    from matplotlib.figure import Figure

    figure = Figure(figsize=(9, 4))
    rows = document["rows"]
    axes = figure.add_subplot(1, 2, 1)
    for r in rows:
        methods = list(r["ms"])
        low = [r["ms"][m] - r["ms_min"][m] for m in methods]
        high = [r["ms_max"][m] - r["ms"][m] for m in methods]
        axes.bar(methods, [r["ms"][m] for m in methods], yerr=[low, high], capsize=3, label=r["name"])
    axes.set_yscale("log")
    axes.set_ylabel("ms per frame (median, min–max)")
    axes.legend(fontsize=7)
    rays = document.get("rays_per_second")
    if rays:
        right = figure.add_subplot(1, 2, 2)
        right.bar(list(rays), list(rays.values()), color="tab:purple")
        right.set_yscale("log")
        right.set_ylabel("rays per second")
    title(figure, document, "ray tracer: GPU vs CPU vs POV-Ray")
    figure.tight_layout()
    return figure


def charts(out="out/charts", docs="docs/charts", bench_folder="out") -> dict:
    return chart_from_suite("raytrace", "raytrace", chart, out, docs, bench_folder)
