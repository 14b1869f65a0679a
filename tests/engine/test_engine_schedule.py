"""Learning-rate schedules: closed-form values, the trainer's per-step rates, and exact resume under cosine."""

from __future__ import annotations

import math

import pytest

from bm2cp.engine.schedule import cosine_lr, multistep_lr
from bm2cp.engine.trainer import train
from bm2cp.errors import ConfigError
from engine_helpers import read_metrics, tiny_config, tiny_factory

COSINE = {"schedule": "cosine", "warmup_epochs": 1.0, "min_lr_factor": 0.01}


class Interrupt(Exception):
    pass


def test_multistep_values():
    assert multistep_lr(1.0, [2, 4], 0.1, 0) == 1.0
    assert multistep_lr(1.0, [2, 4], 0.1, 2) == pytest.approx(0.1)
    assert multistep_lr(1.0, [4, 2], 0.1, 5) == pytest.approx(0.01)


def test_cosine_values():
    assert cosine_lr(2.0, progress=0.0, warmup=0.25) == pytest.approx(0.2)        # warm-up start: 0.1 x lr
    assert cosine_lr(2.0, progress=0.125, warmup=0.25) == pytest.approx(1.1)      # half-way up the ramp
    assert cosine_lr(2.0, progress=0.25, warmup=0.25) == pytest.approx(2.0)       # peak
    mid = 0.01 + 0.99 * 0.5 * (1 + math.cos(math.pi * 0.5))
    assert cosine_lr(2.0, progress=0.625, warmup=0.25) == pytest.approx(2.0 * mid)
    assert cosine_lr(2.0, progress=1.0, warmup=0.25) == pytest.approx(0.02)       # min_factor x lr
    decay = [cosine_lr(1.0, progress=p / 100, warmup=0.0) for p in range(101)]
    assert all(a > b for a, b in zip(decay, decay[1:]))


def test_trainer_sets_cosine_rate_every_step(tmp_path):
    train(tiny_config(optim=COSINE), run_dir=tmp_path / "run", factory=tiny_factory)
    logged = [(r["step"], r["lr"]) for r in read_metrics(tmp_path / "run") if r["kind"] == "train"]
    assert len(logged) == 18  # 3 epochs x 6 steps
    # The rate of step s (1-based) is the schedule at the position before it: (s - 1) / 18 of the run.
    expected = [cosine_lr(0.01, progress=(s - 1) / 18, warmup=1 / 3) for s, _ in logged]
    assert [lr for _, lr in logged] == pytest.approx(expected)
    assert logged[0][1] < logged[5][1] and logged[6][1] > logged[-1][1]


def test_cosine_resume_is_exact(tmp_path):
    reference = tmp_path / "ref"
    train(tiny_config(optim=COSINE, ckpt_interval=2), run_dir=reference, factory=tiny_factory)

    def stop(state):
        if state.step == 9:  # mid-epoch 2, one step after the step-8 checkpoint
            raise Interrupt

    run = tmp_path / "run"
    with pytest.raises(Interrupt):
        train(tiny_config(optim=COSINE, ckpt_interval=2), run_dir=run, factory=tiny_factory, on_step=stop)
    train(tiny_config(optim=COSINE, ckpt_interval=2), run_dir=run, factory=tiny_factory, resume=True)

    def trajectory(path):
        return [(r["step"], r["loss"], r["lr"]) for r in read_metrics(path) if r["kind"] == "train"]

    assert trajectory(run) == trajectory(reference)


@pytest.mark.parametrize("bad", [{"schedule": "linear"}, {"schedule": "cosine", "warmup_epochs": 3},
                                 {"schedule": "cosine", "min_lr_factor": 0.0}])
def test_bad_schedule_is_named(bad):
    with pytest.raises(ConfigError, match="optim"):
        tiny_config(optim=bad)
