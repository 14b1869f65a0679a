"""BEV pictures are written under a temporary name unique to each call, so two evaluations drawing into the same
run folder (``bm2cp eval --viz``) never rename each other's files away."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from bm2cp.viz.bev_plot import plot_frame
from bm2cp.eval.frames import FrameResult

PC_RANGE = (-20.0, -10.0, -3.0, 20.0, 10.0, 1.0)


def _frame() -> FrameResult:
    boxes = np.array([[5.0, 1.0, 0.0, 4.0, 2.0, 1.5, 0.3]], np.float32)
    return FrameResult(index=0, scenario="s", timestamp=1, ego_id=0, boxes=boxes, scores=np.array([0.9], np.float32),
                       gt_boxes=boxes.copy(), num_elements=0, num_value_elements=0, num_nonzero=0, num_bytes=0,
                       num_messages=0)


def test_two_writers_of_one_picture_do_not_share_a_temporary_file(tmp_path, monkeypatch):
    out = tmp_path / "viz" / "00000_s_000001.png"
    real_savefig = Figure.savefig
    targets: list[str] = []

    def savefig(fig, target, *args, **kwargs):
        targets.append(str(target))
        real_savefig(fig, target, *args, **kwargs)
        if len(targets) == 1:  # another process draws the same picture before this one renames its file
            plot_frame(out, _frame(), None, pc_range=PC_RANGE)

    monkeypatch.setattr(Figure, "savefig", savefig)
    plot_frame(out, _frame(), None, pc_range=PC_RANGE)
    assert len(targets) == 2 and targets[0] != targets[1]
    assert out.stat().st_size > 1000 and out.read_bytes().startswith(b"\x89PNG")
    assert [p.name for p in out.parent.iterdir()] == [out.name]  # no temporary file left behind
