"""`run [SCENE]`: open the window (without a scene: every scene, Tab switches). SCENE may be a name,
a scene file (every scene in it, Tab switches; FILE.py:name one of them) or a GLUT program."""

from __future__ import annotations

import os

from app.cli.args import CliError, check_output_path, parse_settings, parse_size
from app.cli.scene_args import SCENE_HELP

HELP = "open a scene or program in a window (no scene: the scene browser)"


def add_arguments(parser) -> None:
    parser.add_argument("scene", nargs="?", help=f"{SCENE_HELP} (default: all, Tab switches)")
    parser.add_argument("--size", help="WIDTHxHEIGHT")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument("--screenshot", default="screenshot.png", help="where the s key saves (PNG)")
    parser.add_argument(
        "--fixed-function",
        default="emulated",
        choices=("emulated", "native"),
        help="emulated: the emulation (default); native: Mesa's own pipeline, drawn offscreen and shown",
    )


def run(args) -> int:
    from app.context import BackendUnavailable
    from app.programs.catalog import ProgramError, find_scenes
    from app.programs.running import scene_file
    from app.scene.window import WindowApp, has_display
    from scenes import all_scenes

    if args.scene is None:
        if args.set:
            raise CliError("--set needs a scene name")
        classes = list(all_scenes().values())
    else:
        try:
            classes = find_scenes(args.scene)
        except ProgramError as exc:
            raise CliError(str(exc)) from None
    if not has_display():
        raise CliError("no display: set DISPLAY (or use `render` for headless pictures)")
    check_output_path(args.screenshot)
    screenshot = os.path.abspath(args.screenshot)
    folders = {scene_file(cls).parent for cls in classes if scene_file(cls) is not None}
    if len(folders) == 1:
        os.chdir(folders.pop())  # a scene file's data files load from beside it, as headless
    if args.set and len(classes) > 1:
        raise CliError(
            f"--set needs one scene; {args.scene} holds {len(classes)}: pick one with FILE.py:NAME"
        )
    scenes = [cls(**parse_settings(cls, args.set)) for cls in classes]
    if args.fixed_function == "native" and not all(getattr(s, "is_program", False) for s in scenes):
        raise CliError("the window runs GLUT programs on Mesa's pipeline; a scene: `compare SCENE`")
    try:
        if args.fixed_function == "native":
            from app.oracle.virtual_display import virtual_display
            from app.programs.native_window import native_window_app

            with virtual_display():  # DISPLAY is set: freeglut's solids use the same X server
                native_window_app(scenes, screenshot, parse_size(args.size)).run()
        else:
            WindowApp(scenes, screenshot, parse_size(args.size)).run()
    except BackendUnavailable as exc:
        raise CliError(str(exc)) from None
    return 0
