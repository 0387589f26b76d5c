"""`bench [raster|lighting|shading|raytrace|viewer|scenes|startup|geometry|fragments|all]`: run benchmark suites, write
out/bench-<suite>.json and print each table (the suites and their runner: app/bench/suites.py)."""

from __future__ import annotations

from app.bench.suites import SUITES, Unavailable, run_suite

HELP = "run benchmarks side by side; write out/bench-<suite>.json and print the table"


def add_arguments(parser) -> None:
    parser.add_argument("suite", nargs="?", default="all", choices=[*SUITES, "all"], help="which suite")
    parser.add_argument("-o", "--output", default="out", help="folder for bench-<suite>.json (default out)")


def _print_table(rows: list[dict]) -> None:
    from app.bench.harness import table

    # Suites may report a ratio per method (a dict); the shared table shows one number per row.
    flat = [{**r, "ratio": r["ratio"] if isinstance(r.get("ratio"), float) else float("nan")} for r in rows]
    print(table(flat))


def run(args) -> int:
    suites = list(SUITES) if args.suite == "all" else [args.suite]
    ran = 0
    for suite in suites:
        try:
            path, rows = run_suite(suite, args.output)
        except Unavailable as exc:
            print(f"bench: {exc}")
            continue
        ran += 1
        print(f"## {suite} → {path}")
        _print_table(rows)
    return 0 if ran else 1
