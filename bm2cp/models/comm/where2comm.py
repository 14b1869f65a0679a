"""Where2comm spatial-confidence communication (Hu et al., NeurIPS 2022).

Confidence map: the per-agent detection head's sigmoid classification score, max over anchors, of each
agent's own features (given by the detector), optionally smoothed by a normalised Gaussian kernel
(Where2comm: 5 x 5, sigma 1). A collaborator sends the cells with confidence > ``threshold`` (0.01) at test
time; in training a random top-K (K ~ U(0, 1) * cells per agent, as the authors' code) so the fusion learns
from every sparsity level. The ego sends nothing and fuses all its own cells; an agent without valid
features sends nothing. Selection is a hard mask (no gradient through it, as in Where2comm).
Choice: the selection is made on the head's grid. Single scale (default): the backbone output is sent, the
configuration of Where2comm without its multi-scale option; with ``fusion.multiscale`` the same cells of the
first stage's output (level 0) are sent, as the release does (:mod:`bm2cp.models.multiscale`).
"""

from __future__ import annotations


import torch
import torch.nn.functional as F

from bm2cp.models.comm.send import send_cells
from bm2cp.models.parts import AgentFeatures, CommOutput, Communication


def gaussian_kernel(size: int, sigma: float) -> torch.Tensor:
    """(1, 1, size, size) float32 Gaussian summing to 1."""
    r = torch.arange(size, dtype=torch.float64) - (size - 1) / 2
    g = torch.exp(-(r[:, None] ** 2 + r[None, :] ** 2) / (2 * sigma * sigma))
    return (g / g.sum()).float().view(1, 1, size, size)


def random_topk_selection(conf: torch.Tensor) -> torch.Tensor:
    """(A, 1, H, W) scores -> (A, 1, H, W) {0, 1}: each agent's K highest-scoring cells, K drawn uniformly from
    0 .. H * W - 1 per agent (``torch.rand``), so that a fusion trained on it sees every sparsity."""
    a, _, h, w = conf.shape
    k = (torch.rand(a, device=conf.device) * (h * w)).long()
    order = torch.argsort(conf.reshape(a, -1), dim=1, descending=True)
    rank = torch.empty_like(order).scatter_(1, order, torch.arange(h * w, device=conf.device).expand(a, -1))
    return (rank < k[:, None]).to(conf.dtype).view(a, 1, h, w)


class Where2commCommunication(Communication):
    """Confidence-thresholded sparse BEV messages.

    Args:
        threshold: test-time confidence threshold (0.01).
        smooth_kernel: Gaussian kernel size for the confidence map (0 or 1: no smoothing).
        smooth_sigma: its standard deviation in cells.
        random_topk_train: in training, select a random top-K instead of thresholding.
    """

    needs_confidence = True
    reads_maps = False  # the confidence maps only

    def __init__(
        self, *, threshold: float = 0.01, smooth_kernel: int = 5, smooth_sigma: float = 1.0,
        random_topk_train: bool = True,
    ) -> None:
        super().__init__()
        self.threshold = threshold
        self.random_topk_train = random_topk_train
        self.smooth_kernel = smooth_kernel if smooth_kernel and smooth_kernel > 1 else 0
        if self.smooth_kernel:
            self.register_buffer("kernel", gaussian_kernel(smooth_kernel, smooth_sigma), persistent=False)

    def selection(self, confidence: torch.Tensor) -> torch.Tensor:
        """(A, 1, H, W) confidence -> (A, 1, H, W) float {0, 1} cells to send (before ego / validity rules)."""
        conf = confidence.detach()
        if self.smooth_kernel:
            conf = F.conv2d(conf, self.kernel.to(conf.dtype), padding=self.smooth_kernel // 2)
        if self.training and self.random_topk_train:
            return random_topk_selection(conf)
        return (conf > self.threshold).to(conf.dtype)

    def forward(
        self,
        features: AgentFeatures,
        *,
        record_len: torch.Tensor,
        to_ego: torch.Tensor,
        confidence: torch.Tensor | None,
    ) -> CommOutput:
        if confidence is None:
            raise ValueError("Where2comm communication needs the per-agent confidence maps")
        return send_cells(features, record_len=record_len, to_ego=to_ego, selection=self.selection(confidence))


