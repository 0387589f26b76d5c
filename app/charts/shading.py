"""Accuracy against speed for flat / Gouraud / Phong: one chart per scene kind of `bench shading`.

Each chart has two panels, RMSE and FLIP against the reference, both against ms per frame on log
axes; a series per shading runs over the tessellations (labelled n). The Pareto front over all
points is the dashed line, and the automatic choices of "model no more than a scene needs" are
stars: per shading, the cheapest tessellation meeting the panel's error target (`slices_for_error`
on the measured errors), and for the sphere the silhouette-tolerance choice (`slices_for_sphere`).
"""

from __future__ import annotations

from app.charts import save
from app.charts.data import load
from app.charts.pareto import front
from app.models.lod import slices_for_error

SHADINGS = ("flat", "gouraud", "phong")
COLORS = {"flat": "tab:orange", "gouraud": "tab:blue", "phong": "tab:green"}
TARGETS = {"rmse": 4.0, "flip": 0.02}  # the error targets the stars mark (0–255 RMSE; FLIP mean)
SILHOUETTE_TOLERANCES = (0.5, 2.0)  # pixels


def series(rows: list[dict], kind: str, method: str, metric: str) -> list[tuple[int, float, float]]:
    """(n, ms, error) for one method of one kind, by n."""
    out = []
    for r in rows:
        if r.get("kind") == kind and method in r.get("ms", {}) and method in r.get("error", {}):
            out.append((r["n"], r["ms"][method], r["error"][method][metric]))
    return sorted(out)


def automatic_choice(
    rows, kind: str, method: str, metric: str, target: float
) -> tuple[int, float, float] | None:
    """The (n, ms, error) `slices_for_error` picks from the measured errors; None when none meets it."""
    points = {n: (ms, error) for n, ms, error in series(rows, kind, method, metric)}
    if not points:
        return None
    try:
        n = slices_for_error(lambda k: points[k][1], target, ladder=tuple(points))
    except ValueError:
        return None
    return n, *points[n]


def silhouette_choices(size, tolerances=SILHOUETTE_TOLERANCES) -> list[tuple[float, int]]:
    """(τ, slices) for the sphere kind's camera: the outline within τ pixels in every view."""
    from app.stability.shading_cases import cases, sphere_slices

    case = cases()["sphere"]
    return [(tau, sphere_slices(case, size, tau)) for tau in tolerances]


def _draw_panel(axes, rows, kind, metric, size):
    points, labels = [], []
    for method in SHADINGS:
        data = series(rows, kind, method, metric)
        if not data:
            continue
        ns, ms, errors = zip(*data, strict=True)
        axes.plot(ms, errors, "o-", color=COLORS[method], label=method, markersize=4)
        for n, x, y in data:
            axes.annotate(
                str(n), (x, y), textcoords="offset points", xytext=(3, 3), fontsize=6, color=COLORS[method]
            )
        points += list(zip(ms, errors, strict=True))
        labels += [method] * len(data)
        choice = automatic_choice(rows, kind, method, metric, TARGETS[metric])
        if choice:
            axes.plot(choice[1], choice[2], "*", color=COLORS[method], markersize=14, markeredgecolor="black")
    positive = [(x, y) for x, y in points if y > 0]
    if positive:
        kept = front(positive)
        axes.plot(
            [positive[i][0] for i in kept], [positive[i][1] for i in kept], "k--", lw=1, label="Pareto front"
        )
    axes.axhline(
        TARGETS[metric], color="grey", lw=0.8, ls=":", label=f"target {TARGETS[metric]:g} (★ = choice)"
    )
    if kind == "sphere" and metric == "rmse":
        for tau, slices in silhouette_choices(size):
            data = {n: (x, y) for n, x, y in series(rows, kind, "gouraud", metric)}
            rung = min((n for n in data if n >= slices), default=None)
            if rung is not None:
                axes.plot(*data[rung], "D", mfc="none", mec="black", markersize=10)
                axes.annotate(
                    f"τ={tau:g} px → n={slices}",
                    data[rung],
                    textcoords="offset points",
                    xytext=(8, -12),
                    fontsize=7,
                )
    axes.set_xscale("log")
    axes.set_yscale("log")
    axes.set_xlabel("ms per frame (median)")
    axes.set_ylabel({"rmse": "RMSE (0–255)", "flip": "FLIP (mean)"}[metric])
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(fontsize=7)


def chart(document: dict, kind: str):
    from matplotlib.figure import Figure

    rows = document["rows"]
    size = tuple(next((r["size"] for r in rows if r.get("kind") == kind and "size" in r), (512, 512)))
    reference = next((r.get("error_reference") for r in rows if r.get("kind") == kind), "analytic")
    figure = Figure(figsize=(11, 4.6))
    for index, metric in enumerate(("rmse", "flip")):
        _draw_panel(figure.add_subplot(1, 2, index + 1), rows, kind, metric, size)
    renderer = document.get("machine", {}).get("renderer", "")
    figure.suptitle(
        f"{kind}: error against {reference} vs ms/frame, {size[0]}×{size[1]} ({renderer})", fontsize=10
    )
    figure.tight_layout()
    return figure


def charts(out="out/charts", docs="docs/charts", bench_folder="out") -> dict:
    document = load("shading", bench_folder)
    if document is None:
        return {"shading": "bench shading is unavailable"}
    kinds = []
    for r in document["rows"]:
        if "kind" in r and r["kind"] not in kinds:
            kinds.append(r["kind"])
    return {f"shading-{kind}": save(chart(document, kind), f"shading-{kind}", out, docs) for kind in kinds}
