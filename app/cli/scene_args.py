"""Arguments every scene command shares: the scene, --size, --set, --backend, --fixed-function."""

from __future__ import annotations

from app.cli.args import CliError, parse_settings, parse_size
from app.context import BACKENDS
from app.scene.offscreen import FIXED_FUNCTIONS


def add_scene_arguments(parser, backend: bool = True) -> None:
    parser.add_argument("scene", help="scene name (see `list`)")
    parser.add_argument("--size", help="WIDTHxHEIGHT (default: the scene's own)")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="scene parameter")
    if backend:
        parser.add_argument("--backend", default="auto", choices=BACKENDS)
        parser.add_argument("--fixed-function", default="emulated", choices=FIXED_FUNCTIONS)


def require_native_can_draw(scene) -> None:
    """Refuse, in one line, a native render of what only the emulation has."""
    if not type(scene).native_can_draw(scene.values):
        changed = {k: v for k, v in scene.values.items() if v != scene.params[k].default}
        settings = ", ".join(f"{k}={v}" for k, v in changed.items()) or "its defaults"
        raise CliError(
            f"scene {scene.name!r} with {settings} needs the emulation: Mesa's fixed-function pipeline has "
            "no per-fragment Phong shading or R·V specular"
        )


def scene_from_args(args):
    """(scene instance, size) from the parsed arguments, or a one-line CliError."""
    from scenes import all_scenes

    scenes = all_scenes()
    if args.scene not in scenes:
        raise CliError(f"unknown scene {args.scene!r}; accepted: {', '.join(scenes)}")
    cls = scenes[args.scene]
    scene = cls(**parse_settings(cls, args.set))
    return scene, parse_size(args.size) or tuple(cls.size)
