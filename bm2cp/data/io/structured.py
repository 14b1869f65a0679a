"""YAML and JSON: safe readers (OpenCDA's numpy tags decoded without unpickling), atomic writers, and the
value checks dataset readers use on what they parse."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from bm2cp.data.io.files import atomic_write_bytes, read_bytes
from bm2cp.errors import DataFormatError

_YAML_BASE = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_YAML_DUMPER = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


class _DatasetYamlLoader(_YAML_BASE):  # type: ignore[misc, valid-type]
    """Safe loader that also understands what OpenCDA's (unsafe) dumper leaves in OPV2V YAMLs.

    ``!!python/tuple`` becomes a list; numpy scalars (``!!python/object/apply:numpy...scalar`` with a dtype
    and raw bytes) are decoded from their bytes without importing or calling anything; every other
    ``!!python/...`` tag is an error. Floats written without a dot (``1e-05``) are read as floats, which
    YAML 1.1 resolvers otherwise read as strings.
    """


def _construct_python(loader: yaml.SafeLoader, suffix: str, node: yaml.Node) -> Any:
    if suffix == "tuple":
        return loader.construct_sequence(node, deep=True)
    if suffix.startswith("object/apply:numpy") and suffix.endswith(".dtype"):
        args = loader.construct_mapping(node, deep=True).get("args") if isinstance(node, yaml.MappingNode) \
            else loader.construct_sequence(node, deep=True)
        return np.dtype(str(args[0]))
    if suffix.startswith("object/apply:numpy") and suffix.endswith("multiarray.scalar"):
        args = loader.construct_sequence(node, deep=True) if isinstance(node, yaml.SequenceNode) \
            else loader.construct_mapping(node, deep=True).get("args")
        if not (isinstance(args, list) and len(args) == 2 and isinstance(args[0], np.dtype)
                and isinstance(args[1], (bytes, str))):
            raise yaml.constructor.ConstructorError(None, None, "malformed numpy scalar", node.start_mark)
        raw = args[1].encode("latin-1") if isinstance(args[1], str) else args[1]
        return np.frombuffer(raw, dtype=args[0], count=1)[0].item()
    raise yaml.constructor.ConstructorError(None, None, f"refusing unsafe tag !!python/{suffix}", node.start_mark)


_DatasetYamlLoader.add_multi_constructor("tag:yaml.org,2002:python/", _construct_python)
_DatasetYamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                   |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                   |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                   |[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+\.[0-9_]*
                   |[-+]?\.(?:inf|Inf|INF)
                   |\.(?:nan|NaN|NAN))$""", re.X),
    list("-+0123456789."))


def read_yaml(path: str | Path) -> dict:
    """Read a YAML mapping safely (see :class:`_DatasetYamlLoader`); an empty or non-mapping file is an error."""
    path = Path(path)
    text = read_bytes(path)
    try:
        data = yaml.load(text, Loader=_DatasetYamlLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1})" if mark is not None else ""
        raise DataFormatError(path, f"bad YAML{where}: {getattr(exc, 'problem', None) or exc}") from None
    except (ValueError, TypeError) as exc:
        raise DataFormatError(path, f"bad YAML value: {exc}") from None
    if not isinstance(data, dict):
        raise DataFormatError(path, f"YAML must hold a mapping, got {type(data).__name__}")
    return data


def read_json(path: str | Path) -> Any:
    """Read a JSON file (any top-level type)."""
    path = Path(path)
    text = read_bytes(path)
    try:
        return json.loads(text)
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise DataFormatError(path, f"bad JSON: {exc}") from None


def to_plain(data: Any) -> Any:
    """numpy arrays / scalars / tuples / paths -> plain Python lists, numbers and strings, recursively."""
    if isinstance(data, dict):
        return {(k.item() if isinstance(k, np.generic) else k): to_plain(v) for k, v in data.items()}
    if isinstance(data, (list, tuple)):
        return [to_plain(v) for v in data]
    if isinstance(data, np.ndarray):
        return data.tolist()
    if isinstance(data, np.generic):
        return data.item()
    if isinstance(data, Path):
        return str(data)
    return data


def write_yaml(path: str | Path, data: dict) -> None:
    """Write a mapping as block YAML (numpy values converted), atomically."""
    text = yaml.dump(to_plain(data), Dumper=_YAML_DUMPER, sort_keys=False, default_flow_style=None, width=120)
    atomic_write_bytes(Path(path), text.encode("utf-8"))


def write_json(path: str | Path, data: Any, *, indent: int | None = 2) -> None:
    """Write JSON (numpy values converted; NaN/inf refused), atomically."""
    text = json.dumps(to_plain(data), indent=indent, allow_nan=False)
    atomic_write_bytes(Path(path), text.encode("utf-8"))


def finite_array(path: str | Path, value: Any, shape: tuple[int, ...], what: str) -> np.ndarray:
    """``value`` as a float64 array of ``shape`` (any nesting with the right number of elements, e.g. DAIR's
    3x1 translations or 9-number ``cam_K``), all finite; otherwise DataFormatError naming ``what``."""
    if value is None:
        raise DataFormatError(path, f"{what} is missing")
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise DataFormatError(path, f"{what} is not a numeric array: {str(value)[:80]}") from None
    if arr.size != int(np.prod(shape)):
        raise DataFormatError(path, f"{what} must have shape {shape}, got {arr.shape}")
    if not np.isfinite(arr).all():
        raise DataFormatError(path, f"{what} holds a non-finite value")
    return arr.reshape(shape)


def require_key(path: str | Path, data: Any, key: str, where: str = "") -> Any:
    """``data[key]`` or a DataFormatError saying which key is missing (``where`` names the enclosing part)."""
    if not isinstance(data, dict):
        raise DataFormatError(path, f"{where or 'file'} must be a mapping, got {type(data).__name__}")
    if key not in data:
        raise DataFormatError(path, f"missing key '{key}'" + (f" in {where}" if where else ""))
    return data[key]
