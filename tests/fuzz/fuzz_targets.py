"""Every fuzz target, by name: what tests/fuzz samples and benchmarks/bench_fuzz.py runs at length."""

from __future__ import annotations

from pathlib import Path

from fuzz_checkpoints import overrides_target, state_target, weights_target
from fuzz_core import Target
from fuzz_files import json_target, pcd_target, yaml_target
from fuzz_kinds import (duplicate_keys_target, envelope_target, names_target, ranges_target,
                        schema_target)
from fuzz_npz import predictions_target
from fuzz_os import lock_target, paths_target, signals_target, special_target
from fuzz_wire import gate_target, wire_target

BUILDERS = {"pcd": pcd_target, "yaml": yaml_target, "json": json_target, "predictions-npz": predictions_target,
            "checkpoint-weights": weights_target, "checkpoint-state": state_target, "key=value": overrides_target,
            "wire-frame": wire_target, "gate-frame": gate_target, "payload-schema": schema_target,
            "round-envelope": envelope_target, "config-ranges": ranges_target, "dataset-names": names_target,
            "yaml-duplicate-keys": duplicate_keys_target, "output-paths": paths_target, "run-lock": lock_target,
            "special-files": special_target, "signals": signals_target}
#: Targets whose cases are arrangements on the file system or runs of processes, not mutated bytes: tests/fuzz
#: samples them with seeded cases only (test_fuzz_readers.py), not through hypothesis' byte-level examples.
CASE_TARGETS = ("output-paths", "run-lock", "special-files", "signals")


def build_targets(work: Path, names: list[str] | None = None) -> dict[str, Target]:
    """The targets ``names`` (default all), their scratch files under ``work`` (one folder each)."""
    targets = {}
    for name in names or list(BUILDERS):
        folder = work / name.replace("=", "-")
        folder.mkdir(parents=True, exist_ok=True)
        targets[name] = BUILDERS[name](folder)
    return targets
