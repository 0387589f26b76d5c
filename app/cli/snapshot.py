"""`snapshot PATH…`: snapshot tests without writing a test — each program against its reference
PNG in snapshots/ beside it, with the same report as the pytest plugin (app/snapshot/plugin.py)."""

from __future__ import annotations

import shlex
import sys
from pathlib import Path

from app.cli.args import CliError, parse_size

HELP = "check programs against their reference PNGs (snapshots/ beside each); --update writes them"

MARKS = {
    "match": "ok",
    "unchanged": "ok",
    "written": "new",
    "updated": "updated",
    "mismatch": "DIFFERS",
    "missing": "MISSING",
    "unreadable": "UNREADABLE",
}


def add_arguments(parser) -> None:
    parser.add_argument("paths", nargs="+", metavar="PATH", help="program file, path.py:scene or scene name")
    parser.add_argument(
        "--update", action="store_true", help="write missing references, refresh changed ones"
    )
    parser.add_argument("--report", default="snapshot-report", metavar="DIR", help="report folder on failure")
    parser.add_argument("--backend", default="auto", choices=("auto", "egl", "osmesa"))
    parser.add_argument("--fixed-function", default="emulated", choices=("emulated", "native"))
    parser.add_argument("--size", help="WIDTHxHEIGHT (default: each program's own)")
    parser.add_argument("--frames", type=int, default=1, help="the frame after N turns of the main loop")
    parser.add_argument("--keys", default=None, help="keys pressed before the first frame, one per character")
    parser.add_argument("--tolerance", type=int, default=2, help="per-channel tolerance, of 255 (default 2)")
    parser.add_argument("--min-match", default="0.999", help="fraction of pixels within it (default 0.999)")


def run(args) -> int:
    from app.snapshot.book import SnapshotBook
    from app.snapshot.program import SnapshotInputError
    from app.snapshot.report import Report
    from app.snapshot.targets import targets
    from app.snapshot.tolerance import Tolerance, parse_fraction

    size = parse_size(args.size)
    if args.frames < 1:
        raise CliError(f"--frames {args.frames} must be at least 1")
    try:
        tolerance = Tolerance(args.tolerance, parse_fraction(args.min_match, "--min-match"))
    except ValueError as exc:
        raise CliError(str(exc)) from None
    report = Path(args.report)
    if report.exists() and not report.is_dir():
        raise CliError(f"--report {args.report!r} is a file, not a folder")
    try:  # every path is looked at before anything renders: bad input writes nothing
        checks = [target for path in args.paths for target in targets(path)]
    except SnapshotInputError as exc:
        raise CliError(str(exc)) from None
    book = SnapshotBook(args.update, Report(report))
    failed = errors = 0
    for target in checks:
        image = render(target, size, args, errors_to=sys.stderr)
        if image is None:
            errors += 1
            continue
        remedy = f"datorgrafik snapshot {shlex.quote(target.shown)} --update"
        outcome = book.check(image, target.reference, tolerance, target.shown, remedy)
        failed += not outcome.passed
        print(f"{MARKS[outcome.status]:<10} {target.shown}: {outcome.message}", flush=True)
    index = book.report.finish()
    passed = len(checks) - failed - errors
    line = f"{passed} of {len(checks)} snapshot{'s' if len(checks) != 1 else ''} passed"
    if index is not None:
        line += f"; report: {index}"
    print(line)
    return 2 if errors else (1 if failed else 0)


def render(target, size, args, errors_to):
    """The target's picture, or None after one line on `errors_to` naming what went wrong in it."""
    from app.programs.catalog import user_error
    from app.snapshot.program import SnapshotInputError, render_program

    try:
        return render_program(
            target.spec,
            size=size,
            frames=args.frames,
            keys=args.keys,
            fixed_function=args.fixed_function,
            backend=args.backend,
        )
    except SnapshotInputError as exc:
        print(f"ERROR      {target.shown}: {exc}", file=errors_to)
    except NotImplementedError as exc:
        print(f"ERROR      {target.shown}: not supported: {exc}", file=errors_to)
    except Exception as exc:  # the program's own error: its file, line and message, as the CLI shows them
        if target.shown.partition(".py")[1]:
            where = user_error(exc, Path(target.spec.partition(".py:")[0]).resolve())
        else:
            where = f"{type(exc).__name__}: {exc}"
        print(f"ERROR      {target.shown}: {where}", file=errors_to)
    return None
