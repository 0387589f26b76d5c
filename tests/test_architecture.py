"""docs/architecture.md draws the layers that pyproject.toml's import-linter contract enforces: the
two must be the same stack, and every package of app/ must have its place in it (a new package is
placed in a layer, or `make lint` would not look at it)."""

from __future__ import annotations

import tomllib
from pathlib import Path

ROOT = Path(__file__).parents[1]


def contract_layers() -> list[str]:
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]
    (layers,) = [c["layers"] for c in config["contracts"] if c["type"] == "layers"]
    return layers


def documented_layers() -> list[str]:
    text = (ROOT / "docs" / "architecture.md").read_text()
    block = text.split("<!-- begin:layers -->")[1].split("<!-- end:layers -->")[0]
    return [line.strip() for line in block.splitlines() if line.strip() and not line.startswith("```")]


def normalised(layers: list[str]) -> list[set[str]]:
    return [{name.strip() for name in layer.split("|")} for layer in layers]


def test_the_documented_stack_is_the_enforced_one():
    assert normalised(documented_layers()) == normalised(contract_layers())


def test_every_package_of_app_has_a_layer():
    placed = set().union(*normalised(contract_layers()))
    packages = {f"app.{p.parent.name}" for p in (ROOT / "app").glob("*/__init__.py")}
    assert sorted(packages - placed) == []
    assert sorted(placed - packages - {"scenes"}) == []
