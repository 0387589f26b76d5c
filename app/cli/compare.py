"""`compare SCENE`: the emulation against Mesa's own fixed-function pipeline, pixel by pixel."""

from __future__ import annotations

import json

import numpy as np

from app.cli.args import check_output_path, parse_drag, parse_time
from app.cli.native_display import native_display
from app.cli.scene_args import (
    add_frame_arguments,
    add_scene_arguments,
    frame_options,
    require_native_can_draw,
    scene_from_args,
)
from app.context import BACKENDS
from app.pictures.files import save_png

HELP = "render emulated and native, print the metrics, write native | emulated | difference"


def add_arguments(parser) -> None:
    add_scene_arguments(parser, backend=False)
    parser.add_argument("--backend", default="auto", choices=BACKENDS)
    parser.add_argument(
        "-o", "--output", default=None, help="side-by-side .png (default: out/compare-SCENE.png)"
    )
    parser.add_argument("--json", action="store_true", help='print {"match", "rmse", "psnr", "max"} as JSON')
    parser.add_argument("--time", type=parse_time, default=None, help="animation time in seconds")
    parser.add_argument("--drag", action="append", default=[], help="x0,y0:x1,y1[:…] one press-move-release")
    add_frame_arguments(parser, frames_dir=False)


def run(args) -> int:
    import os

    # Here rather than at the top, so that other commands' cold start does not load the metrics
    # and the picture code (Pillow's fonts among them).
    from app.oracle.compare import compare_images, side_by_side
    from app.programs.frames import render_frames
    from app.programs.running import user_code

    scene, size = scene_from_args(args)
    require_native_can_draw(scene)
    drags = [parse_drag(d) for d in args.drag]
    options = frame_options(args)
    output = args.output or os.path.join("out", f"compare-{scene.name}.png")
    if args.output is None:
        os.makedirs("out", exist_ok=True)
    check_output_path(output)
    with native_display("native"), user_code(scene):  # the oracle's GLUT solids are freeglut's: X
        native = render_frames(
            type(scene)(**scene.values), size, fixed_function="native", time=args.time, drags=drags, **options
        )
    with user_code(scene):
        emulated = render_frames(
            scene, size, args.backend, "emulated", time=args.time, drags=drags, **options
        )
    metrics = compare_images(emulated, native)
    save_png(side_by_side(native, emulated), output)
    if args.json:
        finite = {
            k: (metrics[k] if np.isfinite(metrics[k]) else None) for k in ("match", "rmse", "psnr", "max")
        }
        print(json.dumps(finite))  # psnr is null when the images are identical
    else:
        print(
            f"{scene.name} {size[0]}x{size[1]}: match {metrics['match']:.4%} (within 2/255), "
            f"rmse {metrics['rmse']:.3f}, psnr {metrics['psnr']:.2f} dB, max {metrics['max']}  -> {output}"
        )
    return 0 if np.isfinite(metrics["rmse"]) else 1
