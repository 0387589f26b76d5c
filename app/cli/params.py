"""`params SCENE|FILE`: a scene's parameters — name, type, default, range or choices, help — what
`--set name=value` accepts."""

from __future__ import annotations

from app.cli.scene_args import SCENE_HELP, scene_class

HELP = "print a scene's parameters: name, type, default, range or choices, help"


def add_arguments(parser) -> None:
    parser.add_argument("scene", help=SCENE_HELP)


def kind_text(param) -> str:
    """The type column: what kind of value, without the range (which has its own column)."""
    if param.choices:
        return "a choice"
    if param.kind is tuple:
        return f"{len(param.default)} numbers"
    return {bool: "on/off", int: "an integer", float: "a number", str: "text"}.get(
        param.kind, param.kind.__name__
    )


def describe_range(param) -> str:
    if param.choices:
        return "one of " + ", ".join(map(str, param.choices))
    if param.minimum is not None or param.maximum is not None:
        low = "" if param.minimum is None else param.minimum
        high = "" if param.maximum is None else param.maximum
        return f"{low}..{high}"
    return ""


def run(args) -> int:
    cls = scene_class(args.scene)
    print(f"{cls.name}: {cls.summary()}")
    if not cls.params:
        print("  no parameters")
        return 0
    rows = [("name", "type", "default", "range / choices", "help")]
    for name, param in cls.params.items():
        default = (
            ",".join(map(str, param.default)) if isinstance(param.default, tuple) else str(param.default)
        )
        rows.append((name, kind_text(param), default, describe_range(param), param.help))
    widths = [max(len(row[i]) for row in rows) for i in range(4)]
    for row in rows:
        print(
            "  " + "  ".join(f"{cell:<{w}}" for cell, w in zip(row[:4], widths, strict=True)) + f"  {row[4]}"
        )
    return 0
