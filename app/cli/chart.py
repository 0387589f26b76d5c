"""`chart`: regenerate every chart from out/bench-*.json (running a suite whose JSON is missing)."""

from __future__ import annotations

HELP = "draw the accuracy-vs-speed, emulated-vs-native, ray tracer and unprojection charts (PNG)"


def add_arguments(parser) -> None:
    parser.add_argument(
        "-o", "--output", default="out/charts", help="folder for the PNGs (default out/charts)"
    )
    parser.add_argument("--docs", default="docs/charts", help="copy them here too ('' for no copy)")
    parser.add_argument("--bench", default="out", help="folder with bench-<suite>.json (default out)")


def run(args) -> int:
    from app.charts import all_charts

    made = all_charts(args.output, args.docs or None, args.bench)
    for name, result in made.items():
        if isinstance(result, str):
            print(f"chart {name}: skipped, {result}")
        else:
            print(f"chart {name}: {', '.join(result)}")
    return 0
