"""`render SCENE -o FILE.png`: one frame headless; `--frames N`, `--frames-dir`, `--fps` and
`-o anim.gif|anim.mp4` render several (app/cli/render_frames.py)."""

from __future__ import annotations

from app.cli.args import check_output_path, parse_drag, parse_time
from app.cli.native_display import native_display
from app.cli.render_frames import add_fps_argument, run_frames, wants_frames
from app.cli.scene_args import (
    add_frame_arguments,
    add_scene_arguments,
    frame_options,
    require_native_can_draw,
    scene_from_args,
)
from app.pictures.files import save_png

HELP = "render one frame of a scene or program headless to a PNG (or several: an animation)"


def add_arguments(parser) -> None:
    add_scene_arguments(parser)
    parser.add_argument("-o", "--output", required=True, help="output .png (or .gif / .mp4 of every frame)")
    parser.add_argument("--time", type=parse_time, default=None, help="animation time in seconds")
    parser.add_argument("--drag", action="append", default=[], help="x0,y0:x1,y1[:…] one press-move-release")
    add_frame_arguments(parser)
    add_fps_argument(parser)


def run(args) -> int:
    from app.programs.frames import render_frames
    from app.programs.running import user_code

    scene, size = scene_from_args(args)
    drags = [parse_drag(d) for d in args.drag]
    options = frame_options(args)
    if args.fixed_function == "native":
        require_native_can_draw(scene)
    if wants_frames(args):
        return run_frames(args, scene, size, drags, options["events"])
    check_output_path(args.output)
    with native_display(args.fixed_function), user_code(scene):  # native: freeglut needs X
        image = render_frames(
            scene, size, args.backend, args.fixed_function, time=args.time, drags=drags, **options
        )
    save_png(image, args.output)
    print(f"wrote {args.output} ({size[0]}x{size[1]}, {args.fixed_function}, {scene.name})")
    return 0
