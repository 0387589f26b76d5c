"""What `datorgrafik snapshot PATH…` checks: every scene each PATH names, and the reference PNG
each one has — in snapshots/ beside the program file (`planet.py` → `snapshots/planet.png`; a file
with several scenes → `snapshots/planet-<scene>.png`), for a shipped scene name in snapshots/ of
the working folder."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from app.snapshot.program import SnapshotInputError, is_program_path, not_a_program


@dataclass(frozen=True)
class Target:
    spec: str  # what render_program is given
    shown: str  # the PATH as the user typed it (with :scene where the file has several)
    reference: Path


def targets(path: str) -> list[Target]:
    """Every scene `path` names; a path that names none raises SnapshotInputError (one line)."""
    from app.programs.catalog import ProgramError, find_scenes

    if complaint := not_a_program(path, None):
        raise SnapshotInputError(complaint)
    try:
        found = find_scenes(path)
    except ProgramError as exc:
        raise SnapshotInputError(str(exc)) from None
    if not is_program_path(path):
        return [Target(path, path, Path("snapshots") / f"{path}.png")]
    file, colon, picked = path.partition(".py:")
    file = Path(file + ".py" if colon else file)
    several = len(find_scenes(str(file))) > 1 if colon else len(found) > 1
    result = []
    for cls in found:
        suffix = f"-{cls.name}" if several else ""
        spec = f"{file}:{cls.name}" if several else str(file)
        result.append(Target(spec, spec, file.parent / "snapshots" / f"{file.stem}{suffix}.png"))
    return result
