"""`list [SCENE|FILE]`: every scene with its lecture page and a one-line description; with a scene,
its parameters (as `params`)."""

from __future__ import annotations

HELP = "list the scenes (with a scene or file: its parameters)"


def add_arguments(parser) -> None:
    parser.add_argument("scene", nargs="?", help="a scene or file: print its parameters, as `params` does")


def run(args) -> int:
    if args.scene is not None:
        from app.cli import params

        return params.run(args)
    from scenes import all_scenes

    scenes = all_scenes()
    width = max(len(name) for name in scenes)
    for name, cls in scenes.items():
        page = f"p. {cls.page}" if cls.page else ""
        print(f"{name:<{width}}  {page:<12}  {cls.summary()}")
    return 0
