"""`python -m app raytrace SCENE.toml -o FILE.png …`: check, trace (GPU or CPU), export to POV-Ray.

Bad input (an unreadable or invalid scene file, a bad option) prints one line on stderr and returns
2; nothing is written then, and an image is written to a temporary file first and renamed, so a
failed run never leaves a partial PNG behind.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

from app.cli.args import CliError, check_output_path, parse_size
from app.pictures.files import WriteError, save_png, write_atomically
from app.raytrace.stats import DEPTH_LIMIT

BAD_INPUT = 2
FAILED = 1


SHIPPED = Path(__file__).resolve().parents[2] / "scenes" / "raytrace"  # the repository's scene files


class UsageError(ValueError):
    """A bad option value; the message is one line."""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "scene",
        metavar="SCENE.toml",
        help="scene file (see docs/raytrace.md), or a shipped one by name: "
        + ", ".join(shipped_scene_files()),
    )
    parser.add_argument("-o", "--output", metavar="FILE.png", help="write the traced image here")
    parser.add_argument("--device", choices=("gpu", "cpu"), default="gpu", help="tracer (default: gpu)")
    parser.add_argument("--depth", type=int, metavar="N", help=f"override max_depth (0..{DEPTH_LIMIT})")
    parser.add_argument("--size", metavar="WxH", help="override the camera's image size")
    parser.add_argument("--pov", metavar="FILE.pov", help="also write a POV-Ray 3.7 scene")
    parser.add_argument("--check", action="store_true", help="validate the scene file and stop")
    parser.add_argument("--stats-image", metavar="FILE.png", help="false-colour map of the statistics")
    parser.add_argument(
        "--compare-raster",
        action="store_true",
        help="-o gets the traced image beside the GL 1.x emulation's (no shadows, reflection, refraction)",
    )


def _png_target(option: str, path: str) -> str:
    check_output_path(path, ".png", option)
    return path


def trace(scene, device: str, stats: bool = True):
    """Linear image and statistics from the chosen tracer (the GPU needs a headless context)."""
    if device == "cpu":
        from app.raytrace.cpu import render_cpu

        return render_cpu(scene, progress=True)
    from app.context import open_core
    from app.raytrace.gpu import GpuTracer

    core = open_core("auto")
    try:
        return GpuTracer(core).render(scene, stats=stats)
    finally:
        core.release()


def run(args: argparse.Namespace) -> int:
    # Imported here, not at the top: every command's module is loaded to build the parser, and the
    # scene-file reader (tomllib, a dozen dataclasses) would be part of every command's cold start.
    from app.raytrace.scene_file import SceneFileError

    try:
        return _run(args)
    except (SceneFileError, UsageError, CliError, WriteError) as exc:
        print(f"raytrace: {exc}", file=sys.stderr)
        return BAD_INPUT
    except NotImplementedError as exc:
        print(f"raytrace: {exc}", file=sys.stderr)
        return FAILED


def shipped_scene_files() -> list[str]:
    return sorted(p.stem for p in SHIPPED.glob("*.toml"))


def scene_path(spec: str) -> str:
    """The file as given; where there is none, the shipped scene that `whitted`, `whitted.toml` or
    `scenes/raytrace/whitted.toml` names, so the README's commands work from any folder."""
    if os.path.exists(spec):
        return spec
    shipped = SHIPPED / f"{Path(spec).stem}.toml"
    named = spec in (shipped.stem, shipped.name, f"scenes/raytrace/{shipped.name}")
    return str(shipped) if named and shipped.is_file() else spec


def _run(args: argparse.Namespace) -> int:
    from app.raytrace.scene_file import load_scene

    args.scene = scene_path(args.scene)
    scene = load_scene(args.scene)
    if args.depth is not None and not 0 <= args.depth <= DEPTH_LIMIT:
        raise UsageError(f"--depth takes an integer from 0 to {DEPTH_LIMIT}, not {args.depth}")
    scene = scene.with_overrides(
        size=parse_size(args.size),
        max_depth=args.depth,
    )
    output = _png_target("-o", args.output) if args.output else None
    stats_target = _png_target("--stats-image", args.stats_image) if args.stats_image else None
    if args.check:
        counts = f"{len(scene.objects)} objects, {len(scene.materials)} materials, {len(scene.lights)} lights"
        print(f"{args.scene}: ok ({counts}, ε = {scene.render.epsilon:.3g})")
        return 0
    if args.compare_raster:
        from app.raytrace.raster_view import check_drawable

        if output is None:
            raise UsageError("--compare-raster needs -o FILE.png for the side-by-side picture")
        check_drawable(scene)
    if output is None and args.pov is None and stats_target is None:
        raise UsageError("nothing to do: give -o FILE.png, --pov FILE.pov, --stats-image FILE or --check")
    if args.pov:
        from app.raytrace.pov import export_pov

        check_output_path(args.pov, ".pov", "--pov")
        text, warnings = export_pov(scene)
        for warning in warnings:
            print(f"raytrace: POV-Ray export not exact: {warning}", file=sys.stderr)
        write_atomically(args.pov, lambda stream: stream.write(text.encode()))
    if output is None and stats_target is None:
        return 0

    from app.raytrace.cpu import to_uint8

    start = time.perf_counter()
    image, stats = trace(scene, args.device)
    elapsed = time.perf_counter() - start
    width, height = scene.camera.size
    print(f"{args.device}: {width}x{height}, depth {scene.render.max_depth}, {1000 * elapsed:.0f} ms")
    print(stats.format())
    if output is not None and args.compare_raster:
        from app.raytrace.raster_view import comparison_strip, render_raster

        save_png(comparison_strip(to_uint8(image), render_raster(scene)), output)
    elif output is not None:
        save_png(to_uint8(image), output)
    if stats_target is not None:
        save_png(stats.image(), stats_target)
        print(stats.legend())
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m app raytrace", description=__doc__.splitlines()[0])
    add_arguments(parser)
    return run(parser.parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
