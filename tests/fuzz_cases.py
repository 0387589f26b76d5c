"""What the property tests (Hypothesis) share: one settings profile that keeps them cheap, and a
count of the cases each run tries, printed in pytest's terminal summary (tests/conftest.py)."""

from __future__ import annotations

import os
from collections import Counter

from hypothesis import HealthCheck, settings

TRIED: Counter[str] = Counter()


def tried(kind: str) -> None:
    """Called once per generated case: the summary line says how many of each kind a run tried."""
    TRIED[kind] += 1


def cheap(examples: int):
    """Bounded examples, no deadline (2 shared cores make timings noisy; a hang is caught by the
    subprocess timeouts and the suite's own), no shrinking budget beyond the default.
    DATORGRAFIK_FUZZ_SCALE=N tries N times as many cases (a deeper search, outside the suite's time)."""
    scale = max(1, int(os.environ.get("DATORGRAFIK_FUZZ_SCALE", "1")))
    return settings(
        max_examples=examples * scale,
        deadline=None,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
    )
