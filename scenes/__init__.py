"""One module per lecture example; `all_scenes()` finds every `Scene` subclass in them."""

from __future__ import annotations

import importlib
import pkgutil

from app.scene.base import Scene


def all_scenes() -> dict[str, type[Scene]]:
    found: dict[str, type[Scene]] = {}
    for info in pkgutil.iter_modules(__path__):
        module = importlib.import_module(f"{__name__}.{info.name}")
        for value in vars(module).values():
            if (
                isinstance(value, type)
                and issubclass(value, Scene)
                and value is not Scene
                and value.__module__ == module.__name__
            ):
                found[value.name] = value
    return dict(sorted(found.items()))


def scene_class(name: str) -> type[Scene]:
    scenes = all_scenes()
    if name not in scenes:
        raise KeyError(f"unknown scene {name!r}; accepted: {', '.join(scenes)}")
    return scenes[name]
