"""A torch ``Dataset`` of :class:`CooperativeSample` s over a dataset reader (OPV2V or DAIR-V2X-C).

Per item: load the frame (and the delayed frame when the config asks for a time delay), choose the ego (random
in training, fixed at test), build the sample (range, max agents, GT, noise, sensors), augment (training), keep
the GT boxes whose 8 corners lie in ``pc_range`` (after the augmentation, so a box rotated into the grid keeps
its label and one rotated out loses it; the builder keeps the candidates from
:func:`~bm2cp.data.augment.covering_range`), drop sensors at random (training, optional), and resize the
cameras to the model's input size with the matching intrinsics. Randomness is drawn from a generator seeded by
``(seed, epoch, item)``, so an item is reproducible across runs and DataLoader workers and changes between epochs (:meth:`CooperativeDataset.set_epoch`). The dataset holds only the reader, the index and configs:
it is picklable, as ``DataLoader(num_workers > 0)`` needs.
"""

from __future__ import annotations

import dataclasses
from typing import Literal, Protocol

import numpy as np
from torch.utils.data import Dataset

from bm2cp.data.augment import AugmentConfig, Augmenter, covering_range
from bm2cp.data.cooperative import CooperativeConfig, CooperativeSampleBuilder
from bm2cp.data.image_ops import fit_view
from bm2cp.data.sample import CooperativeSample
from bm2cp.data.sensors import SensorDropoutConfig, drop_sensors
from bm2cp.data.types import AgentFrame, DatasetIndex, ScenarioFrame
from bm2cp.errors import BM2CPError
from bm2cp.geometry.boxes import boxes_in_range

Modalities = Literal["lidar", "camera", "both"]

# Streams of the per-item generator, kept apart so that turning one feature on does not change another's draws.
_STREAM_EGO, _STREAM_AUGMENT, _STREAM_DROPOUT = 1, 2, 3


class FrameReader(Protocol):
    """What the dataset needs of a reader (``OPV2VReader`` / ``DAIRReader``)."""

    def index(self) -> DatasetIndex: ...

    def load(self, split: str, scenario: str, timestamp: int, *, load_points: bool = True,
             load_images: bool = True) -> ScenarioFrame: ...


class SampleError(BM2CPError):
    """An item of a :class:`CooperativeDataset` could not be built; the message names the frame and the cause."""


class CooperativeDataset(Dataset):
    """Cooperative samples of one split.

    Args:
        reader: a dataset reader (``.index()``, ``.load(...)``).
        split: ``train`` / ``validate`` / ``test``.
        config: how samples are formed.
        image_hw: model input image size (H, W); ``None`` keeps the dataset's size.
        resize_hw: resize to this size before cropping ``image_hw`` (bottom-aligned, centred); default ``image_hw``.
        augment: global augmentation, applied only when ``training``; ``None`` = off.
        sensor_dropout: random drop of an agent's LiDAR or cameras, applied only when ``training``; ``None`` = off.
        modalities: which sensors to read from disk (``lidar`` skips images, ``camera`` skips point clouds).
        training: draw a random ego per item (when the config allows it) and apply ``augment``.
        seed: seed of the per-item randomness (ego, augmentation, sensor drop-out; the noise has its own seed in
            ``config``).
    """

    def __init__(self, *, reader: FrameReader, split: str, config: CooperativeConfig,
                 image_hw: tuple[int, int] | None = None, resize_hw: tuple[int, int] | None = None,
                 augment: AugmentConfig | None = None,
                 sensor_dropout: SensorDropoutConfig | None = None, modalities: Modalities = "both",
                 training: bool = False, seed: int = 0) -> None:
        if modalities not in ("lidar", "camera", "both"):
            raise ValueError(f"modalities must be 'lidar', 'camera' or 'both', got {modalities!r}")
        self.reader = reader
        self.split = split
        self.config = config
        self.image_hw = None if image_hw is None else (int(image_hw[0]), int(image_hw[1]))
        self.resize_hw = None if resize_hw is None else (int(resize_hw[0]), int(resize_hw[1]))
        self.augmenter = Augmenter(config=augment) if augment is not None else None
        self.sensor_dropout = sensor_dropout
        self.modalities = modalities
        self.training = training
        self.seed = int(seed)
        self.epoch = 0
        self.builder = CooperativeSampleBuilder(config=config)
        augmenting = training and augment is not None
        self.gt_range = covering_range(config.pc_range, augment) if augmenting else config.pc_range
        self.index = reader.index()
        self.frames = self.index.frames(split)
        self._timestamps = self.index.timestamps.get(split, {})
        self._position = {(s, t): k for s, ts in self._timestamps.items() for k, t in enumerate(ts)}

    def __len__(self) -> int:
        return len(self.frames)

    def set_epoch(self, epoch: int) -> None:
        """Change the random draws (ego, augmentation, noise) of every item for a new epoch."""
        self.epoch = int(epoch)

    def _rng(self, item: int, stream: int) -> np.random.Generator:
        return np.random.default_rng(np.random.SeedSequence([self.seed & 0xFFFFFFFF, self.epoch, item, stream]))

    def _load(self, scenario: str, timestamp: int) -> ScenarioFrame:
        return self.reader.load(self.split, scenario, timestamp, load_points=self.modalities != "camera",
                                load_images=self.modalities != "lidar")

    def _delayed(self, current: ScenarioFrame, scenario: str, timestamp: int) -> tuple[ScenarioFrame | None, int]:
        """The frame ``time_delay`` frames before ``current`` (clamped at the scenario's first frame; the reader
        interface loads whole frames, so the ego's old data are read too) and the delay actually applied."""
        delay = self.config.time_delay
        if delay <= 0:
            return None, 0
        stamps = self._timestamps[scenario]
        pos = self._position[(scenario, timestamp)]
        earlier = max(0, pos - delay)
        if earlier == pos:
            return current, 0
        return self._load(scenario, stamps[earlier]), pos - earlier

    def _resize(self, agent: AgentFrame) -> AgentFrame:
        if agent.cameras is None or self.image_hw is None:
            return agent
        return dataclasses.replace(agent, cameras=[fit_view(v, self.image_hw, resize_hw=self.resize_hw)
                                                   for v in agent.cameras])

    def _filter_gt(self, sample: CooperativeSample) -> CooperativeSample:
        """Keep the GT boxes (and ids) whose 8 corners lie in ``pc_range``, in the (augmented) ego frame."""
        inside = np.asarray(boxes_in_range(sample.gt_boxes, np.asarray(self.config.pc_range), mode="all_corners"),
                            bool)
        if inside.all():
            return sample
        return dataclasses.replace(sample, gt_boxes=sample.gt_boxes[inside], gt_ids=sample.gt_ids[inside])

    def build(self, item: int) -> CooperativeSample:
        """The sample of ``item`` (exceptions propagate unwrapped; :meth:`__getitem__` names the frame)."""
        scenario, timestamp = self.frames[item]
        frame = self._load(scenario, timestamp)
        delayed, applied = self._delayed(frame, scenario, timestamp)
        rng_ego = self._rng(item, _STREAM_EGO) if self.training else None
        ego_id = self.builder.choose_ego(frame, rng=rng_ego)
        sample = self.builder.build(frame, ego_id=ego_id, delayed_frame=delayed, applied_delay=applied,
                                    epoch=self.epoch if self.training else 0, gt_range=self.gt_range)
        if self.training and self.augmenter is not None:
            sample = self.augmenter(sample, self._rng(item, _STREAM_AUGMENT))
        sample = self._filter_gt(sample)
        if self.training and self.sensor_dropout is not None:
            rng = self._rng(item, _STREAM_DROPOUT)
            draws = [float(u) for u in rng.random(len(sample.agents))]
            sample = dataclasses.replace(sample, agents=drop_sensors(sample.agents, self.sensor_dropout, draws))
        if self.image_hw is not None:
            sample = dataclasses.replace(sample, agents=[self._resize(a) for a in sample.agents])
        return sample

    def __getitem__(self, item: int) -> CooperativeSample:
        if not -len(self) <= item < len(self):
            raise IndexError(f"item {item} out of range for {len(self)} frames of split {self.split!r}")
        item = item % len(self)
        scenario, timestamp = self.frames[item]
        try:
            return self.build(item)
        except Exception as exc:  # re-raised with the frame named; the cause stays chained
            raise SampleError(f"{self.index.root}: split {self.split!r}, scenario {scenario!r}, frame {timestamp} "
                              f"(item {item}): {type(exc).__name__}: {exc}") from exc
