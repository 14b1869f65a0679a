"""Names that come from a dataset (DAIR ``data_info.json`` scenario names, OPV2V scenario folder names) and
may become path components: of pictures (``eval --viz``), of result and cache files.

:func:`check_name` is the one check: a name is a non-empty string of at most :data:`MAX_NAME` characters
without a path separator (``/``, ``\\``), ``..``, NUL or any other control character, and is not ``.``. The
readers refuse (and ``check-dataset`` reports) every other name, and writers that join a dataset name into a
path check it again, so a name can never lead a path out of its folder.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from bm2cp.errors import DataFormatError

#: Longest name accepted: a file-name component holds 255 bytes on every common file system.
MAX_NAME = 200
_SEPARATORS = {"/", "\\"} | {s for s in (os.sep, os.altsep) if s}


def name_problem(value: Any) -> str | None:
    """Why ``value`` cannot be a dataset name, or ``None`` when it can."""
    if not isinstance(value, str) or not value:
        return "must be a non-empty string"
    if len(value) > MAX_NAME:
        return f"is longer than {MAX_NAME} characters"
    if value == "." or ".." in value:
        return "holds '..' (or is '.'), which would lead a path out of its folder"
    if any(c in _SEPARATORS for c in value):
        return "holds a path separator ('/' or '\\\\')"
    if any(ord(c) < 32 or ord(c) == 127 for c in value):
        return "holds NUL or another control character"
    return None


def check_name(path: str | Path, value: Any, what: str) -> str:
    """``value`` when it is a safe dataset name (:func:`name_problem`), else DataFormatError on ``path``
    naming ``what``."""
    problem = name_problem(value)
    if problem is not None:
        shown = repr(value)[:80] if isinstance(value, str) else type(value).__name__
        raise DataFormatError(path, f"{what} {shown} {problem}")
    return value
