"""Fixtures of the fuzz suite: every target built once per session, its scratch files in a temporary folder."""

from __future__ import annotations

import warnings

import pytest

from fuzz_core import Target
from fuzz_targets import build_targets


@pytest.fixture(scope="session")
def targets(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Target]:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the seeds' writers warn about nothing that matters here
        return build_targets(tmp_path_factory.mktemp("fuzz"))


@pytest.fixture(scope="session")
def scratch(tmp_path_factory: pytest.TempPathFactory):
    """A folder for the round-trip properties (hypothesis runs many examples per test function)."""
    return tmp_path_factory.mktemp("round-trip")
