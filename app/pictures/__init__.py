"""Pictures on disk (`files`: PNGs written atomically) and for people (`sheets`: strips, contact sheets)."""
