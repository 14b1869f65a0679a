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
