"""F12 and Ctrl+R: what the window shows, as pictures and animations for slides.

F12 writes `--screenshot FILE` when one was given, else the next numbered
`datorgrafik-<scene>-NNN.png` in `--out DIR`. Ctrl+R starts a recording into the next numbered
`.gif` (or `.mp4`, `--record-format`), capturing the composed window — what the audience sees —
at `RECORD_FPS`; Ctrl+R again stops it, and the file is written in the background so the window
does not stall. Both read the window's back buffer after the frame is composed, before the swap.
"""

from __future__ import annotations

import os
import sys
import time

import glfw
import numpy as np

from app.pictures.files import WriteError
from app.scene.recorder import Animation, numbered_path

RECORD_FPS = {".gif": 15.0, ".mp4": 30.0}


class WindowRecording:
    def init_recording(self) -> None:
        self.screenshot_pending = False
        self.recording: Animation | None = None
        self.recorded_at = 0.0
        self.writers = []  # recordings still being written when the window closes

    def read_screen(self) -> np.ndarray:
        ctx = self.core.ctx
        width, height = glfw.get_framebuffer_size(self.window)  # the screen's own size is its first
        data = ctx.screen.read(viewport=(0, 0, width, height), components=4, alignment=1)
        return np.frombuffer(data, np.uint8).reshape(height, width, 4)[::-1]

    def after_frame(self) -> None:
        if self.screenshot_pending:
            self.screenshot_pending = False
            self.save_screenshot()
        if self.recording is not None:
            now = time.perf_counter()
            if now - self.recorded_at >= 1.0 / self.recording.fps:
                self.recorded_at = now
                self.recording.add(self.read_screen())
                if self.recording.full:
                    self.say("the recording is as long as memory allows: stopped")
                    self.toggle_recording()

    def save_screenshot(self) -> None:
        """The window's back buffer right after composing: exactly what the next swap shows."""
        from app.pictures.files import save_png

        path = self.options.screenshot or numbered_path(self.options.out, self.scene.name)
        try:
            save_png(np.ascontiguousarray(self.read_screen()), path)
        except WriteError as exc:
            self.say(str(exc))
            return
        self.say(f"saved {path}")

    def toggle_recording(self) -> None:
        if self.recording is None:
            extension = self.options.record_format
            path = numbered_path(self.options.out, self.scene.name, extension)
            try:
                self.recording = Animation(path, RECORD_FPS[extension])
            except WriteError as exc:
                self.say(str(exc))
                return
            self.recorded_at = 0.0
            self.say(f"recording {path} (Ctrl+R stops)")
            return
        recording, self.recording = self.recording, None
        if recording.count == 0:
            self.say("recording stopped before a frame: nothing written")
            return
        self.say(f"writing {recording.path} ({recording.count} frames)")
        self.writers.append(recording.close_in_background(self.say_later))

    def say_later(self, text: str) -> None:
        # From the writing thread: the terminal at once, the window at its next frame.
        self.message = (text, time.perf_counter())
        print(text, file=sys.stderr, flush=True)

    def recording_name(self) -> str:
        return os.path.basename(self.recording.path) if self.recording is not None else ""

    def finish_recording(self) -> None:
        """Closing the window ends a recording as Ctrl+R would, and waits for every file."""
        if self.recording is not None:
            self.toggle_recording()
        for thread in self.writers:
            thread.join()
