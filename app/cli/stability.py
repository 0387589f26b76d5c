"""`stability`: the stability catalogue measured — a table printed, out/stability.md and .json written."""

from __future__ import annotations

import json
import os

HELP = "measure every method's known failure cases; print the table, write out/stability.md and .json"


def add_arguments(parser) -> None:
    parser.add_argument("-o", "--output", default="out", help="folder for stability.md / .json (default out)")


def _write(path: str, text: str) -> None:
    temporary = path + ".partial"
    with open(temporary, "w") as handle:
        handle.write(text)
    os.replace(temporary, path)


def run(args) -> int:
    from app.stability import markdown, stability_report

    rows = stability_report()
    table = markdown(rows)
    print(table)
    os.makedirs(args.output, exist_ok=True)
    _write(os.path.join(args.output, "stability.md"), table + "\n")
    _write(os.path.join(args.output, "stability.json"), json.dumps(rows, indent=2, ensure_ascii=False) + "\n")
    failed = [r for r in rows if not r["ok"]]
    print(
        f"{len(rows) - len(failed)} of {len(rows)} rows behave as the lecture says; wrote {args.output}/stability.md"
    )
    return 1 if failed else 0
