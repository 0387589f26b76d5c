"""`gl-calls`: the GL, GLU and GLUT calls the emulation has — what a program may call today. A call
outside this list stops a program with NotImplementedError naming the call and the program's line."""

from __future__ import annotations

HELP = "list the GL, GLU and GLUT calls the emulation has (and the GLUT calls programs may make)"


def add_arguments(parser) -> None:
    parser.add_argument("--grep", default=None, help="only names containing this text")


def run(args) -> int:
    from app.gl.emulator import EmulatedGL
    from app.glut.runtime import GlutRuntime
    from app.glut.session import Session

    gl_names = {n for n in dir(EmulatedGL) if n.startswith("gl") and callable(getattr(EmulatedGL, n))}
    glut_names = {n for n in dir(GlutRuntime) if n.startswith("glut")} | {
        n for n in dir(Session) if n.startswith("glut")
    }
    groups = {
        "GL": sorted(n for n in gl_names if not n.startswith(("glu", "glut"))),
        "GLU": sorted(n for n in gl_names if n.startswith("glu") and not n.startswith("glut")),
        "GLUT": sorted(glut_names | {n for n in gl_names if n.startswith("glut")}),
    }
    for group, names in groups.items():
        names = [n for n in names if args.grep is None or args.grep.lower() in n.lower()]
        print(f"{group} ({len(names)}):")
        for start in range(0, len(names), 4):
            print("  " + "  ".join(f"{n:<26}" for n in names[start : start + 4]).rstrip())
    return 0
