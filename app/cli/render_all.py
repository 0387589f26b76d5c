"""`render-all`: every scene headless into a folder, and the contact sheet index.png.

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


def run(args) -> int:
    from app.context.shared import shared_contexts
    from app.pictures.sheets import contact_sheet
    from app.scene.headless import render_scene
    from scenes import all_scenes

    check_folder(args.output)
    scenes = all_scenes()
    entries = []
    with shared_contexts(), folder_written_atomically(args.output) as temporary:  # one context
        for i, (name, cls) in enumerate(scenes.items(), start=1):
            started = time.perf_counter()
            image = render_scene(cls(), backend=args.backend)
            save_png(image, os.path.join(temporary, f"{name}.png"))
            entries.append((name, image))
            shown = os.path.join(args.output, f"{name}.png")
            print(f"[{i}/{len(scenes)}] {shown} ({time.perf_counter() - started:.2f} s)", file=sys.stderr)
        save_png(contact_sheet(entries), os.path.join(temporary, "index.png"))
    print(f"wrote {len(entries)} scenes and the contact sheet {os.path.join(args.output, 'index.png')}")
    return 0
