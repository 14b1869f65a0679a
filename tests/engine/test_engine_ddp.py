"""DistributedDataParallel under ``torchrun``: two gloo processes end with identical parameters, equal to
one process training on the same batches (batch 2 = 2 ranks x 1)."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import torch
from safetensors.torch import load_file

from bm2cp.engine.checkpoint import CheckpointManager
from bm2cp.engine.trainer import train
from engine_helpers import read_metrics, tiny_config, tiny_factory

HERE = Path(__file__).parent

SCRIPT = """
import sys
import torch
from safetensors.torch import save_file
from bm2cp.engine.trainer import train
from engine_helpers import tiny_config, tiny_factory

holder = {}

def factory(cfg):
    parts = tiny_factory(cfg, dropout=0.0)
    holder["model"] = parts.model
    return parts

rank = int(__import__("os").environ["RANK"])
cfg = tiny_config(ckpt_interval=0)
cfg.optim.batch_size = 1
cfg.optim.epochs = 2
train(cfg, run_dir=sys.argv[1], factory=factory)
save_file({k: v.contiguous() for k, v in holder["model"].state_dict().items()}, f"{sys.argv[1]}/rank{rank}.safetensors")
"""


def test_two_gloo_processes_end_identical(tmp_path):
    script = tmp_path / "ddp_tiny.py"
    script.write_text(textwrap.dedent(SCRIPT))
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(HERE), os.environ.get("PYTHONPATH", "")]),
           "OMP_NUM_THREADS": "1"}
    run = tmp_path / "ddp"
    proc = subprocess.run([sys.executable, "-m", "torch.distributed.run", "--standalone", "--nproc_per_node=2",
                           str(script), str(run)], env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-3000:]
    r0, r1 = load_file(str(run / "rank0.safetensors")), load_file(str(run / "rank1.safetensors"))
    assert r0.keys() == r1.keys() and all(torch.equal(r0[k], r1[k]) for k in r0)
    assert len(CheckpointManager(directory=run / "checkpoints").step_dirs()) >= 1
    log = (run / "train.log").read_text()
    assert log.count("model tiny:") == 1 and "2 process(es)" in log  # rank 0 alone writes the log
    # rank 0 alone logged: one line per step, 12 samples / 2 ranks = 6 steps per epoch
    steps = [r["step"] for r in read_metrics(run) if r["kind"] == "train"]
    assert steps == list(range(1, 13))

    # One process with batch 2 sees the same pairs (DistributedSampler: rank r takes perm[r::2]).
    single = tmp_path / "single"
    holder = {}

    def factory(cfg):
        parts = tiny_factory(cfg, dropout=0.0)
        holder["model"] = parts.model
        return parts

    cfg = tiny_config(ckpt_interval=0)
    cfg.optim.epochs = 2
    train(cfg, run_dir=single, factory=factory)
    ref = holder["model"].state_dict()
    # Same gradients up to float rounding of the all-reduce average vs. the in-batch mean.
    assert all(torch.allclose(ref[k], r0[k], atol=1e-5, rtol=1e-4) for k in ref)
    # ...and the validation (sharded over the two ranks, gathered on rank 0) saw every frame once.
    val = [r for r in read_metrics(run) if r["kind"] == "val"]
    single_val = [r for r in read_metrics(single) if r["kind"] == "val"]
    assert len(val) == 2 and val[-1]["comm_mean_elements"] == single_val[-1]["comm_mean_elements"]
