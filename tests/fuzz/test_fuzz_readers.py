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
from fuzz_targets import BUILDERS


@pytest.mark.parametrize("name", list(BUILDERS))
def test_seeds_are_valid(targets, name):
    for seed in targets[name].seeds:
        outcome = run_one(targets[name], seed)
        assert outcome.kind == "ok", describe(seed, outcome)


@pytest.mark.parametrize("name", list(BUILDERS))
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
_KIND_GENERATORS = ("payload-schema", "round-envelope", "config-ranges", "dataset-names", "yaml-duplicate-keys")
_KIND_CASES = 40


@pytest.mark.parametrize("name", _KIND_GENERATORS)
def test_issue_30_generators_find_nothing(targets, name):
    target = targets[name]
    for i in range(_KIND_CASES):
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
