"""The application's own scenes, each at its example parameter sets, against the committed PNGs in
snapshots/ beside this file — through the gl_snapshot plugin (app/snapshot/plugin.py), on EGL and on
OSMesa against the same reference: both backends must draw the same picture.

References are regenerated only by `make snapshots` (pytest --update-snapshots) and reviewed as
pictures; a failure writes the reference, the rendered picture and their difference to
snapshot-report/index.html."""

from __future__ import annotations

import pytest

from scenes import all_scenes


def snapshot_name(scene: str, values: dict) -> str:
    suffix = "".join(f"_{k}-{v}" for k, v in sorted(values.items())).replace(",", "-").replace(" ", "")
    return f"{scene}{suffix}"


CASES = [(name, values) for name, cls in all_scenes().items() for values in cls.examples]


@pytest.mark.parametrize("backend", ["egl", "osmesa"])
@pytest.mark.parametrize(("scene", "values"), CASES, ids=[snapshot_name(n, v) for n, v in CASES])
def test_scene_matches_snapshot(gl_snapshot, scene, values, backend):
    gl_snapshot.check(scene, name=snapshot_name(scene, values), set=values, backend=backend)
