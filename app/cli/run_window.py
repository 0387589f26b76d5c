"""`run [PROGRAM…]`: open the window (without one: every shipped scene, Tab switches).

A program is what `app.programs.catalog.find_scenes` accepts: a shipped scene's name, a path to a
scene file (each of its scenes), or `path.py:name`. F5 — and saving the file — loads it again
through the same lookup, so a student edits and sees.
"""

from __future__ import annotations

import importlib
import os
import sys

from app.cli.args import CliError, check_output_path, parse_settings, parse_size

HELP = "open scenes or programs in a window (none: the scene browser)"
RECORD_FORMATS = ("gif", "mp4")


def add_arguments(parser) -> None:
    parser.add_argument("scene", nargs="*", help="scene names or program files (default: every scene)")
    parser.add_argument("--size", help="WIDTHxHEIGHT of the window (default: the first scene's)")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE")
    parser.add_argument(
        "--screenshot", default=None, help="F12 writes this PNG (default: numbered files in --out)"
    )
    parser.add_argument("--out", default=".", help="folder for numbered screenshots and recordings")
    parser.add_argument("--record-format", default=None, choices=RECORD_FORMATS, help="Ctrl+R's file type")
    parser.add_argument("--status", action="store_true", help="start with the status line (F3)")
    parser.add_argument("--panel", action="store_true", help="start with the parameter panel (F2)")
    parser.add_argument(
        "--fixed-function",
        default="emulated",
        choices=("emulated", "native"),
        help="emulated: the emulation (default); native: a GLUT program on Mesa's own pipeline",
    )


def run(args) -> int:
    from app.context import BackendUnavailable
    from app.programs.catalog import ProgramError, find_scenes
    from app.programs.running import scene_file
    from app.scene.recorder import mp4_available
    from app.scene.window import SceneEntry, SceneStartError, WindowApp, WindowOptions, has_display

    try:
        entries = entries_for(args.scene, find_scenes, SceneEntry)
    except ProgramError as exc:
        raise CliError(str(exc)) from None
    if args.set:
        if len(entries) != 1:
            raise CliError("--set needs exactly one scene (a name or a file with one scene)")
        entries[0].values = parse_settings(entries[0].cls, args.set)
    if not has_display():
        raise CliError("no display: set DISPLAY (or use `render` for headless pictures)")
    if args.screenshot is not None:
        check_output_path(args.screenshot, option="--screenshot")
    if not os.path.isdir(args.out) or not os.access(args.out, os.W_OK):
        raise CliError(f"--out {args.out!r} is not a writable folder")
    record = args.record_format or ("mp4" if mp4_available() else "gif")
    if record == "mp4" and not mp4_available():
        raise CliError(
            "--record-format mp4 needs imageio-ffmpeg (pip install imageio-ffmpeg); gif needs nothing"
        )
    options = WindowOptions(
        size=parse_size(args.size),
        screenshot=os.path.abspath(args.screenshot) if args.screenshot else None,
        out=os.path.abspath(args.out),  # absolute: a program's window runs in the program's folder
        record_format=f".{record}",
        status=args.status,
        panel=args.panel,
    )
    if args.fixed_function == "native" and not all(getattr(e.cls, "is_program", False) for e in entries):
        raise CliError("the window runs GLUT programs on Mesa's pipeline; a scene: `compare SCENE`")
    folders = {scene_file(e.cls).parent for e in entries if scene_file(e.cls) is not None}
    if len(folders) == 1:
        os.chdir(folders.pop())  # a program's data files load from beside it, as headless
    try:
        if args.fixed_function == "native":
            from app.oracle.virtual_display import virtual_display
            from app.programs.native_window import native_window_app

            with virtual_display():  # DISPLAY is set: freeglut's solids use the same X server
                native_window_app(entries, options).run()
        else:
            WindowApp(entries, options).run()
    except (BackendUnavailable, SceneStartError) as exc:
        raise CliError(str(exc)) from None
    return 0


def entries_for(specs: list[str], find_scenes, entry_type) -> list:
    """One entry per scene the specs name (every shipped scene when there are none)."""
    if not specs:
        from scenes import all_scenes

        return [
            entry_type(cls, {}, reloader(name, cls.name, find_scenes)) for name, cls in all_scenes().items()
        ]
    entries = []
    for spec in specs:
        for cls in find_scenes(spec):
            entries.append(entry_type(cls, {}, reloader(spec, cls.name, find_scenes)))
    return entries


def reloader(spec: str, name: str, find_scenes):
    """F5's loader: the file read again (a shipped scene's module re-imported), the same scene."""

    def reload():
        if not spec.endswith(".py") and ".py:" not in spec:
            module = sys.modules.get(find_scenes(spec)[0].__module__)
            if module is not None:
                importlib.reload(module)
        found = find_scenes(spec)
        return next((cls for cls in found if cls.name == name), found[0])

    return reload
