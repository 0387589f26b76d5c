"""The references of one run: compare each rendered picture with its PNG, or under --update write
it where it is missing or no longer matches, and remember which were used so the ones no check
uses any more can be listed.

A reference checked twice in one run (the project's scenes on EGL and on OSMesa share theirs) is
written once under --update; the second check compares with what the first wrote, so an update
cannot hide two backends that disagree.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from app.snapshot.judge import as_rgba, judge
from app.snapshot.tolerance import Tolerance

PASSING = ("match", "written", "updated", "unchanged")


@dataclass(frozen=True)
class Outcome:
    status: str  # match | mismatch | missing | unreadable | written | updated | unchanged
    reference: Path
    message: str

    @property
    def passed(self) -> bool:
        return self.status in PASSING


@dataclass
class SnapshotBook:
    update: bool
    report: object  # app.snapshot.report.Report
    used: set[Path] = field(default_factory=set)
    written: list[Path] = field(default_factory=list)
    updated: list[Path] = field(default_factory=list)
    _settled: set[Path] = field(default_factory=set)

    def check(self, image, reference: Path, tolerance: Tolerance, title: str, remedy: str) -> Outcome:
        """`remedy`: the command that makes or refreshes this reference, for the messages."""
        image = as_rgba(image)
        reference = Path(reference).resolve()
        self.used.add(reference)
        if self.update and reference not in self._settled:
            self._settled.add(reference)
            return self._write(image, reference, tolerance)
        if not reference.exists():
            message = (
                f"no reference {shown(reference)}; make it with: {remedy}  (then look at it and commit it)"
            )
            self.report.add(title, message, image)
            return Outcome("missing", reference, message)
        try:
            expected = read_png(reference)
        except (OSError, ValueError) as exc:
            message = f"cannot read the reference {shown(reference)} ({exc}); remake it with: {remedy}"
            self.report.add(title, message, image)
            return Outcome("unreadable", reference, message)
        verdict = judge(expected, image, tolerance)
        if verdict.passed:
            return Outcome("match", reference, f"{shown(reference)}: {verdict.summary}")
        explained = f"{verdict.summary}\nif the change is right: {remedy}"
        where = self.report.add(title, explained, image, expected, tolerance.channel, verdict.worst)
        message = f"{shown(reference)} differs: {verdict.summary}; see {shown(where)}; if the change is right: {remedy}"
        return Outcome("mismatch", reference, message)

    def _write(self, image: np.ndarray, reference: Path, tolerance: Tolerance) -> Outcome:
        """A reference that still matches is left as it is: rewriting it for a difference within
        the tolerance (a backend's rounding) would only churn the repository."""
        from app.pictures.files import save_png

        existed = reference.exists()
        if existed:
            try:
                if judge(read_png(reference), image, tolerance).passed:
                    return Outcome("unchanged", reference, f"{shown(reference)} still matches")
            except (OSError, ValueError):
                pass  # an unreadable reference is simply rewritten
        reference.parent.mkdir(parents=True, exist_ok=True)
        save_png(image, reference)
        (self.updated if existed else self.written).append(reference)
        return Outcome("updated" if existed else "written", reference, f"wrote {shown(reference)}")


def read_png(path: Path) -> np.ndarray:
    from PIL import Image

    with Image.open(path) as picture:
        return as_rgba(np.asarray(picture.convert("RGBA")))


def shown(path: Path) -> str:
    """A path as the user would type it: relative to the working folder when inside it."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)
