"""The pytest plugin: the `gl_snapshot` fixture and its options, loaded through the package's
`pytest11` entry point so that installing the package is enough.

    def test_planet(gl_snapshot):
        gl_snapshot.check("planet.py")                      # beside the test file
        gl_snapshot.check("planet.py", frames=30, keys="d")
        gl_snapshot.check(image, name="custom")             # an (h, w, 3|4) uint8 array

References are PNGs in `snapshots/` beside the test file. This module loads in every pytest run of
an environment that has the package, so it imports nothing heavy: rendering, numpy and PIL come in
with the first check.
"""

from __future__ import annotations

import fnmatch
import os
import re
import shlex
from pathlib import Path

import pytest

BACKENDS = ("auto", "egl", "osmesa")
FIXED_FUNCTIONS = ("emulated", "native")


def pytest_addoption(parser):
    group = parser.getgroup("snapshot", "GL snapshots (datorgrafik's gl_snapshot fixture)")
    group.addoption(
        "--update-snapshots",
        action="store_true",
        help="write missing snapshot references, refresh changed ones, list unused ones (look at them)",
    )
    group.addoption(
        "--snapshot-backend", choices=BACKENDS, default=None, help="headless GL for snapshots (default: auto)"
    )
    group.addoption(
        "--snapshot-report",
        metavar="DIR",
        default=None,
        help="failure report folder (default: snapshot-report)",
    )
    parser.addini("snapshot_backend", "headless GL for snapshots: auto, egl or osmesa", default="auto")
    parser.addini("snapshot_tolerance", "per-channel tolerance of snapshots, of 255", default="2")
    parser.addini("snapshot_min_match", "fraction of pixels that must be within it", default="0.999")
    parser.addini("snapshot_report", "failure report folder", default="snapshot-report")


class SnapshotRun:
    """What one pytest run knows about snapshots: its options, the references (a SnapshotBook, made
    at the first check) and which test files ran completely (for the unused-reference list)."""

    def __init__(self, config):
        from app.snapshot.tolerance import Tolerance, parse_channel, parse_fraction

        self.config = config
        self.update = bool(config.getoption("--update-snapshots"))
        self.backend = config.getoption("--snapshot-backend") or config.getini("snapshot_backend").strip()
        if self.backend not in BACKENDS:
            raise pytest.UsageError(
                f"snapshot_backend = {self.backend!r} is not one of {', '.join(BACKENDS)}"
            )
        try:
            self.tolerance = Tolerance(
                parse_channel(config.getini("snapshot_tolerance"), "snapshot_tolerance"),
                parse_fraction(config.getini("snapshot_min_match"), "snapshot_min_match"),
            )
        except ValueError as exc:
            raise pytest.UsageError(str(exc)) from None
        folder = config.getoption("--snapshot-report") or config.getini("snapshot_report")
        self.report_folder = Path(config.invocation_params.dir, folder)
        self._book = None
        self.passed: set[str] = set()  # node ids whose test body passed
        self.deselected: set[Path] = set()  # test files some of whose tests were deselected
        self.index: Path | None = None

    @property
    def book(self):
        if self._book is None:
            from app.snapshot.book import SnapshotBook
            from app.snapshot.report import Report

            self._book = SnapshotBook(self.update, Report(self.report_folder))
        return self._book

    def finish(self) -> None:
        """The report of this run's failures; one an earlier run left goes only when this run made
        checks of its own (a run of other tests leaves the last snapshot report to be looked at)."""
        if self._book is not None:
            self.index = self._book.report.finish()


RUN = pytest.StashKey[SnapshotRun]()


def pytest_configure(config):
    config.stash[RUN] = SnapshotRun(config)


@pytest.fixture
def gl_snapshot(request):
    """Renders a GL program headless and compares it with its reference PNG under snapshots/."""
    return GlSnapshot(request, request.config.stash[RUN])


class GlSnapshot:
    def __init__(self, request, run: SnapshotRun):
        self._request = request
        self._run = run
        self._names: list[str] = []

    def check(
        self,
        program,
        name=None,
        size=None,
        frames=1,
        keys=None,
        set=None,  # the name the CLI's --set has
        fixed_function="emulated",
        drags=(),
        tolerance=None,
        min_match=None,
        backend=None,
    ):
        """Render `program` (a path relative to the test file, `path.py:scene`, a shipped scene name)
        or take `program` as an (h, w, 3|4) uint8 image, and compare it with snapshots/NAME.png.
        Returns the picture (RGBA) so a test can assert more about it."""
        from app.snapshot.judge import as_rgba

        run = self._run
        tol = self._tolerance(tolerance, min_match)
        name = self._name(name)
        if isinstance(program, str | os.PathLike):
            image = self._render(program, size, frames, keys, set, fixed_function, drags, backend)
        else:
            try:
                image = as_rgba(program)
            except ValueError as exc:
                problem = f"{exc} (or a path to a program)"
            else:
                problem = None
            if problem:
                fail(problem)
        node = self._request.node
        reference = Path(node.path).parent / "snapshots" / f"{name}.png"
        remedy = f"pytest {shlex.quote(node.nodeid)} --update-snapshots"
        title = node.nodeid if name == self._default_name(1) else f"{node.nodeid} · {name}"
        from app.pictures.files import WriteError

        try:
            outcome = run.book.check(image, reference, tol, title, remedy)
        except WriteError as exc:  # a read-only snapshots/ or report folder
            problem = str(exc)
        else:
            problem = None if outcome.passed else outcome.message
        if problem:
            fail(problem)
        return image

    def _tolerance(self, tolerance, min_match):
        from app.snapshot.tolerance import Tolerance

        base = self._run.tolerance
        try:
            return Tolerance(
                base.channel if tolerance is None else tolerance,
                base.min_match if min_match is None else min_match,
            )
        except ValueError as exc:
            problem = str(exc)
        fail(problem)  # outside the except: the message alone, not the chain of exceptions

    def _name(self, name) -> str:
        """name= as given, or the test's own name (numbered from its second check on)."""
        if name is None:
            name = self._default_name(len(self._names) + 1)
        else:
            name = str(name).removesuffix(".png")
            if not name or name in (".", "..") or re.search(r"[/\\\x00]", name):
                fail(f"name {name!r} is not a file name (no folders; letters, digits, - _ .)")
        if name in self._names:
            fail(f"name {name!r} is used twice in this test: give each check a name of its own")
        self._names.append(name)
        return name

    def _default_name(self, count: int) -> str:
        base = re.sub(r"[^A-Za-z0-9._-]+", "-", self._request.node.name).strip("-.")
        return base if count == 1 else f"{base}-{count}"

    def _render(self, program, size, frames, keys, values, fixed_function, drags, backend):
        from app.context import BackendUnavailable
        from app.snapshot.program import SnapshotInputError, render_program

        backend = backend or self._run.backend
        if backend not in BACKENDS:
            fail(f"backend {backend!r} is not one of {', '.join(BACKENDS)}")
        if fixed_function not in FIXED_FUNCTIONS:
            fail(f"fixed_function {fixed_function!r} is not one of {', '.join(FIXED_FUNCTIONS)}")
        base = Path(self._request.node.path).parent
        try:
            return render_program(
                os.fspath(program), base, size, frames, keys, values, drags, fixed_function, backend
            )
        except SnapshotInputError as exc:
            problem = str(exc)
        except BackendUnavailable as exc:
            problem = f"no GL context on backend {backend}: {exc}"
        fail(problem)


def fail(message: str):
    __tracebackhide__ = True
    pytest.fail(f"gl_snapshot: {message}", pytrace=False)


# --- which references no test used any more (listed under --update-snapshots) ---------------------


def pytest_deselected(items):
    config = items[0].config if items else None
    if config is not None and RUN in config.stash:
        config.stash[RUN].deselected.update(Path(item.path) for item in items)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if report.when == "call" and report.passed and RUN in item.config.stash:
        item.config.stash[RUN].passed.add(item.nodeid)


def pytest_sessionfinish(session):
    run = session.config.stash.get(RUN, None)
    if run is None:
        return
    run.finish()
    run.unused, run.unchecked = unused_references(session, run) if run.update else ([], [])


def unused_references(session, run) -> tuple[list[Path], list[Path]]:
    """(references no check used, snapshot folders not looked at because not every test beside
    them ran). A folder counts only when every test file beside it that uses gl_snapshot was
    collected, none of its tests deselected, and every test in them passed: a test that stopped
    early has not made its checks."""
    used = run.book.used if run._book is not None else set()
    by_file: dict[Path, list] = {}
    for item in session.items:
        by_file.setdefault(Path(item.path), []).append(item)
    patterns = session.config.getini("python_files")
    unused, unchecked = [], []
    for folder in sorted({path.parent for path in by_file}):
        snapshots = folder / "snapshots"
        if not snapshots.is_dir():
            continue
        tests = [
            p
            for p in folder.iterdir()
            if any(fnmatch.fnmatch(p.name, pat) for pat in patterns) and mentions_fixture(p)
        ]
        complete = all(
            path in by_file
            and path not in run.deselected
            and all(item.nodeid in run.passed for item in by_file[path])
            for path in tests
        )
        if not complete:
            unchecked.append(snapshots)
            continue
        unused += [p for p in sorted(snapshots.glob("*.png")) if p.resolve() not in used]
    return unused, unchecked


def mentions_fixture(path: Path) -> bool:
    """A test file that never names gl_snapshot makes no snapshot checks, run or not."""
    try:
        return "gl_snapshot" in path.read_text(errors="replace")
    except OSError:
        return True


def pytest_terminal_summary(terminalreporter, config):
    run = config.stash.get(RUN, None)
    if run is None:
        return
    from_here = _relative(config)
    if run.index is not None:
        failures = len(run.book.report.entries)
        plural = "s" if failures != 1 else ""
        terminalreporter.write_line(
            f"snapshot report: {failures} failing snapshot{plural}, see {from_here(run.index)}"
        )
    if not run.update:
        return
    book = run._book
    if book is not None:
        for label, paths in (("new", book.written), ("updated", book.updated)):
            for path in paths:
                terminalreporter.write_line(f"snapshot reference {label}: {from_here(path)}")
    unused = getattr(run, "unused", [])
    if unused:
        terminalreporter.write_line(
            f"snapshot references no test used ({len(unused)}; delete them if obsolete):"
        )
        for path in unused:
            terminalreporter.write_line(f"  {from_here(path)}")
    for folder in getattr(run, "unchecked", []):
        terminalreporter.write_line(
            f"snapshot references in {from_here(folder)} not checked for use: not every test beside it ran"
        )


def _relative(config):
    here = Path(config.invocation_params.dir).resolve()

    def show(path: Path) -> str:
        try:
            return str(Path(path).resolve().relative_to(here))
        except ValueError:
            return str(path)

    return show
