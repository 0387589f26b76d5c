"""`render-all`: every scene headless into a folder, and the contact sheet index.png."""

from __future__ import annotations

import os
import sys
import time

from app.cli.args import CliError
from app.pictures.files import save_png

HELP = "render every scene headless into a folder, with a contact sheet index.png"


def add_arguments(parser) -> None:
    parser.add_argument("-o", "--output", default="out", help="folder (default: out)")
    parser.add_argument("--backend", default="auto")


def run(args) -> int:
    from app.pictures.sheets import contact_sheet
    from app.scene.headless import render_scene
    from scenes import all_scenes

    os.makedirs(args.output, exist_ok=True)
    if not os.access(args.output, os.W_OK):
        raise CliError(f"cannot write into {args.output!r}")
    scenes = all_scenes()
    entries = []
    for i, (name, cls) in enumerate(scenes.items(), start=1):
        started = time.perf_counter()
        image = render_scene(cls(), backend=args.backend)
        path = os.path.join(args.output, f"{name}.png")
        save_png(image, path)
        entries.append((name, image))
        print(f"[{i}/{len(scenes)}] {path} ({time.perf_counter() - started:.2f} s)", file=sys.stderr)
    sheet = os.path.join(args.output, "index.png")
    save_png(contact_sheet(entries), sheet)
    print(f"wrote {len(entries)} scenes and the contact sheet {sheet}")
    return 0
