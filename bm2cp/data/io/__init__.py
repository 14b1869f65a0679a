"""Robust readers and atomic writers of the files the datasets are made of: PCD, PNG/JPG, depth PNG, YAML, JSON.

Every reader raises :class:`~bm2cp.errors.DataFormatError` naming the file and the problem (missing, truncated,
garbage, wrong shape, non-finite); every writer writes to a temporary file in the target folder and renames
it, so a crash never leaves a half-written file under the final name and an existing file is never lost.

Modules: :mod:`.files` (atomic writes), :mod:`.pcd`, :mod:`.images` (RGB and depth PNG), :mod:`.structured`
(YAML, JSON and value checks). Everything is re-exported here.
"""

from bm2cp.data.io.files import atomic_write_bytes, read_bytes
from bm2cp.data.io.images import DEPTH_SCALE, image_size, read_depth_png, read_image, write_depth_png, write_image
from bm2cp.data.io.pcd import EGO_CAR_BOX, MAX_POINT_COORD_M, normalise_intensity, read_pcd, write_pcd
from bm2cp.data.io.structured import (finite_array, read_json, read_yaml, require_key, short_repr, to_plain, write_json,
                                      write_yaml, yaml_problem)

__all__ = [
    "DEPTH_SCALE", "EGO_CAR_BOX", "MAX_POINT_COORD_M", "atomic_write_bytes", "finite_array", "image_size",
    "normalise_intensity", "read_bytes", "read_depth_png", "read_image", "read_json", "read_pcd", "read_yaml",
    "require_key", "short_repr", "to_plain", "write_depth_png", "write_image", "write_json", "write_pcd",
    "write_yaml", "yaml_problem",
]
