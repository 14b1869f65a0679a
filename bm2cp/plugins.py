"""Code from outside the package: the modules an experiment imports and the ``bm2cp.methods`` entry points.

A method (:func:`bm2cp.models.zoo.register`) or a part of one (a collaborative fusion, a communication, a modal
fusion: the registries of :mod:`bm2cp.models.registry`) is added by registering it in a module of one's own
package; the import of that module registers it. bm2cp finds such a module in two ways:

- ``imports:``, a list of module names in the experiment YAML, and ``--import MODULE`` on the command line of
  ``bm2cp train``, ``eval`` and ``replay``: imported before the config's model is resolved or built. The
  resolved config of a run keeps the list, plus the modules outside bm2cp that registered the model and the
  parts it names (:func:`providers`); every checkpoint stores that config, so a checkpoint names the code it
  needs, and loading one imports it first (``bm2cp eval``, ``bm2cp replay`` and each agent process of
  ``replay --agents-as-processes``).
- an entry point of the group :data:`ENTRY_POINT_GROUP` in the package's metadata, e.g. in its
  ``pyproject.toml``::

      [project.entry-points."bm2cp.methods"]
      my_fusion = "my_fusion"

  Each one names a module (or an object in one, ``module:attr``); the entry points are loaded when a name is
  asked for that no registered builder or part has, in every process.

A module that cannot be imported is one :class:`~bm2cp.errors.ConfigError` line naming it and where it was
asked for (exit 2 on the command line).
"""

from __future__ import annotations

import importlib
import importlib.metadata
import re
import sys
from typing import Any, Iterable, Sequence

from bm2cp.config import short_repr, short_text
from bm2cp.errors import ConfigError

#: The entry-point group whose entries bm2cp imports to find methods and parts of other packages.
ENTRY_POINT_GROUP = "bm2cp.methods"
#: A dotted module name (what ``imports:`` and ``--import`` accept).
MODULE_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*)*")
_PACKAGE = __name__.split(".", 1)[0]

_loaded_entry_points: set[tuple[str, str]] = set()


def check_module_names(names: Sequence[Any], *, where: str) -> list[str]:
    """``names`` as a list of dotted module names; a ConfigError naming ``where[i]`` for anything else."""
    out = []
    for i, name in enumerate(names):
        if not isinstance(name, str) or not MODULE_NAME.fullmatch(name):
            raise ConfigError(f"{where}[{i}]: {short_repr(name)} is not a module name (e.g. my_package.fusion)")
        out.append(name)
    return out


def import_modules(names: Sequence[str], *, where: str) -> None:
    """Import every module of ``names`` (in order; already imported ones cost nothing). A module that is
    missing, or fails while it is imported, raises one ConfigError line naming it and ``where[i]``."""
    for i, name in enumerate(check_module_names(names, where=where)):
        _import(name, where=f"{where}[{i}]")


def _import(name: str, *, where: str) -> None:
    if name in sys.modules:
        return
    try:
        importlib.import_module(name)
    except ModuleNotFoundError as exc:
        missing = exc.name or ""
        if missing and (name == missing or name.startswith(missing + ".")):
            raise ConfigError(f"{where}: cannot import module {name!r}: no module named {missing!r} (install the "
                              "package that provides it, or put its folder on PYTHONPATH)") from None
        raise ConfigError(f"{where}: module {name!r} failed to import: {short_text(str(exc))}") from None
    except Exception as exc:  # noqa: BLE001 - whatever another package's import raises, one line naming it
        raise ConfigError(f"{where}: module {name!r} failed to import ({type(exc).__name__}: "
                          f"{short_text(str(exc))})") from None


def merged(*lists: Iterable[str]) -> list[str]:
    """The names of ``lists`` in order, each once."""
    return list(dict.fromkeys(name for names in lists for name in names))


def load_entry_points() -> list[str]:
    """Load the entry points of :data:`ENTRY_POINT_GROUP` not loaded yet (the installed distributions on
    ``sys.path`` now); returns their names. One that fails raises a ConfigError naming it and its
    distribution."""
    loaded = []
    for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP):
        key = (ep.name, ep.value)
        if key in _loaded_entry_points:
            continue
        dist = getattr(getattr(ep, "dist", None), "name", None) or "?"
        where = f"entry point {ep.name} = {ep.value} (group {ENTRY_POINT_GROUP}, distribution {dist})"
        module = ep.value.split(":", 1)[0].strip()
        if not MODULE_NAME.fullmatch(module):
            raise ConfigError(f"{where}: {short_repr(module)} is not a module name")
        _import(module, where=where)
        if ":" in ep.value:
            try:
                ep.load()
            except Exception as exc:  # noqa: BLE001 - an attribute the module lacks, or its own error
                raise ConfigError(f"{where}: cannot load ({type(exc).__name__}: {short_text(str(exc))})") from None
        _loaded_entry_points.add(key)
        loaded.append(ep.name)
    return loaded


def is_outside(module: str) -> bool:
    """Whether ``module`` belongs to another package than bm2cp."""
    return module.split(".", 1)[0] != _PACKAGE


def providers(model_name: str, params: Any) -> list[str]:
    """The modules outside bm2cp that registered model ``model_name`` and the registered parts whose names are
    values in ``params`` (a model's resolved settings): what a run of it needs imported, besides its
    ``imports:``. Reads the registries as they are; imports nothing."""
    from bm2cp.models.registry import REGISTRIES
    from bm2cp.models.zoo import provider

    found = [provider(model_name)]

    def walk(value: Any) -> None:
        if isinstance(value, dict):
            for item in value.values():
                walk(item)
        elif isinstance(value, (list, tuple)):
            for item in value:
                walk(item)
        elif isinstance(value, str):
            found.extend(registry.provider(value) for registry in REGISTRIES)

    walk(params)
    return merged(m for m in found if m is not None and is_outside(m))


__all__ = ["ENTRY_POINT_GROUP", "MODULE_NAME", "check_module_names", "import_modules", "is_outside",
           "load_entry_points", "merged", "providers"]
