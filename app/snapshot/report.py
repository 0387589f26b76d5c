"""The report people look at: for every failing snapshot the reference, the rendered picture and the
amplified difference side by side in one index.html (as pytest-mpl's summary shows them).

The pictures are written as each failure happens and index.html is rewritten with them, so an
interrupted run still leaves a complete report. A report left by an earlier run is removed file by
file from its manifest — never the folder wholesale, which could be anything the user named.
"""

from __future__ import annotations

import html
import json
import re
from dataclasses import dataclass
from pathlib import Path

MANIFEST = ".snapshot-report.json"
SHOWN_WIDTH = 240  # small framebuffers are enlarged to at least this many CSS pixels, unsmoothed


@dataclass(frozen=True)
class Entry:
    title: str
    message: str
    width: int
    pictures: tuple[tuple[str, str], ...]  # (caption, file name)


class Report:
    def __init__(self, folder: Path):
        self.folder = Path(folder)
        self.entries: list[Entry] = []
        self._files: list[str] = []
        self._cleaned = False

    @property
    def index(self) -> Path:
        return self.folder / "index.html"

    def add(self, title, message, rendered, reference=None, channel_tolerance=2, worst=None) -> Path:
        """One failure; `reference` None when there is none yet. Returns index.html's path."""
        from app.pictures.files import save_png
        from app.snapshot.difference import amplified_difference

        self._start()
        self.folder.mkdir(parents=True, exist_ok=True)
        slug = self._slug(title)
        pictures = []
        if reference is not None:
            pictures.append(("reference", reference))
        pictures.append(("rendered", rendered))
        if reference is not None and reference.shape == rendered.shape:
            pictures.append(
                ("difference", amplified_difference(reference, rendered, channel_tolerance, worst))
            )
        named = []
        for caption, image in pictures:
            name = f"{slug}.{caption}.png"
            save_png(image, self.folder / name)
            self._files.append(name)
            named.append((caption, name))
        self.entries.append(Entry(title, message, rendered.shape[1], tuple(named)))
        self._write_index()
        return self.index

    def finish(self) -> Path | None:
        """index.html's path when there were failures; otherwise any earlier report is cleared."""
        self._start()
        if not self.entries:
            (self.folder / MANIFEST).unlink(missing_ok=True)
            if self.folder.is_dir() and not any(self.folder.iterdir()):
                self.folder.rmdir()
            return None
        return self.index

    def _start(self) -> None:
        if self._cleaned:
            return
        self._cleaned = True
        manifest = self.folder / MANIFEST
        try:
            stale = json.loads(manifest.read_text())
        except (OSError, ValueError):
            stale = []
        for name in stale if isinstance(stale, list) else []:
            if isinstance(name, str) and "/" not in name and "\\" not in name:
                (self.folder / name).unlink(missing_ok=True)

    def _slug(self, title: str) -> str:
        base = re.sub(r"[^A-Za-z0-9._-]+", "-", title).strip("-.")[:120] or "snapshot"
        slug, n = base, 1
        while any(name.startswith(slug + ".") for name in self._files):
            n += 1
            slug = f"{base}-{n}"
        return slug

    def _write_index(self) -> None:
        from app.pictures.files import write_atomically

        self.folder.mkdir(parents=True, exist_ok=True)
        files = [*self._files, "index.html"]
        write_atomically(str(self.folder / MANIFEST), lambda s: s.write(json.dumps(files).encode()))
        page = render_index(self.entries)
        write_atomically(str(self.index), lambda s: s.write(page.encode()))


def render_index(entries: list[Entry]) -> str:
    cards = "\n".join(render_entry(entry) for entry in entries)
    count = f"{len(entries)} failing snapshot{'s' if len(entries) != 1 else ''}"
    return PAGE.format(count=count, cards=cards)


def render_entry(entry: Entry) -> str:
    shown = max(entry.width, min(SHOWN_WIDTH, entry.width * 8))
    # each picture takes up to `shown` pixels and shrinks with the window: the row stays side by side
    figures = "".join(
        f'<figure style="flex-basis: {shown}px"><a href="{html.escape(name)}"><img src="{html.escape(name)}" '
        f'alt="{caption}"></a><figcaption>{caption}</figcaption></figure>'
        for caption, name in entry.pictures
    )
    return (
        f'<section><h2>{html.escape(entry.title)}</h2><p class="message">{html.escape(entry.message)}</p>'
        f'<div class="row">{figures}</div></section>'
    )


PAGE = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Snapshot report: {count}</title>
<style>
body {{ font-family: sans-serif; margin: 1.5em; background: #f4f4f4; color: #222; }}
section {{ background: #fff; border-left: 6px solid #c33; margin: 0 0 1.5em; padding: 0.6em 1em; }}
h2 {{ font-size: 1.05em; margin: 0.2em 0; font-family: monospace; }}
.message {{ font-family: monospace; white-space: pre-wrap; margin: 0.3em 0 0.8em; }}
.row {{ display: flex; gap: 1em; align-items: flex-start; }}
figure {{ margin: 0; text-align: center; flex-grow: 0; flex-shrink: 1; min-width: 0; }}
img {{ width: 100%; height: auto; box-sizing: border-box; image-rendering: pixelated; border: 1px solid #999;
       background: repeating-conic-gradient(#ddd 0 25%, #fff 0 50%) 0 0 / 16px 16px; }}
.legend {{ color: #555; }}
</style></head>
<body>
<h1>Snapshot report: {count}</h1>
<p class="legend">Each row: the committed reference, what was rendered now, and their difference
amplified (the reference dimmed in grey; red to yellow: beyond the tolerance, by how much; blue: within
it; a white square rings the worst pixel). Click a picture for it at full size.</p>
{cards}
</body></html>
"""
