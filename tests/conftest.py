"""One context factory for every test, as moderngl's own tests do, and an X server for the few
tests that need one (freeglut's glutInit, real windows)."""

from __future__ import annotations

import os

import pytest

from app.context import open_core
from app.oracle.pyopengl_platform import choose_osmesa

choose_osmesa()  # before any test module imports PyOpenGL

pytest_plugins = ["pytester"]  # the snapshot plugin's own tests run pytest inside pytest


@pytest.fixture(scope="session")
def core_context():
    """A headless moderngl core context (EGL, else OSMesa) shared by the session."""
    context = open_core("auto")
    yield context
    context.release()


@pytest.fixture(scope="session")
def xvfb():
    """An Xvfb of the session's own (DISPLAY points at it), for freeglut and real windows."""
    from app.oracle.virtual_display import virtual_display

    with virtual_display(force=True) as display:
        yield display


@pytest.fixture(scope="module")
def private_display(xvfb):
    """An X server of the module's own, for real windows. With freeglut initialised in the test
    process on the shared display (the native tests), windows started later on that display were
    seen to stop receiving character keys and titles; a private server keeps window tests
    independent of what ran before them."""
    from app.oracle.virtual_display import virtual_display

    with virtual_display(force=True) as display:
        yield display


@pytest.fixture(autouse=True, scope="session")
def gl_errors_are_checked():
    """Every headless context checks glGetError when it closes: a test leaves no GL error behind."""
    os.environ["DATORGRAFIK_CHECK_GL_ERRORS"] = "1"
    yield
    os.environ.pop("DATORGRAFIK_CHECK_GL_ERRORS", None)


def pytest_terminal_summary(terminalreporter):
    """The number of cases the property tests tried in this run, by kind (tests/fuzz_cases.py)."""
    import sys

    fuzz = sys.modules.get("fuzz_cases")
    if fuzz is not None and fuzz.TRIED:
        counts = ", ".join(f"{kind} {n}" for kind, n in sorted(fuzz.TRIED.items()))
        terminalreporter.write_line(f"property tests tried {sum(fuzz.TRIED.values())} cases: {counts}")
