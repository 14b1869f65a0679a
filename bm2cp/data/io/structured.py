"""YAML and JSON: safe readers (OpenCDA's numpy tags decoded without unpickling), atomic writers, and the
value checks dataset readers use on what they parse."""

from __future__ import annotations

import json
import re
import reprlib
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from bm2cp.data.io.files import atomic_write_bytes, read_bytes
from bm2cp.errors import DataFormatError

_YAML_BASE = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_YAML_DUMPER_BASE = getattr(yaml, "CSafeDumper", yaml.SafeDumper)


class _DatasetYamlDumper(_YAML_DUMPER_BASE):  # type: ignore[misc, valid-type]
    """Safe dumper that quotes every string :class:`_DatasetYamlLoader` would read as a float (``"1e5"``), so
    what is written reads back as it was."""


_YAML_DUMPER = _DatasetYamlDumper
#: Most nodes a YAML document may hold once its aliases are expanded. An OPV2V frame YAML holds a few thousand
#: (a few hundred vehicles of ~25 nodes); a 10 KB "billion laughs" alias bomb expands to billions, which numpy,
#: str() or any walk of the value would pay for in time and memory.
MAX_YAML_NODES = 1_000_000
#: Deepest nesting accepted (OPV2V frames nest 4 levels: vehicles / id / key / list); the constructor recurses.
MAX_YAML_DEPTH = 64
_REPR = reprlib.Repr()
_REPR.maxlevel, _REPR.maxlist, _REPR.maxtuple, _REPR.maxdict = 3, 4, 4, 4
_REPR.maxstring, _REPR.maxlong, _REPR.maxother = 40, 40, 40


class _DatasetYamlLoader(_YAML_BASE):  # type: ignore[misc, valid-type]
    """Safe loader that also understands what OpenCDA's (unsafe) dumper leaves in OPV2V YAMLs.

    ``!!python/tuple`` becomes a list; numpy scalars (``!!python/object/apply:numpy...scalar`` with a dtype
    and raw bytes) are decoded from their bytes without importing or calling anything; every other
    ``!!python/...`` tag is an error. Floats written without a dot (``1e-05``) are read as floats, which
    YAML 1.1 resolvers otherwise read as strings.

    A mapping that holds the same key twice (two ``lidar_pose``, the same vehicle id twice under
    ``vehicles``) is an error naming the key and both lines; PyYAML otherwise keeps the last one silently.
    Keys a ``<<`` merge brings in may be overridden by the mapping's own keys, as YAML's merge defines.
    """

    def construct_mapping(self, node: yaml.Node, deep: bool = False) -> dict:
        if isinstance(node, yaml.MappingNode):
            _refuse_duplicate_keys(self, node)
        return super().construct_mapping(node, deep=deep)


def _construct_python(loader: yaml.SafeLoader, suffix: str, node: yaml.Node) -> Any:
    if suffix == "tuple":
        return loader.construct_sequence(node, deep=True)
    if suffix.startswith("object/apply:numpy") and suffix.endswith(".dtype"):
        args = loader.construct_mapping(node, deep=True).get("args") if isinstance(node, yaml.MappingNode) \
            else loader.construct_sequence(node, deep=True)
        if not (isinstance(args, list) and args and isinstance(args[0], str)):
            raise yaml.constructor.ConstructorError(None, None, "malformed numpy dtype", node.start_mark)
        return np.dtype(args[0])
    if suffix.startswith("object/apply:numpy") and suffix.endswith("multiarray.scalar"):
        args = loader.construct_sequence(node, deep=True) if isinstance(node, yaml.SequenceNode) \
            else loader.construct_mapping(node, deep=True).get("args")
        if not (isinstance(args, list) and len(args) == 2 and isinstance(args[0], np.dtype)
                and isinstance(args[1], (bytes, str))):
            raise yaml.constructor.ConstructorError(None, None, "malformed numpy scalar", node.start_mark)
        raw = args[1].encode("latin-1") if isinstance(args[1], str) else args[1]
        return np.frombuffer(raw, dtype=args[0], count=1)[0].item()
    raise yaml.constructor.ConstructorError(None, None, f"refusing unsafe tag !!python/{suffix}", node.start_mark)


def _refuse_duplicate_keys(loader: yaml.SafeLoader, node: yaml.MappingNode) -> None:
    """ConstructorError at the second occurrence of a key among ``node``'s own keys (merge keys excluded)."""
    seen: dict[Any, yaml.Node] = {}
    for knode, _ in node.value:
        if knode.tag == "tag:yaml.org,2002:merge":
            continue
        key = loader.construct_object(knode, deep=True)
        try:
            first = seen.setdefault(key, knode)
        except TypeError:  # an unhashable key: SafeConstructor refuses it with its own message
            continue
        if first is not knode:
            raise yaml.constructor.ConstructorError(
                "while constructing a mapping", node.start_mark,
                f"found duplicate key {short_repr(key)} (first at line {first.start_mark.line + 1})",
                knode.start_mark)


_DatasetYamlLoader.add_multi_constructor("tag:yaml.org,2002:python/", _construct_python)
_FLOAT_PATTERN = re.compile(r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                   |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
                   |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
                   |[-+]?[0-9][0-9_]*(?::[0-5]?[0-9])+\.[0-9_]*
                   |[-+]?\.(?:inf|Inf|INF)
                   |\.(?:nan|NaN|NAN))$""", re.X)

for _cls in (_DatasetYamlLoader, _DatasetYamlDumper):
    _cls.add_implicit_resolver("tag:yaml.org,2002:float", _FLOAT_PATTERN, list("-+0123456789."))


def short_repr(value: Any) -> str:
    """A bounded repr for error messages: a few items per level, a few levels, long strings and ints clipped,
    so a huge (or alias-expanded) value is never turned into text in full."""
    return _one_line(_REPR.repr(value), 120)


def yaml_problem(exc: yaml.YAMLError) -> str:
    """One line for a PyYAML error: ``bad YAML at line L, column C: problem (context)`` (PyYAML's own message
    spans several lines and repeats the stream name)."""
    if isinstance(exc, yaml.reader.ReaderError):
        char = exc.character if isinstance(exc.character, int) else ord(exc.character or "\0")
        return f"bad YAML at byte {exc.position}: {exc.reason} (character #x{char:04x})"
    cmark = getattr(exc, "context_mark", None)
    mark = getattr(exc, "problem_mark", None) or cmark
    problem, context = getattr(exc, "problem", None), getattr(exc, "context", None)
    text = str(problem or context or exc)
    if problem and context:
        elsewhere = cmark is not None and (cmark.line, cmark.column) != (mark.line, mark.column)
        text += f" ({context}" + (f" at line {cmark.line + 1}, column {cmark.column + 1})" if elsewhere else ")")
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
    return f"bad YAML{where}: {_one_line(text)}"


def _one_line(text: str, limit: int = 200) -> str:
    text = " ".join(text.split())
    return text if len(text) <= limit else text[:limit] + "..."


def _mark(node: yaml.Node) -> str:
    return f"line {node.start_mark.line + 1}, column {node.start_mark.column + 1}"


def _check_expansion(path: Path, root: yaml.Node) -> None:
    """Refuse a composed document whose aliases expand it beyond :data:`MAX_YAML_NODES` nodes, that nests
    deeper than :data:`MAX_YAML_DEPTH` or that contains itself. Each distinct node is visited once (sizes are
    memoised), so the check costs the size of the text, not of the expansion."""
    sizes: dict[int, int] = {}
    open_nodes: set[int] = set()

    def walk(node: yaml.Node, depth: int, key: str) -> int:
        if isinstance(node, yaml.ScalarNode):
            return 1
        ident = id(node)
        if ident in sizes:
            return sizes[ident]
        where = f" (under key {key})" if key else ""
        if ident in open_nodes:
            raise DataFormatError(path, f"bad YAML at {_mark(node)}{where}: an alias refers to a value that "
                                        "contains it (a recursive value)")
        if depth > MAX_YAML_DEPTH:
            raise DataFormatError(path, f"bad YAML at {_mark(node)}{where}: nested deeper than {MAX_YAML_DEPTH} "
                                        "levels")
        open_nodes.add(ident)
        pairs = node.value if isinstance(node, yaml.MappingNode) else [(None, v) for v in node.value]
        total = 1
        for knode, vnode in pairs:
            child_key = key
            if knode is not None:
                total += walk(knode, depth + 1, key)
                label = _one_line(str(knode.value), 40) if isinstance(knode, yaml.ScalarNode) else "?"
                child_key = f"{key}.{label}" if key else label
            total += walk(vnode, depth + 1, child_key)
            if total > MAX_YAML_NODES:
                raise DataFormatError(path, f"bad YAML at {_mark(node)}{where}: its aliases expand to more than "
                                            f"{MAX_YAML_NODES:,} values (an alias bomb); refused")
        open_nodes.discard(ident)
        sizes[ident] = total
        return total

    walk(root, 0, "")


def read_yaml(path: str | Path) -> dict:
    """Read a YAML mapping safely (see :class:`_DatasetYamlLoader`); an empty or non-mapping file, an alias bomb
    or a too deep nesting is an error (one line naming the file, the line and column)."""
    path = Path(path)
    text = read_bytes(path, "yaml")
    loader = _DatasetYamlLoader(text)
    try:
        node = loader.get_single_node()
        if node is not None:
            _check_expansion(path, node)  # before anything walks the value (constructor, numpy, str())
        data = loader.construct_document(node) if node is not None else None
    except yaml.YAMLError as exc:
        raise DataFormatError(path, yaml_problem(exc)) from None
    except (ValueError, TypeError, OverflowError) as exc:
        raise DataFormatError(path, f"bad YAML value: {_one_line(str(exc))}") from None
    except (AttributeError, KeyError) as exc:  # PyYAML's constructors on explicit tags whose value does not fit
        # them (`!!timestamp x`, `!!bool maybe`)
        raise DataFormatError(path, f"bad YAML value ({type(exc).__name__}: {_one_line(str(exc))})") from None
    finally:
        loader.dispose()
    if not isinstance(data, dict):
        raise DataFormatError(path, f"YAML must hold a mapping, got {type(data).__name__}")
    return data


def read_json(path: str | Path) -> Any:
    """Read a JSON file (any top-level type); a syntax error, non-UTF-8 text, an integer of more digits than
    Python converts, or a too deep nesting is a DataFormatError."""
    path = Path(path)
    text = read_bytes(path, "json")
    try:
        return json.loads(text)
    except (ValueError, UnicodeDecodeError) as exc:  # JSONDecodeError is a ValueError, so is the digit limit
        raise DataFormatError(path, f"bad JSON: {_one_line(str(exc))}") from None
    except RecursionError:
        raise DataFormatError(path, "bad JSON: nested too deeply") from None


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


def finite_array(path: str | Path, value: Any, shape: tuple[int, ...], what: str, *,
                 bound: float | None = None) -> np.ndarray:
    """``value`` as a float64 array of ``shape`` (any nesting with the right number of elements, e.g. DAIR's
    3x1 translations or 9-number ``cam_K``), all finite and, with ``bound``, all within ``[-bound, bound]``
    (the caller states why that bound is plausible); otherwise DataFormatError naming ``what``.

    The value is walked with a budget before numpy sees it, so a huge (e.g. alias-expanded) list costs nothing,
    and an integer beyond float64 is a clear error rather than numpy's OverflowError.
    """
    if value is None:
        raise DataFormatError(path, f"{what} is missing")
    size = int(np.prod(shape))
    _check_numbers(path, value, shape, size, what)
    try:
        arr = np.asarray(value, dtype=np.float64)
    except OverflowError:
        raise DataFormatError(path, f"{what} holds a number beyond float64") from None
    except (TypeError, ValueError):
        raise DataFormatError(path, f"{what} is not a numeric array: {short_repr(value)}") from None
    if arr.size != size:
        raise DataFormatError(path, f"{what} must have shape {shape}, got {arr.shape}")
    if not np.isfinite(arr).all():
        raise DataFormatError(path, f"{what} holds a non-finite value")
    if bound is not None and np.abs(arr).max(initial=0.0) > bound:
        worst = float(arr.flat[int(np.abs(arr).argmax())])
        raise DataFormatError(path, f"{what} holds {worst:.6g}, beyond the plausible range +-{bound:g}")
    return arr.reshape(shape)


def _check_numbers(path: str | Path, value: Any, shape: tuple[int, ...], size: int, what: str) -> None:
    """Walk ``value`` (lists / tuples / arrays of numbers) with a budget of a few items per expected number;
    refuse more numbers than ``size``, booleans, and integers too long for float64, without converting them."""
    budget = 4 * size + 16  # nesting lists (DAIR's [[x], [y], [z]]) count too
    count = 0
    stack = [value]
    while stack:
        item = stack.pop()
        budget -= 1
        if budget < 0:
            raise DataFormatError(path, f"{what} must have shape {shape}, got a larger value")
        if isinstance(item, (list, tuple)):
            stack.extend(item)
        elif isinstance(item, np.ndarray):
            if item.size > size:
                raise DataFormatError(path, f"{what} must have shape {shape}, got {item.shape}")
            count += item.size
        elif isinstance(item, (bool, np.bool_)):
            raise DataFormatError(path, f"{what} holds {item!r} where a number is expected")
        elif isinstance(item, int) and item.bit_length() > 1000:  # float64 ends near 2**1024
            digits = int(item.bit_length() * 0.30103) + 1  # log10(2): str() itself refuses > 4300 digits
            raise DataFormatError(path, f"{what} holds an integer of about {digits} digits, beyond float64")
        else:
            count += 1
        if count > size:
            raise DataFormatError(path, f"{what} must have shape {shape}, got more than {size} numbers")


def require_key(path: str | Path, data: Any, key: str, where: str = "") -> Any:
    """``data[key]`` or a DataFormatError saying which key is missing (``where`` names the enclosing part)."""
    if not isinstance(data, dict):
        raise DataFormatError(path, f"{where or 'file'} must be a mapping, got {type(data).__name__}")
    if key not in data:
        raise DataFormatError(path, f"missing key '{key}'" + (f" in {where}" if where else ""))
    return data[key]
