"""Arguments every scene command shares: the scene (a name, a scene file or a GLUT program), --size,
--set, --backend, --fixed-function; and for headless runs --frames, --frames-dir, --keys."""

from __future__ import annotations

from app.cli.args import CliError, parse_settings, parse_size
from app.context import BACKENDS
from app.scene.offscreen import FIXED_FUNCTIONS

SCENE_HELP = "a scene's name (see `list`), a path to a scene file (FILE.py[:name]) or a GLUT program"


def add_scene_arguments(parser, backend: bool = True) -> None:
    parser.add_argument("scene", help=SCENE_HELP)
    parser.add_argument("--size", help="WIDTHxHEIGHT (default: the scene's own)")
    parser.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="scene parameter")
    if backend:
        parser.add_argument("--backend", default="auto", choices=BACKENDS)
        parser.add_argument("--fixed-function", default="emulated", choices=FIXED_FUNCTIONS)


def add_frame_arguments(parser, frames_dir: bool = True) -> None:
    """Turns of a program's main loop (a scene's 1/60 s steps) and the input scripted into them."""
    parser.add_argument("--frames", type=int, default=1, help="draw N frames, keep the last (default 1)")
    if frames_dir:
        parser.add_argument("--frames-dir", default=None, help="also write every frame as DIR/frame-NNNN.png")
    parser.add_argument(
        "--keys", default=None, help='scripted input, e.g. "a @30 left menu=2 click=40,50" (see README)'
    )


def frame_options(args) -> dict:
    """render_frames' keyword arguments from --frames and --keys, or a one-line CliError."""
    from app.programs.events import EventError, parse_events

    if args.frames < 1:
        raise CliError(f"--frames {args.frames} is out of range; accepted: 1..100000")
    try:
        events = parse_events(args.keys)
    except EventError as exc:
        raise CliError(str(exc)) from None
    if events and max(events) > args.frames:
        raise CliError(f"--keys sends input before frame {max(events)}, but --frames is {args.frames}")
    return {"frames": args.frames, "events": events}


def require_native_can_draw(scene) -> None:
    """Refuse, in one line, a native render of what only the emulation has."""
    if not type(scene).native_can_draw(scene.values):
        changed = {k: v for k, v in scene.values.items() if v != scene.params[k].default}
        settings = ", ".join(f"{k}={v}" for k, v in changed.items()) or "its defaults"
        raise CliError(
            f"scene {scene.name!r} with {settings} needs the emulation: Mesa's fixed-function pipeline has "
            "no per-fragment Phong shading or R·V specular"
        )


def scene_class(spec: str):
    """The one scene `spec` names (a name, FILE.py, FILE.py:name, a GLUT program), or a CliError."""
    from app.programs.catalog import ProgramError, find_scenes

    try:
        found = find_scenes(spec)
    except ProgramError as exc:
        raise CliError(str(exc)) from None
    if len(found) > 1:
        names = ", ".join(cls.name for cls in found)
        raise CliError(f"{spec} holds {len(found)} scenes ({names}): pick one with {spec}:NAME")
    return found[0]


def scene_from_args(args):
    """(scene instance, size) from the parsed arguments, or a one-line CliError."""
    cls = scene_class(args.scene)
    scene = cls(**parse_settings(cls, args.set))
    return scene, parse_size(args.size) or tuple(cls.size)
