"""`render SCENE -o FILE.png`: one frame headless (`--frames N`: several, app/cli/render_frames.py)."""

from __future__ import annotations

from app.cli.args import check_output_path, parse_drag
from app.cli.render_frames import add_frame_arguments, run_frames, wants_frames
from app.cli.scene_args import add_scene_arguments, require_native_can_draw, scene_from_args
from app.pictures.files import save_png

HELP = "render one frame of a scene headless to a PNG"


def add_arguments(parser) -> None:
    add_scene_arguments(parser)
    parser.add_argument("-o", "--output", required=True, help="output .png")
    parser.add_argument("--time", type=float, default=None, help="animation time in seconds")
    parser.add_argument("--drag", action="append", default=[], help="x0,y0:x1,y1[:…] one press-move-release")
    add_frame_arguments(parser)


def run(args) -> int:
    from app.scene.headless import render_scene

    scene, size = scene_from_args(args)
    drags = [parse_drag(d) for d in args.drag]
    if args.fixed_function == "native":
        require_native_can_draw(scene)
    if wants_frames(args):
        return run_frames(args, scene, size, drags)
    check_output_path(args.output)
    image = render_scene(scene, size, args.backend, args.fixed_function, time=args.time, drags=drags)
    save_png(image, args.output)
    print(f"wrote {args.output} ({size[0]}x{size[1]}, {args.fixed_function}, {scene.name})")
    return 0
