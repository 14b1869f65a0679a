"""Exception types of the project.

Every error caused by bad input (a file, a config, a checkpoint) is raised as one of these, with the file and
the problem in the message, so the CLI can print one readable line instead of a stack trace from a parser.
"""

from __future__ import annotations

from pathlib import Path


class BM2CPError(Exception):
    """Base class of every error the project raises on purpose."""


class DataFormatError(BM2CPError):
    """A dataset file is missing, corrupt, truncated or holds values of the wrong shape or kind.

    Attributes:
        path: the offending file (or folder).
        problem: what is wrong with it, in words.
    """

    def __init__(self, path: str | Path, problem: str | None = None) -> None:
        if problem is None:
            # One message: how a DataLoader worker's error is re-raised in the main process, as the worker's
            # text "Caught ... Original Traceback ... bm2cp.errors.DataFormatError: PATH: PROBLEM".
            text = str(path).strip().splitlines()[-1] if str(path).strip() else ""
            text = text.split(f"{type(self).__module__}.{type(self).__qualname__}: ", 1)[-1]
            path, _, problem = text.partition(": ")
        self.path = Path(path)
        self.problem = problem
        super().__init__(f"{self.path}: {problem}")


class ConfigError(BM2CPError):
    """A config file or KEY=VALUE override has an unknown key, a wrong type or an invalid value."""


class CheckpointError(BM2CPError):
    """A checkpoint cannot be loaded into the model it was asked for (missing file, other model, bad keys)."""
