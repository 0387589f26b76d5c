"""docs/snapshots.md's course repository, built from the page itself in a temporary folder and run
as its CI job runs it: the references made once, the job passing, then the student's change from
the page failing the job with a report.

The job's set-up steps (apt-get, a virtual environment, pip install) are what this test
environment already is: they are checked — the packages are the ones the Makefile installs and are
installed here, pip installs the package — not run, and the test step runs with this interpreter,
in which the package (and so its pytest11 entry point) is installed."""

from __future__ import annotations

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[2]
PAGE = REPOSITORY / "docs" / "snapshots.md"
SET_UP = ("apt-get ", "python3 -m venv ", ".venv/bin/pip ")


def course_files(page: str) -> dict[str, str]:
    """Each fenced block that follows a `<!-- file: NAME -->` line, by NAME."""
    blocks = re.findall(r"<!-- file: (\S+) -->\n```[a-z]*\n(.*?)```", page, flags=re.S)
    return dict(blocks)


def job_steps(script: str) -> list[str]:
    return [line for line in script.splitlines() if line.strip() and not line.lstrip().startswith("#")]


def run_steps(steps: list[str], folder: Path) -> subprocess.CompletedProcess:
    script = "\n".join(steps).replace(".venv/bin/python", shlex.quote(sys.executable))
    return subprocess.run(["sh", "-c", script], cwd=folder, capture_output=True, text=True, timeout=300)


@pytest.fixture
def course(tmp_path):
    files = course_files(PAGE.read_text())
    assert set(files) == {"planet.py", "test_planet.py", "pyproject.toml", "ci.sh"}
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    return tmp_path


def test_the_jobs_set_up_is_what_this_project_needs():
    steps = job_steps(course_files(PAGE.read_text())["ci.sh"])
    makefile = (REPOSITORY / "Makefile").read_text()
    needed = set(
        re.search(r"SYSTEM_PACKAGES := ((?:.*\\\n)*.*)", makefile).group(1).replace("\\", " ").split()
    )
    for step in steps:
        if step.startswith("apt-get install"):
            packages = [word for word in step.split()[2:] if not word.startswith("-")]
            assert set(packages) - {"python3-venv"} <= needed, "Mesa packages the Makefile also installs"
            for package in packages:
                status = subprocess.run(
                    ["dpkg-query", "-W", "-f=${Status}", package], capture_output=True, text=True
                ).stdout
                assert "install ok installed" in status, f"{package} is not installed here"
    assert any(step.startswith(".venv/bin/pip install") and '"$DATORGRAFIK"' in step for step in steps)
    assert steps[-1] == ".venv/bin/python -m pytest -q"


def test_the_course_example_passes_then_a_change_fails_with_a_report(course):
    page = PAGE.read_text()
    steps = [s for s in job_steps((course / "ci.sh").read_text()) if not s.startswith(SET_UP)]
    assert steps[0] == "set -eu" and len(steps) == 2

    made = run_steps([".venv/bin/python -m pytest --update-snapshots"], course)  # the page's first step
    assert made.returncode == 0, made.stdout + made.stderr
    references = sorted(p.name for p in (course / "snapshots").iterdir())
    named = re.search(r"pytest --update-snapshots +# writes (\S+) and (\S+)", page).groups()
    assert references == sorted(Path(name).name for name in named)

    job = run_steps(steps, course)
    assert job.returncode == 0, job.stdout + job.stderr
    assert "2 passed" in job.stdout

    before, after = re.search(r"`(gl\.glColor3f\([^`]*\))` to\s+`(gl\.glColor3f\([^`]*\))`", page).groups()
    program = (course / "planet.py").read_text()
    assert program.count(before) == 1
    (course / "planet.py").write_text(program.replace(before, after))
    job = run_steps(steps, course)
    assert job.returncode == 1, job.stdout + job.stderr
    assert "2 failed" in job.stdout
    shown = re.search(r"<!-- output of the failing job -->\n```\n(.*?)```", page, flags=re.S).group(1)
    for line in shown.splitlines():
        assert line in job.stdout, "the page shows what the job prints"
    index = course / "snapshot-report" / "index.html"
    pictures = re.findall(r'src="([^"]+)"', index.read_text())
    assert len(pictures) == 6 and all((index.parent / name).is_file() for name in pictures)
