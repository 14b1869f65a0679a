"""Data order that is a pure function of (seed, epoch, rank), so a resumed run sees the same batches.

- :class:`ResumableSampler` is a :class:`~torch.utils.data.DistributedSampler` (it also serves one process:
  ``num_replicas=1``) that can skip the samples of the batches already done in the interrupted epoch.
- :class:`ShardSampler` splits an evaluation set over ranks without padding duplicates (duplicates would
  count frames twice in AP).
- :class:`SeededDataset` makes each sample's own randomness (augmentation, noise, sensor drop) a function of
  (seed, epoch, index), independent of which worker loads it and of what was loaded before: it seeds the
  global generators before the wrapped ``__getitem__`` and restores them afterwards.
"""

from __future__ import annotations

import random
from typing import Iterator, Sized

import numpy as np
import torch
from torch.utils.data import Dataset, DistributedSampler, Sampler


class ResumableSampler(DistributedSampler):
    """DistributedSampler whose epoch ``e`` order is fixed by ``seed + e`` and that can start mid-epoch.

    ``set_position(epoch, skip)`` selects the epoch and drops the first ``skip`` indices of this rank's share.
    """

    def __init__(self, dataset: Sized, *, num_replicas: int, rank: int, shuffle: bool, seed: int) -> None:
        super().__init__(dataset, num_replicas=num_replicas, rank=rank, shuffle=shuffle, seed=seed, drop_last=False)
        self.skip = 0

    def set_position(self, epoch: int, skip: int = 0) -> None:
        self.set_epoch(epoch)
        self.skip = skip

    def __iter__(self) -> Iterator[int]:
        indices = list(super().__iter__())
        return iter(indices[self.skip:])

    def __len__(self) -> int:
        return max(0, self.num_samples - self.skip)


class ShardSampler(Sampler[int]):
    """Indices ``rank, rank + world, ...`` of ``range(n)`` in order, with no padding."""

    def __init__(self, n: int, *, rank: int = 0, world_size: int = 1) -> None:
        self.indices = list(range(rank, n, world_size))

    def __iter__(self) -> Iterator[int]:
        return iter(self.indices)

    def __len__(self) -> int:
        return len(self.indices)


def sample_seed(seed: int, epoch: int, index: int) -> int:
    """A 63-bit seed mixing the three numbers (SplitMix64-style), so nearby inputs give unrelated streams."""
    z = (seed * 0x9E3779B97F4A7C15 + epoch * 0xBF58476D1CE4E5B9 + index * 0x94D049BB133111EB) & (2**64 - 1)
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & (2**64 - 1)
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & (2**64 - 1)
    return (z ^ (z >> 31)) & (2**63 - 1)


class SeededDataset(Dataset):
    """Wraps a map-style dataset so that item ``i`` in epoch ``e`` draws from generators seeded by
    ``sample_seed(seed, e, i)``; the caller's generator states are left untouched."""

    def __init__(self, dataset: Dataset, *, seed: int) -> None:
        self.dataset = dataset
        self.seed = seed
        self.epoch = 0

    def set_epoch(self, epoch: int) -> None:
        self.epoch = epoch

    def __len__(self) -> int:
        return len(self.dataset)  # type: ignore[arg-type]

    def __getitem__(self, index: int):
        s = sample_seed(self.seed, self.epoch, int(index))
        saved = (random.getstate(), np.random.get_state(), torch.get_rng_state())
        random.seed(s)
        np.random.seed(s % 2**32)
        torch.manual_seed(s)
        try:
            return self.dataset[index]
        finally:
            random.setstate(saved[0])
            np.random.set_state(saved[1])
            torch.set_rng_state(saved[2])
