"""The array-draw cache (app/gl/array_draw_cache.py): found only while every source has its bytes,
least recently used entries dropped, oversized draws not kept."""

from __future__ import annotations

import numpy as np

import app.gl.array_draw_cache as cache_module
from app.gl.array_draw_cache import ArrayDrawCache, Built, same_bytes


def _built() -> Built:
    return Built(np.zeros((3, 7), np.float32), None)


def test_found_while_the_bytes_are_unchanged():
    source = np.arange(12, dtype=np.float32)
    cache = ArrayDrawCache()
    value = _built()
    cache.store("k", [source.view(np.uint8)], value)
    assert cache.find("k", [source.view(np.uint8)]) is value
    assert value.hits == 1
    source[5] = -1.0  # changed in place
    assert cache.find("k", [source.view(np.uint8)]) is None
    assert cache.find("k", [source.view(np.uint8)]) is None  # the stale entry is gone


def test_same_bytes_at_every_length_and_offset():
    raw = np.arange(40, dtype=np.uint8)
    for start in range(3):
        for stop in (start + 7, start + 16, 40):
            a, b = raw[start:stop], raw[start:stop].copy()
            assert same_bytes(a, b)
            b[-1] ^= 1
            assert not same_bytes(a, b)
    assert not same_bytes(raw[:8], raw[:9])


def test_least_recently_used_dropped_and_large_draws_not_kept(monkeypatch):
    cache = ArrayDrawCache(entries=2)
    sources = [np.zeros(8, np.uint8)]
    for key in "abc":
        cache.store(key, sources, _built())
    assert cache.find("a", sources) is None
    assert cache.find("b", sources) is not None and cache.find("c", sources) is not None
    monkeypatch.setattr(cache_module, "MAX_BYTES", 4)
    cache.store("d", sources, _built())
    assert cache.find("d", sources) is None
