"""`run [SCENE]`: open the window (without a scene: every scene, Tab switches)."""

from __future__ import annotations

from app.cli.args import CliError, check_output_path, parse_settings, parse_size

HELP = "open a scene in a window (no scene: the scene browser)"


def add_arguments(parser) -> None:
    parser.add_argument("scene", nargs="?", help="scene name (default: all, Tab switches)")
    parser.add_argument("--size", help="WIDTHxHEIGHT")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--screenshot", default="screenshot.png", help="where the s key saves (PNG)")


def run(args) -> int:
    from app.context import BackendUnavailable
    from app.scene.window import WindowApp, has_display
    from scenes import all_scenes

    classes = all_scenes()
    if args.scene is not None and args.scene not in classes:
        raise CliError(f"unknown scene {args.scene!r}; accepted: {', '.join(classes)}")
    if not has_display():
        raise CliError("no display: set DISPLAY (or use `render` for headless pictures)")
    check_output_path(args.screenshot)
    if args.scene is None:
        if args.set:
            raise CliError("--set needs a scene name")
        scenes = [cls() for cls in classes.values()]
    else:
        scenes = [classes[args.scene](**parse_settings(classes[args.scene], args.set))]
    try:
        WindowApp(scenes, args.screenshot, parse_size(args.size)).run()
    except BackendUnavailable as exc:
        raise CliError(str(exc)) from None
    return 0
