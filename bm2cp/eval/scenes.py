"""Which scene each frame belongs to: the unit a bootstrap of AP resamples (:mod:`bm2cp.eval.bootstrap`).

Frames of one scene (an OPV2V / synthetic scenario, a DAIR-V2X-C sequence) share the road, the traffic and the
agents, so their detection errors are correlated: resampling frames as if they were independent understates the
uncertainty. The units are, in order of preference:

1. the scenes stored with the frames (a predictions file's ``scene_ids``, a :class:`FrameResult`'s scenario);
2. for predictions files written before ``scene_ids`` existed, the scene read back from frame ids in the
   evaluator's format ``split/scenario/timestamp[/ego<id>]`` (:func:`bm2cp.eval.scoring.frame_id`), when every
   frame id has that form;
3. otherwise each frame on its own, which the result states (an interval that ignores within-scene correlation).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence

from bm2cp.eval.predictions import FramePredictions

#: A frame id as :func:`bm2cp.eval.scoring.frame_ids` writes it: split, scenario, six-digit (or longer)
#: timestamp and, where one timestamp has several egos, ``/ego<id>``.
_FRAME_ID = re.compile(r"(?P<scene>[^/]+/[^/]+)/\d{6,}(?:/ego-?\d+)?")

STORED = "stored"
FROM_FRAME_IDS = "frame ids"
NONE = "none"


@dataclass(frozen=True, kw_only=True)
class Units:
    """What a bootstrap resamples.

    Attributes:
        labels: per frame, in the frames' order, the label of its unit (frames with one label form one unit).
        kind: "scene" (units are scenes) or "frame" (each frame is its own unit).
        source: where the scenes come from: :data:`STORED`, :data:`FROM_FRAME_IDS` or :data:`NONE`.
    """

    labels: tuple[str, ...]
    kind: str
    source: str

    @property
    def count(self) -> int:
        """The number of distinct units."""
        return len(set(self.labels))

    def describe(self) -> str:
        """One line for tables: what is resampled and why, e.g. ``4 scenes (stored with the frames)``."""
        n = self.count
        if self.source == STORED:
            return f"{n} scene{'s' * (n != 1)} (stored with the frames)"
        if self.source == FROM_FRAME_IDS:
            return f"{n} scene{'s' * (n != 1)} (read from the frame ids: the file stores no scene ids)"
        return (f"{n} frame{'s' * (n != 1)}: the file stores no scenes, so frames are resampled as if "
                "independent (frames of one scene are correlated: expect too narrow an interval)")

    def to_dict(self) -> dict[str, object]:
        """``{"unit": "scene" | "frame", "units": N, "unit_source": "stored" | "frame ids" | "none"}``."""
        return {"unit": self.kind, "units": self.count, "unit_source": self.source}


def scenario_units(*, scenarios: Sequence[str]) -> Units:
    """Units of frames whose scenarios are known (the evaluator's frames: ``FrameResult.scenario``)."""
    return Units(labels=tuple(str(s) for s in scenarios), kind="scene", source=STORED)


def scene_of_frame_id(frame_id: str) -> str | None:
    """``split/scenario`` of a frame id in the evaluator's format, else None."""
    match = _FRAME_ID.fullmatch(frame_id)
    return None if match is None else match["scene"]


def prediction_units(*, frames: Sequence[FramePredictions]) -> Units:
    """Units of a predictions file's frames: stored scenes, else scenes read from the frame ids, else frames
    (see the module docstring). A file whose frames have a stored scene only in part falls back as if none had."""
    if frames and all(f.scene is not None for f in frames):
        return Units(labels=tuple(str(f.scene) for f in frames), kind="scene", source=STORED)
    parsed = [scene_of_frame_id(f.frame_id) for f in frames]
    if frames and all(p is not None for p in parsed):
        return Units(labels=tuple(str(p) for p in parsed), kind="scene", source=FROM_FRAME_IDS)
    return Units(labels=tuple(f.frame_id for f in frames), kind="frame", source=NONE)


def same_partition(a: Units, b: Units) -> bool:
    """Whether ``a`` and ``b`` (of the same frames, in the same order) group the frames alike, whatever the
    labels are called."""
    if len(a.labels) != len(b.labels):
        return False
    pairs = set(zip(a.labels, b.labels))
    return len(pairs) == a.count == b.count
