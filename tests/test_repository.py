"""A lean repository: no tracked file over 10 MB, and run folders and training state are ignored by git.

Training state (optimiser moments, RNG states) and run folders are products of a machine, not sources; the
packaged weights are the largest files the repository holds (a few MB each). Skipped outside a git checkout
(an unpacked source archive, an installed package)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
MAX_BYTES = 10 * 1024 * 1024


def _git(*args: str, stdin: str | None = None) -> str:
    return subprocess.run(["git", "-C", str(REPO), *args], input=stdin, capture_output=True, text=True,
                          check=True).stdout


@pytest.fixture(scope="module")
def checkout() -> Path:
    if shutil.which("git") is None:
        pytest.skip("git is not installed")
    try:
        top = _git("rev-parse", "--show-toplevel").strip()
    except subprocess.CalledProcessError:
        pytest.skip("not a git checkout")
    if Path(top).resolve() != REPO.resolve():
        pytest.skip(f"the repository root {REPO} is not the checkout's top ({top})")
    return REPO


def test_no_tracked_file_is_over_10_mb(checkout):
    # The index's blob of each tracked file (what a commit of it holds), sized by git itself.
    entries = [line.split("\t", 1) for line in _git("ls-files", "-s", "-z").split("\0") if line]
    blobs = {meta.split()[1]: path for meta, path in entries if meta.split()[0] != "160000"}  # no submodules
    sizes = _git("cat-file", "--batch-check=%(objectname) %(objectsize)", stdin="\n".join(blobs) + "\n")
    large = sorted((int(size), blobs[name]) for name, size in (line.split() for line in sizes.splitlines())
                   if int(size) > MAX_BYTES)
    assert not large, "tracked files over 10 MB: " + ", ".join(f"{p} ({s / 2**20:.1f} MB)" for s, p in large)


@pytest.mark.parametrize("path", [
    "runs/lite-bm2cp/checkpoints/step-00000420/state.safetensors",
    "experiments/progress/lite12/v2vnet/checkpoints/step-00000240/model.safetensors",
    "experiments/progress/lite12/v2vnet/metrics.jsonl",
    "somewhere/run/checkpoints/step-00000001/model.safetensors",
    "eval/lite-no_fusion/test.yaml",
    "model.pt",
    "runs/x/tensorboard/events.out.tfevents.1.host",
])
def test_run_folders_and_training_state_are_ignored(checkout, path):
    assert _git("check-ignore", "--no-index", path).strip() == path
