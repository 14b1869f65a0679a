"""Fuzz targets of the dataset file readers: PCD (bm2cp.data.io.pcd), YAML and JSON (bm2cp.data.io.structured).

Seeds are small files of the shapes the datasets hold (an OPV2V frame YAML, DAIR-V2X-C JSON records, PCDs
as Open3D and DAIR write them), built here so that no dataset is needed.
"""

from __future__ import annotations

import datetime
import json
import random
import struct
from pathlib import Path
from typing import Any

import numpy as np

from bm2cp.data.io import read_json, read_pcd, read_yaml, write_pcd
from fuzz_core import NASTY_WORDS, Target, mutate_bytes, mutate_text

# ------------------------------------------------------------------------------------------------------ PCD
_PCD_WORDS = NASTY_WORDS + ("x", "y", "z", "rgb", "rgba", "intensity", "i", "_", "F", "I", "U", "X", "ascii",
                            "binary", "binary_compressed", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT",
                            "POINTS", "DATA", "VIEWPOINT", "VERSION")
# float32 bit patterns: NaN, +-inf, the largest finite, a subnormal, -0, 3e38 (the coordinate).
_NASTY_F32 = (b"\x00\x00\xc0\x7f", b"\x00\x00\x80\x7f", b"\x00\x00\x80\xff", b"\xff\xff\x7f\x7f", b"\x01\x00\x00\x00",
              b"\x00\x00\x00\x80", struct.pack("<f", 3e38))


def _pcd_seeds(work: Path) -> list[bytes]:
    rng = np.random.default_rng(0)
    pts = np.column_stack([rng.uniform(-50, 50, (12, 3)), rng.uniform(0, 1, 12)]).astype(np.float32)
    seeds = []
    for encoding in ("ascii", "binary"):
        for field in ("intensity", "rgb"):
            write_pcd(work / "seed.pcd", pts, encoding=encoding, intensity_field=field)
            seeds.append((work / "seed.pcd").read_bytes())
    # DAIR-like: float64 coordinates, 8-bit reflectivity, a padding field, a ring number of COUNT 2.
    rec = np.zeros(5, dtype=[("x", "<f8"), ("y", "<f8"), ("z", "<f8"), ("intensity", "<u1"), ("_", "<u1"),
                             ("ring", "<u2", (2,))])
    rec["x"], rec["y"], rec["z"], rec["intensity"] = pts[:5, 0], pts[:5, 1], pts[:5, 2], 200
    header = ("VERSION 0.7\nFIELDS x y z intensity _ ring\nSIZE 8 8 8 1 1 2\nTYPE F F F U U U\n"
              "COUNT 1 1 1 1 1 2\nWIDTH 5\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 5\nDATA binary\n")
    seeds.append(header.encode() + rec.tobytes())
    return seeds


def _mutate_pcd(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    end = seed.index(b"\nDATA ") + 1
    end = seed.index(b"\n", end) + 1
    header, body = seed[:end], seed[end:]
    op = rng.randrange(10)
    if op <= 3:
        header = mutate_text(header.decode("ascii"), rng, words=_PCD_WORDS).encode("utf-8", "surrogatepass")
    elif op <= 5 and b"DATA ascii" in header:
        body = mutate_text(body.decode("ascii"), rng, words=("", " ", "\n", "x", "1 2", "#")).encode()
    elif op <= 6 and body:
        for _ in range(rng.randint(1, 4)):
            at = rng.randrange(0, max(len(body) - 4, 1), 4)
            body = body[:at] + rng.choice(_NASTY_F32) + body[at + 4:]
    else:
        return mutate_bytes(seed, rng, pool)
    return header + body


def _check_points(points: Any) -> None:
    assert isinstance(points, np.ndarray) and points.dtype == np.float32, f"not a float32 array: {type(points)}"
    assert points.ndim == 2 and points.shape[1] == 4, f"shape {points.shape}, expected (N, 4)"
    assert np.isfinite(points).all(), "non-finite points returned"
    assert ((points[:, 3] >= 0) & (points[:, 3] <= 1)).all(), "intensity outside [0, 1]"


def pcd_target(work: Path) -> Target:
    path = work / "fuzz.pcd"

    def parse(data: bytes) -> np.ndarray:
        path.write_bytes(data)
        return read_pcd(path)

    return Target(name="pcd", seeds=_pcd_seeds(work), mutate=_mutate_pcd, parse=parse, check=_check_points,
                  names_file=path.name)


# ---------------------------------------------------------------------------------------------- YAML, JSON
_FRAME_YAML = """\
lidar_pose: [65.89758674415133, -42.32800943194482, 1.8935979656631257, -0.0, -180.0, 0.0]
true_ego_pos: [65.39758674415133, -42.32800943194482, 0.0, -0.0, -180.0, 0.0]
ego_speed: 29.36657749454116
plan_trajectory: []
camera0:
  cords: [62.89758674415132, -42.32800943194482, 1.0, -0.0, -180.0, 0.0]
  intrinsic:
  - [107.4, 0.0, 128.0]
  - [0.0, 107.4, 96.0]
  - [0.0, 0.0, 1.0]
  extrinsic:
  - [1.0, 0.0, 0.0, -3.000000000000014]
  - [0.0, 1.0, 0.0, 0.0]
  - [0.0, 0.0, 1.0, 0.8935979656631257]
  - [0.0, 0.0, 0.0, 1.0]
vehicles:
  72:
    angle: [0.0, 89.99999, 0.0]
    center: [0.0, 0.0, 0.7]
    extent: [2.25, 1.0, 0.75]
    location: [80.1, -35.2, 0.03]
    obj_type: Car
    speed: 8.3
  105: {angle: [0.0, -90.0, 0.0], center: [0.0, 0.0, 0.9], extent: [2.6, 1.1, 0.9], location: [40.0, -50.5, 0.0],
    obj_type: Car, speed: 0.0}
"""
_OPENCDA_YAML = """\
lidar_pose: !!python/tuple [1.0, 2.0, 3.0, 0.0, 90.0, 0.0]
ego_speed: !!python/object/apply:numpy.core.multiarray.scalar
- !!python/object/apply:numpy.dtype
  args: [f8, false, true]
  state: !!python/tuple [3, <, null, null, null, -1, -1, 0]
- !!binary |
  AAAAAAAAJEA=
small: 1e-05
name: "000069"
anchors: &pose [1.0, 2.0]
again: *pose
"""
_YAML_WORDS = NASTY_WORDS + ("vehicles", "extent", "intrinsic", "lidar_pose", "obj_type", "Car", "&pose", "*pose",
                             "!!python/object/apply:numpy.dtype", "!!python/object/apply:numpy.core.multiarray.scalar")


def _alias_bomb(rng: random.Random) -> str:
    levels, refs = rng.randint(2, 9), rng.randint(2, 10)
    lines = ["l0: &l0 [lol, lol]"]
    for k in range(1, levels):
        lines.append(f"l{k}: &l{k} [" + ", ".join([f"*l{k - 1}"] * refs) + "]")
    key = rng.choice(["extent", "intrinsic", "lidar_pose", "bomb"])
    return "\n".join(lines) + f"\n{key}: *l{levels - 1}\n"


def _mutate_yaml(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    op = rng.randrange(10)
    if op <= 6:
        return mutate_text(seed.decode("utf-8"), rng, words=_YAML_WORDS).encode("utf-8", "surrogatepass")
    if op == 7:
        return (_alias_bomb(rng) + seed.decode("utf-8")).encode()
    return mutate_bytes(seed, rng, pool)


_PLAIN = (str, int, float, bool, type(None), bytes, datetime.date, np.dtype)


def _walk(value: Any, budget: int) -> None:
    """AssertionError unless ``value`` holds only plain values and at most ``budget`` of them when expanded."""
    stack = [value]
    seen = 0
    while stack:
        v = stack.pop()
        seen += 1
        assert seen <= budget, f"the value expands to more than {budget:,} items (an alias bomb accepted)"
        if isinstance(v, dict):
            for k, item in v.items():
                assert isinstance(k, _PLAIN), f"a key of type {type(k).__name__}"
                stack.append(item)
        elif isinstance(v, list):
            stack.extend(v)
        else:
            assert isinstance(v, _PLAIN), f"a value of type {type(v).__name__}"


# The node bound of the YAML reader (OPV2V frames hold a few thousand); the same bound for JSON.
_MAX_ITEMS = 1_000_000


def _check_yaml(value: Any) -> None:
    assert isinstance(value, dict), f"read_yaml returned {type(value).__name__}, not a mapping"
    _walk(value, _MAX_ITEMS + 1)


def _check_json(value: Any) -> None:
    _walk(value, _MAX_ITEMS + 1)


def yaml_target(work: Path) -> Target:
    path = work / "fuzz.yaml"

    def parse(data: bytes) -> Any:
        path.write_bytes(data)
        return read_yaml(path)

    return Target(name="yaml", seeds=[_FRAME_YAML.encode(), _OPENCDA_YAML.encode()], mutate=_mutate_yaml,
                  parse=parse, check=_check_yaml, names_file=path.name)


_DAIR_JSON = [
    [{"vehicle_image_path": "vehicle-side/image/015344.jpg",
      "vehicle_pointcloud_path": "vehicle-side/velodyne/015344.pcd",
      "infrastructure_image_path": "infrastructure-side/image/000009.jpg",
      "infrastructure_pointcloud_path": "infrastructure-side/velodyne/000009.pcd",
      "cooperative_label_path": "cooperative/label_world/015344.json", "system_error_offset": {"delta_x": 0.5,
                                                                                               "delta_y": -0.2}}],
    [{"type": "Car", "3d_dimensions": {"h": 1.5, "w": 2.0, "l": 4.0}, "3d_location": {"x": 40.0, "y": 0.0, "z": 1.5},
      "rotation": 0.5, "world_8_points": [[1.0, 2.0, 0.0]] * 8}],
    {"cam_K": [1000.0, 0, 960, 0, 1000.0, 540, 0, 0, 1], "cam_D": [0, 0, 0, 0, 0]},
    {"transform": {"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "translation": [[1.0], [0.0], [1.5]]}},
    {"cooperative_split": {"train": ["015344", "015345"], "val": [], "test": ["600000"]}},
]
_JSON_WORDS = ("null", "true", "false", "[]", "{}", '""', '"', "[", "]", "{", "}", ":", ",", "NaN", "Infinity",
               '"\\ud800"', '"\\u0000"', "\x00", "\ufeff", "'x'", "/* */", "\\")


def _mutate_json(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    if rng.randrange(10) <= 6:
        return mutate_text(seed.decode("utf-8"), rng, words=_JSON_WORDS).encode("utf-8", "surrogatepass")
    return mutate_bytes(seed, rng, pool)


def json_target(work: Path) -> Target:
    path = work / "fuzz.json"

    def parse(data: bytes) -> Any:
        path.write_bytes(data)
        return read_json(path)

    seeds = [json.dumps(value, indent=indent).encode() for value, indent in zip(_DAIR_JSON, (2, None, 1, 2, None))]
    return Target(name="json", seeds=seeds, mutate=_mutate_json, parse=parse, check=_check_json,
                  names_file=path.name)

