"""`bench lighting` as a picture: each row's emulated and native ms side by side (median, with the
fastest frame as a tick), the ratio beside it against the project's target for that kind of row (`target`)."""

from __future__ import annotations

from app.charts.data import chart_from_suite, title

COLORS = {"emulated": "tab:blue", "native": "tab:gray"}


def target(name: str) -> float | None:
    """The ratio the project asks of a row: immediate mode 0.35, a cached mesh parity; none for the
    rows that switch the hidden-face saving off (they show what it saves)."""
    if "every face drawn" in name:
        return None
    return 0.35 if name.startswith("immediate") else 1.0


def chart(document: dict):
    from matplotlib.figure import Figure

    rows = [r for r in document["rows"] if set(r["ms"]) >= set(COLORS)]
    figure = Figure(figsize=(9, 0.55 * len(rows) + 1.4))
    axes = figure.add_subplot(1, 1, 1)
    height = 0.38
    for i, r in enumerate(rows):
        for k, method in enumerate(COLORS):
            y = i + (k - 0.5) * height
            axes.barh(y, r["ms"][method], height, color=COLORS[method], label=method if i == 0 else None)
            axes.plot([r["ms_min"][method]], [y], "|", color="black", markersize=9)
        goal = target(r["name"])
        verdict = "" if goal is None else (" ✓" if r["ratio"] <= goal else f" ✗ (target ≤ {goal:g})")
        axes.text(max(r["ms"].values()) * 1.02, i, f"{r['ratio']:.2f}{verdict}", va="center", fontsize=8)
    axes.set_yticks(range(len(rows)), [r["name"] for r in rows], fontsize=8)
    axes.invert_yaxis()
    axes.set_xlabel("ms per frame (median; tick: fastest frame)")
    axes.set_xlim(0, max(max(r["ms"].values()) for r in rows) * 1.35)
    axes.legend(fontsize=8, loc="lower right")
    axes.grid(True, axis="x", alpha=0.3)
    title(figure, document, "lighting: emulated vs Mesa's fixed function, ratio beside")
    figure.tight_layout()
    return figure


def charts(out="out/charts", docs="docs/charts", bench_folder="out") -> dict:
    return chart_from_suite("lighting", "lighting", chart, out, docs, bench_folder)
