"""The packaged lite weights (``lite-<method>.safetensors`` in this folder) and their record, ``manifest.yaml``.

Each file holds a model's weights and, in its metadata, the resolved training config it was built from
(:mod:`bm2cp.engine.checkpoint`). The manifest gives, per file, its sha256, the experiment and the code commit
that trained it, the commands that made its data, and the test AP it reached (with the committed result file
each figure is read from); ``experiments/pretrained_manifest.py`` regenerates it. Its ``accuracy_check``
section is the fresh-data check that ``tests/test_pretrained.py`` runs: one packaged model evaluated on a
small split simulated anew must reach the AP floor recorded there.

Manifest fields: ``data`` (the commands that simulated the training data, trained and evaluated each
method); per file under ``weights``: ``sha256``, ``bytes``, ``experiment`` (the packaged experiment it was
trained with), ``model``, ``epochs`` and ``steps`` (stored in the file), ``trained_with_commit`` (the code),
``train_args`` (beyond the experiment), ``committed_in`` (the commit holding this version of the file; null
when the file differs from every commit), ``test_ap`` (AP in % at BEV IoU 0.3 / 0.5 / 0.7 on the test split
of ``data``, ``test_split`` its size) and ``test_ap_source`` (the committed result file the figures are read
from); ``accuracy_check`` (:mod:`bm2cp.pretrained.check`).

A config refers to a packaged file as ``pretrained:<name>`` (``pretrained:lite-early``, as DiscoNet's lite
teacher does: ``model.params.distill.teacher``), which :func:`resolve_reference` maps to the file.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from bm2cp.errors import ConfigError

FOLDER = Path(__file__).resolve().parent
MANIFEST = FOLDER / "manifest.yaml"
#: How a config names a packaged weights file: ``pretrained:<name>``.
SCHEME = "pretrained:"


def names() -> list[str]:
    """The packaged weights, by name (``lite-<method>``)."""
    return sorted(p.stem for p in FOLDER.glob("*.safetensors"))


def weights_path(name: str) -> Path:
    """The file of packaged weights ``name`` (``lite-no_fusion``, with or without ``.safetensors``); a
    ConfigError listing the packaged ones when there is none."""
    stem = name[: -len(".safetensors")] if name.endswith(".safetensors") else name
    path = FOLDER / f"{stem}.safetensors"
    if "/" in stem or "\\" in stem or not stem or not path.is_file():
        raise ConfigError(f"{name!r}: no packaged weights of that name; packaged: {', '.join(names()) or 'none'}")
    return path


def is_reference(text: str) -> bool:
    """Whether ``text`` names packaged weights (``pretrained:<name>``)."""
    return text.startswith(SCHEME)


def resolve_reference(text: str) -> str:
    """``pretrained:<name>`` -> the path of that packaged file; any other text unchanged."""
    return str(weights_path(text[len(SCHEME):])) if is_reference(text) else text


def manifest() -> dict[str, Any]:
    """The manifest (``manifest.yaml``) as a mapping."""
    from bm2cp.config import read_yaml_mapping

    return read_yaml_mapping(MANIFEST)


__all__ = ["FOLDER", "MANIFEST", "SCHEME", "is_reference", "manifest", "names", "resolve_reference", "weights_path"]
