"""GL's error flag: the first error sticks until glGetError reads it, later ones are dropped."""

from __future__ import annotations

from app.enums import GL

GL_NO_ERROR = 0


class ErrorFlag:
    def __init__(self) -> None:
        self._code = GL_NO_ERROR
        self.last_message = ""

    def record(self, code_name: str, message: str = "") -> None:
        if self._code == GL_NO_ERROR:
            self._code = GL[code_name]
            self.last_message = message

    def take(self) -> int:
        code, self._code = self._code, GL_NO_ERROR
        return code
