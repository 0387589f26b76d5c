"""shared_contexts(): many renders on one context give the same pictures as a fresh context each,
in any order, and the context is released when the scope ends."""

from __future__ import annotations

import numpy as np

from app.context import open_core
from app.context.shared import shared_contexts, sharing
from app.scene.headless import render_scene
from scenes import all_scenes

NAMES = ("gl-belys", "raster-copy", "lighting-terms", "arcball")


def test_renders_on_one_context_match_fresh_contexts():
    scenes = all_scenes()
    fresh = {name: render_scene(scenes[name](), (48, 36)) for name in NAMES}
    with shared_contexts():
        first = open_core("auto")
        for name in (*NAMES, *reversed(NAMES)):
            assert np.array_equal(render_scene(scenes[name](), (48, 36)), fresh[name]), name
        assert open_core("auto").ctx is first.ctx  # one context lent to all
    assert not sharing()


def test_the_scope_releases_its_context_and_nests():
    with shared_contexts():
        with shared_contexts():
            inner = open_core("auto")
            inner.release()  # a lent context's release leaves it open
        assert open_core("auto").ctx is inner.ctx  # the outer scope still holds it
        assert type(inner.ctx.mglo).__name__ == "Context"
    assert type(inner.ctx.mglo).__name__ == "InvalidObject"  # released with the outer scope
