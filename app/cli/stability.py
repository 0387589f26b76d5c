"""`stability`: the stability catalogue measured — a table printed, out/stability.md and .json written."""

from __future__ import annotations

import json
import os
import sys

from app.cli.args import CliError
from app.pictures.files import write_atomically

HELP = "measure every method's known failure cases; print the table, write out/stability.md and .json"


def add_arguments(parser) -> None:
    parser.add_argument("-o", "--output", default="out", help="folder for stability.md / .json (default out)")
    parser.add_argument(
        "--stress",
        action="store_true",
        help="add row 15: 10,000 frames on one context and 1,000 context open/close cycles (about a minute)",
    )
    parser.add_argument(
        "--stress-frames", type=int, default=None, metavar="N", help="frames of the stress row"
    )
    parser.add_argument(
        "--stress-cycles", type=int, default=None, metavar="N", help="cycles of the stress row"
    )


def _write(path: str, text: str) -> None:
    write_atomically(path, lambda stream: stream.write(text.encode()))


def run(args) -> int:
    from app.stability import markdown, stability_report

    stress_sizes = None
    if args.stress or args.stress_frames is not None or args.stress_cycles is not None:
        from app.stability import stress

        frames = stress.STRESS_FRAMES if args.stress_frames is None else args.stress_frames
        cycles = stress.STRESS_CYCLES if args.stress_cycles is None else args.stress_cycles
        if not (1 <= frames <= 1_000_000 and 1 <= cycles <= 100_000):
            raise CliError("--stress-frames takes 1..1000000 and --stress-cycles 1..100000")
        stress_sizes = (frames, cycles)
    try:  # before the work, so that a folder that cannot be made fails in a second, not a minute
        os.makedirs(args.output, exist_ok=True)
    except OSError as exc:
        raise CliError(f"cannot write into {args.output!r}: {exc.strerror or exc}") from None
    rows = stability_report()
    if stress_sizes is not None:
        print(f"stress: {stress_sizes[0]} frames, {stress_sizes[1]} context cycles ...", file=sys.stderr)
        rows += stress.rows(*stress_sizes)
    table = markdown(rows)
    print(table)
    _write(os.path.join(args.output, "stability.md"), table + "\n")
    _write(os.path.join(args.output, "stability.json"), json.dumps(rows, indent=2, ensure_ascii=False) + "\n")
    failed = [r for r in rows if not r["ok"]]
    print(
        f"{len(rows) - len(failed)} of {len(rows)} rows behave as the lecture says; wrote {args.output}/stability.md"
    )
    return 1 if failed else 0
