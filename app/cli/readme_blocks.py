"""Generated parts of the README: each lives between `<!-- begin:NAME -->` and `<!-- end:NAME -->`
and is rewritten by `python -m app docs` from what the code measures, never typed in by hand."""

from __future__ import annotations

import json
import os

from app.bench.harness import table


def replace_block(text: str, name: str, content: str) -> str:
    begin, end = f"<!-- begin:{name} -->", f"<!-- end:{name} -->"
    start = text.find(begin)
    stop = text.find(end)
    if start < 0 or stop < start:
        raise ValueError(f"the README has no block {name!r} ({begin} … {end})")
    return text[: start + len(begin)] + "\n" + content.strip("\n") + "\n" + text[stop:]


def scenes_table() -> str:
    from scenes import all_scenes

    lines = ["| scene | lecture page | what it shows |", "| --- | --- | --- |"]
    for name, cls in all_scenes().items():
        lines.append(f"| `{name}` | {cls.page} | {cls.summary()} |")
    return "\n".join(lines)


def bench_block(suite: str, folder: str = "out") -> str | None:
    """The suite's table with the machine it ran on, or None when it has not been run."""
    path = os.path.join(folder, f"bench-{suite}.json")
    if not os.path.exists(path):
        return None
    with open(path) as handle:
        document = json.load(handle)
    machine = document.get("machine", {})
    rows = [r for r in document.get("rows", []) if isinstance(r.get("ratio"), (int, float))]
    where = f"{machine.get('renderer') or 'renderer not recorded'}, {machine.get('cpus', '?')} CPUs"
    with_error = [r for r in rows if "error" in r]
    if suite == "startup":
        body = startup_table(rows)
    else:
        body = error_table(with_error) if with_error else table(rows)
    return f"Measured on {where} (`python -m app bench {suite}`):\n\n{body}"


def startup_table(rows: list[dict]) -> str:
    """`bench startup`'s rows: the floor's imports, the application's on top of them (median and
    min–max, wall clock, then CPU time), against the target."""
    lines = [
        "| imports | floor ms | the application on top, ms | CPU ms: floor · on top | target on top |",
        "|---|---|---|---|---|",
    ]
    for r in rows:
        ms, low, high, cpu = r["ms"], r["ms_min"], r["ms_max"], r["cpu_ms"]
        verdict = "met" if r["meets_target"] else "missed"
        lines.append(
            f"| {r['name']} | {ms['floor']:.0f} ({low['floor']:.0f}–{high['floor']:.0f}) "
            f"| **{ms['application']:.0f}** ({low['application']:.0f}–{high['application']:.0f}) "
            f"| {cpu['floor']:.0f} · {cpu['application']:.0f} | ≤ {r['target_on_top_ms']:.0f} ms: {verdict} |"
        )
    return "\n".join(lines)


def error_table(rows: list[dict]) -> str:
    """Speed beside accuracy: each method's median ms with its RMSE and FLIP against the reference."""
    methods = list(rows[0]["error"])
    lines = [
        "| case | " + " | ".join(f"{m}: ms · RMSE · FLIP" for m in methods) + " |",
        "|" + "---|" * (len(methods) + 1),
    ]
    for r in rows:
        cells = []
        for m in methods:
            error = r["error"].get(m)
            ms = r["ms"].get(m)
            if error is None or ms is None:
                cells.append("—")
            else:
                cells.append(f"{ms:.2f} · {error['rmse']:.2f} · {error['flip']:.3f}")
        lines.append(f"| {r['name']} | " + " | ".join(cells) + " |")
    reference = rows[0].get("error_reference", "the reference")
    return (
        "\n".join(lines) + f"\n\nErrors are against {reference}; RMSE on the 0–255 scale, FLIP 0 = identical."
    )
