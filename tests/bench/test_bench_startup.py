"""bench startup: each row in app/bench/harness.py's schema, the floor and the application timed as
two spans of one interpreter (what a case imports lands in its own span, not the floor's), and the
README's table made from the rows."""

from __future__ import annotations

from app.bench.startup import FLOOR, bench_startup
from app.cli.readme_blocks import startup_table


def test_a_case_is_timed_apart_from_the_floor():
    (result,) = bench_startup(
        repeats=1, warmup=0, cases={"a quarter second": "import time; time.sleep(0.25)"}
    )
    assert result["reference"] == "floor" and set(result["ms"]) == {"floor", "application"}
    assert result["ms"]["application"] >= 250.0
    assert result["cpu_ms"]["application"] < 100.0  # sleeping takes no CPU time
    assert result["ms"]["floor"] > 0.0 and result["cpu_ms"]["floor"] > 0.0
    assert result["meets_target"] is False  # 250 ms is over the 150 ms target
    assert "import time" in result["imports"] and "numpy" in FLOOR


def test_the_readme_table_has_a_row_per_case():
    rows = bench_startup(repeats=1, warmup=0, cases={"nothing": "pass", "json": "import json"})
    table = startup_table(rows).splitlines()
    assert len(table) == 4 and table[2].startswith("| nothing |") and table[3].startswith("| json |")
    assert all(line.endswith("ms: met |") for line in table[2:])
