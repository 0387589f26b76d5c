"""`probe SCENE --at x,y`: each lighting term's rendered colour at one pixel beside the CPU formula.

Only scenes whose module offers `probe(values, x, y, size, fixed_function)` can be probed (today:
lighting-terms). The pixel is counted from the top left of each term's picture, as images are read.
"""

from __future__ import annotations

import importlib
import json

from app.cli.args import CliError
from app.cli.native_display import native_display
from app.cli.scene_args import add_scene_arguments, scene_from_args

HELP = "print each lighting term's rendered RGB at pixel x,y next to the CPU formula's"


def add_arguments(parser) -> None:
    add_scene_arguments(parser)
    parser.add_argument(
        "--at",
        "--probe",
        dest="at",
        required=True,
        metavar="X,Y",
        help="pixel in each term's picture, top-left origin",
    )
    parser.add_argument("--json", action="store_true", help="print {term: {rendered, formula}} as JSON")


def parse_pixel(text: str) -> tuple[int, int]:
    try:
        x, y = (int(part) for part in text.split(","))
    except ValueError:
        raise CliError(f"--at takes X,Y (two integers), not {text!r}") from None
    return x, y


def run(args) -> int:
    scene, size = scene_from_args(args)
    module = importlib.import_module(type(scene).__module__)
    if not hasattr(module, "probe"):
        raise CliError(f"scene {scene.name!r} has no pixel probe; lighting-terms has one")
    x, y = parse_pixel(args.at)
    try:
        with native_display(args.fixed_function):  # the native sphere is freeglut's: X is needed
            result = module.probe(scene.values, x, y, size, args.fixed_function)
    except ValueError as exc:
        raise CliError(str(exc)) from None
    if args.json:
        print(json.dumps({t: {"rendered": r, "formula": f} for t, (r, f) in result.items()}))
        return 0
    print(
        f"{scene.name} pixel ({x}, {y}), {args.fixed_function}:   rendered        formula         difference"
    )
    for term, (rendered, formula) in result.items():
        difference = tuple(a - b for a, b in zip(rendered, formula, strict=True))
        print(f"  {term:9s} {str(rendered):15s} {str(formula):15s} {difference}")
    return 0
