"""`docs [--tables]`: regenerate the pictures under docs/ and the generated blocks of README.md,
docs/scenes.md and scenes/gl_ljus.py's docstring (each from what the code measures)."""

from __future__ import annotations

import os
from pathlib import Path

from app.pictures.files import save_png, write_atomically

HELP = "regenerate the README's pictures (docs/) and its generated tables"

# The README's and docs/scenes.md's pictures: file -> (scene, parameters, size or None).
PICTURES = {
    "raster-copy.png": ("raster-copy", {}, None),
    "raster-copy-150x100.png": ("raster-copy", {}, (150, 100)),
    "arcball.png": ("arcball", {}, None),
    "raytrace.png": ("raytrace", {}, None),
    "scenes/gl-belys.png": ("gl-belys", {"view": "back", "two_side": True}, None),
    "scenes/gl-anim.png": ("gl-anim", {"distance": 2.0}, None),
    "scenes/gl-ljus.png": ("gl-ljus", {}, None),
    "scenes/materials.png": ("materials", {}, None),
    "scenes/materials-blue-light.png": ("materials", {"light_color": (0.0, 0.0, 1.0)}, None),
    "scenes/shading.png": ("shading", {}, None),
    "scenes/lighting-terms.png": (
        "lighting-terms",
        {"lights": 3, "attenuation": (0.3, 0.1, 0.02), "probe": (100.0, 90.0)},
        None,
    ),
}
BENCH_SUITES = (
    "raster",
    "lighting",
    "shading",
    "raytrace",
    "viewer",
    "scenes",
    "startup",
    "geometry",
    "fragments",
)


def add_arguments(parser) -> None:
    parser.add_argument("--folder", default="docs")
    parser.add_argument("--readme", default="README.md")
    parser.add_argument(
        "--tables", action="store_true", help="only the generated tables (no pictures rendered)"
    )


def outline_aspect_files() -> tuple[Path, ...]:
    """Where gl-ljus's outline-aspect table is printed: the scene's own docstring, the scenes' page
    and the README (beside the installed scenes package, so in a checkout of the repository)."""
    import scenes.gl_ljus

    module = Path(scenes.gl_ljus.__file__)
    return (module, module.parents[1] / "docs" / "scenes.md", module.parents[1] / "README.md")


def write_outline_aspects(paths=None) -> str:
    """Measure gl-ljus's outline aspects and write the table into every file that has its block."""
    from app.cli.readme_blocks import replace_block
    from scenes.gl_ljus import aspect_table, outline_aspects

    table = aspect_table(outline_aspects())
    for path in outline_aspect_files() if paths is None else paths:
        if path.exists() and "<!-- begin:outline-aspects -->" in path.read_text():
            path.write_text(replace_block(path.read_text(), "outline-aspects", table))
    return table


def write_pictures(folder: str) -> None:
    from app.oracle.compare import compare_images, side_by_side
    from app.pictures.sheets import contact_sheet
    from app.scene.headless import render_scene
    from scenes import all_scenes

    scenes = all_scenes()
    for file, (name, values, size) in PICTURES.items():
        path = os.path.join(folder, file)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        save_png(render_scene(scenes[name](**values), size), path)
        print(f"wrote {path}")
    from app.scene.window_picture import window_picture

    # The window as the README shows it: arcball with the parameter panel (F2) and status line (F3).
    panel_scene = scenes["arcball"](object="torus", material="ruby", lights=3, shading="phong")
    save_png(window_picture(panel_scene, (1280, 720), selected=1), os.path.join(folder, "window-panel.png"))
    print(f"wrote {os.path.join(folder, 'window-panel.png')}")
    entries = [(name, render_scene(cls())) for name, cls in scenes.items()]
    save_png(contact_sheet(entries), os.path.join(folder, "index.png"))
    native = render_scene(scenes["raster-copy"](), fixed_function="native")
    emulated = render_scene(scenes["raster-copy"]())
    assert compare_images(emulated, native)["match"] == 1.0
    save_png(side_by_side(native, emulated), os.path.join(folder, "compare-raster-copy.png"))


def run(args) -> int:
    from app.context.shared import shared_contexts

    with shared_contexts():  # some 20 renders on one context instead of 20 leaking ones
        return _run(args)


def _run(args) -> int:
    from app.cli.args import CliError
    from app.cli.readme_blocks import bench_block, replace_block, scenes_table

    # Checked before anything is written: the pictures and tables belong to one checkout.
    if not os.path.isfile(args.readme):
        raise CliError(
            f"no README at {args.readme!r}; run docs in the repository's root or give --readme FILE"
        )
    if not args.tables:
        write_pictures(args.folder)
    write_outline_aspects()  # gl-ljus's table: its module docstring, docs/scenes.md, the README
    with open(args.readme) as handle:
        text = handle.read()
    text = replace_block(text, "scenes", scenes_table())
    for suite in BENCH_SUITES:
        block = bench_block(suite)
        if block is not None and f"<!-- begin:bench-{suite} -->" in text:
            text = replace_block(text, f"bench-{suite}", block)
    if os.path.exists(os.path.join("out", "stability.md")) and "<!-- begin:stability -->" in text:
        with open(os.path.join("out", "stability.md")) as handle:
            text = replace_block(text, "stability", handle.read())
    write_atomically(args.readme, lambda stream: stream.write(text.encode()))
    print(f"updated {args.readme}")
    return 0
