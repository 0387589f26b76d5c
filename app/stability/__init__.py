"""The stability catalogue (rows 1–13 the lecture's methods, row 14 the emulation's own hidden-face
saving; FAMILIES below says which module holds which rows): each method's known failure cases, measured.

`stability_report()` runs every row and returns dicts with the row number, method, case, what fails
and how (the lecture's or the literature's words), what the program must show, what it measured,
whether it stayed finite, and the verdict. One module per row family; tests/stability/test_stability.py
turns each row into a test.
"""

from __future__ import annotations

FAMILIES = (
    "app.stability.shading",  # 1–2
    "app.stability.normals",  # 3–4
    "app.stability.lighting_edges",  # 5–6
    "app.stability.raster",  # 7–9
    "app.stability.projection",  # 10–11
    "app.stability.arcball",  # 12
    "app.stability.raytrace",  # 13
    "app.stability.hidden_faces",  # 14
    "app.stability.fragment_ops",  # 20–22
    "app.stability.texture_clip",  # 23–24
)


def stability_report() -> list[dict]:
    """Every row of the catalogue, in the order of its row numbers."""
    import importlib

    rows = []
    for name in FAMILIES:
        rows += importlib.import_module(name).rows()
    return sorted(rows, key=lambda r: r["row"])


def markdown(rows: list[dict]) -> str:
    """The catalogue as a Markdown table."""
    lines = [
        "| # | method | case | what fails and how | expected | measured | verdict |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        cells = [
            str(r["row"]),
            r["method"],
            r["case"],
            r["fails"],
            r["expected"],
            r["measured"],
            r["verdict"],
        ]
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    return "\n".join(lines)
