"""`render … --frames N [--fps F] [-o anim.gif|anim.mp4|last.png] [--frames-dir DIR]`: several
frames of a scene on the virtual clock (app/scene/frames.py), written as one animation, as the
last frame, or each as a PNG; a progress bar on a terminal while it works."""

from __future__ import annotations

import os

from app.cli.args import CliError

OUTPUTS = (".png", ".gif", ".mp4")


def add_frame_arguments(parser) -> None:
    parser.add_argument("--frames", type=int, default=None, help="how many frames (default 1)")
    parser.add_argument("--fps", type=float, default=30.0, help="frames a second of the clock and of -o anim")
    parser.add_argument("--frames-dir", default=None, help="also write each frame as DIR/frame-NNNN.png")


def wants_frames(args) -> bool:
    return (
        args.frames is not None
        or args.frames_dir is not None
        or os.path.splitext(args.output)[1].lower() in (".gif", ".mp4")
    )


def check_frame_arguments(args) -> None:
    """Every refusal before any work: nothing is written when an argument is wrong."""
    from app.scene.recorder import mp4_available

    frames = 1 if args.frames is None else args.frames
    if not 1 <= frames <= 100_000:
        raise CliError(f"--frames {frames} is out of range; accepted: 1..100000")
    if not (0.1 <= args.fps <= 1000.0):
        raise CliError(f"--fps {args.fps:g} is out of range; accepted: 0.1..1000")
    extension = os.path.splitext(args.output)[1].lower()
    if extension not in OUTPUTS:
        raise CliError(f"output {args.output!r} must be a .png (the last frame), .gif or .mp4 file")
    if extension == ".mp4" and not mp4_available():
        raise CliError("an .mp4 needs imageio-ffmpeg (pip install imageio-ffmpeg); a .gif needs nothing")
    folder = os.path.dirname(os.path.abspath(args.output))
    if not os.path.isdir(folder) or not os.access(folder, os.W_OK):
        raise CliError(f"cannot write {args.output!r}: folder {folder!r} is not a writable folder")
    if args.frames_dir is not None:
        parent = os.path.dirname(os.path.abspath(args.frames_dir))
        if os.path.exists(args.frames_dir) and not os.path.isdir(args.frames_dir):
            raise CliError(f"--frames-dir {args.frames_dir!r} is a file, not a folder")
        if not os.path.isdir(parent):
            raise CliError(f"--frames-dir {args.frames_dir!r}: folder {parent!r} does not exist")


def run_frames(args, scene, size, drags) -> int:
    from app.pictures.files import save_png
    from app.raytrace.progress import Progress
    from app.raytrace.scene_file import SceneFileError
    from app.scene.frames import render_frames
    from app.scene.recorder import Animation

    check_frame_arguments(args)
    frames = 1 if args.frames is None else args.frames
    extension = os.path.splitext(args.output)[1].lower()
    animation = Animation(args.output, args.fps) if extension != ".png" else None
    if args.frames_dir is not None:
        os.makedirs(args.frames_dir, exist_ok=True)
    bar = Progress(frames, f"rendering {scene.name}")
    frames_iter = render_frames(
        scene, size, frames, args.fps, args.backend, args.fixed_function, args.time or 0.0, drags
    )
    try:
        last = write_frames(args, frames_iter, animation, bar)
    except SceneFileError as exc:  # the ray tracer's scene file, read at the first frame
        raise CliError(str(exc)) from None
    bar.close()
    if animation is not None:
        animation.close()
    else:
        save_png(last, args.output)
    where = f", each in {args.frames_dir}/" if args.frames_dir else ""
    what = "the last of" if animation is None else "all"
    print(
        f"wrote {args.output} ({what} {frames} frames at {args.fps:g} fps, {size[0]}x{size[1]}, "
        f"{args.fixed_function}, {scene.name}){where}"
    )
    return 0


def write_frames(args, frames_iter, animation, bar):
    """Each frame to --frames-dir and the animation as it comes; returns the last one."""
    from app.pictures.files import save_png

    last = None
    for index, image in enumerate(frames_iter):
        if args.frames_dir is not None:
            save_png(image, os.path.join(args.frames_dir, f"frame-{index + 1:04d}.png"))
        if animation is not None:
            animation.add(image)
        last = image
        bar.update(index + 1)
    return last
