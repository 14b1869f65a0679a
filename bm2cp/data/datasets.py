"""Open a dataset folder with the right reader, detecting its format from what is on disk.

DAIR-V2X-C is recognised by ``cooperative/data_info.json``; OPV2V / V2XSet by a ``train``, ``validate`` or
``test`` folder holding scenario folders. Anything else is a DataFormatError naming the folder.
"""

from __future__ import annotations

from pathlib import Path

from bm2cp.data.dair import DAIRReader
from bm2cp.data.opv2v import SPLITS, OPV2VReader
from bm2cp.errors import DataFormatError


def detect_format(path: str | Path) -> str:
    """``dair`` or ``opv2v`` for a dataset root; DataFormatError when it is neither."""
    root = Path(path)
    if not root.is_dir():
        raise DataFormatError(root, "dataset folder not found")
    if (root / "cooperative" / "data_info.json").is_file():
        return "dair"
    if any((root / s).is_dir() for s in SPLITS):
        return "opv2v"
    raise DataFormatError(root, "neither OPV2V (train/validate/test folders) nor DAIR-V2X-C "
                                "(cooperative/data_info.json)")


def open_dataset(path: str | Path, **options: object) -> OPV2VReader | DAIRReader:
    """The reader of the dataset at ``path``; ``options`` go to the reader's constructor
    (``drop_ego_points`` for OPV2V, ``labels`` for DAIR)."""
    fmt = detect_format(path)
    return DAIRReader(path, **options) if fmt == "dair" else OPV2VReader(path, **options)  # type: ignore[arg-type]
