"""Fuzz targets, one per kind of hole of issue 30 that a generated case can reach in-process: payloads that do
not fit their message kind (the gate's schema), round envelopes with hostile fields, out-of-range values of a
packaged experiment's ranged settings, dataset names, and frame YAMLs with duplicate keys.

Each target's ``check`` is an oracle written independently of the code under test, so an input the code
accepts but should have refused is reported ``invalid`` (a silent accept); an ``escape:`` prefix marks a
name that would lead a path out of its folder (bench_fuzz counts those apart).
"""

from __future__ import annotations

import json
import math
import random
from pathlib import Path, PurePosixPath
from typing import Any

import torch
import yaml

from bm2cp.config import config_from_dict, ranged_settings, read_config_file
from bm2cp.data.io import read_yaml
from bm2cp.data.names import check_name
from bm2cp.engine.experiment import ExperimentConfig
from bm2cp.errors import BM2CPError
from bm2cp.models.comm.message import Message
from bm2cp.runtime.codec import Codec, WireHeader
from bm2cp.runtime.gate import Gate
from bm2cp.runtime.peer import Collected, _parse
from bm2cp.runtime.rounds import accept_round
from fuzz_core import NASTY_NUMBERS, Target, mutate_bytes, mutate_text

_CODEC = Codec()
_KINDS = ("bev", "points", "boxes", "depth", "pose", "request", "match")


# -- payload schema per kind --------------------------------------------------------------------------------
def _fits(m: Message) -> bool:
    """The oracle: what each kind's consumer indexes (Message's docstring), written out once more."""
    shape, sparse = tuple(m.values.shape), m.indices is not None
    floating = m.values.is_floating_point()
    if m.kind == "bev":
        if sparse:
            return floating and len(shape) == 2 and len(m.shape) == 3 and shape[1] == m.shape[0]
        return floating and len(shape) == 3 and not m.shape
    if m.kind == "depth":
        return sparse and len(shape) == 1 and len(m.shape) == 3 and m.values.dtype != torch.bool
    if sparse or m.shape or not floating:
        return False
    return {"points": len(shape) == 2 and shape[-1] == 4, "boxes": len(shape) == 2 and shape[-1] == 8,
            "pose": len(shape) == 2 and shape[-1] == 6, "request": len(shape) == 1 and shape[0] >= 1,
            "match": shape == (1,)}[m.kind]


def _random_message(rng: random.Random) -> Message:
    kind = rng.choice(_KINDS)
    ndim = rng.choice([1, 2, 2, 2, 3])
    dims = [rng.choice([0, 1, 2, 3, 4, 5, 6, 7, 8, 9]) for _ in range(ndim)]
    if rng.random() < 0.5:  # near the right shape more often than not
        dims = {"points": [rng.randint(0, 6), 4], "boxes": [rng.randint(0, 6), 8], "pose": [rng.randint(0, 4), 6],
                "request": [rng.randint(0, 16)], "match": [1], "bev": [2, 3, 4], "depth": [3]}[kind]
        if rng.random() < 0.5:
            dims[rng.randrange(len(dims))] += rng.choice([-1, 1])
            dims = [max(0, d) for d in dims]
    dtype = rng.choice([torch.float32] * 4 + [torch.int8, torch.int32, torch.bool])
    values = (torch.rand(dims) * 4).to(dtype)
    sparse = rng.random() < (0.8 if kind in ("bev", "depth") else 0.15)
    if sparse and dims and dims[0] > 0:
        k = dims[0]
        c = dims[1] if len(dims) >= 2 else 1
        dense = rng.choice([(c, 2, 3), (c + 1, 2, 3), (k, 3), (1, 2, k)])
        cells = math.prod(dense) // max(1, math.prod(dims[1:]))
        if cells >= k:
            return Message(sender=1, receiver=0, kind=kind, values=values,
                           indices=torch.tensor(sorted(rng.sample(range(cells), k))), shape=dense)
    return Message(sender=1, receiver=0, kind=kind, values=values)


def _schema_generate(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    for _ in range(20):
        try:
            return _CODEC.encode(_random_message(rng), WireHeader(timestamp_ns=100, grid_id=7))
        except (ValueError, BM2CPError):  # a message the encoder itself cannot represent
            continue
    return seed


def _schema_accept(frame: bytes):
    return Gate(codec=_CODEC, receiver=0, known_senders=frozenset({1})).accept(frame, now_ns=150)


def _schema_check(decoded: Any) -> None:
    if decoded is not None:
        m = decoded.message
        assert _fits(m), f"accepted a {m.kind} payload of {tuple(m.values.shape)} {m.values.dtype}" \
                         f"{' sparse into ' + str(m.shape) if m.indices is not None else ''}"


def schema_target(work: Path) -> Target:
    seeds = [_CODEC.encode(Message(sender=1, receiver=0, kind="boxes", values=torch.rand(3, 8)), WireHeader(100, 7))]
    return Target(name="payload-schema", seeds=seeds, mutate=_schema_generate, parse=_schema_accept,
                  check=_schema_check)


# -- round envelopes ----------------------------------------------------------------------------------------
_ARRIVALS = ("NaN", "Infinity", "-Infinity", "1e999", "-1e999", "1e300", "-1e300", "9" * 400, "-0.5", "0.01",
             "0.05", '"0.01"', "null", "true", "[]", "{}", "0", "1e9", "1e10")
_FIELD_VALUES = ("0", "1", "-1", "2", "1.5", '"1"', "null", "true", "[]", "{}", "9" * 30, "NaN", "[0]", "[0, 1]",
                 "[\"0\"]", "5", '{"late": "x"}', '{"late": 1}', "1e999")


def _envelope_generate(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    kind = rng.choice(["data", "data", "done"])
    fields = {"type": f'"{kind}"', "frame": "0", "round": "1", "from": "1"}
    if kind == "data":
        fields["arrival_s"] = rng.choice(_ARRIVALS)
    else:
        for key in ("messages", "lost", "bytes", "elements", "evaluator_bytes", "lost_to", "depth_outcomes"):
            fields[key] = {"lost_to": "[0]", "depth_outcomes": "{}"}.get(key, "1")
    for _ in range(rng.randint(0, 2)):
        key = rng.choice(list(fields) + ["extra"])
        fields[key] = rng.choice(_FIELD_VALUES + _ARRIVALS)
    if rng.random() < 0.2:
        del fields[rng.choice(list(fields))]
    text = "{" + ", ".join(f'"{k}": {v}' for k, v in fields.items()) + "}"
    return text.encode() if rng.random() < 0.9 else mutate_bytes(text.encode(), rng, pool)


_ROUND_FRAME = Codec().encode(Message(sender=1, receiver=0, kind="boxes", values=torch.rand(2, 8)),
                              WireHeader(timestamp_ns=0, grid_id=7))


def _envelope_run(data: bytes) -> Any:
    env = _parse([data, _ROUND_FRAME])
    got = Collected()
    if env is not None and env.head["type"] == "data" and env.head.get("from") == 1:
        got.data.append(env)
    elif env is not None and env.head["type"] == "done" and env.head.get("from") == 1:
        got.done[1] = env.head
    gate = Gate(codec=_CODEC, receiver=0, known_senders=frozenset({1}), grid_id=7)
    return got, accept_round(got, gate=gate, sensor_s=0.0, deadline_s=0.1)


def _envelope_check(result: Any) -> None:
    got, out = result
    counted = sum(v for k, v in out.outcomes.items() if k not in ("lost", "missing"))
    assert counted == len(got.data), f"{len(got.data)} data envelope(s), {counted} counted: {dict(out.outcomes)}"
    for env in got.data:
        a = env.head["arrival_s"]
        assert isinstance(a, (int, float)) and not isinstance(a, bool) and math.isfinite(a) and abs(a) <= 1e9, \
            f"delivered an envelope with arrival_s {a!r}"


def envelope_target(work: Path) -> Target:
    seeds = [b'{"type": "data", "frame": 0, "round": 1, "from": 1, "arrival_s": 0.01}']
    return Target(name="round-envelope", seeds=seeds, mutate=_envelope_generate, parse=_envelope_run,
                  check=_envelope_check)


# -- ranged config values -----------------------------------------------------------------------------------
_EXPERIMENT = Path(__file__).resolve().parents[2] / "bm2cp" / "configs" / "experiments" / "full-bm2cp-opv2v.yaml"


def _edges(rng: random.Random, low: float | None, high: float | None) -> str:
    picks = list(NASTY_NUMBERS[:22]) + ["-1", "0", "-0.5", "2", "1e308", "-1e308"]
    for bound in (low, high):
        if bound is not None:
            picks += [repr(bound), repr(bound - 1), repr(bound + 1), repr(bound * 2), repr(-bound),
                      repr(math.nextafter(bound, math.inf)), repr(math.nextafter(bound, -math.inf))]
    return rng.choice(picks)


def ranges_target(work: Path) -> Target:
    """Overrides of a packaged experiment's ranged settings with values at, inside and beyond their bounds: a
    loaded config holds every ranged value inside its range, anything else is refused at load in one line."""
    base = read_config_file(_EXPERIMENT)
    loaded = config_from_dict(ExperimentConfig, base, "<fuzz>", [])
    keyed = [(k, r) for k, r, _ in ranged_settings(loaded) if "[" not in k]

    def mutate(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
        key, bounds = rng.choice(keyed)
        value = _edges(rng, bounds.low, bounds.high)
        if rng.random() < 0.15:
            value = f"[{value}, {value}]"
        return f"{key}={value}".encode()

    def parse(data: bytes) -> ExperimentConfig:
        return config_from_dict(ExperimentConfig, base, "<fuzz>", [data.decode()])

    def check(cfg: ExperimentConfig) -> None:
        for key, bounds, value in ranged_settings(cfg):
            items = value if isinstance(value, (list, tuple)) else value.values() if isinstance(value, dict) \
                else [value]
            for v in items:
                assert v is None or (isinstance(v, (int, float)) and bounds.admits(float(v))), \
                    f"{key} = {v!r} accepted outside {bounds}"

    seeds = [b"run.seed=7"]
    return Target(name="config-ranges", seeds=seeds, mutate=mutate, parse=parse, check=check)


# -- dataset names ------------------------------------------------------------------------------------------
_NAME_PARTS = ("..", ".", "/", "\\", "\x00", "\n", "\x7f", "a", "scene_1", "2021_08_18", "\u00e9", "\u2215",
               "\uff0e\uff0e", " ", "~", "$HOME", "%2e%2e", "C:", "x" * 60, "-", "\u202e")


def _name_generate(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
    name = "".join(rng.choice(_NAME_PARTS) for _ in range(rng.randint(0, 5)))
    return name.encode("utf-8", "surrogatepass")


def names_target(work: Path) -> Target:
    """A dataset name is accepted only when joining it under a folder stays one level inside that folder."""
    root = work / "results"

    def parse(data: bytes) -> str:
        return check_name(work / "data_info.json", data.decode("utf-8", "surrogatepass"), "scenario")

    def check(name: str) -> None:
        joined = PurePosixPath(str(root)) / name
        parts = PurePosixPath(name).parts
        assert len(parts) == 1 and parts[0] not in (".", "..") and joined.parent == PurePosixPath(str(root)) \
            and "\\" not in name and "\x00" not in name, f"escape: {name!r} leads out of its folder"
        assert len(name.encode("utf-8", "surrogatepass")) <= 255, f"{len(name)} characters: not a file name"

    return Target(name="dataset-names", seeds=[b"scene_1"], mutate=_name_generate, parse=parse, check=check,
                  names_file="data_info.json")


# -- duplicate keys in a frame YAML -------------------------------------------------------------------------
_FRAME_YAML = """\
lidar_pose: [100.0, 50.0, 2.0, 0.0, 90.0, 0.0]
ego_speed: 18.49
camera0:
  cords: [100.5, 50.0, 3.5, 0.0, 90.0, 0.0]
  intrinsic: [[335.6, 0.0, 400.0], [0.0, 335.6, 300.0], [0.0, 0.0, 1.0]]
vehicles:
  641:
    angle: [0.0, 90.0, 0.0]
    extent: [2.2, 0.9, 0.75]
    location: [98.0, 60.0, 0.0]
  650:
    angle: [0.0, 180.0, 0.0]
    extent: [2.0, 1.0, 0.7]
    location: [110.0, 45.0, 0.0]
"""


def _has_duplicate_keys(text: str) -> bool:
    """The oracle: any mapping node of the composed document with two equal scalar keys (merge keys aside)."""
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError:
        return False
    stack, seen_nodes = [root], set()
    while stack:
        node = stack.pop()
        if node is None or id(node) in seen_nodes:
            continue
        seen_nodes.add(id(node))
        if isinstance(node, yaml.MappingNode):
            keys = [(k.tag, k.value) for k, _ in node.value if isinstance(k, yaml.ScalarNode)
                    and k.tag != "tag:yaml.org,2002:merge"]
            if len(keys) != len(set(keys)):
                return True
            stack.extend(v for _, v in node.value)
        elif isinstance(node, yaml.SequenceNode):
            stack.extend(node.value)
    return False


def duplicate_keys_target(work: Path) -> Target:
    """A frame YAML with lines repeated, keys renamed onto others, values swapped: read_yaml accepts it only
    when no mapping holds the same key twice."""
    path = work / "000069.yaml"
    lines = _FRAME_YAML.splitlines()

    def mutate(seed: bytes, rng: random.Random, pool: list[bytes]) -> bytes:
        text = seed.decode()
        rows = text.splitlines()
        for _ in range(rng.randint(1, 3)):
            op = rng.randrange(4)
            i = rng.randrange(len(rows))
            if op == 0:  # a line (a key) repeated
                rows.insert(i, rows[i])
            elif op == 1:  # a key renamed onto a sibling's name
                head, sep, rest = rows[i].partition(":")
                others = [r.partition(":")[0] for r in rows if r.partition(":")[0].strip() and
                          len(r) - len(r.lstrip()) == len(head) - len(head.lstrip())]
                rows[i] = rng.choice(others) + sep + rest if sep and others else rows[i]
            elif op == 2:  # a block appended again under the top level
                rows += rng.choice([["lidar_pose: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]"], ["vehicles: {}"],
                                    ["ego_speed: 1.0"], ["camera0: {}"]])
            else:
                return mutate_text("\n".join(rows), rng).encode("utf-8", "surrogatepass")
        return "\n".join(rows).encode()

    def parse(data: bytes) -> tuple[dict, bytes]:
        path.write_bytes(data)
        return read_yaml(path), data

    def check(result: tuple[dict, bytes]) -> None:
        _, data = result
        text = data.decode("utf-8", "replace")
        assert not _has_duplicate_keys(text), "a mapping with a duplicate key was accepted (the last one wins)"

    return Target(name="yaml-duplicate-keys", seeds=["\n".join(lines).encode()], mutate=mutate, parse=parse,
                  check=check, names_file=path.name)
