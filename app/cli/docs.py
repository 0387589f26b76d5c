"""`docs`: regenerate the pictures under docs/ and the generated blocks of README.md."""

from __future__ import annotations

import os

from app.pictures.files import save_png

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
BENCH_SUITES = ("raster", "lighting", "shading", "raytrace", "viewer", "scenes")


def add_arguments(parser) -> None:
    parser.add_argument("--folder", default="docs")
    parser.add_argument("--readme", default="README.md")


def run(args) -> int:
    from app.cli.readme_blocks import bench_block, replace_block, scenes_table
    from app.oracle.compare import compare_images, side_by_side
    from app.pictures.sheets import contact_sheet
    from app.scene.headless import render_scene
    from scenes import all_scenes

    scenes = all_scenes()
    for file, (name, values, size) in PICTURES.items():
        path = os.path.join(args.folder, file)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        save_png(render_scene(scenes[name](**values), size), path)
        print(f"wrote {path}")
    from app.scene.window_picture import window_picture

    # The window as the README shows it: arcball with the parameter panel (F2) and status line (F3).
    panel_scene = scenes["arcball"](object="torus", material="ruby", lights=3, shading="phong")
    save_png(
        window_picture(panel_scene, (1280, 720), selected=1), os.path.join(args.folder, "window-panel.png")
    )
    print(f"wrote {os.path.join(args.folder, 'window-panel.png')}")
    entries = [(name, render_scene(cls())) for name, cls in scenes.items()]
    save_png(contact_sheet(entries), os.path.join(args.folder, "index.png"))
    native = render_scene(scenes["raster-copy"](), fixed_function="native")
    emulated = render_scene(scenes["raster-copy"]())
    assert compare_images(emulated, native)["match"] == 1.0
    save_png(side_by_side(native, emulated), os.path.join(args.folder, "compare-raster-copy.png"))

    from scenes.gl_ljus import write_figures

    write_figures()  # the outline-aspect table: module docstring, docs/scenes.md, README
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
    temporary = args.readme + ".partial"
    with open(temporary, "w") as handle:
        handle.write(text)
    os.replace(temporary, args.readme)
    print(f"updated {args.readme}")
    return 0
