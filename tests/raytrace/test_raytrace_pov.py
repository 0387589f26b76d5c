"""POV-Ray 3.7 renders our export of an opaque shipped scene like our tracer does (PSNR >= 30 dB).

The residue is at silhouettes and shadow borders, where POV-Ray's intersection tolerances and its
own ε differ from ours by a pixel here and there; shading itself is term for term the same."""

from __future__ import annotations

import shutil

import pytest

from app.oracle.metrics import compare
from app.raytrace.cpu import render_cpu, to_uint8
from app.raytrace.pov import export_pov
from app.raytrace.povray import render_povray
from app.raytrace.scene_file import load_scene


@pytest.fixture(autouse=True)
def povray_is_installed():
    # make test installs povray; a missing one is a failure, never a silently skipped comparison.
    assert shutil.which("povray"), "povray is not installed (make test installs it: apt-get install povray)"


def test_opaque_scene_matches_povray():
    scene = load_scene("scenes/raytrace/lecture.toml").with_overrides(size=(160, 120))
    text, warnings = export_pov(scene)
    assert warnings == []  # exact by construction for this scene
    ours = to_uint8(render_cpu(scene, progress=False)[0])
    theirs, _ = render_povray(scene)
    figure = compare(ours, theirs, flip=False)["psnr"]
    print(f"lecture.toml 160x120: PSNR {figure:.1f} dB against POV-Ray 3.7")
    assert figure >= 30.0


def test_inexact_features_are_commented_and_listed():
    scene = load_scene("scenes/raytrace/whitted.toml")
    text, warnings = export_pov(scene)
    assert any("transparent" in w for w in warnings)
    assert text.count("// not exact:") == len(warnings)
