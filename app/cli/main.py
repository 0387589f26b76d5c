"""`python -m app …` / `datorgrafik …`: list, render, run, compare, shader, bench, chart, stability,
raytrace, render-all. Bad input exits 2 with one line on stderr."""

from __future__ import annotations

import os
import signal
import sys
import threading
import traceback

from app.cli.args import CliError, OneLineParser
from app.cli.commands import COMMANDS
from app.context import BackendUnavailable
from app.enums.gl_error import GLError
from app.glut.errors import ProgramError
from app.pictures.files import WriteError
from app.raytrace.scene_file import SceneFileError


def build_parser() -> OneLineParser:
    parser = OneLineParser(prog="datorgrafik", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    for name, (help_text, add_arguments, _run) in COMMANDS.items():
        add_arguments(sub.add_parser(name, help=help_text, description=help_text))
    return parser


class Terminated(BaseException):
    """SIGTERM, raised where the program is so that every `finally` runs: temporary files and
    folders are removed (app/pictures/files.py) instead of being left half-written. A BaseException,
    as KeyboardInterrupt is, so that no `except Exception` on the way swallows it."""


def _terminate(signum, _frame):
    raise Terminated()


def main(argv: list[str] | None = None) -> int:
    previous = None
    if threading.current_thread() is threading.main_thread():
        previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        return _run(argv)
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def _run(argv: list[str] | None) -> int:
    try:
        args = build_parser().parse_args(argv)
        return COMMANDS[args.command][2](args) or 0
    except (
        CliError,
        WriteError,
        ProgramError,
        SceneFileError,
        GLError,
    ) as exc:  # the user's file:line: message, or a scene file a scene reads
        print(f"datorgrafik: error: {exc}", file=sys.stderr)
        return 2
    except BackendUnavailable as exc:
        print(f"datorgrafik: no GL context: {exc}", file=sys.stderr)
        return 1
    except NotImplementedError as exc:  # the emulation or the oracle names what it lacks
        print(f"datorgrafik: not supported: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:  # a folder or file the user named that the system refuses
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"datorgrafik: error: cannot write or read {where}{exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("datorgrafik: interrupted", file=sys.stderr)
        return 130
    except Terminated:
        print("datorgrafik: terminated", file=sys.stderr)
        return 128 + signal.SIGTERM
    except MemoryError:
        print(
            "datorgrafik: out of memory: try a smaller --size (or --device gpu for raytrace)", file=sys.stderr
        )
        return 1
    except Exception as exc:  # a bug of ours: one line that says where, the traceback on request
        if os.environ.get("DATORGRAFIK_TRACEBACK") == "1":
            raise
        frame = traceback.extract_tb(exc.__traceback__)[-1]
        where = f"{os.path.relpath(frame.filename)}:{frame.lineno}"
        print(
            f"datorgrafik: internal error: {type(exc).__name__}: {exc} (at {where}; "
            "DATORGRAFIK_TRACEBACK=1 shows the traceback, please report it)".replace("\n", " "),
            file=sys.stderr,
        )
        return 1
