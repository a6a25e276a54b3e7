"""The one error type the CLI turns into a one-line message and exit code 2."""

from __future__ import annotations

import re
from pathlib import Path

_LINE_BREAKS = re.compile(r"\s*[\r\n]+\s*")


class InputError(Exception):
    """Bad input: names the file and says what is wrong with it.

    The problem is kept to one line: it often quotes a library's message (SQLite, YAML, OpenCV,
    onnxruntime), and those can span lines, which would break ``replay: error: <file>: <problem>``.
    """

    def __init__(self, path: str | Path, problem: str) -> None:
        self.path = str(path)
        self.problem = _LINE_BREAKS.sub(" ", problem).strip()
        super().__init__(f"{self.path}: {self.problem}")


class DamagedFrame(Exception):
    """One frame whose pixels do not decode: the reader skips it with a warning and goes on."""
