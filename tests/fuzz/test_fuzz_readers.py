"""Property of every reader (issue 15): a generated input (a valid file mutated: bit flips, truncations,
splices, nasty numbers and words, wrong dtypes and shapes, forged sizes) either parses into a valid value or
raises a BM2CPError of one line naming the file, in bounded CPU time. A bounded, deterministic sample of what
benchmarks/bench_fuzz.py runs at length. Inputs found to break a reader are kept, smallest first, in
test_fuzz_minimal_inputs.py (marked xfail while the reader still fails)."""

from __future__ import annotations

import random
import warnings

import pytest
from hypothesis import given
from hypothesis import strategies as st

from fuzz_core import FUZZ_SETTINGS, describe, run_one
from fuzz_targets import BUILDERS, CASE_TARGETS

_BYTE_TARGETS = [name for name in BUILDERS if name not in CASE_TARGETS]


@pytest.mark.parametrize("name", [name for name in BUILDERS if name != "signals"])
def test_seeds_are_valid(targets, name):
    for seed in targets[name].seeds:
        outcome = run_one(targets[name], seed)
        assert outcome.kind == "ok", describe(seed, outcome)


@pytest.mark.parametrize("name", _BYTE_TARGETS)
@FUZZ_SETTINGS
@given(rng=st.randoms(use_true_random=False))
def test_mutated_inputs_parse_or_fail_clearly(targets, name, rng: random.Random):
    target = targets[name]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # zipfile's duplicate names, numpy casts of the mutators
        data = target.generate(rng)
    outcome = run_one(target, data)
    assert not outcome.failed, describe(data, outcome, seeds=target.seeds)


# -- issue 30: a seeded sample of a few dozen cases per generator of tests/fuzz/fuzz_kinds.py ------------------
_KIND_GENERATORS = ("payload-schema", "round-envelope", "config-ranges", "dataset-names", "yaml-duplicate-keys",
                    "output-paths", "run-lock", "special-files")
_KIND_CASES = {"run-lock": 20}  # each run-lock case starts a few holder processes
_CASES = 40


@pytest.mark.parametrize("name", _KIND_GENERATORS)
def test_issue_30_generators_find_nothing(targets, name):
    target = targets[name]
    for i in range(_KIND_CASES.get(name, _CASES)):
        data = target.generate(random.Random(f"ci:{name}:{i}"))
        outcome = run_one(target, data)
        assert not outcome.failed, describe(data, outcome, seeds=target.seeds)


def test_wire_frame_mutator_reads_the_signed_flag_from_the_flags_byte(targets):
    """The wire-frame mutator recomputes the CRC of a signed frame in front of its tag (flags: byte 7)."""
    import zlib
    import struct

    from bm2cp.runtime.auth import TAG_BYTES

    target = targets["wire-frame"]
    signed = [s for s in target.seeds if s[7] & 1]
    assert signed
    hits = 0
    for i in range(200):
        rng = random.Random(f"flag:{i}")
        seed = rng.choice(signed)
        data = target.mutate(seed, rng, target.seeds)
        if len(data) > 40 + TAG_BYTES and data[7] & 1:
            body = data[:-4 - TAG_BYTES]
            hits += struct.unpack("<I", data[-4 - TAG_BYTES:-TAG_BYTES])[0] == zlib.crc32(body)
    assert hits > 20


@pytest.mark.slow
@pytest.mark.timeout(600)
@pytest.mark.parametrize("i", range(3))
def test_signals_generator_finds_nothing(targets, i):
    """A handful of seeded signal cases (each runs ``bm2cp simulate --workers N`` for seconds)."""
    target = targets["signals"]
    data = target.generate(random.Random(f"ci:signals:{i}"))
    outcome = run_one(target, data)
    assert not outcome.failed, describe(data, outcome, seeds=target.seeds)


@pytest.mark.slow
@pytest.mark.timeout(600)
@pytest.mark.parametrize("case", [
    # the spawned workers' start: a Ctrl-C to the whole group used to print their KeyboardInterrupt tracebacks
    {"delay_s": 0.0, "format": "opv2v", "signal": "SIGINT", "to": "group", "workers": 3},
    # the signal handler used to kill multiprocessing's resource tracker too: its relaunch printed KeyErrors
    {"delay_s": 1.5, "format": "opv2v", "signal": "SIGTERM", "to": "process", "workers": 2},
    {"delay_s": 0.3, "format": "dair", "signal": "SIGINT", "to": "group", "workers": 2},
])
def test_signal_cases_once_failing(targets, case):
    import json

    data = json.dumps(case, sort_keys=True).encode()
    outcome = run_one(targets["signals"], data)
    assert not outcome.failed, describe(data, outcome, seeds=targets["signals"].seeds)


def test_special_files_harness_catches_a_reader_that_blocks(tmp_path):
    """The special-files harness's wall-clock limit: a reader blocked opening a FIFO is reported, not waited on."""
    import os
    import time

    import fuzz_os

    fifo = tmp_path / "blocks.fifo"
    os.mkfifo(fifo)
    server = fuzz_os._Server()
    try:
        start = time.monotonic()
        with pytest.raises(fuzz_os.WallTimeExceeded):
            server.ask("unguarded", fifo, wall_s=2.0)
        assert time.monotonic() - start < 120
        assert server.ask("unguarded", tmp_path.parent)["status"] == "crash"  # a fresh server answers
    finally:
        server.stop()
