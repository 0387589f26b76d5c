"""`shader SCENE`: the GLSL the emulation generated for the scene's GL state — what the
fixed-function pipeline turns into, one program per state key. By default each stage is listed
expanded, as the GLSL preprocessor leaves it: the code of unused lights and features is gone.
`--form source` lists what the driver is given instead: the shader file behind the state's #defines."""

from __future__ import annotations

from app.cli.scene_args import add_scene_arguments, scene_from_args
from app.context import BACKENDS

HELP = "print the GLSL generated for a scene's fixed-function state"


def add_arguments(parser) -> None:
    add_scene_arguments(parser, backend=False)
    parser.add_argument("--backend", default="auto", choices=BACKENDS)
    parser.add_argument("--stage", choices=("vertex", "fragment", "both"), default="both")
    parser.add_argument("--keys", action="store_true", help="print only the state keys")
    parser.add_argument(
        "--form",
        choices=("expanded", "source"),
        default="expanded",
        help="expanded: only the code the state keeps (default); source: the file and its #defines",
    )


def run(args) -> int:
    from app.gl.programs import expanded
    from app.scene.headless import started_scene

    scene, size = scene_from_args(args)
    with started_scene(scene, size, backend=args.backend) as gl:
        scene.display(gl)
        programs = gl.generated_shaders()
    listed = (lambda text: text) if args.form == "source" else expanded
    print(f"// {scene.name}: {len(programs)} program(s) for its fixed-function state")
    for key, vertex, fragment, geometry in programs:
        print(f"// ==== {key}")
        if args.keys:
            continue
        if args.stage in ("vertex", "both"):
            print(f"// ---- vertex shader\n{listed(vertex)}")
        if geometry is not None and args.stage == "both":
            print(f"// ---- geometry shader\n{listed(geometry)}")
        if args.stage in ("fragment", "both"):
            print(f"// ---- fragment shader\n{listed(fragment)}")
    return 0
