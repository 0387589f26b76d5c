"""Recordings for slides: numbered screenshots, and animations as GIF (Pillow) or MP4 (imageio-ffmpeg).

`numbered_path(folder, scene)` is the next free `datorgrafik-<scene>-NNN.<ext>`, so F12 never
overwrites an earlier picture. `Animation` collects frames and writes them as one file when closed:
an MP4 is streamed to ffmpeg as the frames come (any length); a GIF is kept in memory until it is
written, so a window recording stops itself at `GIF_MEMORY` bytes of frames and says so. Either is
written beside its final name and renamed into place, so a failure leaves no half-written file.
"""

from __future__ import annotations

import os
import re
import threading

import numpy as np

from app.pictures.files import WriteError, write_atomically

FORMATS = (".gif", ".mp4")
GIF_MEMORY = 1_500_000_000  # about 8 s of 1920x1080 at 30 frames a second


def mp4_available() -> bool:
    try:
        import imageio_ffmpeg  # noqa: F401
    except ImportError:
        return False
    return True


def numbered_path(folder: str, scene: str, extension: str = ".png") -> str:
    """The first `datorgrafik-<scene>-NNN<extension>` in `folder` above every number already used."""
    safe = re.sub(r"[^A-Za-z0-9_.-]+", "-", scene).strip("-") or "scene"
    pattern = re.compile(rf"datorgrafik-{re.escape(safe)}-(\d+)\.[A-Za-z0-9]+$")
    used = [int(m.group(1)) for m in map(pattern.match, os.listdir(folder or ".")) if m]
    number = max(used, default=0) + 1
    return os.path.join(folder, f"datorgrafik-{safe}-{number:03d}{extension}")


class Animation:
    """Frames (RGBA or RGB uint8, row 0 at the top, all one size) into `path` at `fps`."""

    def __init__(self, path: str, fps: float) -> None:
        extension = os.path.splitext(path)[1].lower()
        if extension not in FORMATS:
            raise WriteError(f"cannot write {path!r}: an animation is a .gif or an .mp4")
        if extension == ".mp4" and not mp4_available():
            raise WriteError(f"cannot write {path!r}: MP4 needs imageio-ffmpeg (pip install imageio-ffmpeg)")
        self.path, self.fps, self.extension = path, float(fps), extension
        self.frames: list = []
        self.count = 0
        self.bytes = 0
        self._writer = None
        self._temporary = None
        self._size = None

    @property
    def full(self) -> bool:
        return self.extension == ".gif" and self.bytes >= GIF_MEMORY

    def add(self, frame: np.ndarray) -> None:
        rgb = np.ascontiguousarray(frame[..., :3])
        size = (rgb.shape[1], rgb.shape[0])
        if self._size is None:
            self._size = size
        elif size != self._size:
            # A resized window: keep the animation's size (centre crop or pad), a video has one.
            rgb = fit(rgb, self._size)
        self.count += 1
        if self.extension == ".mp4":
            self._stream(rgb)
        else:
            from PIL import Image

            self.frames.append(Image.fromarray(rgb))
            self.bytes += rgb.nbytes

    def _stream(self, rgb: np.ndarray) -> None:
        if self._writer is None:
            import imageio_ffmpeg

            folder = os.path.dirname(os.path.abspath(self.path))
            self._temporary = os.path.join(folder, f".{os.path.basename(self.path)}.partial.mp4")
            width, height = self._size
            self._writer = imageio_ffmpeg.write_frames(
                self._temporary,
                (width + width % 2, height + height % 2),
                fps=self.fps,
                macro_block_size=1,
                quality=8,
                ffmpeg_log_level="error",
            )
            self._writer.send(None)
        # yuv420p needs even sides: an odd one gets its last row or column once more.
        pad = ((0, rgb.shape[0] % 2), (0, rgb.shape[1] % 2), (0, 0))
        self._writer.send(np.ascontiguousarray(np.pad(rgb, pad, mode="edge")))

    def close(self) -> None:
        """Write the file (GIF) or finish the stream (MP4); an empty animation writes nothing."""
        if self.count == 0:
            return
        if self.extension == ".mp4":
            self._writer.close()
            try:
                os.replace(self._temporary, self.path)
            except OSError as exc:
                raise WriteError(f"cannot write {self.path!r}: {exc.strerror or exc}") from None
            return
        first, *rest = self.frames
        duration = max(int(round(1000.0 / self.fps)), 10)  # GIF counts in hundredths; browsers floor at 10 ms

        def write(stream) -> None:
            first.save(stream, format="GIF", save_all=True, append_images=rest, duration=duration, loop=0)

        write_atomically(self.path, write)
        self.frames = []

    def close_in_background(self, done) -> threading.Thread:
        """Write without holding up the window (a long GIF takes seconds); `done(message)` after."""

        def work() -> None:
            try:
                self.close()
                done(f"wrote {self.path} ({self.count} frames, {self.fps:g} fps)")
            except WriteError as exc:
                done(str(exc))

        thread = threading.Thread(target=work, name="write-recording", daemon=False)
        thread.start()
        return thread


def fit(rgb: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """`rgb` centred in a black picture of `size` (cropped where larger)."""
    width, height = size
    out = np.zeros((height, width, 3), np.uint8)
    h, w = min(height, rgb.shape[0]), min(width, rgb.shape[1])
    sy, sx = (rgb.shape[0] - h) // 2, (rgb.shape[1] - w) // 2
    dy, dx = (height - h) // 2, (width - w) // 2
    out[dy : dy + h, dx : dx + w] = rgb[sy : sy + h, sx : sx + w]
    return out
