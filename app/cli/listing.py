"""`list [SCENE|FILE]`: every scene with its lecture page and a one-line description; `list SCENE` (a
name or a path) adds each parameter with its default and what it accepts, in the words a refused
`--set` uses (`params` prints the same as a table)."""

from __future__ import annotations

HELP = "list the scenes, or one scene's parameters"


def add_arguments(parser) -> None:
    parser.add_argument("scene", nargs="?", help="a scene or file: list its parameters and what each accepts")


def as_typed(value) -> str:
    """A default as one would type it after `--set name=`."""
    from app.scene.base import shown

    if isinstance(value, bool):
        return "on" if value else "off"
    return value if isinstance(value, str) else shown(value)


def run(args) -> int:
    if args.scene is not None:
        from app.cli.scene_args import scene_class

        cls = scene_class(args.scene)
        page = f" (p. {cls.page})" if cls.page else ""
        print(f"{cls.name}{page}: {cls.summary()}")
        for name, param in cls.params.items():
            print(f"  --set {name}={as_typed(param.default)}  {param.help}; takes {param.describe()}")
        if not cls.params:
            print("  no parameters")
        return 0
    from scenes import all_scenes

    scenes = all_scenes()
    width = max(len(name) for name in scenes)
    for name, cls in scenes.items():
        page = f"p. {cls.page}" if cls.page else ""
        print(f"{name:<{width}}  {page:<12}  {cls.summary()}")
    return 0
