"""GL's enum values as a table of our own (`gl.tsv`: name, value), so that the emulated path needs no
PyOpenGL: the same numbers every GL uses, checked against PyOpenGL's in tests/enums/test_enums.py.
`extensions` holds the project's own names beyond GL 1.x."""

from __future__ import annotations

from importlib import resources


def _load() -> dict[str, int]:
    text = resources.files(__package__).joinpath("gl.tsv").read_text()
    return {name: int(value, 16) for name, value in (line.split("\t") for line in text.splitlines())}


GL: dict[str, int] = _load()
