"""`list`: every scene with its lecture page and a one-line description; `list SCENE` adds each
parameter with its default and what it accepts (the same words a refused `--set` uses)."""

from __future__ import annotations

from app.cli.args import CliError

HELP = "list the scenes, or one scene's parameters"


def add_arguments(parser) -> None:
    parser.add_argument("scene", nargs="?", help="list this scene's parameters and what each accepts")


def as_typed(value) -> str:
    """A default as one would type it after `--set name=`."""
    from app.scene.base import shown

    if isinstance(value, bool):
        return "on" if value else "off"
    return value if isinstance(value, str) else shown(value)


def run(args) -> int:
    from scenes import all_scenes

    scenes = all_scenes()
    if args.scene is not None:
        if args.scene not in scenes:
            raise CliError(f"unknown scene {args.scene!r}; accepted: {', '.join(scenes)}")
        cls = scenes[args.scene]
        print(f"{cls.name} (p. {cls.page}): {cls.summary()}")
        for name, param in cls.params.items():
            print(f"  --set {name}={as_typed(param.default)}  {param.help}; takes {param.describe()}")
        if not cls.params:
            print("  no parameters")
        return 0
    width = max(len(name) for name in scenes)
    for name, cls in scenes.items():
        page = f"p. {cls.page}" if cls.page else ""
        print(f"{name:<{width}}  {page:<12}  {cls.summary()}")
    return 0
