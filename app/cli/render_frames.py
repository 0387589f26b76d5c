"""`render … --frames N [--fps F] [-o anim.gif|anim.mp4|last.png] [--frames-dir DIR]`: several
frames of a scene on the virtual clock (app/scene/frames.py), written as one animation, as the
last frame, or each as a PNG; a progress bar on a terminal while it works."""

from __future__ import annotations

import os

from app.cli.args import CliError

OUTPUTS = (".png", ".gif", ".mp4")


def add_fps_argument(parser) -> None:
    """--frames, --frames-dir and --keys are every scene command's (app/cli/scene_args.py)."""
    parser.add_argument(
        "--fps",
        type=float,
        default=None,
        help="frames a second of a scene's clock and of -o anim (default: 30 for .gif/.mp4, else the "
        "virtual clock's 60); a GLUT program turns its main loop once a frame, 1/60 s",
    )


def is_animation(args) -> bool:
    return os.path.splitext(args.output)[1].lower() in (".gif", ".mp4")


def wants_frames(args) -> bool:
    """Whether this render is the frame sequence's (animations, --frames-dir, --fps, a scene's
    frames > 1) rather than one picture."""
    return args.frames_dir is not None or args.fps is not None or is_animation(args) or args.frames > 1


def clock_fps(args) -> float:
    return args.fps if args.fps is not None else (30.0 if is_animation(args) else 60.0)


def check_frame_arguments(args) -> None:
    """Every refusal before any work: nothing is written when an argument is wrong."""
    from app.scene.recorder import mp4_available

    frames = args.frames
    if not 1 <= frames <= 100_000:
        raise CliError(f"--frames {frames} is out of range; accepted: 1..100000")
    fps = clock_fps(args)
    if not (0.1 <= fps <= 1000.0):
        raise CliError(f"--fps {fps:g} is out of range; accepted: 0.1..1000")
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


def run_frames(args, scene, size, drags, events=None) -> int:
    """`events`: scripted input (--keys) per frame; with them, or for a GLUT program, the frames are
    turns of the program's main loop (app/programs/frames.py), else a scene on its clock. Each frame
    is written as it is drawn, so a long run holds one frame in memory, not all of them."""
    from app.pictures.files import save_png
    from app.raytrace.progress import Progress
    from app.raytrace.scene_file import SceneFileError
    from app.scene.recorder import Animation

    check_frame_arguments(args)
    frames, fps = args.frames, clock_fps(args)
    # Absolute: a program draws from its own folder (app/programs/running.py's user_code).
    output = os.path.abspath(args.output)
    frames_dir = os.path.abspath(args.frames_dir) if args.frames_dir is not None else None
    animation = Animation(output, fps) if is_animation(args) else None
    if frames_dir is not None:
        os.makedirs(frames_dir, exist_ok=True)
    bar = Progress(frames, f"rendering {scene.name}")
    written = {"count": 0, "last": None}

    def take(image) -> None:
        written["count"] += 1
        if frames_dir is not None:
            save_png(image, os.path.join(frames_dir, f"frame-{written['count']:04d}.png"))
        if animation is not None:
            animation.add(image)
        written["last"] = image
        bar.update(written["count"])

    try:
        if events or getattr(scene, "is_program", False):
            program_frames(args, scene, size, drags, events, take)
        else:
            from app.scene.frames import render_frames

            for image in render_frames(
                scene, size, frames, fps, args.backend, args.fixed_function, args.time or 0.0, drags
            ):
                take(image)
    except SceneFileError as exc:  # the ray tracer's scene file, read at the first frame
        raise CliError(str(exc)) from None
    bar.close()
    if animation is not None:
        animation.close()
    else:
        save_png(written["last"], output)
    where = f", each in {args.frames_dir}/" if args.frames_dir else ""
    what = "the last of" if animation is None else "all"
    print(
        f"wrote {args.output} ({what} {frames} frames at {fps:g} fps, {size[0]}x{size[1]}, "
        f"{args.fixed_function}, {scene.name}){where}"
    )
    return 0


def program_frames(args, scene, size, drags, events, take) -> None:
    """Each turn of a program's main loop (or a scene's 1/60 s step) with its scripted input, handed
    to `take` as it is drawn."""
    from app.cli.native_display import native_display
    from app.programs.frames import render_frames
    from app.programs.running import user_code

    with native_display(args.fixed_function), user_code(scene):
        render_frames(
            scene,
            size,
            args.backend,
            args.fixed_function,
            frames=args.frames,
            events=events,
            drags=drags,
            time=args.time,
            on_frame=lambda _n, image: take(image),
        )
