"""Bad input to ``bm2cp train`` / ``eval`` / ``simulate``: exit 2 with one line naming the file or flag, the key
and the problem, raised before any model, data or inference (issue 15: train / eval / checkpoints / CLI)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest
import torch
from safetensors import safe_open
from safetensors.torch import load_file, save_file

from bm2cp.cli import main
from bm2cp.data.collate import Collator
from bm2cp.engine.checkpoint import CheckpointManager, load_model_weights
from bm2cp.engine.evaluate import EvalRequest, default_result_path, evaluate_checkpoint
from bm2cp.engine.trainer import train
from bm2cp.errors import CheckpointError
from engine_helpers import TinyDataset, TinyDetector, tiny_config, tiny_factory

PRETRAINED = Path(__file__).resolve().parents[2] / "bm2cp" / "pretrained"


def _fails(argv: list[str], capsys, *words: str) -> str:
    """Run the CLI; it must exit 2 with one stderr line holding ``words`` and no traceback."""
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    for word in words:
        assert word in lines[0], (word, lines[0])
    return lines[0]


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("bad-input") / "run"
    cfg = tiny_config()
    cfg.optim.epochs = 1
    train(cfg, run_dir=folder, factory=lambda c: tiny_factory(c, n_train=4, n_val=2))
    return folder


def _weights(run: Path) -> Path:
    return CheckpointManager(directory=run / "checkpoints").last() / "model.safetensors"


def _rewrite_weights(src: Path, dst: Path, *, meta: dict | None = None, edit=None) -> Path:
    with safe_open(str(src), framework="pt") as f:
        metadata = {**f.metadata(), **(meta or {})}
    tensors = load_file(str(src))
    if edit is not None:
        tensors = {k: edit(v) for k, v in tensors.items()}
    dst.parent.mkdir(parents=True, exist_ok=True)
    save_file(tensors, str(dst), metadata=metadata)
    return dst


def _evaluate(req: EvalRequest):
    def no_build(*args, **kwargs):
        raise AssertionError("the model or data was built before the bad input was found")

    return evaluate_checkpoint(req, build_model=no_build, build_dataset=no_build, build_collate=no_build)


# -- checkpoint metadata and weights ------------------------------------------------------------------------
def test_metadata_epoch_not_an_integer_fails_before_inference(run, tmp_path, capsys):
    bad = _rewrite_weights(_weights(run), tmp_path / "w.safetensors", meta={"epoch": "twelve"})
    _fails(["eval", str(bad)], capsys, str(bad), "'epoch'", "'twelve'", "integer")
    with pytest.raises(CheckpointError, match="'epoch'"):
        _evaluate(EvalRequest(path=bad))


@pytest.mark.parametrize("edit, words", [
    (lambda t: t.to(torch.int8) if t.is_floating_point() else t, ("wrong kind of dtype", "torch.int8")),
    (lambda t: t.to(torch.complex64) if t.is_floating_point() else t, ("wrong kind of dtype", "torch.complex64")),
    (lambda t: torch.full_like(t, float("nan")) if t.is_floating_point() else t, ("NaN or infinite",)),
])
def test_integer_or_nan_weights_are_refused(run, tmp_path, edit, words):
    bad = _rewrite_weights(_weights(run), tmp_path / "w.safetensors", edit=edit)
    with pytest.raises(CheckpointError) as info:
        load_model_weights(TinyDetector(), bad, model_name="tiny")
    assert str(bad) in str(info.value) and "encoder.weight" in str(info.value)
    for word in words:
        assert word in str(info.value)


# -- config values ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("override, key", [
    ("optim.lr=.nan", "optim.lr"), ("optim.lr=.inf", "optim.lr"), ("optim.lr=5.0", "optim.lr"),
    ("optim.grad_clip=.nan", "optim.grad_clip"), ("optim.weight_decay=-0.0001", "optim.weight_decay"),
    ("optim.betas=[0.9, 1.5]", "optim.betas[1]"), ("optim.gamma=.inf", "optim.gamma"),
    ("optim.warmup_epochs=.nan", "optim.warmup_epochs"), ("optim.milestones=[-3]", "optim.milestones"),
    ("run.seed=-1", "run.seed"), (f"run.seed={10**30}", "run.seed"),
])
def test_non_finite_or_out_of_range_optim_values(tmp_path, capsys, override, key):
    cfg = tmp_path / "exp.yaml"
    cfg.write_text("name: x\n")
    _fails(["train", str(cfg), override, "--out", str(tmp_path / "run")], capsys, "exp.yaml", key)
    assert not (tmp_path / "run").exists()


# -- output paths -------------------------------------------------------------------------------------------
def test_out_pointing_at_a_file(tmp_path, capsys):
    cfg = tmp_path / "exp.yaml"
    cfg.write_text("name: x\n")
    taken = tmp_path / "taken"
    taken.write_text("keep me\n")
    _fails(["train", str(cfg), "--out", str(taken)], capsys, str(taken), "not a folder")
    _fails(["train", str(cfg), "--out", str(taken / "run")], capsys, str(taken), "is a file")
    _fails(["simulate", "--out", str(taken), "--frames", "1", "--no-progress"], capsys, "--out", str(taken),
           "not a folder")
    assert taken.read_text() == "keep me\n"


def test_save_predictions_folder_is_refused_before_inference(run, tmp_path, capsys):
    folder = tmp_path / "preds"
    folder.mkdir()
    _fails(["eval", str(run), "--save-predictions", str(folder), "--out", str(tmp_path / "r.yaml")], capsys,
           "--save-predictions", str(folder), "folder")
    as_folder = tmp_path / "res.yaml"
    as_folder.mkdir()
    _fails(["eval", str(run), "--out", str(as_folder)], capsys, "--out", str(as_folder), "is a folder")
    assert not (tmp_path / "r.yaml").exists()


# -- devices and eval settings ------------------------------------------------------------------------------
def test_unknown_or_absent_device(run, tmp_path, capsys):
    cfg = tmp_path / "exp.yaml"
    cfg.write_text("name: x\n")
    _fails(["train", str(cfg), "run.device=tpu:9", "--out", str(tmp_path / "a")], capsys, "run.device", "tpu:9")
    _fails(["train", str(cfg), "run.device=cuda:999", "--out", str(tmp_path / "b")], capsys, "run.device",
           "cuda:999", "this machine has")
    _fails(["eval", str(run), "--device", "tpu:9"], capsys, "--device", "tpu:9")
    if torch.cuda.device_count() <= 7:
        _fails(["eval", str(run), "--device", "cuda:7"], capsys, "--device", "cuda:7", "this machine has")


@pytest.mark.parametrize("value", ["nan", "inf", "-0.5"])
def test_noise_std_must_be_finite_and_non_negative(run, tmp_path, capsys, value):
    _fails(["eval", str(run), "--noise-std", value, "--out", str(tmp_path / "r.yaml")], capsys, "--noise-std",
           value)


# -- default result paths -----------------------------------------------------------------------------------
def test_packaged_weights_default_result_goes_to_the_working_directory(tmp_path, monkeypatch):
    weights = PRETRAINED / "lite-no_fusion.safetensors"
    if not weights.is_file():
        pytest.skip("packaged weights not present")
    inside = PRETRAINED / "eval"
    existed = inside.exists()
    monkeypatch.chdir(tmp_path)
    try:
        report = evaluate_checkpoint(EvalRequest(path=weights, batch_size=2),
                                     build_dataset=lambda cfg, split, **kw: TinyDataset(2, 3),
                                     build_collate=lambda cfg: Collator())
        assert report.result_path == tmp_path / "eval" / "lite-no_fusion" / "test.yaml"
        assert report.result_path.is_file()
        assert existed or not inside.exists()
    finally:
        if not existed and inside.exists():  # what the unfixed code wrote into the package
            shutil.rmtree(inside)


def test_default_result_path_of_runs_and_checkpoint_folders(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    run = Path("/r/run")
    assert default_result_path(run / "checkpoints/step-1/model.safetensors", run, "test") == run / "eval/test.yaml"
    assert default_result_path(Path("/x/step-7/model.safetensors"), None, "test") == tmp_path / "eval/step-7/test.yaml"


def test_a_data_error_in_a_loader_worker_stays_one_line():
    """A DataLoader worker re-raises errors in the main process from their text alone: a DataFormatError comes
    back as one, with its file and problem, not as the worker's traceback."""
    from torch.utils.data import DataLoader, Dataset

    from bm2cp.errors import DataFormatError

    class Broken(Dataset):
        def __len__(self) -> int:
            return 2

        def __getitem__(self, i):
            raise DataFormatError("/data/s1/641/000068.pcd", "binary body holds 12 bytes more than POINTS says")

    with pytest.raises(DataFormatError) as err:
        next(iter(DataLoader(Broken(), num_workers=1)))
    assert str(err.value) == "/data/s1/641/000068.pcd: binary body holds 12 bytes more than POINTS says"
    assert str(err.value.path) == "/data/s1/641/000068.pcd"
