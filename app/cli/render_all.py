"""`render-all [SOURCE…]`: every scene headless into a folder, and the contact sheet index.png.

Without sources, the shipped scenes; a source is a scene's name, a scene file or GLUT program, or a
folder, whose `.py` files (not `_*.py`, not `test_*.py`, in name order) are taken when they are
scene files or GLUT programs (a helper module beside them is passed over). A program that fails
stops the run with its one line, before the folder changes.

The pictures are written into a temporary folder beside the target and moved into it only when all
of them (and the sheet) are written: a failure, Ctrl+C or SIGTERM leaves the old folder as it was."""

from __future__ import annotations

import os
import sys
import time

from app.cli.args import CliError
from app.context import BACKENDS
from app.pictures.files import folder_written_atomically, save_png

HELP = "render every scene headless into a folder, with a contact sheet index.png"


def add_arguments(parser) -> None:
    parser.add_argument(
        "source",
        nargs="*",
        help="scene names, scene files, GLUT programs or folders of them (default: the scenes)",
    )
    parser.add_argument("-o", "--output", default="out", help="folder (default: out)")
    parser.add_argument("--backend", default="auto", choices=BACKENDS)


def check_folder(path: str) -> None:
    """Refuse, before any work, a target that is a file, or that cannot take the pictures (an
    existing folder) or be made (a new one)."""
    target = os.path.abspath(path)
    if os.path.exists(target) and not os.path.isdir(target):
        raise CliError(f"cannot write into {path!r}: it is a file, not a folder")
    if os.path.isdir(target):
        if not os.access(target, os.W_OK | os.X_OK):
            raise CliError(f"cannot write into {path!r}: it is not writable")
        return
    parent = os.path.dirname(target)
    if not os.path.isdir(parent):
        raise CliError(f"cannot write into {path!r}: folder {parent!r} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise CliError(f"cannot write into {path!r}: folder {parent!r} is not writable")


def scenes_from(sources: list[str]) -> dict:
    """Picture name -> scene class for the sources (each name once: a repeat gets -2, -3, …)."""
    from app.programs.catalog import ProgramError, find_scenes
    from scenes import all_scenes

    if not sources:
        return all_scenes()
    found: dict = {}
    for source in sources:
        if os.path.isdir(source):
            files = sorted(
                f
                for f in os.listdir(source)
                if f.endswith(".py")
                and not f.startswith(("_", "test_"))
                and os.path.isfile(os.path.join(source, f))
            )
            classes = []
            for name in files:
                try:
                    classes += find_scenes(os.path.join(source, name))
                except ProgramError as exc:
                    if "defines no Scene subclass" not in str(exc):
                        raise CliError(str(exc)) from None
            if not classes:
                raise CliError(f"{source!r} holds no scene file or GLUT program (*.py)")
        else:
            try:
                classes = find_scenes(source)
            except ProgramError as exc:
                raise CliError(str(exc)) from None
        for cls in classes:
            name, n = cls.name, 1
            while name in found:
                n += 1
                name = f"{cls.name}-{n}"
            found[name] = cls
    return found


def run(args) -> int:
    from app.context.shared import shared_contexts
    from app.pictures.sheets import contact_sheet
    from app.programs.catalog import ProgramError
    from app.programs.frames import render_frames
    from app.programs.running import user_code

    check_folder(args.output)
    scenes = scenes_from(args.source)
    entries = []
    with shared_contexts(), folder_written_atomically(args.output) as temporary:  # one context
        for i, (name, cls) in enumerate(scenes.items(), start=1):
            started = time.perf_counter()
            scene = cls()
            try:
                with user_code(scene):  # a scene file's or program's failure is its own line
                    image = render_frames(scene, backend=args.backend)
            except (ProgramError, NotImplementedError) as exc:
                raise CliError(str(exc)) from None
            save_png(image, os.path.join(temporary, f"{name}.png"))
            entries.append((name, image))
            shown = os.path.join(args.output, f"{name}.png")
            print(f"[{i}/{len(scenes)}] {shown} ({time.perf_counter() - started:.2f} s)", file=sys.stderr)
        save_png(contact_sheet(entries), os.path.join(temporary, "index.png"))
    print(f"wrote {len(entries)} scenes and the contact sheet {os.path.join(args.output, 'index.png')}")
    return 0
