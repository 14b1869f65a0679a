"""The rank-0 records of a training run: ``train.log`` (and stderr), ``metrics.jsonl`` and TensorBoard."""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path

from tqdm import tqdm

from bm2cp.data.io.files import named_os_error, read_regular


class RunLog:
    """Rank-0 text log (``train.log`` + stderr), ``metrics.jsonl`` and TensorBoard."""

    def __init__(self, *, run_dir: Path, enabled: bool, tensorboard: bool, purge_step: int | None) -> None:
        self.enabled = enabled
        self.metrics_path = run_dir / "metrics.jsonl"
        self.text = open(run_dir / "train.log", "a") if enabled else None
        self.tb = None
        if enabled and tensorboard:
            from torch.utils.tensorboard import SummaryWriter  # imported here: it pulls in tensorboard

            self.tb = SummaryWriter(str(run_dir / "tensorboard"), purge_step=purge_step)

    def truncate_after(self, step: int) -> None:
        """Drop records logged after ``step`` (they belong to the part of an interrupted run that is redone)."""
        if not self.enabled or not self.metrics_path.is_file():
            return
        keep, torn = [], 0
        for line in read_regular(self.metrics_path, "log").decode("utf-8", errors="replace").splitlines():
            try:
                record = json.loads(line) if line.strip() else None
                at = record["step"] if isinstance(record, dict) else None
            except (ValueError, KeyError):  # a kill in the middle of a write leaves a torn last line
                at = None
            if at is None or not isinstance(at, int):
                torn += bool(line.strip())
            elif at <= step:
                keep.append(line)
        tmp = self.metrics_path.with_name(f".{self.metrics_path.name}.{os.getpid()}.tmp")
        try:
            tmp.write_text("".join(line + "\n" for line in keep))
            os.replace(tmp, self.metrics_path)
        except OSError as exc:  # a full disk: the old metrics.jsonl stays as it was
            tmp.unlink(missing_ok=True)
            raise named_os_error(exc, tmp) from None
        if torn:
            self.info(f"note: dropped {torn} unreadable line(s) of {self.metrics_path} (a write cut short)")

    def info(self, message: str) -> None:
        if self.enabled:
            tqdm.write(message, file=sys.stderr)
            assert self.text is not None
            try:
                self.text.write(message + "\n")
                self.text.flush()
            except OSError as exc:
                raise named_os_error(exc, self.text.name) from None

    def record(self, kind: str, step: int, epoch: int, values: dict[str, float]) -> None:
        if not self.enabled:
            return
        try:
            with open(self.metrics_path, "a") as f:
                # time: Unix seconds, so that a run's wall-clock training time can be read back
                # (experiments/train_time.py), across resumed processes too.
                f.write(json.dumps({"kind": kind, "step": step, "epoch": epoch, "time": round(time.time(), 1),
                                    **values}) + "\n")
        except OSError as exc:  # a full disk leaves at most a torn last line, which a resume drops
            raise named_os_error(exc, self.metrics_path) from None
        if self.tb is not None:
            for key, value in values.items():
                self.tb.add_scalar(f"{kind}/{key}", value, step)

    def close(self) -> None:
        if self.tb is not None:
            self.tb.close()
        if self.text is not None:
            self.text.close()
