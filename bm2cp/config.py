"""Dataclass configs from YAML, with strict checking and ``KEY=VALUE`` overrides.

``load_config(cls, path, overrides)`` reads a YAML mapping into the (nested) dataclass ``cls``: an unknown key
or a value of the wrong type raises :class:`ConfigError` naming the key and the file. Fields whose name ends in
``_path`` or ``_dir`` are resolved relative to the config file's folder. ``dump_config`` writes the resolved
config (e.g. into a run folder) so that a run can be reproduced from it alone.

Value ranges are declared on the fields themselves: ``x: float = ranged(0.5, ge=0, le=1)`` (a
:class:`Range` in the field's ``metadata["range"]``). The loader checks every given value against its field's
range (each item of a list / tuple, each value of a mapping; ``None`` switches an optional setting off and is
not checked) before the dataclass is built, and an out-of-range value raises :class:`ConfigError` naming the
key and the file. ``__post_init__`` keeps only the checks that relate several fields.
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import math
import re
import reprlib
import types
import typing
from pathlib import Path
from typing import Any, TypeVar

import yaml

from bm2cp.data.io.files import atomic_write_bytes, read_regular
from bm2cp.errors import ConfigError

T = TypeVar("T")

#: Integers must fit a signed 64-bit value: seeds, counts and ids end up in torch / NumPy int64 tensors.
_INT64 = 2**63
#: Bounds of what a config may hold. The packaged configs have a few hundred values, at most 6 levels deep and
#: a few KB; these limits refuse YAML alias bombs (``&a [*a, *a, ...]``, a few KB that expand to billions of
#: values) and deep nesting before anything walks the data.
MAX_VALUES = 100_000
MAX_DEPTH = 32
MAX_TEXT = 1 << 20  # characters of a config file or of one KEY=VALUE override
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml: fast, and refuses deep nesting itself
_REPR = reprlib.Repr()  # bounded: at most a few items per level and 3 levels (keyword arguments need 3.12)
_REPR.maxlevel, _REPR.maxlist, _REPR.maxdict, _REPR.maxstring, _REPR.maxother = 3, 6, 6, 60, 60


_EXPONENT_FLOAT = re.compile(r"[-+]?[0-9][0-9_]*(?:\.[0-9_]*)?[eE][-+]?[0-9]+")


def _is_path_field(name: str) -> bool:
    return name.endswith("_path") or name.endswith("_dir") or name == "root"


def _coerce(value: Any, tp: Any, where: str) -> Any:
    origin = typing.get_origin(tp)
    args = typing.get_args(tp)
    if tp is Any:
        return value
    if origin in (typing.Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        errors = []
        for arg in args:
            if arg is type(None):
                continue
            try:
                return _coerce(value, arg, where)
            except ConfigError as exc:
                errors.append(str(exc))
        raise ConfigError(errors[0] if errors else f"{where}: invalid value {short_repr(value)}")
    if origin is typing.Literal:
        if value not in args:
            raise ConfigError(f"{where}: {short_repr(value)} is not one of {list(args)}")
        return value
    if dataclasses.is_dataclass(tp):
        if isinstance(value, tp):
            return value
        if not isinstance(value, dict):
            raise ConfigError(f"{where}: expected a mapping for {tp.__name__}, got {type(value).__name__}")
        return _from_dict(tp, value, where)
    if origin in (list, tuple):
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{where}: expected a list, got {type(value).__name__} {short_repr(value)}")
        if origin is tuple and args and args[-1] is not Ellipsis:
            if len(args) != len(value):
                raise ConfigError(f"{where}: expected {len(args)} items, got {len(value)}")
            return tuple(_coerce(v, a, f"{where}[{i}]") for i, (v, a) in enumerate(zip(value, args)))
        item = args[0] if args else Any
        out = [_coerce(v, item, f"{where}[{i}]") for i, v in enumerate(value)]
        return tuple(out) if origin is tuple else out
    if origin is dict:
        if not isinstance(value, dict):
            raise ConfigError(f"{where}: expected a mapping, got {type(value).__name__}")
        kt, vt = args if args else (Any, Any)
        return {_coerce(k, kt, where): _coerce(v, vt, f"{where}.{k}") for k, v in value.items()}
    if tp is bool:
        if isinstance(value, bool):
            return value
        raise ConfigError(f"{where}: expected true/false, got {short_repr(value)}")
    if tp is int:
        if isinstance(value, int) and not isinstance(value, bool):
            if not -_INT64 <= value < _INT64:
                raise ConfigError(f"{where}: {short_repr(value)} does not fit a 64-bit integer")
            return value
        raise ConfigError(f"{where}: expected an integer, got {short_repr(value)}")
    if tp is float:
        if isinstance(value, str) and _EXPONENT_FLOAT.fullmatch(value.strip()):
            # YAML 1.1 reads `1e-3` (no dot) as a string; every reader of numbers means the float
            value = float(value)
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            # No setting of the project means anything at NaN or infinity (ranges, rates, noise, sizes), and
            # a NaN slips through every `<` / `>` range check; `null` is how an optional limit is switched off.
            try:
                number = float(value)
            except OverflowError:
                number = math.inf
            if not math.isfinite(number):
                raise ConfigError(f"{where}: expected a finite number, got {short_repr(value)}")
            return number
        raise ConfigError(f"{where}: expected a number, got {short_repr(value)}")
    if tp is str:
        if isinstance(value, str):
            return value
        raise ConfigError(f"{where}: expected a string, got {short_repr(value)}")
    return value


def short_repr(value: Any) -> str:
    """A bounded repr: a 400-digit number or a huge (alias-expanded) list stays one short line."""
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() > 64:
        return f"an integer of about {int(value.bit_length() * 0.30103) + 1} digits"
    return _REPR.repr(value)


def short_text(text: str, limit: int = 200) -> str:
    """``text`` on one line and at most ``limit`` characters (messages quote parsers' errors with this)."""
    flat = " ".join(text[: 4 * limit].split())
    return flat if len(flat) <= limit else flat[:limit] + "..."


def check_size(data: Any, source: str) -> None:
    """ConfigError unless ``data`` nests at most :data:`MAX_DEPTH` levels and expands to at most
    :data:`MAX_VALUES` values (counted once per distinct object, so an alias bomb costs its size, not its
    expansion)."""
    memo: dict[int, int] = {}

    def size(value: Any, depth: int) -> int:
        if not isinstance(value, (dict, list)):
            return 1
        if depth > MAX_DEPTH:
            raise ConfigError(f"{source}: nested more than {MAX_DEPTH} levels deep (or refers to itself)")
        if id(value) not in memo:
            items = [*value.keys(), *value.values()] if isinstance(value, dict) else value
            total = 1
            for item in items:
                total += size(item, depth + 1)
                if total > MAX_VALUES:
                    raise ConfigError(f"{source}: expands to more than {MAX_VALUES} values (YAML aliases?)")
            memo[id(value)] = total
        return memo[id(value)]

    size(data, 0)


def load_yaml_text(text: str, source: str) -> Any:
    """Parse config YAML, bounded in size and nesting; every failure is one ConfigError line naming ``source``."""
    if len(text) > MAX_TEXT:
        raise ConfigError(f"{source}: more than {MAX_TEXT} characters, more than a config holds")
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as exc:  # lone surrogates, from command-line bytes that are not UTF-8
        raise ConfigError(f"{source}: not UTF-8 text (character {exc.start})") from None
    try:
        data = yaml.load(text, Loader=_YAML_LOADER)  # noqa: S506 - a safe loader
    except yaml.YAMLError as exc:
        raise ConfigError(f"{source}: not valid YAML ({yaml_problem(exc)})") from None
    except Exception as exc:  # noqa: BLE001 - PyYAML's constructors raise any type for a value that does not
        # fit an explicit tag (`!!int 1e400`, `!!bool maybe`, `!!timestamp x`) or a 5000-digit integer
        raise ConfigError(f"{source}: bad YAML value ({type(exc).__name__}: {short_text(str(exc), 100)})") from None
    check_size(data, source)
    return data


def yaml_problem(exc: yaml.YAMLError) -> str:
    """One line for a YAML error: the problem and its line / column (PyYAML's own message spans several lines
    and quotes the offending text)."""
    mark = getattr(exc, "problem_mark", None)
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
    problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
    return " ".join(f"{problem}{where}".split())


@dataclasses.dataclass(frozen=True)
class Range:
    """The numbers a setting may take: from ``low`` to ``high``, each end closed unless ``low_open`` /
    ``high_open`` (``None``: no bound on that side)."""

    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False

    def admits(self, value: float) -> bool:
        if not math.isfinite(value):
            return False
        if self.low is not None and (value <= self.low if self.low_open else value < self.low):
            return False
        return self.high is None or (value < self.high if self.high_open else value <= self.high)

    def __str__(self) -> str:
        low = "-inf" if self.low is None else _number_text(self.low)
        high = "inf" if self.high is None else _number_text(self.high)
        left = "(" if self.low_open or self.low is None else "["
        right = ")" if self.high_open or self.high is None else "]"
        return f"{left}{low}, {high}{right}"

    def check(self, value: Any, key: str) -> None:
        """ConfigError naming ``key`` unless ``value`` (a number, or a list / tuple / mapping of them; ``None``
        passes) lies in the range."""
        if value is None or isinstance(value, (bool, str)):
            return
        if isinstance(value, (list, tuple)):
            for i, item in enumerate(value):
                self.check(item, f"{key}[{i}]")
        elif isinstance(value, dict):
            for name, item in value.items():
                self.check(item, f"{key}.{name}")
        elif isinstance(value, (int, float)) and not self.admits(value):
            raise ConfigError(f"{key}: {short_repr(value)} is out of range, must be in {self}")


def _number_text(x: float) -> str:
    return str(int(x)) if float(x).is_integer() and abs(x) < 1e16 else repr(float(x))


def ranged(default: Any = dataclasses.MISSING, *, ge: float | None = None, gt: float | None = None,
           le: float | None = None, lt: float | None = None, default_factory: Any = dataclasses.MISSING) -> Any:
    """A dataclass field whose values must lie in ``[ge, le]`` (``gt`` / ``lt``: open ends); the strict loader
    checks it (module docstring). Use in place of ``dataclasses.field``: ``x: int = ranged(4, ge=1, le=64)``."""
    if ge is not None and gt is not None or le is not None and lt is not None:
        raise TypeError("ranged: give at most one of ge / gt and one of le / lt")
    bounds = Range(low=ge if gt is None else gt, high=le if lt is None else lt, low_open=gt is not None,
                   high_open=lt is not None)
    return dataclasses.field(default=default, default_factory=default_factory, metadata={"range": bounds})


def field_range(cls: type, name: str) -> Range | None:
    """The :class:`Range` declared on field ``name`` of dataclass ``cls`` (``None``: no range)."""
    for f in dataclasses.fields(cls):
        if f.name == name:
            return f.metadata.get("range")
    raise KeyError(name)


def ranged_settings(cfg: Any, prefix: str = "") -> list[tuple[str, Range, Any]]:
    """``(dotted key, range, value)`` of every ranged field of the (nested) dataclass instance ``cfg``; items of
    a list of dataclasses are keyed ``name[i]``."""
    out: list[tuple[str, Range, Any]] = []
    for f in dataclasses.fields(cfg):
        key = f"{prefix}{f.name}"
        value = getattr(cfg, f.name)
        if "range" in f.metadata:
            out.append((key, f.metadata["range"], value))
        if dataclasses.is_dataclass(value):
            out += ranged_settings(value, f"{key}.")
        elif isinstance(value, (list, tuple)):
            for i, item in enumerate(value):
                if dataclasses.is_dataclass(item):
                    out += ranged_settings(item, f"{key}[{i}].")
    return out


_type_hints = functools.lru_cache(maxsize=None)(typing.get_type_hints)


def _from_dict(cls: type[T], data: dict, where: str) -> T:
    hints = _type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(fields))
    if unknown:
        raise ConfigError(f"{where}: unknown key(s) {short_repr(unknown)}; known keys: {sorted(fields)}")
    kwargs = {k: _coerce(v, hints[k], f"{where}.{k}" if where else k) for k, v in data.items()}
    for k, v in kwargs.items():  # before the dataclass is built: its __post_init__ sees values in range
        bounds = fields[k].metadata.get("range")
        if bounds is not None:
            bounds.check(v, f"{where}.{k}" if where else k)
    try:
        return cls(**kwargs)
    except TypeError as exc:
        raise ConfigError(f"{where}: {exc}") from None
    except ValueError as exc:
        raise ConfigError(f"{where}: {exc}") from None


def parse_override(text: str) -> tuple[list[str], Any]:
    """``a.b.c=VALUE`` -> (["a", "b", "c"], VALUE parsed as YAML)."""
    if "=" not in text:
        raise ConfigError(f"override {short_repr(text)}: expected KEY=VALUE")
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as exc:  # lone surrogates: command-line bytes that are not UTF-8
        raise ConfigError(f"override {short_repr(text)}: not UTF-8 text (character {exc.start})") from None
    key, raw = text.split("=", 1)
    value = load_yaml_text(raw, f"override {short_repr(text)}") if raw != "" else ""
    return key.strip().split("."), value


def _set_nested(data: dict, keys: list[str], value: Any, text: str) -> None:
    node = data
    for k in keys[:-1]:
        nxt = node.setdefault(k, {})
        if not isinstance(nxt, dict):
            raise ConfigError(f"override {short_repr(text)}: {short_repr(k)} is not a section")
        node = nxt
    node[keys[-1]] = value


def _resolve_paths(data: Any, base: Path) -> Any:
    if isinstance(data, dict):
        out = {}
        for k, v in data.items():
            if isinstance(v, str) and _is_path_field(str(k)) and v and not Path(v).is_absolute():
                out[k] = str((base / v).resolve())
            else:
                out[k] = _resolve_paths(v, base)
        return out
    if isinstance(data, list):
        return [_resolve_paths(v, base) for v in data]
    return data


def _config_file_error(path: Path, problem: str) -> ConfigError:
    return ConfigError(f"{path}: cannot read config ({problem})")


def read_yaml_mapping(path: str | Path) -> dict:
    """Read a YAML file that must hold a mapping; errors name the file."""
    p = Path(path)
    # a regular file of at most MAX_TEXT bytes: a config is a few KB, never a FIFO, a device or a data file
    raw = read_regular(p, "config", max_bytes=MAX_TEXT, error=_config_file_error)
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{p}: not UTF-8 text (byte {exc.start})") from None
    data = load_yaml_text(text, str(p))
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(f"{p}: expected a mapping at the top level, got {type(data).__name__}")
    return data


def config_from_dict(cls: type[T], data: dict, source: str = "<dict>", overrides: list[str] | None = None) -> T:
    """Build ``cls`` from a mapping plus overrides; errors are prefixed with ``source``."""
    check_size(data, source)
    data = copy.deepcopy(data)  # overrides edit nested sections: the caller's mapping stays as it was
    for text in overrides or []:
        keys, value = parse_override(text)
        _set_nested(data, keys, value, text)
    try:
        return _from_dict(cls, data, "")
    except ConfigError as exc:
        # One bounded line whatever a section's own check quotes (the key comes first and stays).
        raise ConfigError(f"{source}: {short_text(str(exc).lstrip(': '), 600)}") from None


MAX_BASES = 4  # a leaf, its base, the base's base, ...: the packaged experiments use one level


def read_config_file(path: str | Path, *, depth: int = 0) -> dict:
    """A config file's mapping with its ``base:`` file(s) merged under it (mappings merge key by key, other
    values replace), relative ``*_path`` / ``*_dir`` / ``root`` values resolved from each file's own folder.
    ``base:`` is a path relative to the file, or ``bm2cp:<name>``, a packaged experiment."""
    p = Path(path)
    data = _resolve_paths(read_yaml_mapping(p), p.resolve().parent)
    if "base" not in data:
        return data
    base = data.pop("base")
    if not isinstance(base, str) or not base:
        raise ConfigError(f"{p}: base: expected the path of a base config file, got {short_repr(base)}")
    if depth >= MAX_BASES:
        raise ConfigError(f"{p}: base: more than {MAX_BASES} levels of base files (a cycle?)")
    return merge_mappings(read_config_file(_base_file(p, base), depth=depth + 1), data)


#: ``base: bm2cp:<name>`` names a packaged experiment (``bm2cp:lite-bm2cp``, ``bm2cp:base/lite``), so a config
#: outside the package can start from one.
PACKAGED_BASE = "bm2cp:"
_PACKAGED_NAME = re.compile(r"[A-Za-z0-9_-][A-Za-z0-9_.-]*(?:/[A-Za-z0-9_-][A-Za-z0-9_.-]*)?")


def _base_file(config: Path, base: str) -> Path:
    """The file of ``base:`` in ``config``: relative to its folder, or a packaged experiment (``bm2cp:NAME``)."""
    if not base.startswith(PACKAGED_BASE):
        return config.resolve().parent / base
    name = base[len(PACKAGED_BASE):].removesuffix(".yaml")
    path = Path(__file__).resolve().parent / "configs" / "experiments" / f"{name}.yaml"
    if not _PACKAGED_NAME.fullmatch(name) or ".." in name or not path.is_file():
        raise ConfigError(f"{config}: base: {short_repr(base)} is not a packaged experiment (bm2cp:<name>, "
                          "e.g. bm2cp:lite-bm2cp; the names bm2cp train lists)")
    return path


def merge_mappings(base: dict, over: dict) -> dict:
    """``over`` merged into ``base`` recursively (mappings merge, other values replace)."""
    out = dict(base)
    for k, v in over.items():
        out[k] = merge_mappings(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def load_config(cls: type[T], path: str | Path, overrides: list[str] | None = None) -> T:
    """Read YAML ``path`` (and its ``base:`` files, :func:`read_config_file`) into dataclass ``cls``."""
    p = Path(path)
    return config_from_dict(cls, read_config_file(p), str(p), overrides)


def config_to_dict(cfg: Any) -> Any:
    """Dataclass (nested) -> plain YAML-safe mapping."""
    if dataclasses.is_dataclass(cfg):
        return {f.name: config_to_dict(getattr(cfg, f.name)) for f in dataclasses.fields(cfg)}
    if isinstance(cfg, (list, tuple)):
        return [config_to_dict(v) for v in cfg]
    if isinstance(cfg, dict):
        return {k: config_to_dict(v) for k, v in cfg.items()}
    return cfg


def dump_config(cfg: Any, path: str | Path) -> None:
    """Write the resolved config as YAML (atomically)."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_bytes(p, yaml.safe_dump(config_to_dict(cfg), sort_keys=False).encode("utf-8"))
