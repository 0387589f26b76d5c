"""The student's program of planet_program.py, written where a test wants it."""

from __future__ import annotations

import pytest
from planet_program import PLANET


@pytest.fixture
def planet_file(tmp_path):
    path = tmp_path / "planet.py"
    path.write_text(PLANET)
    return path
