"""GL's error flag: the first error sticks until glGetError reads it, later ones are dropped.

In the checked mode (`checked`, on for scenes and programs the CLI and the window run) a recorded
error raises `GLError` at once instead, naming the call and the user's line (docs/errors.md); the
call is ignored either way, as GL ignores it."""

from __future__ import annotations

from app.enums import GL
from app.enums.gl_error import GLError, user_call

GL_NO_ERROR = 0


class ErrorFlag:
    def __init__(self) -> None:
        self._code = GL_NO_ERROR
        self.last_message = ""
        self.checked = False

    def record(self, code_name: str, message: str = "") -> None:
        if self.checked:
            call, where = user_call(2)
            raise GLError(GL[code_name], call or message.split(" ")[0], message, where)
        if self._code == GL_NO_ERROR:
            self._code = GL[code_name]
            self.last_message = message

    def take(self) -> int:
        code, self._code = self._code, GL_NO_ERROR
        return code
