"""`list`: every scene with its lecture page and a one-line description."""

from __future__ import annotations

HELP = "list the scenes"


def add_arguments(parser) -> None:
    pass


def run(args) -> int:
    from scenes import all_scenes

    scenes = all_scenes()
    width = max(len(name) for name in scenes)
    for name, cls in scenes.items():
        page = f"p. {cls.page}" if cls.page else ""
        print(f"{name:<{width}}  {page:<12}  {cls.summary()}")
    return 0
